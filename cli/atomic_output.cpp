#include "cli/atomic_output.hpp"

#include <unistd.h>

#include <string>
#include <system_error>

namespace anomdiff::cli {

AtomicOutput::AtomicOutput(std::filesystem::path target)
    : target_(std::move(target)),
      temporary_(target_.string() + ".tmp." + std::to_string(::getpid())) {
  stream_.open(temporary_, std::ios::binary | std::ios::trunc);
  if (!stream_) {
    throw std::ios_base::failure("cannot write " + target_.string() + " (creating " +
                                 temporary_.string() + " failed)");
  }
  stream_.precision(17);
}

AtomicOutput::~AtomicOutput() {
  if (!committed_) {
    stream_.close();
    std::error_code ignored;
    std::filesystem::remove(temporary_, ignored);
  }
}

void AtomicOutput::commit() {
  stream_.flush();
  if (!stream_) throw std::ios_base::failure("writing " + temporary_.string() + " failed");
  stream_.close();
  std::filesystem::rename(temporary_, target_);  // throws filesystem_error naming both paths
  committed_ = true;
}

}  // namespace anomdiff::cli
