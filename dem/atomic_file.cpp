#include "dem/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ios>
#include <string>
#include <system_error>

namespace anomdiff::dem {

namespace {
[[noreturn]] void fail(const std::filesystem::path& p, const char* what) {
  throw std::ios_base::failure(std::string(what) + " '" + p.string() + "': " + std::strerror(errno),
                               std::error_code(errno, std::generic_category()));
}
}  // namespace

void write_file_atomically(const std::filesystem::path& path, std::string_view content) {
  const std::filesystem::path tmp = path.string() + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail(tmp, "cannot create");
  std::size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      ::close(fd);
      ::unlink(tmp.c_str());
      fail(tmp, "cannot write");
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    ::unlink(tmp.c_str());
    fail(tmp, "cannot flush");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    ::unlink(tmp.c_str());
    fail(path, "cannot rename onto");
  }
}

void write_rotating(const std::filesystem::path& path,
                    const std::filesystem::path& previous,
                    std::string_view content) {
  if (std::filesystem::exists(path) && std::rename(path.c_str(), previous.c_str()) != 0) {
    fail(previous, "cannot rename onto");
  }
  write_file_atomically(path, content);
}

}  // namespace anomdiff::dem
