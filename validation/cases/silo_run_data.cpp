#include "validation/cases/silo_run_data.hpp"

#include <cstdio>
#include <fstream>
#include <iterator>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "dem/config_json.hpp"
#include "dem/flow_intermittency.hpp"
#include "dem/velocity_field_plot.hpp"
#include "stats/trajectory_reader.hpp"
#include "validation/cases/lammps_run_data.hpp"

namespace anomdiff::validation {

namespace {

std::ifstream open(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path.string() + ": cannot be opened");
  return in;
}

[[noreturn]] void bad_line(const std::filesystem::path& path, long line, const char* what) {
  throw std::invalid_argument(path.string() + ":" + std::to_string(line) + ": " + what);
}

}  // namespace

std::vector<FlowBin> read_flow_rate(const std::filesystem::path& csv) {
  std::ifstream in = open(csv);
  std::string line;
  std::getline(in, line);
  if (line.rfind("t_start,t_end,discharged", 0) != 0) {
    bad_line(csv, 1, "expected the header t_start,t_end,discharged,flow_rate");
  }
  std::vector<FlowBin> bins;
  long number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    FlowBin b;
    if (std::sscanf(line.c_str(), "%lf,%lf,%ld", &b.t_start, &b.t_end, &b.discharged) != 3 ||
        b.t_end <= b.t_start || b.discharged < 0) {
      bad_line(csv, number, "expected t_start < t_end and a count discharged >= 0");
    }
    bins.push_back(b);
  }
  return bins;
}

dem::SiloConfig read_run_config(const std::filesystem::path& config_json) {
  std::ifstream in = open(config_json);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  try {
    return dem::parse_config_json(text);
  } catch (const std::exception& e) {
    throw std::invalid_argument(config_json.string() + ": " + e.what());
  }
}

bool is_silo_run(const std::filesystem::path& dir) {
  return std::filesystem::exists(dir / "summary.json") || is_lammps_run(dir);
}

RunInfo read_run_info(const std::filesystem::path& dir) {
  RunInfo info;
  if (is_lammps_run(dir)) {
    const dem::SiloConfig c = read_run_config(dir / "config.json");
    info.orifice = c.silo.orifice;
    info.seed = c.protocol.seed;
    info.grains = c.silo.grains;
    info.duration = c.protocol.discharge_time;
    info.lammps = true;
    return info;
  }
  std::ifstream in = open(dir / "summary.json");
  try {
    const nlohmann::json s = nlohmann::json::parse(in);
    info.orifice = s.at("orifice").get<double>();
    info.seed = s.at("seed").get<std::uint64_t>();
    info.grains = s.at("grains").get<long>();
    info.duration = s.at("simulated_time").get<double>();
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument((dir / "summary.json").string() +
                                ": no orifice/seed/grains/simulated_time (" + e.what() + ")");
  }
  return info;
}

RunData read_run(const std::filesystem::path& dir) {
  if (is_lammps_run(dir)) return read_lammps_run(dir);
  RunData run;
  run.dir = dir;
  {
    std::ifstream in = open(dir / "summary.json");
    nlohmann::json summary;
    try {
      summary = nlohmann::json::parse(in);
      run.duration = summary.at("simulated_time").get<double>();
      if (summary.contains("trajectory_window")) {
        const nlohmann::json& w = summary.at("trajectory_window");
        run.window = {w.at("x0").get<double>(), w.at("x1").get<double>(), w.at("y0").get<double>(),
                      w.at("y1").get<double>()};
        run.follow_time = w.at("follow_time").get<double>();
      } else {
        constexpr double kAll = std::numeric_limits<double>::infinity();
        run.window = {-kAll, kAll, -kAll, kAll};
      }
    } catch (const nlohmann::json::exception& e) {
      throw std::invalid_argument((dir / "summary.json").string() +
                                  ": no number simulated_time or a malformed trajectory_window (" +
                                  e.what() + ")");
    }
  }
  run.tracks = stats::read_trajectories(dir / "trajectories.csv", stats::ReadOptions{});
  run.field = dem::read_velocity_field(dir / "velocity_field.csv");
  run.flow = read_flow_rate(dir / "flow_rate.csv");
  if (std::filesystem::exists(dir / "exits.csv")) {
    run.has_exit_times = true;
    run.exit_times = dem::read_exit_times(dir / "exits.csv");
  }
  return run;
}

}  // namespace anomdiff::validation
