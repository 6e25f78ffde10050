#include "stats/input_error.hpp"

namespace anomdiff::stats {

namespace {
// what() is a C string: a NUL byte quoted from the input (a field, a file name) would end the
// message there, so it is spelled \x00, as the CLI spells the other control bytes.
std::string without_nul(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    if (c == '\0') {
      out += "\\x00";
    } else {
      out += c;
    }
  }
  return out;
}

std::string located(const std::string& source, long line, const std::string& what) {
  return without_nul(line > 0 ? source + ":" + std::to_string(line) + ": " + what
                              : source + ": " + what);
}
}  // namespace

TrajectoryInputError::TrajectoryInputError(const std::string& source,
                                           long line,
                                           const std::string& what)
    : std::invalid_argument(located(source, line, what)), source_(source), line_(line) {}

}  // namespace anomdiff::stats
