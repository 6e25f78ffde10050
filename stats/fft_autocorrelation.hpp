// Linear autocorrelation by FFTW, the FFT behind the time-averaged MSD (internal to stats).
#pragma once

#include <complex>
#include <cstddef>
#include <mutex>
#include <span>
#include <vector>

namespace anomdiff::stats::detail {

// The padded length used for a series of n values: the smallest power of two >= 2n, so the
// circular correlation equals the linear one for every lag < n.
[[nodiscard]] std::size_t padded_length(std::size_t n) noexcept;

// Reusable buffers for one thread; FFTW plans are shared (created once per length under a
// lock, with FFTW_ESTIMATE so that the plan, and hence the rounding, is the same every run).
class Autocorrelator {
 public:
  Autocorrelator() = default;
  Autocorrelator(const Autocorrelator&) = delete;
  Autocorrelator& operator=(const Autocorrelator&) = delete;
  ~Autocorrelator();

  // Adds |FFT(a zero-padded to nfft)|^2 to power[0 .. nfft/2] (power.size() == nfft/2 + 1).
  void add_power_spectrum(std::span<const double> a, std::size_t nfft, std::span<double> power);
  // IFFT of a power spectrum of length nfft/2 + 1: out[m] = sum_k a_k a_{k+m} for m < nfft/2.
  void correlation_from_power(std::span<const double> power,
                              std::size_t nfft,
                              std::span<double> out);

 private:
  void ensure(std::size_t nfft);
  double* real_ = nullptr;   // fftw_malloc'd, nfft doubles
  void* complex_ = nullptr;  // fftw_malloc'd, nfft/2 + 1 fftw_complex
  std::size_t capacity_ = 0;
};

}  // namespace anomdiff::stats::detail

namespace anomdiff::stats::detail {
// The lock every FFTW planner call in stats takes (FFTW's planner is not thread-safe).
[[nodiscard]] std::mutex& fftw_planner_mutex();
}  // namespace anomdiff::stats::detail
