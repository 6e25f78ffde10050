#include "validation/cases/lammps_run_data.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/number_parsing.hpp"
#include "dem/config_json.hpp"
#include "dem/flow_intermittency.hpp"
#include "dem/silo.hpp"
#include "stats/number_parsing.hpp"
#include "stats/trajectory_reader.hpp"

namespace anomdiff::validation {

namespace {

constexpr const char* kDump = "trajectories.lammpstrj";
constexpr const char* kExits = "exits.txt";
constexpr const char* kLog = "discharge.log";
// The discharge deck's last line (bench/peers/dem_silo_protocol.lmp): the run got to its end.
constexpr std::string_view kDone = "discharge done:";

// True when a line of the log's last kilobytes starts with kDone (the print's output; the echo
// of the print command itself, just before it, does not start with it).
bool log_says_done(const std::filesystem::path& log) {
  std::ifstream in(log, std::ios::binary | std::ios::ate);
  if (!in) return false;
  const std::streamoff size = in.tellg();
  const std::streamoff tail = std::min<std::streamoff>(size, 4096);
  in.seekg(size - tail);
  std::string text(static_cast<std::size_t>(tail), '\0');
  in.read(text.data(), tail);
  return text.rfind(kDone, 0) == 0 || text.find("\n" + std::string(kDone)) != std::string::npos;
}

[[noreturn]] void bad(const std::filesystem::path& file, long line, const std::string& what) {
  throw std::invalid_argument(file.string() + (line > 0 ? ":" + std::to_string(line) : "") + ": " +
                              what);
}

// The fields of a line, into `out` (stats' splitter; a CRLF file's '\r' dropped first).
void fields(std::string_view line, std::vector<std::string_view>& out) {
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  stats::split_whitespace(line, out);
}

double number(std::string_view token, const std::filesystem::path& file, long line) {
  const core::ParsedDouble p = core::parse_double(token);
  if (p.error != core::NumberError::kNone) {
    bad(file, line, "expected a number, found '" + std::string(token) + "'");
  }
  return p.value;
}

// The number a line holds alone (ITEM: TIME's and NUMBER OF ATOMS' value lines).
double line_number(std::string_view line,
                   const std::filesystem::path& file,
                   long number_of_line,
                   std::vector<std::string_view>& f) {
  fields(line, f);
  if (f.size() != 1) bad(file, number_of_line, "expected one number");
  return number(f[0], file, number_of_line);
}

// The configuration's grid and windows, as SiloOutputs sets them up at the opening.
struct FieldGrid {
  double cell = 2.0, half_width = 0.0;
  int nx = 1, ny = 1;
  long window_steps = 1, sample_steps = 1, windows = 0;
  double dt = 1.0;
  std::vector<double> sum_vy;  // window-major, then cy, then cx
  std::vector<long> count;

  explicit FieldGrid(const dem::SiloConfig& c) {
    dt = c.integrator.dt;
    cell = c.output.field_cell;
    half_width = 0.5 * c.silo.width;
    nx = std::max(1, static_cast<int>(std::ceil(c.silo.width / cell)));
    const double y_top = 1.2 * dem::build_silo(c.silo, c.protocol).fill_height + 2.0;
    ny = std::max(1, static_cast<int>(std::ceil(y_top / cell)));
    sample_steps = std::max(1L, std::lround(c.output.sample_dt / dt));
    window_steps = std::max(1L, std::lround(c.output.field_window / dt));
    windows = std::lround(c.protocol.discharge_time / dt) / window_steps;  // complete ones
    const auto cells = static_cast<std::size_t>(nx) * ny * static_cast<std::size_t>(windows);
    sum_vy.assign(cells, 0.0);
    count.assign(cells, 0);
  }

  // Sample k (discharge step k * sample_steps): the opening's goes to window 0, a later one to
  // the window whose end it is at or before (SiloOutputs writes window w at step (w + 1) W).
  [[nodiscard]] long window_of(long k) const noexcept {
    const long step = k * sample_steps;
    return step == 0 ? 0 : (step - 1) / window_steps;
  }

  void add(long window, double x, double y, double vy) {
    if (window >= windows) return;
    const double cx = std::floor((x + half_width) / cell), cy = std::floor(y / cell);
    if (cx < 0 || cy < 0 || cx >= nx || cy >= ny) return;
    const std::size_t c =
        (static_cast<std::size_t>(window) * ny + static_cast<std::size_t>(cy)) * nx +
        static_cast<std::size_t>(cx);
    sum_vy[c] += vy;
    ++count[c];
  }

  [[nodiscard]] std::vector<dem::VelocityFieldRow> rows() const {
    std::vector<dem::VelocityFieldRow> out;
    for (long w = 0; w < windows; ++w) {
      for (int cy = 0; cy < ny; ++cy) {
        for (int cx = 0; cx < nx; ++cx) {
          const std::size_t c = (static_cast<std::size_t>(w) * ny + cy) * nx + cx;
          dem::VelocityFieldRow r;
          r.window = w;
          r.t_start = static_cast<double>(w * window_steps) * dt;
          r.t_end = static_cast<double>((w + 1) * window_steps) * dt;
          r.x = -half_width + (cx + 0.5) * cell;
          r.y = (cy + 0.5) * cell;
          r.samples = count[c];
          r.vy = count[c] ? sum_vy[c] / static_cast<double>(count[c]) : 0.0;
          out.push_back(r);
        }
      }
    }
    return out;
  }
};

struct DumpScan {
  double mean_y_at_opening = 0.0;
  double last_time = 0.0;
  long frames = 0;
};

// One pass over the deck's dump: the velocity field and the grains' mean height at the opening.
DumpScan scan_dump(const std::filesystem::path& file, const dem::SiloConfig& c, FieldGrid& grid) {
  std::ifstream in(file);
  if (!in) bad(file, 0, "cannot be opened (the deck's run.sh has not run, or not here)");
  const double sample_dt = static_cast<double>(grid.sample_steps) * grid.dt;
  DumpScan scan;
  std::string line;
  long number_of_line = 0;
  double time = -1.0;
  long atoms = -1;
  std::vector<std::string_view> f;  // one row's fields, reused
  auto next = [&](const char* what) {
    if (!std::getline(in, line)) bad(file, number_of_line, std::string("ends before ") + what);
    ++number_of_line;
  };
  while (std::getline(in, line)) {
    ++number_of_line;
    if (line.rfind("ITEM: TIME", 0) == 0 && line.rfind("ITEM: TIMESTEP", 0) != 0) {
      next("the time");
      time = line_number(line, file, number_of_line, f);
    } else if (line.rfind("ITEM: NUMBER OF ATOMS", 0) == 0) {
      next("the number of atoms");
      atoms = std::lround(line_number(line, file, number_of_line, f));
    } else if (line.rfind("ITEM: ATOMS", 0) == 0) {
      std::vector<std::string_view> names;
      fields(line, names);
      int cx = -1, cy = -1, cvy = -1;
      for (std::size_t k = 2; k < names.size(); ++k) {
        const int col = static_cast<int>(k) - 2;
        if (names[k] == "x") cx = col;
        if (names[k] == "y") cy = col;
        if (names[k] == "vy") cvy = col;
      }
      if (cx < 0 || cy < 0 || cvy < 0) bad(file, number_of_line, "no x, y and vy columns");
      if (time < 0.0) bad(file, number_of_line, "a frame without ITEM: TIME (dump_time yes)");
      if (atoms < 0) bad(file, number_of_line, "a frame without ITEM: NUMBER OF ATOMS");
      const long k = std::lround(time / sample_dt);
      if (k != scan.frames || std::abs(time - static_cast<double>(k) * sample_dt) > 1e-6) {
        bad(file, number_of_line,
            "frame at t = " + std::to_string(time) + " tau where frame " +
                std::to_string(scan.frames) + " of sample_dt = " + std::to_string(sample_dt) +
                " tau was expected");
      }
      const long window = grid.window_of(k);
      const int needed = std::max({cx, cy, cvy});
      double sum_y = 0.0;
      for (long a = 0; a < atoms; ++a) {
        next("the frame's last atom");
        fields(line, f);
        if (static_cast<int>(f.size()) <= needed) bad(file, number_of_line, "a short atom row");
        const double x = number(f[cx], file, number_of_line);
        const double y = number(f[cy], file, number_of_line);
        grid.add(window, x, y, number(f[cvy], file, number_of_line));
        sum_y += y;
      }
      if (k == 0) scan.mean_y_at_opening = atoms > 0 ? sum_y / static_cast<double>(atoms) : 0.0;
      scan.last_time = time;
      ++scan.frames;
      time = -1.0;
      atoms = -1;
    }
  }
  const double duration = c.protocol.discharge_time;
  if (scan.frames == 0 || scan.last_time < duration - 0.5 * sample_dt) {
    bad(file, 0,
        "ends at t = " + std::to_string(scan.last_time) + " tau, before the discharge time " +
            std::to_string(duration) +
            " tau of config.json, though discharge.log says the run is done (a truncated dump?)");
  }
  return scan;
}

// exits.txt, binned as run_silo's flow_rate.csv bins the exit times (dem::FlowBins).
std::vector<FlowBin> read_exits(const std::filesystem::path& file, double t_end, double bin) {
  std::ifstream in(file);
  if (!in) bad(file, 0, "cannot be opened");
  const dem::FlowBins bins{t_end, bin};
  std::vector<FlowBin> out(static_cast<std::size_t>(bins.count()));
  for (long b = 0; b < bins.count(); ++b) {
    out[b].t_start = bins.start(b);
    out[b].t_end = bins.end(b);
  }
  std::string line;
  long number_of_line = 0;
  std::vector<std::string_view> f;
  while (std::getline(in, line)) {
    ++number_of_line;
    fields(line, f);
    if (f.empty()) continue;
    if (f.size() != 2) bad(file, number_of_line, "expected \"t count\"");
    const double t = number(f[0], file, number_of_line);
    const double n = number(f[1], file, number_of_line);
    if (t < 0.0 || n < 0.0 || n != std::floor(n)) {
      bad(file, number_of_line, "expected a time >= 0 and a count >= 0");
    }
    out[bins.bin_of(t)].discharged += static_cast<long>(n);
  }
  return out;
}

}  // namespace

bool is_lammps_run(const std::filesystem::path& dir) {
  return !std::filesystem::exists(dir / "summary.json") &&
         std::filesystem::is_regular_file(dir / "config.json") &&
         std::filesystem::is_regular_file(dir / kDump) &&
         std::filesystem::is_regular_file(dir / kExits) && log_says_done(dir / kLog);
}

RunData read_lammps_run(const std::filesystem::path& dir) {
  const dem::SiloConfig config = read_run_config(dir / "config.json");
  RunData run;
  run.dir = dir;
  run.duration = config.protocol.discharge_time;
  FieldGrid grid(config);
  const DumpScan scan = scan_dump(dir / kDump, config, grid);
  const dem::OutputParams& out = config.output;
  const double centre = out.window_centre_y < 0.0 ? scan.mean_y_at_opening : out.window_centre_y;
  const double x0 = -0.5 * out.window_width, y0 = centre - 0.5 * out.window_height;
  run.window = {x0, x0 + out.window_width, y0, y0 + out.window_height};  // as setup_window
  run.follow_time = out.follow_time;
  run.field = grid.rows();
  run.flow = read_exits(dir / kExits, run.duration, out.flow_bin);
  run.tracks = stats::read_trajectories(dir / kDump, stats::ReadOptions{});
  return run;
}

}  // namespace anomdiff::validation
