// Where a trajectory is read from: a file, or "-" for standard input; gzip data (recognised by
// its magic bytes 1f 8b, whatever the name: "run.csv.gz", a pipe from gzip -c) is decompressed on
// the fly by zlib, in 256 KiB blocks, so memory stays bounded as for plain text. Line numbers
// in messages are those of the decompressed text. A corrupt or truncated gzip stream is a
// TrajectoryInputError naming the input ("FILE: corrupt gzip data: ...").
#pragma once

#include <filesystem>
#include <fstream>
#include <istream>
#include <memory>
#include <streambuf>
#include <string>

namespace anomdiff::stats {

// The name standard input has in messages and in the fit's "inputs".
inline constexpr const char* kStandardInputName = "<stdin>";

// True when `path` is "-", the conventional name of standard input.
[[nodiscard]] inline bool is_standard_input(const std::filesystem::path& path) {
  return path == "-";
}

class InputSource {
 public:
  // Opens the file (std::ios_base::failure naming it if it cannot be opened) or standard input
  // and looks at its first bytes.
  explicit InputSource(const std::filesystem::path& path);
  // The same on a stream already open (read from where it stands; its bytes are not sought
  // back): gzip data decompressed, anything else passed on.
  InputSource(std::istream& in, std::string name);
  InputSource(const InputSource&) = delete;
  InputSource& operator=(const InputSource&) = delete;
  ~InputSource();

  [[nodiscard]] std::istream& stream() noexcept { return stream_; }
  [[nodiscard]] const std::string& name() const noexcept { return name_; }
  [[nodiscard]] bool gzip() const noexcept { return gzip_; }

 private:
  void attach(std::streambuf& raw, bool may_seek);

  std::string name_;
  std::ifstream file_;
  std::unique_ptr<std::streambuf> filter_;  // gzip, or the replay of standard input's first bytes
  std::istream stream_;
  bool gzip_ = false;
};

// The first `count` bytes of a file (fewer if it is shorter; empty if it cannot be read).
[[nodiscard]] std::string first_bytes(const std::filesystem::path& path, std::size_t count);

}  // namespace anomdiff::stats
