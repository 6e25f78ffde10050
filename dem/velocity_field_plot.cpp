#include "dem/velocity_field_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <ios>
#include <map>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "core/gnuplot_runner.hpp"

namespace anomdiff::dem {

namespace {

constexpr double kLowQuantile = 0.02;   // colour range: the 2 % of grain samples fastest down...
constexpr double kHighQuantile = 0.98;  // ...and 2 % fastest up saturate (see the header)
constexpr int kPanelPixels = 320;       // width of one panel; the height is twice that

std::string format_row(const VelocityFieldRow& r) {
  char line[224];
  std::snprintf(line, sizeof line, "%ld,%.10g,%.10g,%.10g,%.10g,%.10g,%ld\n", r.window, r.t_start,
                r.t_end, r.x, r.y, r.vy, r.samples);
  return line;
}

// The value below which a fraction p of the grain samples lie ((vy, samples) sorted by vy).
double sample_quantile(const std::vector<std::pair<double, long>>& sorted, double p) {
  long total = 0;
  for (const auto& [vy, n] : sorted) total += n;
  const double target = p * static_cast<double>(total);
  long seen = 0;
  for (const auto& [vy, n] : sorted) {
    seen += n;
    if (static_cast<double>(seen) >= target) return vy;
  }
  return sorted.back().first;
}

}  // namespace

std::vector<VelocityFieldRow> read_velocity_field(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  if (!in) {
    throw std::ios_base::failure("cannot read '" + csv.string() + "'");
  }
  std::string line;
  if (!std::getline(in, line) || line != kVelocityFieldHeader) {
    throw std::invalid_argument(csv.string() + ":1: expected the header '" + kVelocityFieldHeader +
                                "'");
  }
  std::vector<VelocityFieldRow> rows;
  long number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    VelocityFieldRow r;
    char tail = 0;
    if (std::sscanf(line.c_str(), "%ld,%lf,%lf,%lf,%lf,%lf,%ld%c", &r.window, &r.t_start, &r.t_end,
                    &r.x, &r.y, &r.vy, &r.samples, &tail) != 7 ||
        r.window < 0 || r.samples < 0 || !std::isfinite(r.vy) || !(r.t_end > r.t_start)) {
      throw std::invalid_argument(csv.string() + ":" + std::to_string(number) +
                                  ": expected 'window,t_start,t_end,x,y,vy,samples' with "
                                  "window >= 0, t_end > t_start, finite vy, samples >= 0");
    }
    rows.push_back(r);
  }
  return rows;
}

std::string velocity_field_csv(std::span<const VelocityFieldRow> rows) {
  std::string out = std::string(kVelocityFieldHeader) + "\n";
  for (const VelocityFieldRow& r : rows) out += format_row(r);
  return out;
}

std::vector<long> evolution_windows(std::span<const VelocityFieldRow> rows, int panels) {
  std::vector<long> present;
  for (const VelocityFieldRow& r : rows) {
    if (present.empty() || present.back() != r.window) present.push_back(r.window);
  }
  std::sort(present.begin(), present.end());
  present.erase(std::unique(present.begin(), present.end()), present.end());
  if (panels <= 0 || present.empty()) return {};
  if (static_cast<int>(present.size()) <= panels) return present;
  std::vector<long> chosen;
  const double step = static_cast<double>(present.size() - 1) / (panels - 1);
  for (int k = 0; k < panels; ++k) {
    chosen.push_back(present[static_cast<std::size_t>(std::lround(k * step))]);
  }
  return chosen;
}

core::GnuplotResult plot_velocity_field(const std::filesystem::path& dir,
                                        const std::string& stem,
                                        std::span<const VelocityFieldRow> rows,
                                        const VelocityFieldPlot& plot) {
  const std::vector<long> windows =
      plot.windows.empty() ? evolution_windows(rows, kDefaultFieldPanels) : plot.windows;
  std::map<long, std::vector<const VelocityFieldRow*>> by_window;
  for (const VelocityFieldRow& r : rows) by_window[r.window].push_back(&r);
  std::ostringstream dat;
  std::vector<std::string> titles;
  std::vector<std::pair<double, long>> speeds;  // (vy, samples) of cells with samples
  for (long w : windows) {
    const auto it = by_window.find(w);
    if (it == by_window.end()) {
      throw std::invalid_argument("plot_velocity_field: no window " + std::to_string(w));
    }
    if (!titles.empty()) dat << "\n\n";
    char title[64];
    std::snprintf(title, sizeof title, "t = %.3g-%.3g tau", it->second.front()->t_start,
                  it->second.front()->t_end);
    titles.emplace_back(title);
    for (const VelocityFieldRow* r : it->second) {
      char line[128];
      if (r->samples > 0) {
        std::snprintf(line, sizeof line, "%.10g %.10g %.10g\n", r->x, r->y, r->vy);
        speeds.emplace_back(r->vy, r->samples);
      } else {
        std::snprintf(line, sizeof line, "%.10g %.10g NaN\n", r->x, r->y);  // drawn blank
      }
      dat << line;
    }
  }
  core::GnuplotResult result;
  if (titles.empty()) {
    result.error = "no window to draw";
    return result;
  }
  const std::string png = stem + ".png", data = stem + "_plot.dat";
  std::ostringstream gp;
  gp << "set terminal png size " << kPanelPixels * titles.size() << "," << 2 * kPanelPixels
     << "\nset output '" << png << "'\n"
     << "set multiplot layout 1," << titles.size() << " title '" << plot.title << "'\n"
     << "set palette defined (-1 'blue', 0 'white', 1 'red')\nset size ratio -1\n"
     << "set xlabel 'x [d]'\nset ylabel 'y [d]'\n";
  if (!speeds.empty()) {
    std::sort(speeds.begin(), speeds.end());
    // Centred on rest (white = v_y 0, blue = down, red = up) and symmetric, so that the
    // colour of a speed means the same in both directions: [-m, m] with m the larger of the
    // two quantiles' magnitudes.
    const double m = std::max(std::abs(sample_quantile(speeds, kLowQuantile)),
                              std::abs(sample_quantile(speeds, kHighQuantile)));
    const double half = m > 0.0 ? m : 1.0;  // a field at rest: any range shows it
    char range[96];
    std::snprintf(range, sizeof range, "set cbrange [%.6g:%.6g]\n", -half, half);
    gp << range;
  }
  for (std::size_t w = 0; w < titles.size(); ++w) {
    gp << "set title '" << titles[w] << "'\nplot '" << data << "' index " << w
       << " using 1:2:3 with image notitle\n";
  }
  gp << "unset multiplot\n";
  core::GnuplotJob job;
  job.script_name = stem + ".gp";
  job.script = gp.str();
  job.data = {{data, dat.str()}};
  job.outputs = {png};
  return core::render_gnuplot(dir, job);
}

}  // namespace anomdiff::dem
