// Errors in a trajectory file. Every message starts with "FILE:LINE: " (or "FILE: " for
// whole-file conditions such as an empty file), so that the CLI's one-line report names both;
// the type derives from std::invalid_argument, which cli/run_guarded.cpp maps to exit code 2.
#pragma once

#include <stdexcept>
#include <string>

namespace anomdiff::stats {

class TrajectoryInputError : public std::invalid_argument {
 public:
  // line <= 0 means "the file as a whole".
  TrajectoryInputError(const std::string& source, long line, const std::string& what);

  [[nodiscard]] const std::string& source() const noexcept { return source_; }
  [[nodiscard]] long line() const noexcept { return line_; }

 private:
  std::string source_;
  long line_;
};

}  // namespace anomdiff::stats
