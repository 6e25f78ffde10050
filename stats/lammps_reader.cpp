// LAMMPS / LIGGGHTS text dumps ("dump atom" and "dump custom"). One frame is
//   [ITEM: UNITS / ITEM: TIME]  ITEM: TIMESTEP  ITEM: NUMBER OF ATOMS  ITEM: BOX BOUNDS ...
//   ITEM: ATOMS col1 col2 ...   followed by NUMBER OF ATOMS rows in any order.
// Triclinic boxes ("BOX BOUNDS xy xz yz ..."): bound lines carry the tilt factors and the
// bounds are those of the enclosing orthogonal box (LAMMPS Howto_triclinic):
//   xlo = xlo_bound - min(0, xy, xz, xy + xz),  xhi = xhi_bound - max(0, xy, xz, xy + xz),
//   ylo = ylo_bound - min(0, yz),               yhi = yhi_bound - max(0, yz).
// Scaled to real coordinates: x = xlo + xs lx + ys xy + zs xz,  y = ylo + ys ly + zs yz.
// Image flags unwrap wrapped coordinates: x += ix lx + iy xy + iz xz,  y += iy ly + iz yz.
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "stats/format_parsers.hpp"
#include "stats/input_error.hpp"
#include "stats/number_parsing.hpp"

namespace anomdiff::stats::detail {

namespace {

struct Box {
  double xlo = 0, xhi = 1, ylo = 0, yhi = 1, zlo = 0, zhi = 1;
  double xy = 0, xz = 0, yz = 0;
  bool present = false;
  // False when the header's boundary flags ("ff ff pp") say x and y are not periodic; a box
  // without flags (or no box) may be periodic.
  bool periodic_xy = true;
};

// How x and y are obtained from the ATOMS columns.
enum class PositionKind { kUnwrapped, kScaledUnwrapped, kWrapped, kScaled };

struct AtomColumns {
  std::size_t count = 0;
  int id = -1;
  int px = -1, py = -1, pz = -1;  // the chosen position columns (pz: scaled z for tilts)
  int ix = -1, iy = -1, iz = -1;  // image flags, used with wrapped or scaled kinds
  PositionKind kind = PositionKind::kUnwrapped;
};

struct Frame {
  std::optional<long> step;
  std::optional<double> time;
  std::optional<long> atoms;
  long first_line = 0;
  long step_line = 0;
};

constexpr std::string_view kItem = "ITEM:";

bool starts_with(std::string_view s, std::string_view prefix) {
  return s.substr(0, prefix.size()) == prefix;
}

class DumpParser {
 public:
  explicit DumpParser(ParseContext& ctx) : ctx_(ctx) {}

  void run(std::string_view first) {
    std::string_view line = first;
    bool have_line = true;
    while (have_line) {
      const long n = ctx_.lines.line_number();
      const std::string_view item = trim(line);
      if (item.empty()) {
        have_line = ctx_.lines.next(line);
        continue;
      }
      if (!starts_with(item, kItem)) {
        throw TrajectoryInputError(ctx_.source, n,
                                   "expected an 'ITEM:' line, found '" + shorten(item) + "'");
      }
      const std::string_view what = trim(item.substr(kItem.size()));
      if (frame_.first_line == 0) frame_.first_line = n;
      if (what == "TIMESTEP") {
        if (frame_.step) fail(n, "a second ITEM: TIMESTEP before the frame's ATOMS");
        const auto v = value_line("TIMESTEP");
        if (!v) return truncated("ITEM: TIMESTEP without its value");
        const auto step = parse_integer(*v);
        if (!step)
          fail(ctx_.lines.line_number(), "TIMESTEP '" + shorten(*v) + "' is not an integer");
        frame_.step = *step;
        frame_.step_line = ctx_.lines.line_number();
      } else if (what == "TIME") {
        const auto v = value_line("TIME");
        if (!v) return truncated("ITEM: TIME without its value");
        frame_.time = number(*v, ctx_.lines.line_number(), "TIME");
      } else if (what == "UNITS") {
        if (!value_line("UNITS")) return truncated("ITEM: UNITS without its value");
      } else if (what == "NUMBER OF ATOMS") {
        const auto v = value_line("NUMBER OF ATOMS");
        if (!v) return truncated("ITEM: NUMBER OF ATOMS without its value");
        const auto count = parse_integer(*v);
        if (!count || *count < 0) {
          fail(ctx_.lines.line_number(), "NUMBER OF ATOMS '" + shorten(*v) + "' is not a count");
        }
        frame_.atoms = *count;
      } else if (starts_with(what, "BOX BOUNDS")) {
        if (!read_box(what)) return truncated("ITEM: BOX BOUNDS cut short");
      } else if (starts_with(what, "ATOMS")) {
        if (!read_atoms(what, n)) return;  // truncated: reported inside
        frame_ = Frame{};
      } else {
        fail(n, "unknown dump item '" + shorten(item) + "'");
      }
      have_line = ctx_.lines.next(line);
    }
    if (frame_.first_line != 0) truncated("a frame header without its ITEM: ATOMS section");
  }

 private:
  struct Pending {
    long id = 0;
    double x = 0.0, y = 0.0;
    long line = 0;
  };

  // x and y of a row from its position (and image) columns: shared by both paths below.
  void position(const AtomColumns& c,
                bool scaled,
                bool images,
                double px,
                double py,
                double pz,
                double ix,
                double iy,
                double iz,
                double& x,
                double& y) const noexcept {
    (void)c;
    const double lx = box_.xhi - box_.xlo, ly = box_.yhi - box_.ylo;
    x = px;
    y = py;
    if (scaled) {
      x = box_.xlo + px * lx + py * box_.xy + pz * box_.xz;
      y = box_.ylo + py * ly + pz * box_.yz;
    }
    if (images) {
      x += ix * lx + iy * box_.xy + iz * box_.xz;
      y += iy * ly + iz * box_.yz;
    }
  }

  // The fast path: true with `out` filled when every field parses; false leaves the row to
  // read_row_checked. Pure (runs on the pool's threads).
  bool parse_fast(const AtomColumns& c,
                  bool scaled,
                  bool images,
                  std::string_view row,
                  std::vector<std::string_view>& fields,
                  Pending& out) const {
    split_whitespace(row, fields);
    if (fields.size() != c.count) return false;
    const std::string_view id_field = fields[static_cast<std::size_t>(c.id)];
    const auto parsed = parse_integer(id_field);
    if (!parsed) return false;
    const long id = *parsed;
    auto get = [&](int column, double& v) {
      const ParsedNumber p = parse_finite_double(fields[static_cast<std::size_t>(column)]);
      v = p.value;
      return p.error == nullptr;
    };
    double px = 0, py = 0, pz = 0, ix = 0, iy = 0, iz = 0;
    if (!get(c.px, px) || !get(c.py, py)) return false;
    if (c.pz >= 0 && !get(c.pz, pz)) return false;
    if (images) {
      if (!get(c.ix, ix) || !get(c.iy, iy)) return false;
      if (c.iz >= 0 && !get(c.iz, iz)) return false;
    }
    out.id = id;
    position(c, scaled, images, px, py, pz, ix, iy, iz, out.x, out.y);
    return true;
  }

  // One row with every check and message; false for a truncated last row (reported).
  bool read_row_checked(const AtomColumns& c,
                        bool scaled,
                        bool images,
                        std::string_view row,
                        long n,
                        bool cut,
                        Pending& out) {
    split_whitespace(row, fields_);
    if (fields_.size() != c.count) {
      if (cut) {
        truncated("last row cut short");
        return false;
      }
      fail(n, "wrong column count: " + std::to_string(fields_.size()) +
                  " fields, ITEM: ATOMS names " + std::to_string(c.count));
    }
    const auto id = parse_integer(fields_[static_cast<std::size_t>(c.id)]);
    if (!id) {
      if (cut) {
        truncated("last row cut short");
        return false;
      }
      fail(n,
           "atom id '" + shorten(fields_[static_cast<std::size_t>(c.id)]) + "' is not an integer");
    }
    auto get = [&](int column, const char* name) {
      const ParsedNumber p = parse_finite_double(fields_[static_cast<std::size_t>(column)]);
      if (p.error != nullptr) {
        if (cut) return std::optional<double>{};
        fail(n, std::string("column '") + name + "' = '" +
                    shorten(fields_[static_cast<std::size_t>(column)]) + "': " + p.error);
      }
      return std::optional<double>{p.value};
    };
    auto px = get(c.px, "x"), py = get(c.py, "y");
    std::optional<double> pz = c.pz >= 0 ? get(c.pz, "z") : std::optional<double>{0.0};
    double ix = 0, iy = 0, iz = 0;
    bool ok = px && py && pz;
    if (ok && images) {
      auto fx = get(c.ix, "ix"), fy = get(c.iy, "iy");
      auto fz = c.iz >= 0 ? get(c.iz, "iz") : std::optional<double>{0.0};
      ok = fx && fy && fz;
      if (ok) {
        ix = *fx;
        iy = *fy;
        iz = *fz;
      }
    }
    if (!ok) {
      truncated("last row cut short");
      return false;
    }
    out.id = *id;
    out.line = n;
    position(c, scaled, images, *px, *py, *pz, ix, iy, iz, out.x, out.y);
    return true;
  }

  [[noreturn]] void fail(long line, const std::string& what) {
    throw TrajectoryInputError(ctx_.source, line, what);
  }

  static std::string shorten(std::string_view s) {
    constexpr std::size_t kShown = 60;  // enough to recognise the line, short enough for one line
    return s.size() <= kShown ? std::string(s) : std::string(s.substr(0, kShown)) + "...";
  }

  void truncated(const std::string& what) {
    truncated_record(ctx_, frame_.first_line, "truncated last frame (" + what + ")");
  }

  // The line after an item header; nullopt at the end of the input.
  std::optional<std::string_view> value_line(const char*) {
    std::string_view v;
    if (!ctx_.lines.next(v)) return std::nullopt;
    return trim(v);
  }

  double number(std::string_view token, long line, const std::string& what) {
    const ParsedNumber p = parse_finite_double(token);
    if (p.error != nullptr) fail(line, what + " '" + shorten(token) + "': " + p.error);
    return p.value;
  }

  bool read_box(std::string_view what) {
    std::vector<std::string_view> flags;
    split_whitespace(what.substr(std::string_view("BOX BOUNDS").size()), flags);
    const bool triclinic = std::find(flags.begin(), flags.end(), "xy") != flags.end();
    // `what` and `flags` view the line buffer, which reading the rows below reuses: the
    // boundary styles are decided now (pp, ff, fs, ... per dimension).
    std::vector<std::string_view> boundary;
    for (std::string_view f : flags) {
      if (f.size() == 2 && f.find_first_not_of("pfsm") == std::string_view::npos) {
        boundary.push_back(f);
      }
    }
    // No boundary styles in the header: periodic assumed (Box's default), as before.
    const bool periodic_xy = boundary.size() < 2 || boundary[0] == "pp" || boundary[1] == "pp";
    double lo[3], hi[3], tilt[3] = {0, 0, 0};
    for (int d = 0; d < 3; ++d) {
      std::string_view row;
      if (!ctx_.lines.next(row)) return false;
      const long n = ctx_.lines.line_number();
      if (ctx_.lines.last_line_unterminated()) return false;
      split_whitespace(row, fields_);
      const std::size_t want = triclinic ? 3 : 2;
      if (fields_.size() != want) {
        fail(n, "BOX BOUNDS row has " + std::to_string(fields_.size()) + " numbers, expected " +
                    std::to_string(want));
      }
      lo[d] = number(fields_[0], n, "box bound");
      hi[d] = number(fields_[1], n, "box bound");
      if (triclinic) tilt[d] = number(fields_[2], n, "tilt factor");
    }
    Box b;
    b.present = true;
    b.periodic_xy = periodic_xy;
    b.xy = tilt[0];
    b.xz = tilt[1];
    b.yz = tilt[2];
    b.xlo = lo[0] - std::min({0.0, b.xy, b.xz, b.xy + b.xz});
    b.xhi = hi[0] - std::max({0.0, b.xy, b.xz, b.xy + b.xz});
    b.ylo = lo[1] - std::min(0.0, b.yz);
    b.yhi = hi[1] - std::max(0.0, b.yz);
    b.zlo = lo[2];
    b.zhi = hi[2];
    if (!(b.xhi > b.xlo && b.yhi > b.ylo && b.zhi >= b.zlo)) {
      fail(ctx_.lines.line_number(), "BOX BOUNDS describe an empty box");
    }
    box_ = b;
    return true;
  }

  AtomColumns atom_columns(std::string_view what, long line) {
    std::vector<std::string_view> names;
    split_whitespace(what.substr(std::string_view("ATOMS").size()), names);
    AtomColumns c;
    c.count = names.size();
    auto find = [&](std::string_view name) {
      const auto it = std::find(names.begin(), names.end(), name);
      return it == names.end() ? -1 : static_cast<int>(it - names.begin());
    };
    c.id = find("id");
    if (c.id < 0) fail(line, "ITEM: ATOMS has no 'id' column");
    c.ix = find("ix");
    c.iy = find("iy");
    c.iz = find("iz");
    struct Choice {
      const char* x;
      const char* y;
      const char* z;
      PositionKind kind;
    };
    // Preference order: unwrapped, scaled unwrapped, wrapped (+images), scaled (+images).
    const Choice choices[] = {{"xu", "yu", "zu", PositionKind::kUnwrapped},
                              {"xsu", "ysu", "zsu", PositionKind::kScaledUnwrapped},
                              {"x", "y", "z", PositionKind::kWrapped},
                              {"xs", "ys", "zs", PositionKind::kScaled}};
    for (const Choice& ch : choices) {
      if (find(ch.x) >= 0 && find(ch.y) >= 0) {
        c.px = find(ch.x);
        c.py = find(ch.y);
        c.pz = find(ch.z);
        c.kind = ch.kind;
        return c;
      }
    }
    fail(line, "ITEM: ATOMS has no position columns (xu yu, xsu ysu, x y or xs ys)");
  }

  bool read_atoms(std::string_view what, long header_line) {
    if (!frame_.step) fail(header_line, "ITEM: ATOMS before any ITEM: TIMESTEP");
    if (!frame_.atoms) fail(header_line, "ITEM: ATOMS before ITEM: NUMBER OF ATOMS");
    const AtomColumns c = atom_columns(what, header_line);
    const bool scaled = c.kind == PositionKind::kScaled || c.kind == PositionKind::kScaledUnwrapped;
    const bool images = (c.kind == PositionKind::kWrapped || c.kind == PositionKind::kScaled) &&
                        c.ix >= 0 && c.iy >= 0;
    if ((scaled || images) && !box_.present) {
      fail(header_line, "scaled coordinates or image flags need an ITEM: BOX BOUNDS");
    }
    if (!warned_wrapped_ && (c.kind == PositionKind::kWrapped || c.kind == PositionKind::kScaled) &&
        !images && box_.periodic_xy) {
      ctx_.summary.warnings.push_back(
          ctx_.source + ":" + std::to_string(header_line) +
          ": positions are wrapped into the box and there are no image flags (ix iy): a "
          "crossing of a periodic boundary looks like a jump; set ReadOptions.max_jump to split "
          "there");
      warned_wrapped_ = true;
    }
    const double time =
        frame_.time ? *frame_.time : static_cast<double>(*frame_.step) * ctx_.options.dt;
    if (!(std::abs(time) <= kMaxInputMagnitude)) {
      fail(frame_.step_line, "TIMESTEP " + std::to_string(*frame_.step) +
                                 " times ReadOptions.dt = " + format_double(ctx_.options.dt) +
                                 " is a time of magnitude above 1e100 (its powers overflow a "
                                 "double)");
    }
    // Without ITEM: TIME the steps are compared as the integers they are: near 2^63 two
    // different steps can round to the same step x dt, which is then not a duplicated frame
    // but a time a double cannot tell apart from the one before.
    if (!frame_.time && previous_step_) {
      if (*frame_.step <= *previous_step_) {
        fail(frame_.step_line, std::string(*frame_.step == *previous_step_ ? "duplicated frame"
                                                                           : "TIMESTEP decreases") +
                                   ": TIMESTEP " + std::to_string(*frame_.step) +
                                   " after TIMESTEP " + std::to_string(*previous_step_) +
                                   " in the frame before");
      }
      if (previous_time_ && time <= *previous_time_) {
        fail(frame_.step_line,
             "TIMESTEP " + std::to_string(*frame_.step) + " after TIMESTEP " +
                 std::to_string(*previous_step_) +
                 " gives the same time t = step x dt = " + format_double(time) +
                 ": the steps are too large for a double to tell their times apart");
      }
    }
    if (previous_time_ && time <= *previous_time_) {
      fail(frame_.step_line,
           std::string(time == *previous_time_ ? "duplicated frame" : "time decreases") +
               ": t = " + format_double(time) + " after t = " + format_double(*previous_time_) +
               " in the frame before");
    }
    const std::size_t atoms = static_cast<std::size_t>(*frame_.atoms);
    // pending_ grows with the rows that arrive, not to the count the header claims: a count
    // of 1e15 is then "end of file after N of 1e15 atoms", not a failed allocation.
    pending_.clear();
    // Rows are parsed in batches, in parallel (parse_fast); a row it refuses, and a cut last
    // row, goes through read_row_checked, one at a time, for the reference checks and messages.
    const std::size_t parts = static_cast<std::size_t>(ctx_.pool.threads());
    if (part_fields_.size() < parts) part_fields_.resize(parts);
    std::size_t done = 0;
    while (done < atoms) {
      batch_.clear();
      if (!ctx_.lines.next_batch(atoms - done, batch_)) {
        truncated("end of file after " + std::to_string(done) + " of " +
                  std::to_string(*frame_.atoms) + " atoms");
        return false;
      }
      pending_.resize(done + batch_.size());
      const long first = ctx_.lines.line_number() - static_cast<long>(batch_.size()) + 1;
      const bool cut = ctx_.lines.last_line_unterminated();
      ok_.assign(batch_.size(), 0);
      const std::size_t used = batch_.size() < 1024 ? 1 : parts;
      ctx_.pool.run(used, [&](std::size_t part) {
        const std::size_t begin = batch_.size() * part / used;
        const std::size_t end = batch_.size() * (part + 1) / used;
        for (std::size_t i = begin; i < end; ++i) {
          ok_[i] = parse_fast(c, scaled, images, batch_[i], part_fields_[part], pending_[done + i])
                       ? 1
                       : 0;
        }
      });
      for (std::size_t i = 0; i < batch_.size(); ++i) {
        const long n = first + static_cast<long>(i);
        pending_[done + i].line = n;
        const bool cut_here = cut && i + 1 == batch_.size();
        if (ok_[i] && !cut_here) continue;
        if (!read_row_checked(c, scaled, images, batch_[i], n, cut_here, pending_[done + i])) {
          return false;
        }
      }
      done += batch_.size();
    }
    // The frame is complete: only now do its atoms reach the collector, so that a truncated
    // last frame contributes nothing.
    ++frames_read_;
    // Frames in the file, from the bytes left and the mean frame so far (0.2 % spare), given
    // before the first frame's atoms arrive: the collector then sizes each particle's arrays
    // once instead of growing them (and leaving the smaller blocks behind).
    const std::size_t size = ctx_.lines.input_size(), used = ctx_.lines.bytes_consumed();
    if (size > used && used > 0) {
      const double per_frame = static_cast<double>(used) / static_cast<double>(frames_read_);
      const double left = static_cast<double>(size - used) / per_frame;
      ctx_.collector.expect_samples_per_particle(frames_read_ +
                                                 static_cast<std::size_t>(1.002 * left) + 1);
    }
    for (const Pending& p : pending_) ctx_.collector.add(p.id, time, p.x, p.y, p.line);
    previous_time_ = time;
    previous_step_ = frame_.step;
    return true;
  }

  ParseContext& ctx_;
  std::vector<std::string_view> batch_;
  std::vector<std::vector<std::string_view>> part_fields_;
  std::vector<unsigned char> ok_;
  Frame frame_;
  Box box_;
  std::optional<double> previous_time_;
  std::optional<long> previous_step_;  // of the frame before, when times come from steps
  std::vector<std::string_view> fields_;
  std::vector<Pending> pending_;
  bool warned_wrapped_ = false;
  std::size_t frames_read_ = 0;
};

}  // namespace

void parse_lammps_dump(ParseContext& ctx, std::string_view first) {
  DumpParser parser(ctx);
  parser.run(first);
}

}  // namespace anomdiff::stats::detail
