#include "cli/field_flags.hpp"

#include <utility>

namespace anomdiff::cli {

namespace {

// No field is a prefix of another (each is replaced where it appears whole).
constexpr std::pair<std::string_view, std::string_view> kFieldFlags[] = {
    {"FitOptions.bootstrap", "--bootstrap"},
    {"FitOptions.local_flow_cell", "--local-flow"},
    {"FitOptions.t_ref", "--t-ref"},
    {"FitOptions.displacement_lag", "--lag"},
    {"FitOptions.lags", "--lags"},
    {"ReadOptions.format", "--format"},
    {"ReadOptions.window", "--window"},
    {"ReadOptions.dt", "--dt"},
    {"ReadOptions.length_scale", "--mpp"},
    {"ReadOptions.max_jump", "--max-jump"},
    {"RunSiloOptions.from_pile", "--from-pile"},
    {"RunSiloOptions.out_dir", "--out"},
    {"write_h5md_trajectories", "--h5md"},
    {"ReadOptions.strict", "--strict"},
    {"RunSiloOptions.resume", "--resume"},
    {"prepare_pile", "--prepare-pile"},
    {"ValidationOptions.sensitivity", "--sensitivity"},
    {"ValidationOptions.campaign_dir", "--campaign"},
    {"SensitivityOptions.runs", "--runs"},
    {"CampaignOptions.jobs", "--jobs"},
    {"SolverOptions.atol", "--atol"},
    {"SolverOptions.accuracy", "--accuracy"},
};

bool is_name_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '.';
}

}  // namespace

std::string with_flag_names(std::string_view message) {
  std::string out;
  out.reserve(message.size());
  std::size_t k = 0;
  while (k < message.size()) {
    bool replaced = false;
    if (k == 0 || !is_name_char(message[k - 1])) {
      for (const auto& [field, flag] : kFieldFlags) {
        const std::size_t end = k + field.size();
        if (message.substr(k, field.size()) == field &&
            (end == message.size() || !is_name_char(message[end]) ||
             (message[end] == '.' && (end + 1 == message.size() || message[end + 1] == ' ')))) {
          out += flag;
          k = end;
          replaced = true;
          break;
        }
      }
    }
    if (!replaced) out += message[k++];
  }
  return out;
}

}  // namespace anomdiff::cli
