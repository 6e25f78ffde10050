// The CLI's exit codes (docs/cli.md).
#pragma once

#include <stdexcept>

namespace anomdiff::cli {

enum ExitCode : int {
  kSuccess = 0,
  kInternalError = 1,     // a bug or an unexpected failure
  kUsageError = 2,        // bad command line, bad input file, invalid parameter
  kNumericalFailure = 3,  // a solver or fit could not deliver a trustworthy result
  kIoError = 4,           // a file could not be read or written
  kInterrupted = 130,     // 128 + SIGINT: stopped by a signal, a checkpoint written (resumable)
};

// Thrown by a command stopped by SIGINT/SIGTERM after it saved its state; the CLI prints the
// message (when not empty) and exits with kInterrupted.
struct Interrupted : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace anomdiff::cli
