// Our CSV (id,t,x,y[,z]) and trackpy's CSV (frame, particle, x, y, other columns ignored).
#include <array>
#include <string>
#include <vector>

#include "stats/format_parsers.hpp"
#include "stats/input_error.hpp"
#include "stats/number_parsing.hpp"

namespace anomdiff::stats::detail {

namespace {

constexpr int kMissing = -1;

// Column indices of the fields we read: id, time, x, y, z (z optional, ours only).
struct CsvColumns {
  int id = kMissing, time = kMissing, x = kMissing, y = kMissing, z = kMissing;
  std::size_t count = 0;
};

CsvColumns parse_header(ParseContext& ctx, TrajectoryFormat format, std::string_view header) {
  const long line = ctx.lines.line_number();
  std::vector<std::string_view> names;
  split_fields(header, ',', names);
  CsvColumns c;
  c.count = names.size();
  const bool ours = format == TrajectoryFormat::kCsv;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string_view n = names[i];
    int* slot = nullptr;
    if (ours) {
      if (n == "id")
        slot = &c.id;
      else if (n == "t")
        slot = &c.time;
      else if (n == "x")
        slot = &c.x;
      else if (n == "y")
        slot = &c.y;
      else if (n == "z")
        slot = &c.z;
      else
        throw TrajectoryInputError(ctx.source, line,
                                   "unknown column '" + std::string(n) +
                                       "' in the header (our CSV has id,t,x,y and optionally z; "
                                       "use --format trackpy for trackpy files)");
    } else {
      if (n == "particle")
        slot = &c.id;
      else if (n == "frame")
        slot = &c.time;
      else if (n == "x")
        slot = &c.x;
      else if (n == "y")
        slot = &c.y;
      else
        continue;  // trackpy's extra columns (mass, size, ..., a pandas index) are ignored
    }
    if (*slot != kMissing) {
      throw TrajectoryInputError(ctx.source, line, "column '" + std::string(n) + "' appears twice");
    }
    *slot = static_cast<int>(i);
  }
  const std::array<std::pair<int, const char*>, 4> required =
      ours ? std::array<std::pair<int, const char*>, 4>{{{c.id, "id"},
                                                         {c.time, "t"},
                                                         {c.x, "x"},
                                                         {c.y, "y"}}}
           : std::array<std::pair<int, const char*>, 4>{
                 {{c.id, "particle"}, {c.time, "frame"}, {c.x, "x"}, {c.y, "y"}}};
  for (const auto& [index, name] : required) {
    if (index == kMissing) {
      throw TrajectoryInputError(ctx.source, line,
                                 std::string("header lacks the column '") + name + "' (" +
                                     format_name(format) + " format)");
    }
  }
  return c;
}

}  // namespace

void parse_csv(ParseContext& ctx, TrajectoryFormat format, std::string_view header) {
  const CsvColumns c = parse_header(ctx, format, header);
  const bool ours = format == TrajectoryFormat::kCsv;
  std::vector<std::string_view> fields;
  std::string_view line;
  while (ctx.lines.next(line)) {
    const long n = ctx.lines.line_number();
    if (trim(line).empty() || line.front() == '#') continue;
    split_fields(line, ',', fields);
    const bool cut = ctx.lines.last_line_unterminated();
    if (fields.size() != c.count) {
      const std::string what = "wrong column count: " + std::to_string(fields.size()) +
                               " fields, the header has " + std::to_string(c.count);
      if (cut) {
        truncated_record(ctx, n, what);
        break;
      }
      throw TrajectoryInputError(ctx.source, n, what);
    }
    auto number = [&](int column, const char* name) {
      const ParsedNumber p = parse_finite_double(fields[static_cast<std::size_t>(column)]);
      if (p.error != nullptr) {
        const std::string what = std::string("column '") + name + "' = '" +
                                 std::string(fields[static_cast<std::size_t>(column)]) +
                                 "': " + p.error;
        if (cut) return std::pair<bool, double>{false, 0.0};
        throw TrajectoryInputError(ctx.source, n, what);
      }
      return std::pair<bool, double>{true, p.value};
    };
    const auto id = parse_integer(fields[static_cast<std::size_t>(c.id)]);
    const auto [ok_x, x] = number(c.x, "x");
    const auto [ok_y, y] = number(c.y, "y");
    bool ok_z = true;
    if (c.z != kMissing) ok_z = number(c.z, "z").first;
    double t = 0.0;
    bool ok_t = true;
    if (ours) {
      const auto parsed = number(c.time, "t");
      ok_t = parsed.first;
      t = parsed.second;
    } else {
      const auto frame = parse_integer(fields[static_cast<std::size_t>(c.time)]);
      if (!frame) {
        if (!cut) {
          throw TrajectoryInputError(ctx.source, n,
                                     "column 'frame' = '" +
                                         std::string(fields[static_cast<std::size_t>(c.time)]) +
                                         "' is not an integer frame number");
        }
        ok_t = false;
      } else {
        t = static_cast<double>(*frame) * ctx.options.dt;
      }
    }
    if (!id && !cut) {
      throw TrajectoryInputError(ctx.source, n,
                                 std::string("column '") + (ours ? "id" : "particle") + "' = '" +
                                     std::string(fields[static_cast<std::size_t>(c.id)]) +
                                     "' is not an integer id");
    }
    if (!(id && ok_x && ok_y && ok_z && ok_t)) {
      truncated_record(ctx, n, "unparsable fields");
      break;
    }
    ctx.collector.add(*id, t, x, y, n);
  }
}

}  // namespace anomdiff::stats::detail
