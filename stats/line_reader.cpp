#include "stats/line_reader.hpp"

#include <algorithm>

namespace anomdiff::stats {

LineTooLong::LineTooLong(long line, std::size_t limit)
    : std::length_error("line " + std::to_string(line) + " is longer than " +
                        std::to_string(limit) + " bytes"),
      line_(line),
      limit_(limit) {}

LineReader::LineReader(std::istream& in, std::size_t chunk_bytes, std::size_t max_line_bytes)
    : in_(in),
      chunk_bytes_(chunk_bytes == 0 ? 1 : chunk_bytes),
      max_line_(max_line_bytes),
      next_chunk_(std::min<std::size_t>(chunk_bytes_, kFirstChunk)) {
  // The size, for readers that size their arrays from it; a stream that cannot seek (a pipe)
  // reports -1 and is left as it was.
  const std::istream::pos_type here = in_.tellg();
  if (here != std::istream::pos_type(-1)) {
    in_.seekg(0, std::ios::end);
    const std::istream::pos_type end = in_.tellg();
    if (end != std::istream::pos_type(-1) && end >= here) {
      input_size_ = static_cast<std::size_t>(end - here);
    }
    in_.clear();
    in_.seekg(here);
  }
}

bool LineReader::refill() {
  if (eof_) return false;
  // Keep the unread tail, then append one chunk.
  buffer_.erase(0, begin_);
  consumed_before_ += begin_;
  begin_ = 0;
  const std::size_t old_size = buffer_.size();
  const std::size_t chunk = next_chunk_;
  // Chunks grow from 4 KiB to chunk_bytes: small inputs stay cheap, large ones stream.
  next_chunk_ = std::min(chunk_bytes_, 2 * next_chunk_);
  buffer_.resize(old_size + chunk);
  in_.read(buffer_.data() + old_size, static_cast<std::streamsize>(chunk));
  const auto got = static_cast<std::size_t>(in_.gcount());
  buffer_.resize(old_size + got);
  if (got < chunk) eof_ = true;
  return got > 0;
}

bool LineReader::next(std::string_view& line) {
  unterminated_ = false;
  std::size_t scan_from = begin_;
  for (;;) {
    const std::size_t newline = buffer_.find('\n', scan_from);
    if (newline != std::string::npos) {
      std::size_t end = newline;
      if (end > begin_ && buffer_[end - 1] == '\r') --end;
      if (end - begin_ > max_line_) throw LineTooLong(line_number_ + 1, max_line_);
      line = std::string_view(buffer_).substr(begin_, end - begin_);
      begin_ = newline + 1;
      ++line_number_;
      return true;
    }
    const std::size_t scanned = buffer_.size() - begin_;
    if (scanned > max_line_) throw LineTooLong(line_number_ + 1, max_line_);
    if (!refill()) {
      if (begin_ >= buffer_.size()) return false;
      // A last line without a newline.
      if (buffer_.size() - begin_ > max_line_) throw LineTooLong(line_number_ + 1, max_line_);
      line_.assign(buffer_, begin_, std::string::npos);
      if (!line_.empty() && line_.back() == '\r') line_.pop_back();
      begin_ = buffer_.size();
      ++line_number_;
      unterminated_ = true;
      line = line_;
      return true;
    }
    scan_from = begin_ + scanned;  // refill() moved the unread data to the front
  }
}

bool LineReader::next_batch(std::size_t max_lines, std::vector<std::string_view>& out) {
  if (max_lines == 0) return true;
  std::string_view line;
  if (!next(line)) return false;
  out.push_back(line);
  if (unterminated_) return true;  // the last line of the input
  const std::string_view buffered(buffer_);
  for (std::size_t k = 1; k < max_lines; ++k) {
    const std::size_t newline = buffered.find('\n', begin_);
    if (newline == std::string_view::npos) break;
    std::size_t end = newline;
    if (end > begin_ && buffered[end - 1] == '\r') --end;
    // A line over the bound ends the batch: next() refuses it, after the lines before it.
    if (end - begin_ > max_line_) break;
    out.push_back(buffered.substr(begin_, end - begin_));
    begin_ = newline + 1;
    ++line_number_;
  }
  return true;
}

}  // namespace anomdiff::stats
