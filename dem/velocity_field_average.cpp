#include "dem/velocity_field_average.hpp"

#include <map>
#include <stdexcept>
#include <tuple>

#include "core/atomic_file.hpp"

namespace anomdiff::dem {

namespace {

struct Cell {
  double sum_vy = 0.0;  // sum over runs of vy_r n_r
  long samples = 0;
};

}  // namespace

std::vector<VelocityFieldRow> average_velocity_fields(
    std::span<const std::vector<VelocityFieldRow>> runs) {
  // Keyed by (window, y, x): the simulator's row order (cy outer, cx inner). Cell centres are
  // computed identically in every run with the same width and cell size, so they compare equal.
  std::map<std::tuple<long, double, double>, Cell> cells;
  std::map<long, std::pair<double, double>> spans;  // window -> [t_start, t_end)
  for (std::size_t k = 0; k < runs.size(); ++k) {
    for (const VelocityFieldRow& r : runs[k]) {
      const auto [it, inserted] = spans.try_emplace(r.window, r.t_start, r.t_end);
      if (!inserted && (it->second.first != r.t_start || it->second.second != r.t_end)) {
        throw std::invalid_argument(
            "velocity field of run " + std::to_string(k + 1) + ": window " +
            std::to_string(r.window) + " spans [" + std::to_string(r.t_start) + ", " +
            std::to_string(r.t_end) + ") but [" + std::to_string(it->second.first) + ", " +
            std::to_string(it->second.second) + ") in an earlier run (different field_window?)");
      }
      Cell& c = cells[{r.window, r.y, r.x}];
      c.sum_vy += r.vy * static_cast<double>(r.samples);
      c.samples += r.samples;
    }
  }
  std::vector<VelocityFieldRow> out;
  out.reserve(cells.size());
  for (const auto& [key, c] : cells) {
    VelocityFieldRow r;
    r.window = std::get<0>(key);
    r.y = std::get<1>(key);
    r.x = std::get<2>(key);
    r.t_start = spans[r.window].first;
    r.t_end = spans[r.window].second;
    r.samples = c.samples;
    r.vy = c.samples > 0 ? c.sum_vy / static_cast<double>(c.samples) : 0.0;
    out.push_back(r);
  }
  return out;
}

std::vector<VelocityFieldRow> write_velocity_field_average(
    std::span<const std::filesystem::path> csv_files,
    const std::filesystem::path& out_dir,
    const std::string& stem,
    const VelocityFieldPlot& plot) {
  std::vector<std::vector<VelocityFieldRow>> runs;
  runs.reserve(csv_files.size());
  for (const std::filesystem::path& f : csv_files) runs.push_back(read_velocity_field(f));
  std::vector<VelocityFieldRow> rows;
  try {
    rows = average_velocity_fields(runs);
  } catch (const std::invalid_argument& e) {
    // Name the files: the library's message counts runs from 1 in the order given.
    std::string files;
    for (const auto& f : csv_files) files += " " + f.string();
    throw std::invalid_argument(std::string(e.what()) + "; files:" + files);
  }
  std::filesystem::create_directories(out_dir);
  core::write_file_atomically(out_dir / (stem + ".csv"), velocity_field_csv(rows));
  // Not drawn (no gnuplot): the PNG is absent, which the caller sees (campaign.json records it
  // as null); the CSV is the result, the figure only shows it.
  static_cast<void>(plot_velocity_field(out_dir, stem, rows, plot));
  return rows;
}

}  // namespace anomdiff::dem
