// Extended XYZ (ASE, OVITO, QUIP) and plain XYZ. One frame is
//   N
//   comment line: key=value pairs for extended XYZ, e.g.
//       Lattice="10 0 0 0 10 0 0 0 1" Properties=species:S:1:pos:R:3:id:I:1 Time=0.25
//   N rows of whitespace-separated columns, as Properties lists them (name:type:count; type
//   S string, R real, I integer, L logical); plain XYZ: "species x y z".
// Positions come from the property pos (also Pos, position, positions), ids from id (also ID,
// identifier, particle_id); without ids, atoms are the rows in order (every frame must then have
// as many). Time: the comment's Time= (or time=, t=) if every frame has one, else Timestep= /
// step= times --dt, else the frame's index times --dt. Values may be quoted "..." or {...}.
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "stats/format_parsers.hpp"
#include "stats/input_error.hpp"
#include "stats/number_parsing.hpp"

namespace anomdiff::stats::detail {

namespace {

struct Columns {
  std::size_t count = 4;  // species x y z
  std::size_t x = 1, y = 2;
  std::optional<std::size_t> id;
};

enum class TimeSource { kUnknown, kTime, kStep, kFrameIndex };

struct Comment {
  std::optional<std::string> properties;
  std::optional<double> time;
  std::optional<double> step;
};

bool name_is(std::string_view name, std::initializer_list<std::string_view> names) {
  for (std::string_view n : names) {
    if (name == n) return true;
  }
  return false;
}

// key=value pairs; a value may be "quoted" or {braced}. Tokens without '=' are ignored (plain
// XYZ comments are free text).
Comment parse_comment(std::string_view line, const std::string& source, long number) {
  Comment c;
  std::size_t k = 0;
  auto skip_blanks = [&] {
    while (k < line.size() && (line[k] == ' ' || line[k] == '\t')) ++k;
  };
  while (skip_blanks(), k < line.size()) {
    const std::size_t key_begin = k;
    while (k < line.size() && line[k] != '=' && line[k] != ' ' && line[k] != '\t') ++k;
    const std::string_view key = line.substr(key_begin, k - key_begin);
    if (k >= line.size() || line[k] != '=') continue;  // a bare word
    ++k;
    std::string_view value;
    if (k < line.size() && (line[k] == '"' || line[k] == '{')) {
      const char close = line[k] == '"' ? '"' : '}';
      const std::size_t end = line.find(close, k + 1);
      if (end == std::string_view::npos) {
        throw TrajectoryInputError(source, number,
                                   "extended XYZ comment: the value of '" + std::string(key) +
                                       "' has no closing " + close);
      }
      value = line.substr(k + 1, end - k - 1);
      k = end + 1;
    } else {
      const std::size_t begin = k;
      while (k < line.size() && line[k] != ' ' && line[k] != '\t') ++k;
      value = line.substr(begin, k - begin);
    }
    auto number_of = [&](const char* what) {
      const ParsedNumber v = parse_finite_double(trim(value));
      if (v.error) {
        throw TrajectoryInputError(source, number,
                                   std::string(what) + " '" + std::string(value) + "': " + v.error);
      }
      return v.value;
    };
    if (name_is(key, {"Properties", "properties"})) {
      c.properties = std::string(value);
    } else if (name_is(key, {"Time", "time", "t"})) {
      c.time = number_of("Time");
    } else if (name_is(key, {"Timestep", "timestep", "step", "Step"})) {
      c.step = number_of("Timestep");
    }
  }
  return c;
}

Columns parse_properties(const std::string& spec, const std::string& source, long number) {
  std::vector<std::string_view> parts;
  split_fields(spec, ':', parts);
  if (parts.size() % 3 != 0) {
    throw TrajectoryInputError(source, number,
                               "Properties='" + spec + "' is not a list of name:type:count");
  }
  Columns c;
  c.count = 0;
  std::optional<std::size_t> pos;
  for (std::size_t i = 0; i < parts.size(); i += 3) {
    const std::string_view name = parts[i], type = parts[i + 1];
    const std::optional<long> n = parse_integer(parts[i + 2]);
    if (!n || *n < 1 || *n > 1000 || type.size() != 1 ||
        std::string_view("SRIL").find(type) == std::string_view::npos) {
      throw TrajectoryInputError(source, number,
                                 "Properties='" + spec + "': '" + std::string(name) + ":" +
                                     std::string(type) + ":" + std::string(parts[i + 2]) +
                                     "' needs a type S, R, I or L and a count >= 1");
    }
    if (name_is(name, {"pos", "Pos", "position", "positions"})) {
      if (type != "R" || *n < 2) {
        throw TrajectoryInputError(
            source, number,
            "Properties: " + std::string(name) + " must be real with 2 or 3 columns (R:2 or R:3)");
      }
      pos = c.count;
    } else if (name_is(name, {"id", "ID", "identifier", "particle_id"}) && *n == 1) {
      c.id = c.count;
    }
    c.count += static_cast<std::size_t>(*n);
  }
  if (!pos) {
    throw TrajectoryInputError(source, number,
                               "Properties='" + spec + "' has no positions (pos:R:3)");
  }
  c.x = *pos;
  c.y = *pos + 1;
  return c;
}

class XyzParser {
 public:
  explicit XyzParser(ParseContext& ctx) : ctx_(ctx) {}

  void run(std::string_view first) {
    std::string count_line(first);
    long count_number = ctx_.lines.line_number();
    for (;;) {
      parse_frame(count_line, count_number);
      std::string_view line;
      bool more = false;
      while (ctx_.lines.next(line)) {
        if (!trim(line).empty()) {
          more = true;
          break;
        }
      }
      if (!more) return;
      count_line.assign(line);
      count_number = ctx_.lines.line_number();
    }
  }

 private:
  void parse_frame(std::string_view count_text, long count_number) {
    const std::optional<long> n = parse_integer(trim(count_text));
    if (!n || *n < 0) {
      throw TrajectoryInputError(ctx_.source, count_number,
                                 "expected the number of atoms of a frame, found '" +
                                     std::string(trim(count_text).substr(0, 40)) + "'");
    }
    std::string_view line;
    if (!ctx_.lines.next(line)) {
      truncated_record(ctx_, count_number, "the frame has no comment line (file cut short?)");
      return;
    }
    const long comment_number = ctx_.lines.line_number();
    const Comment comment = parse_comment(line, ctx_.source, comment_number);
    Columns columns;
    if (comment.properties)
      columns = parse_properties(*comment.properties, ctx_.source, comment_number);
    const double t = frame_time(comment, comment_number);
    if (!columns.id) {
      if (frames_ > 0 && *n != first_count_) {
        throw TrajectoryInputError(
            ctx_.source, count_number,
            "frame " + std::to_string(frames_ + 1) + " has " + std::to_string(*n) +
                " atoms, the first had " + std::to_string(first_count_) +
                ": without an id property atoms are identified by their row");
      }
    }
    if (frames_ == 0) first_count_ = *n;
    ++frames_;
    pending_.clear();  // a frame's rows are kept only once it is whole
    for (long row = 0; row < *n; ++row) {
      if (!ctx_.lines.next(line)) {
        truncated_record(ctx_, ctx_.lines.line_number(),
                         "the last frame has " + std::to_string(row) + " of " + std::to_string(*n) +
                             " atoms (file cut short?)");
        return;
      }
      const long number = ctx_.lines.line_number();
      fields_.clear();
      split_whitespace(line, fields_);
      if (fields_.size() != columns.count) {
        throw TrajectoryInputError(ctx_.source, number,
                                   "expected " + std::to_string(columns.count) +
                                       " columns, found " + std::to_string(fields_.size()));
      }
      const double x = value(columns.x, "x", number);
      const double y = value(columns.y, "y", number);
      long id = row + 1;
      if (columns.id) {
        const std::optional<long> parsed = parse_integer(fields_[*columns.id]);
        if (!parsed) {
          throw TrajectoryInputError(
              ctx_.source, number,
              "id '" + std::string(fields_[*columns.id]) + "' is not an integer");
        }
        id = *parsed;
      }
      pending_.push_back({id, x, y, number});
    }
    for (const Pending& p : pending_) {
      ctx_.collector.add(p.id, t, p.x, p.y, p.line);
    }
  }

  double value(std::size_t column, const char* name, long number) const {
    const ParsedNumber v = parse_finite_double(fields_[column]);
    if (v.error) {
      throw TrajectoryInputError(
          ctx_.source, number,
          std::string(name) + " '" + std::string(fields_[column]) + "': " + v.error);
    }
    return v.value;
  }

  // The first frame decides where times come from; every later frame must say the same.
  double frame_time(const Comment& c, long number) {
    const TimeSource here = c.time   ? TimeSource::kTime
                            : c.step ? TimeSource::kStep
                                     : TimeSource::kFrameIndex;
    if (time_source_ == TimeSource::kUnknown) time_source_ = here;
    if (here != time_source_) {
      throw TrajectoryInputError(ctx_.source, number,
                                 "frame " + std::to_string(frames_ + 1) +
                                     (time_source_ == TimeSource::kTime   ? " has no Time="
                                      : time_source_ == TimeSource::kStep ? " has no Timestep="
                                                                          : " has a time") +
                                     " unlike the first frame");
    }
    switch (here) {
      case TimeSource::kTime:
        return *c.time;
      case TimeSource::kStep:
        return *c.step * ctx_.options.dt;
      default:
        return static_cast<double>(frames_) * ctx_.options.dt;
    }
  }

  struct Pending {
    long id;
    double x, y;
    long line;
  };

  ParseContext& ctx_;
  std::vector<std::string_view> fields_;
  std::vector<Pending> pending_;
  TimeSource time_source_ = TimeSource::kUnknown;
  long frames_ = 0;
  long first_count_ = 0;
};

}  // namespace

void parse_xyz(ParseContext& ctx, std::string_view first) { XyzParser(ctx).run(first); }

}  // namespace anomdiff::stats::detail
