#include "stats/input_source.hpp"

#include <zlib.h>

#include <algorithm>
#include <cstring>
#include <iostream>
#include <string_view>
#include <vector>

#include "stats/input_error.hpp"

namespace anomdiff::stats {

namespace {

constexpr std::size_t kBlock = 256 * 1024;  // [bytes] read and inflated at a time
constexpr std::string_view kGzipMagic = "\x1f\x8b";

// Inflates gzip members (one after another, as `cat a.gz b.gz` makes) from `source`, which has
// already given up `head`.
class GzipBuffer : public std::streambuf {
 public:
  GzipBuffer(std::streambuf& source, std::string name, std::string head)
      : source_(source), name_(std::move(name)), in_(std::max(kBlock, head.size())), out_(kBlock) {
    std::memcpy(in_.data(), head.data(), head.size());
    z_.next_in = reinterpret_cast<Bytef*>(in_.data());
    z_.avail_in = static_cast<uInt>(head.size());
    if (inflateInit2(&z_, 15 + 16) != Z_OK) {  // 15: the largest window; +16: gzip framing
      throw std::bad_alloc();
    }
  }
  GzipBuffer(const GzipBuffer&) = delete;
  GzipBuffer& operator=(const GzipBuffer&) = delete;
  ~GzipBuffer() override { inflateEnd(&z_); }

 protected:
  int_type underflow() override {
    if (gptr() < egptr()) return traits_type::to_int_type(*gptr());
    for (;;) {
      if (z_.avail_in == 0 && !source_done_) {
        const std::streamsize got = source_.sgetn(in_.data(), static_cast<std::streamsize>(kBlock));
        source_done_ = got <= 0;
        z_.next_in = reinterpret_cast<Bytef*>(in_.data());
        z_.avail_in = static_cast<uInt>(std::max<std::streamsize>(got, 0));
      }
      if (member_done_) {
        if (z_.avail_in == 0 && source_done_) return traits_type::eof();
        inflateReset(&z_);  // the next member
        member_done_ = false;
      }
      if (z_.avail_in == 0 && source_done_) {
        throw TrajectoryInputError(name_, 0,
                                   "truncated gzip data: the compressed stream ends before its "
                                   "end marker (an interrupted copy?)");
      }
      z_.next_out = reinterpret_cast<Bytef*>(out_.data());
      z_.avail_out = static_cast<uInt>(out_.size());
      const int rc = inflate(&z_, Z_NO_FLUSH);
      if (rc == Z_STREAM_END) {
        member_done_ = true;
      } else if (rc != Z_OK && rc != Z_BUF_ERROR) {
        throw TrajectoryInputError(
            name_, 0, std::string("corrupt gzip data: ") + (z_.msg ? z_.msg : "inflate failed"));
      }
      const std::size_t produced = out_.size() - z_.avail_out;
      if (produced > 0) {
        setg(out_.data(), out_.data(), out_.data() + produced);
        return traits_type::to_int_type(*gptr());
      }
    }
  }

 private:
  std::streambuf& source_;
  std::string name_;
  std::vector<char> in_, out_;
  z_stream z_{};
  bool source_done_ = false;
  bool member_done_ = false;
};

// Gives back the bytes already taken from a stream that cannot seek, then the rest of it.
class ReplayBuffer : public std::streambuf {
 public:
  ReplayBuffer(std::streambuf& source, std::string head)
      : source_(source), buffer_(std::move(head)) {
    setg(buffer_.data(), buffer_.data(), buffer_.data() + buffer_.size());
  }

 protected:
  int_type underflow() override {
    if (gptr() < egptr()) return traits_type::to_int_type(*gptr());
    buffer_.resize(kBlock);
    const std::streamsize got = source_.sgetn(buffer_.data(), static_cast<std::streamsize>(kBlock));
    if (got <= 0) return traits_type::eof();
    setg(buffer_.data(), buffer_.data(), buffer_.data() + got);
    return traits_type::to_int_type(*gptr());
  }

 private:
  std::streambuf& source_;
  std::string buffer_;
};

std::string take(std::streambuf& source, std::size_t count) {
  std::string head(count, '\0');
  const std::streamsize got = source.sgetn(head.data(), static_cast<std::streamsize>(count));
  head.resize(static_cast<std::size_t>(std::max<std::streamsize>(got, 0)));
  return head;
}

}  // namespace

InputSource::InputSource(const std::filesystem::path& path)
    : name_(is_standard_input(path) ? kStandardInputName : path.string()), stream_(nullptr) {
  if (is_standard_input(path)) {
    attach(*std::cin.rdbuf(), false);
  } else {
    file_.open(path, std::ios::binary);
    if (!file_) throw std::ios_base::failure("cannot open " + name_ + " for reading");
    attach(*file_.rdbuf(), true);
  }
}

InputSource::InputSource(std::istream& in, std::string name)
    : name_(std::move(name)), stream_(nullptr) {
  attach(*in.rdbuf(), false);
}

void InputSource::attach(std::streambuf& raw, bool may_seek) {
  std::string head = take(raw, kGzipMagic.size());
  gzip_ = head == kGzipMagic;
  if (gzip_) {
    filter_ = std::make_unique<GzipBuffer>(raw, name_, std::move(head));
    stream_.rdbuf(filter_.get());
    // The gzip buffer's TrajectoryInputError reaches the reader instead of a silent badbit.
    stream_.exceptions(std::ios::badbit);
  } else if (may_seek && raw.pubseekpos(0, std::ios::in) == std::streampos(0)) {
    stream_.rdbuf(&raw);  // a regular file: back to its start, its size known to the reader
  } else {
    // standard input, a FIFO or a stream: the bytes taken are given back
    filter_ = std::make_unique<ReplayBuffer>(raw, std::move(head));
    stream_.rdbuf(filter_.get());
  }
}

InputSource::~InputSource() = default;

std::string first_bytes(const std::filesystem::path& path, std::size_t count) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  return take(*in.rdbuf(), count);
}

}  // namespace anomdiff::stats
