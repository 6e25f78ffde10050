// A small portable generator (xoshiro256**, Blackman & Vigna 2018, seeded through splitmix64)
// with a Box-Muller normal deviate: the same seed gives the same numbers with every compiler and
// standard library (std::normal_distribution does not), and the state is four integers that a
// checkpoint stores exactly.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>

namespace anomdiff::dem {

class Random {
 public:
  explicit Random(std::uint64_t seed = 1) {
    std::uint64_t z = seed;
    for (auto& s : state_) s = splitmix64(z);
  }
  std::uint64_t next() noexcept {
    const std::uint64_t result = rotl(state_[1] * 5, 7) * 9;
    const std::uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = rotl(state_[3], 45);
    return result;
  }
  // Uniform in [0, 1) with 53 random bits.
  double uniform() noexcept { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  // Standard normal (Box-Muller, both deviates used in turn is avoided: one per call, so the
  // stream position is the only state).
  double normal() noexcept {
    const double u1 = 1.0 - uniform();  // (0, 1]
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }
  [[nodiscard]] const std::array<std::uint64_t, 4>& state() const noexcept { return state_; }
  void set_state(const std::array<std::uint64_t, 4>& s) noexcept { state_ = s; }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) noexcept { return (x << k) | (x >> (64 - k)); }
  static std::uint64_t splitmix64(std::uint64_t& z) noexcept {
    z += 0x9e3779b97f4a7c15ULL;
    std::uint64_t r = z;
    r = (r ^ (r >> 30)) * 0xbf58476d1ce4e5b9ULL;
    r = (r ^ (r >> 27)) * 0x94d049bb133111ebULL;
    return r ^ (r >> 31);
  }
  std::array<std::uint64_t, 4> state_{};
};

}  // namespace anomdiff::dem
