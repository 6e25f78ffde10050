#include "core/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ios>
#include <string>
#include <system_error>

namespace anomdiff::core {

namespace {

// std::ios_base::failure's what() appends the error code's text: the system's reason.
[[noreturn]] void fail(const std::filesystem::path& p, const char* what, int error = errno) {
  throw std::ios_base::failure(std::string(what) + " '" + p.string() + "'",
                               std::error_code(error, std::generic_category()));
}

// A refusal with no system error behind it (what() then ends in ": iostream error", which the
// CLI drops).
[[noreturn]] void refuse(const std::filesystem::path& p, const std::string& why) {
  throw std::ios_base::failure("cannot write '" + p.string() + "': " + why);
}

// The streams of the process itself: renaming over what they name would detach the stream.
bool names_own_stream(const std::string& s) {
  return s == "/dev/stdout" || s == "/dev/stderr" || s.rfind("/dev/fd/", 0) == 0 ||
         s.rfind("/proc/self/fd/", 0) == 0;
}

// A dangling symlink's final target (the file to create). 40: the kernel's own limit.
std::filesystem::path follow_links(std::filesystem::path p) {
  constexpr int kMaxLinks = 40;
  for (int k = 0; k < kMaxLinks; ++k) {
    std::error_code ec;
    if (!std::filesystem::is_symlink(std::filesystem::symlink_status(p, ec))) return p;
    const std::filesystem::path to = std::filesystem::read_symlink(p, ec);
    if (ec) fail(p, "cannot read the symlink", ec.value());
    p = to.is_absolute() ? to : p.parent_path() / to;
  }
  fail(p, "too many levels of symlinks at", ELOOP);
}

void write_all(int fd, std::string_view content, const std::filesystem::path& p) {
  std::size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail(p, "cannot write");
    }
    done += static_cast<std::size_t>(n);
  }
}

// Writes `content` to a new file `tmp` and flushes it to disk; on any failure removes it and
// throws naming it.
void write_synced_file(const std::filesystem::path& tmp, std::string_view content) {
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail(tmp, "cannot create");
  try {
    write_all(fd, content, tmp);
  } catch (...) {
    ::close(fd);
    ::unlink(tmp.c_str());
    throw;
  }
  const bool synced = ::fsync(fd) == 0;
  const int sync_error = errno;
  if (::close(fd) != 0 || !synced) {
    const int error = synced ? errno : sync_error;
    ::unlink(tmp.c_str());
    fail(tmp, "cannot flush", error);
  }
}

}  // namespace

OutputTarget resolve_output(const std::filesystem::path& path) {
  struct stat st {};
  if (names_own_stream(path.string()) || ::stat(path.c_str(), &st) != 0) {
    if (names_own_stream(path.string())) return {path, true};
    if (errno != ENOENT) fail(path, "cannot write");
    return {follow_links(path), false};  // a new file, or the one a dangling link names
  }
  if (S_ISREG(st.st_mode)) return {std::filesystem::canonical(path), false};
  if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode)) return {path, true};
  if (S_ISDIR(st.st_mode)) fail(path, "cannot write", EISDIR);
  refuse(path, "not a regular file, character device or FIFO (a device node is never replaced)");
}

void check_writable(const std::filesystem::path& path) {
  const OutputTarget t = resolve_output(path);
  if (t.stream) {
    if (::access(t.path.c_str(), W_OK) != 0) fail(path, "cannot write");
    return;
  }
  const std::filesystem::path probe = t.path.string() + ".probe." + std::to_string(::getpid());
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) fail(path, "cannot write");
  ::close(fd);
  ::unlink(probe.c_str());
}

void check_writable_directory(const std::filesystem::path& dir) {
  std::filesystem::path p = dir.empty() ? std::filesystem::path(".") : dir;
  std::error_code ec;
  while (!std::filesystem::exists(p, ec)) {
    if (!p.has_parent_path()) {
      p = ".";  // a relative name: the working directory
      break;
    }
    if (p.parent_path() == p) break;
    p = p.parent_path();
  }
  if (!std::filesystem::is_directory(p, ec)) {
    refuse(dir,
           p == dir ? std::string("not a directory") : "'" + p.string() + "' is not a directory");
  }
  check_writable(p / ("anomdiff-probe-" + std::to_string(::getpid())));
}

void write_file_atomically(const std::filesystem::path& path, std::string_view content) {
  const OutputTarget target = resolve_output(path);
  if (target.stream) {
    // Appended to: /dev/stdout may name a regular file that stdout writes too.
    const int fd = ::open(target.path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
    if (fd < 0) fail(path, "cannot open");
    try {
      write_all(fd, content, path);
    } catch (...) {
      ::close(fd);
      throw;
    }
    if (::close(fd) != 0) fail(path, "cannot write");
    return;
  }
  const std::filesystem::path tmp = target.path.string() + ".tmp";
  write_synced_file(tmp, content);
  if (std::rename(tmp.c_str(), target.path.c_str()) != 0) {
    const int error = errno;
    ::unlink(tmp.c_str());
    fail(target.path, "cannot rename onto", error);
  }
}

bool create_file_exclusively(const std::filesystem::path& path, std::string_view content) {
  const std::filesystem::path tmp = path.string() + ".tmp." + std::to_string(::getpid());
  write_synced_file(tmp, content);
  const bool linked = ::link(tmp.c_str(), path.c_str()) == 0;
  const int error = errno;
  ::unlink(tmp.c_str());
  if (linked) return true;
  if (error == EEXIST) return false;
  fail(path, "cannot create", error);
}

void write_rotating(const std::filesystem::path& path,
                    const std::filesystem::path& previous,
                    std::string_view content) {
  if (std::filesystem::exists(path) && std::rename(path.c_str(), previous.c_str()) != 0) {
    fail(previous, "cannot rename onto");
  }
  write_file_atomically(path, content);
}

}  // namespace anomdiff::core
