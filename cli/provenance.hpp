// What made a JSON output: the program, its version and commit, the command line and the units
// of the numbers in it (issue 15). Every --json document of the command carries it as
// "provenance"; the Python module adds its own (interface "python").
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace anomdiff::cli {

// Called once by main() with its arguments; provenance() reports them.
void record_command_line(int argc, const char* const* argv);
// For callers without a main() of ours (the Python module): the words to report.
void record_command_line(std::vector<std::string> words);

// {"program", "version", "commit", "build_type", "interface", "command_line", "units"}.
[[nodiscard]] nlohmann::json provenance(std::string_view units);

// The units of each command's numbers, as its provenance states them.
inline constexpr std::string_view kFitUnits =
    "lengths in the input's unit times --mpp; times in the input's unit (t, ITEM: TIME, Time=, "
    "or frame/step times --dt = 1/--fps); MSD in length^2, tau in time";
inline constexpr std::string_view kNldeUnits =
    "the equation's own: x, t, t0, D, mass and p(x,t) as given (no physical unit implied)";
inline constexpr std::string_view kQGaussianUnits = "dimensionless (x in units of the scale)";
inline constexpr std::string_view kSiloUnits =
    "reduced: grain diameter d = 1, mass m = 1, gravity g = 1, time tau = sqrt(d/g)";
// campaign.json (the merged silo runs) and the claims and sensitivity tables built on them.
inline constexpr std::string_view kCampaignUnits = kSiloUnits;
inline constexpr std::string_view kClaimsUnits =
    "each claim's result in the units it states; silo quantities reduced (d = 1, m = 1, g = 1, "
    "tau = sqrt(d/g)); verdicts and digits dimensionless";

}  // namespace anomdiff::cli
