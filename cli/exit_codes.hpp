// The CLI's exit codes (docs/cli.md).
#pragma once

namespace anomdiff::cli {

enum ExitCode : int {
  kSuccess = 0,
  kInternalError = 1,     // a bug or an unexpected failure
  kUsageError = 2,        // bad command line, bad input file, invalid parameter
  kNumericalFailure = 3,  // a solver or fit could not deliver a trustworthy result
  kIoError = 4,           // a file could not be read or written
};

}  // namespace anomdiff::cli
