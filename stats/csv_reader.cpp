// Our CSV (id,t,x,y[,z]) and trackpy's CSV (frame, particle, x, y, other columns ignored).
#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <exception>
#include <string>
#include <system_error>
#include <vector>

#include "core/errors.hpp"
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
                                       "use ReadOptions.format trackpy for trackpy files)");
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

namespace {

// The row checks and messages, one line at a time: the reference behaviour, used for every row
// the fast path below does not accept (bad fields, a cut last line). Returns false when the
// row was a truncated last record (reading stops there).
bool read_row_checked(ParseContext& ctx,
                      const CsvColumns& c,
                      bool ours,
                      std::string_view line,
                      long n,
                      bool cut,
                      std::vector<std::string_view>& fields) {
  if (trim(line).empty() || line.front() == '#') return true;
  split_fields(line, ',', fields);
  if (fields.size() != c.count) {
    const std::string what = "wrong column count: " + std::to_string(fields.size()) +
                             " fields, the header has " + std::to_string(c.count);
    if (cut) {
      truncated_record(ctx, n, what);
      return false;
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
      if (!(std::abs(t) <= kMaxInputMagnitude)) {
        throw TrajectoryInputError(
            ctx.source, n,
            "column 'frame' = '" + std::string(fields[static_cast<std::size_t>(c.time)]) +
                "' times ReadOptions.dt = " + format_double(ctx.options.dt) +
                " is a time of magnitude above 1e100 (its powers overflow a double)");
      }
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
    return false;
  }
  ctx.collector.add(*id, t, x, y, n);
  return true;
}

// One row as the fast path parsed it: kOk (values valid), kSkip (blank or comment), or kCheck
// (anything else: read_row_checked decides, with its message).
struct FastRow {
  enum Kind : unsigned char { kOk, kSkip, kCheck } kind = kCheck;
  long id = 0;
  double t = 0.0, x = 0.0, y = 0.0;
};

// The fast path reads the fields in place, left to right, each number up to the comma that ends
// it (std::from_chars stops there), without splitting the line first. It accepts only rows whose
// every field is a plain number with no surrounding blanks, no '+', no integer written as a
// decimal and no magnitude above kMaxInputMagnitude; anything else goes to read_row_checked, which
// accepts or refuses it with a message. So a row the fast path accepts has the values the checked
// path would give it.
class FieldScanner {
 public:
  explicit FieldScanner(std::string_view line) noexcept
      : at_(line.data()), end_(line.data() + line.size()) {}

  // Moves past the next field; false if there is none.
  bool skip() noexcept {
    if (done_) return false;
    while (at_ != end_ && *at_ != ',') ++at_;
    return separator();
  }
  bool integer(long& v) noexcept {
    if (done_) return false;
    const auto [ptr, ec] = std::from_chars(at_, end_, v);
    at_ = ptr;
    return ec == std::errc() && separator();
  }
  bool number(double& v) noexcept {
    if (done_) return false;
    const auto [ptr, ec] = std::from_chars(at_, end_, v);
    at_ = ptr;
    // As parse_finite_double accepts: finite, and within kMaxInputMagnitude.
    return ec == std::errc() && std::abs(v) <= kMaxInputMagnitude && separator();
  }
  // True when every field was consumed.
  [[nodiscard]] bool finished() const noexcept { return done_; }

 private:
  // After a field: a comma (another field follows) or the end of the line.
  bool separator() noexcept {
    if (at_ == end_) {
      done_ = true;
      return true;
    }
    if (*at_ != ',') return false;
    ++at_;
    return true;
  }

  const char* at_;
  const char* end_;
  bool done_ = false;
};

void parse_fast(const CsvColumns& c, bool ours, double dt, std::string_view line, FastRow& row) {
  row.kind = FastRow::kCheck;
  if (line.empty() || line.front() == '#' || line.front() == ' ' || line.front() == '\t') {
    if (trim(line).empty() || line.front() == '#') row.kind = FastRow::kSkip;
    return;
  }
  FieldScanner scan(line);
  long frame = 0;
  double z = 0.0;
  for (int column = 0; column < static_cast<int>(c.count); ++column) {
    bool ok;
    if (column == c.id)
      ok = scan.integer(row.id);
    else if (column == c.x)
      ok = scan.number(row.x);
    else if (column == c.y)
      ok = scan.number(row.y);
    else if (column == c.z)
      ok = scan.number(z);
    else if (column == c.time)
      ok = ours ? scan.number(row.t) : scan.integer(frame);
    else
      ok = scan.skip();
    // The last column must end the line; an earlier one must not.
    if (!ok || scan.finished() != (column + 1 == static_cast<int>(c.count))) return;
  }
  if (!ours) {
    row.t = static_cast<double>(frame) * dt;
    if (!(std::abs(row.t) <= kMaxInputMagnitude)) return;  // refused, with its message, above
  }
  row.kind = FastRow::kOk;
}

// A batch's rows as the fast path parsed them, with the line number of the first.
struct ParsedBatch {
  std::vector<FastRow> rows;
  long first_line = 0;
};

// The frames expected in a frame-major file (every particle once per time, the times in order,
// as our writers put them), from its first two frames: their rows and bytes give a frame's, the
// input's size the number of frames (0.2 % spare, as the LAMMPS reader's hint). The collector
// then sizes each particle's arrays once instead of doubling them, which copied them and
// touched fresh pages (a fifth of reading a 1000 x 500 file). No hint for anything else:
// particle-major rows, frames of unequal size, a stream of unknown size.
class FrameShape {
 public:
  // Looks at a batch's rows, in file order, until the second frame has ended; returns the
  // number of frames then (once), else 0.
  std::size_t observe(const std::vector<FastRow>& rows,
                      const std::vector<std::string_view>& lines,
                      std::size_t input_size) {
    for (std::size_t i = 0; i < rows.size() && !done_; ++i) {
      const FastRow& r = rows[i];
      if (r.kind != FastRow::kOk) {
        done_ = true;  // a blank line or a row to check: no guess
        return 0;
      }
      if (rows_[0] > 0 && r.t != t_) {
        if (frame_ == 1) {
          done_ = true;
          if (input_size == 0 || rows_[0] < 2 || rows_[1] != rows_[0]) return 0;
          const double frames =
              static_cast<double>(input_size) / (0.5 * static_cast<double>(bytes_));
          return static_cast<std::size_t>(1.002 * frames) + 1;
        }
        frame_ = 1;
      }
      t_ = r.t;
      ++rows_[frame_];
      bytes_ += lines[i].size() + 1;
    }
    return 0;
  }

 private:
  bool done_ = false;
  int frame_ = 0;
  double t_ = 0.0;
  std::size_t rows_[2] = {0, 0};
  std::size_t bytes_ = 0;  // of the rows seen, with their line ends
};

// Gives the collector a batch whose every row the fast path accepted (or skipped).
void ingest(ParseContext& ctx, const ParsedBatch& b) {
  for (std::size_t i = 0; i < b.rows.size(); ++i) {
    const FastRow& r = b.rows[i];
    if (r.kind == FastRow::kOk)
      ctx.collector.add(r.id, r.t, r.x, r.y, b.first_line + static_cast<long>(i));
  }
}

}  // namespace

void parse_csv(ParseContext& ctx, TrajectoryFormat format, std::string_view header) {
  const CsvColumns c = parse_header(ctx, format, header);
  const bool ours = format == TrajectoryFormat::kCsv;
  // Rows are parsed in batches, in parallel, into FastRow; the collector then takes them in
  // file order, so that every check and message is the same as for one row at a time. A batch
  // that the fast path took whole is handed to the collector while the next one is parsed (its
  // rows no longer need their text, which the next read may move); any other batch is finished,
  // row by row with the checked path where needed, before the next is read. A read error of the
  // next batch waits until the pending one is in, so errors come in file order.
  constexpr std::size_t kBatch = std::size_t{1} << 14;
  WorkerPool& pool = ctx.pool;
  const std::size_t parts = 2 * static_cast<std::size_t>(pool.threads());
  std::vector<std::string_view> fields;  // of a row the checked path reads
  std::vector<std::string_view> batch;
  ParsedBatch current, pending;
  bool have_pending = false;
  FrameShape shape;
  for (;;) {
    batch.clear();
    std::exception_ptr read_error;
    bool more = false;
    try {
      more = ctx.lines.next_batch(kBatch, batch);
    } catch (...) {
      read_error = std::current_exception();
    }
    if (read_error || !more) {
      if (have_pending) ingest(ctx, pending);
      if (read_error) std::rethrow_exception(read_error);
      return;
    }
    const long last = ctx.lines.line_number();
    current.first_line = last - static_cast<long>(batch.size()) + 1;
    const bool cut = ctx.lines.last_line_unterminated();
    current.rows.resize(batch.size());
    const std::size_t used = batch.size() < 1024 ? 1 : parts;
    const std::size_t extra = have_pending ? 1 : 0;  // task 0 ingests the pending batch
    pool.run(used + extra, [&](std::size_t task) {
      if (task < extra) {
        ingest(ctx, pending);
        return;
      }
      const std::size_t part = task - extra;
      const std::size_t begin = batch.size() * part / used, end = batch.size() * (part + 1) / used;
      for (std::size_t i = begin; i < end; ++i) {
        parse_fast(c, ours, ctx.options.dt, batch[i], current.rows[i]);
      }
    });
    have_pending = false;
    const std::size_t frames = shape.observe(current.rows, batch, ctx.lines.input_size());
    if (frames > 0) ctx.collector.expect_samples_per_particle(frames);
    const bool whole =
        !cut && std::none_of(current.rows.begin(), current.rows.end(),
                             [](const FastRow& r) { return r.kind == FastRow::kCheck; });
    if (whole) {
      std::swap(current, pending);
      have_pending = true;
      continue;
    }
    for (std::size_t i = 0; i < batch.size(); ++i) {
      const FastRow& r = current.rows[i];
      const long n = current.first_line + static_cast<long>(i);
      const bool cut_here = cut && i + 1 == batch.size();
      if (r.kind == FastRow::kSkip) continue;
      if (r.kind == FastRow::kOk && !cut_here) {
        ctx.collector.add(r.id, r.t, r.x, r.y, n);
      } else if (!read_row_checked(ctx, c, ours, batch[i], n, cut_here, fields)) {
        return;
      }
    }
  }
}

}  // namespace anomdiff::stats::detail
