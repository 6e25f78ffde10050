#include "stats/fft_autocorrelation.hpp"

#include <fftw3.h>

#include <algorithm>
#include <map>
#include <mutex>
#include <new>

namespace anomdiff::stats::detail {

namespace {

struct Plans {
  fftw_plan forward;
  fftw_plan inverse;
};

// Everything FFTW holds for us: the planner lock and the cached plans. Created by the first
// planner call (from here or from synthetic_tracks.cpp); its destructor at exit returns the
// plans and FFTW's planner memory (fftw_cleanup), so that leak checkers see nothing behind.
struct FftwSession {
  std::mutex mutex;
  std::map<std::size_t, Plans> plans;
  ~FftwSession() {
    for (auto& [n, p] : plans) {
      fftw_destroy_plan(p.forward);
      fftw_destroy_plan(p.inverse);
    }
    fftw_cleanup();
  }
};

FftwSession& session() {
  static FftwSession s;
  return s;
}

// FFTW's planner is not thread-safe; execution of an existing plan on new arrays is
// (fftw_execute_dft_r2c / _c2r, FFTW manual 4.6), provided the arrays have the planning
// arrays' alignment, which fftw_malloc guarantees.
Plans plans_for(std::size_t nfft) {
  auto& cache = session().plans;
  const std::lock_guard<std::mutex> lock(session().mutex);
  const auto it = cache.find(nfft);
  if (it != cache.end()) return it->second;
  double* r = fftw_alloc_real(nfft);
  fftw_complex* c = fftw_alloc_complex(nfft / 2 + 1);
  if (r == nullptr || c == nullptr) throw std::bad_alloc();
  const int n = static_cast<int>(nfft);
  Plans p{fftw_plan_dft_r2c_1d(n, r, c, FFTW_ESTIMATE),
          fftw_plan_dft_c2r_1d(n, c, r, FFTW_ESTIMATE)};
  fftw_free(r);
  fftw_free(c);
  cache.emplace(nfft, p);
  return p;
}

}  // namespace

std::mutex& fftw_planner_mutex() { return session().mutex; }

std::size_t padded_length(std::size_t n) noexcept {
  std::size_t nfft = 2;
  while (nfft < 2 * n) nfft *= 2;
  return nfft;
}

Autocorrelator::~Autocorrelator() {
  fftw_free(real_);
  fftw_free(complex_);
}

void Autocorrelator::ensure(std::size_t nfft) {
  if (nfft <= capacity_) return;
  fftw_free(real_);
  fftw_free(complex_);
  real_ = fftw_alloc_real(nfft);
  complex_ = fftw_alloc_complex(nfft / 2 + 1);
  if (real_ == nullptr || complex_ == nullptr) throw std::bad_alloc();
  capacity_ = nfft;
}

void Autocorrelator::add_power_spectrum(std::span<const double> a,
                                        std::size_t nfft,
                                        std::span<double> power) {
  ensure(nfft);
  std::copy(a.begin(), a.end(), real_);
  std::fill(real_ + a.size(), real_ + nfft, 0.0);
  auto* c = static_cast<fftw_complex*>(complex_);
  fftw_execute_dft_r2c(plans_for(nfft).forward, real_, c);
  for (std::size_t k = 0; k <= nfft / 2; ++k) power[k] += c[k][0] * c[k][0] + c[k][1] * c[k][1];
}

void Autocorrelator::correlation_from_power(std::span<const double> power,
                                            std::size_t nfft,
                                            std::span<double> out) {
  ensure(nfft);
  auto* c = static_cast<fftw_complex*>(complex_);
  for (std::size_t k = 0; k <= nfft / 2; ++k) {
    c[k][0] = power[k];
    c[k][1] = 0.0;
  }
  fftw_execute_dft_c2r(plans_for(nfft).inverse, c, real_);  // unnormalised: times nfft
  const double scale = 1.0 / static_cast<double>(nfft);
  const std::size_t m = std::min(out.size(), nfft / 2);
  for (std::size_t i = 0; i < m; ++i) out[i] = real_[i] * scale;
}

}  // namespace anomdiff::stats::detail
