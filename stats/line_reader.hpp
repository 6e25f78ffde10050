// Streaming line reader: reads a std::istream in fixed-size chunks and hands out one line at a
// time as a string_view, so that memory does not grow with the file. Strips "\n" and a "\r"
// before it (files written on Windows) and counts lines from 1.
#pragma once

#include <cstddef>
#include <istream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace anomdiff::stats {

// Thrown by next() for a line longer than the reader's bound: a file that is no text (a
// 2 GB file without a newline, /dev/zero) then ends with a message instead of eating memory.
class LineTooLong : public std::length_error {
 public:
  LineTooLong(long line, std::size_t limit);
  [[nodiscard]] long line() const noexcept { return line_; }
  [[nodiscard]] std::size_t limit() const noexcept { return limit_; }

 private:
  long line_;
  std::size_t limit_;
};

class LineReader {
 public:
  static constexpr std::size_t kDefaultMaxLine = std::size_t{1} << 20;  // 1 MiB
  explicit LineReader(std::istream& in,
                      std::size_t chunk_bytes = std::size_t{1} << 20,
                      std::size_t max_line_bytes = kDefaultMaxLine);

  // The next line, or false at the end of the input. The view is valid until the next call.
  bool next(std::string_view& line);
  // Appends to `out` the next lines, at most max_lines of them: the first as next() would return
  // it, then those already in the buffer (no refill). False at the end of the input. The views
  // are valid until the next call of next() or next_batch(); line_number() is then that of the
  // last line appended. For parsing many rows at once (in parallel).
  bool next_batch(std::size_t max_lines, std::vector<std::string_view>& out);
  // 1-based number of the line last returned by next().
  [[nodiscard]] long line_number() const noexcept { return line_number_; }
  // True when the line last returned was the last of the input and had no final newline:
  // the mark of a file cut off mid-write.
  [[nodiscard]] bool last_line_unterminated() const noexcept { return unterminated_; }
  // The size of the whole input when the stream can tell it (files, string streams), else 0.
  [[nodiscard]] std::size_t input_size() const noexcept { return input_size_; }
  // Bytes handed out so far (lines and their line ends).
  [[nodiscard]] std::size_t bytes_consumed() const noexcept { return consumed_before_ + begin_; }

 private:
  bool refill();

  std::istream& in_;
  static constexpr std::size_t kFirstChunk = 4096;
  std::size_t chunk_bytes_;  // the largest chunk
  std::size_t max_line_;     // bytes of one line, without its line end
  std::size_t next_chunk_;
  std::string buffer_;
  std::size_t begin_ = 0;            // start of unread data in buffer_
  std::size_t consumed_before_ = 0;  // bytes erased from the front of buffer_
  std::size_t input_size_ = 0;
  bool eof_ = false;
  long line_number_ = 0;
  bool unterminated_ = false;
  std::string line_;  // the current line when it had to be copied out of buffer_
};

}  // namespace anomdiff::stats
