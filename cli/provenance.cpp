#include "cli/provenance.hpp"

#include <utility>

#include "cli/version.hpp"

namespace anomdiff::cli {

namespace {

struct Recorded {
  std::vector<std::string> words;
  std::string interface = "command line";
};

Recorded& recorded() {
  static Recorded r;
  return r;
}

}  // namespace

void record_command_line(int argc, const char* const* argv) {
  recorded().words.assign(argv, argv + argc);
  recorded().interface = "command line";
}

void record_command_line(std::vector<std::string> words) {
  recorded().words = std::move(words);
  recorded().interface = "python";
}

nlohmann::json provenance(std::string_view units) {
  return {{"program", "anomdiff"},
          {"version", kVersion},
          {"commit", kGitCommit},
          {"build_type", kBuildType},
          {"interface", recorded().interface},
          {"command_line", recorded().words},
          {"units", units}};
}

}  // namespace anomdiff::cli
