// The `anomdiff nlde` settings as the command line gives them, the problem and solver options
// made from them, and the JSON summary: shared by the command (cli/nlde_command.cpp) and the
// Python module (python/), so that `anomdiff.nlde.solve(...)` returns the CLI's fields.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "nlde/nlde_solve.hpp"

namespace anomdiff::cli {

struct NldeArgs {
  // --nu, --D, --t0, --mass, --cells, --order and --half-line, bound to the problem's own fields
  // (their defaults are the problem's); the rest is read from the flags below.
  nlde::NldeProblem problem;
  double t = 10.0;
  std::string mesh;           // "", "uniform", "sinh"
  bool self_similar = false;  // --self-similar: the same as --mode self-similar
  std::string mode = "auto";  // auto, physical, self-similar
  // --accuracy: target L1 error at t. Unset, it is kDefaultAccuracy unless --cells, --rtol,
  // --atol or --order fix the discretisation (then 0: off, that mesh and those tolerances).
  double accuracy = -1.0;
  bool gamma = false;  // --gamma: the domain also bounds the <x^2> truncation (moment_bias)
  std::string initial = "exact";
  double rtol = 1e-8;
  double atol = 1e-14;
  std::string times;  // "t1,t2,..."
  std::string profile_path;
  std::string csv_path;
  std::string json_path;
  std::string plot_path;
  bool quiet = false;  // --quiet: no progress lines on stderr
};

// The default L1 target at t: below the plot's resolution and the statistics' errors by far,
// and reached in milliseconds for nu = 0.5 ... 3 (docs/nlde.md, work-precision table).
inline constexpr double kDefaultAccuracy = 1e-6;

struct NldeSetup {
  nlde::NldeProblem problem;
  nlde::SolverOptions options;
};

// Validates the settings (std::invalid_argument / InvalidParameter naming the option) and
// reads the --profile file.
[[nodiscard]] NldeSetup nlde_setup(const NldeArgs& args);

// The summary `anomdiff nlde --json` writes.
[[nodiscard]] nlohmann::json nlde_json(const nlde::NldeResult& result);

}  // namespace anomdiff::cli
