// libFuzzer target for the NLDE --profile reader (the two-column "x p" file of `anomdiff nlde
// --profile`): any bytes must either give a profile that nlde accepts or raise
// std::invalid_argument (exit 2, naming the file and line); a crash, a sanitizer report, a
// hang or any other exception is a bug. The reader is file-local to cli/nlde_report.cpp, so
// that file is compiled into this target; the input goes through a real file as in the CLI.
// Inputs up to 1 MiB (scripts/fuzz.sh): long lines and tokens are exercised.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/nlde_report.cpp"  // NOLINT: the reader is in its anonymous namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/anomdiff_fuzz_profile_" + std::to_string(::getpid());
  if (std::FILE* f = std::fopen(path.c_str(), "wb")) {
    std::fwrite(data, 1, size, f);
    std::fclose(f);
  } else {
    return 0;
  }
  std::vector<double> xs, ps;
  try {
    anomdiff::cli::read_profile(path, xs, ps);
    anomdiff::nlde::NldeProblem p;
    p.profile_x = xs;
    p.profile_p = ps;
    anomdiff::nlde::validate(p);
  } catch (const std::invalid_argument&) {
    // the documented answer to bad input
  }
  return 0;
}
