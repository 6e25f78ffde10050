// Output files that appear whole or not at all: written to "<path>.tmp.<pid>" and renamed over
// the target on commit(). A writer destroyed without commit() removes its temporary file, so
// an error or an exception mid-way leaves no partial output behind.
//
// The target is resolved as core::resolve_output does (core/atomic_file.hpp): a symlink is
// followed and the file it names replaced (the link stays); a character device or a FIFO
// (/dev/null, /dev/stdout, a pipe) is written directly, never renamed over; a directory, a
// block device or a socket is refused.
#pragma once

#include <filesystem>
#include <fstream>

namespace anomdiff::cli {

class AtomicOutput {
 public:
  // Throws std::ios_base::failure naming the path (and the system's reason) if the target is
  // refused or the temporary file cannot be created.
  explicit AtomicOutput(std::filesystem::path target);
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;
  ~AtomicOutput();

  [[nodiscard]] std::ofstream& stream() { return stream_; }
  // Flushes, checks the stream, and renames the temporary file onto the target.
  void commit();

 private:
  std::filesystem::path target_;     // as given (for messages)
  std::filesystem::path resolved_;   // the file replaced, or the stream written
  std::filesystem::path temporary_;  // empty for a stream
  std::ofstream stream_;
  bool committed_ = false;
};

}  // namespace anomdiff::cli
