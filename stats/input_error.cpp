#include "stats/input_error.hpp"

namespace anomdiff::stats {

namespace {
std::string located(const std::string& source, long line, const std::string& what) {
  return line > 0 ? source + ":" + std::to_string(line) + ": " + what : source + ": " + what;
}
}  // namespace

TrajectoryInputError::TrajectoryInputError(const std::string& source,
                                           long line,
                                           const std::string& what)
    : std::invalid_argument(located(source, line, what)), source_(source), line_(line) {}

}  // namespace anomdiff::stats
