#include "cli/atomic_output.hpp"

#include <unistd.h>

#include <cerrno>
#include <string>
#include <system_error>

#include "core/atomic_file.hpp"

namespace anomdiff::cli {

namespace {
// The system's reason where there is one (std::ios_base::failure's what() appends it).
[[noreturn]] void fail(const std::string& what, int error) {
  if (error == 0) throw std::ios_base::failure(what, std::error_code(EIO, std::generic_category()));
  throw std::ios_base::failure(what, std::error_code(error, std::generic_category()));
}
}  // namespace

AtomicOutput::AtomicOutput(std::filesystem::path target) : target_(std::move(target)) {
  const core::OutputTarget t = core::resolve_output(target_);
  resolved_ = t.path;
  if (!t.stream) temporary_ = resolved_.string() + ".tmp." + std::to_string(::getpid());
  errno = 0;
  // A stream is appended to: /dev/stdout may name a regular file that stdout writes too.
  stream_.open(t.stream ? resolved_ : temporary_,
               std::ios::binary | (t.stream ? std::ios::app : std::ios::trunc));
  if (!stream_) {
    fail("cannot write " + target_.string() +
             (t.stream ? std::string() : " (creating " + temporary_.string() + " failed)"),
         errno);
  }
  stream_.precision(17);
}

AtomicOutput::~AtomicOutput() {
  if (!committed_) {
    stream_.close();
    if (!temporary_.empty()) {
      std::error_code ignored;
      std::filesystem::remove(temporary_, ignored);
    }
  }
}

void AtomicOutput::commit() {
  // A write that failed in operator<< left its errno (nothing since touched the stream).
  if (!stream_) fail("writing " + target_.string() + " failed", errno);
  errno = 0;
  stream_.flush();
  if (!stream_) fail("writing " + target_.string() + " failed", errno);
  stream_.close();
  if (!stream_) fail("writing " + target_.string() + " failed", errno);
  if (!temporary_.empty()) {
    std::filesystem::rename(temporary_, resolved_);  // throws filesystem_error naming both
  }
  committed_ = true;
}

}  // namespace anomdiff::cli
