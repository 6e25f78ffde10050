// libFuzzer target for checkpoint and prepared-pile files (dem/checkpoint.hpp; a pile is a
// checkpoint in the preparation phase): any bytes must either deserialize into a checkpoint
// whose parts fit together or be refused (nullopt, which read_checkpoint/read_pile turn into
// exit 2); a crash, a sanitizer report or an exception is a bug.
//
// The first byte picks how the rest is read: even, as the file's bytes (the magic and the
// checksum stop almost everything, as they should); odd, as the body after the magic, with the
// harness appending a valid checksum, so that the parser itself is exercised on bytes that pass
// the checksum (a forged or miscomputed file).
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>

#include "dem/checkpoint.hpp"

namespace {
std::uint64_t fnv1a(const std::string& s) {  // as dem/checkpoint.cpp
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : s) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  std::string bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  if (data[0] & 1) {
    bytes.insert(0, "ANDMCKPT");
    const std::uint64_t h = fnv1a(bytes);
    bytes.append(reinterpret_cast<const char*>(&h), sizeof h);
  }
  const std::optional<anomdiff::dem::Checkpoint> c = anomdiff::dem::deserialize(bytes);
  if (c) {
    // What a resume does next with it: the arrays must agree (checked by deserialize).
    const auto& p = c->simulation.particles;
    if (p.y.size() != p.x.size() || p.id.size() != p.x.size()) __builtin_trap();
    // Serialising it again gives the same bytes: nothing was misread.
    if (anomdiff::dem::serialize(*c) != bytes) __builtin_trap();
  }
  return 0;
}
