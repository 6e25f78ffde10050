// Output files that appear whole or not at all: written to "<path>.tmp.<pid>" and renamed over
// the target on commit(). A writer destroyed without commit() removes its temporary file, so
// an error or an exception mid-way leaves no partial output behind.
#pragma once

#include <filesystem>
#include <fstream>

namespace anomdiff::cli {

class AtomicOutput {
 public:
  // Throws std::ios_base::failure naming the path if the temporary file cannot be created.
  explicit AtomicOutput(std::filesystem::path target);
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;
  ~AtomicOutput();

  [[nodiscard]] std::ofstream& stream() { return stream_; }
  // Flushes, checks the stream, and renames the temporary file onto the target.
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path temporary_;
  std::ofstream stream_;
  bool committed_ = false;
};

}  // namespace anomdiff::cli
