// The q-Gaussian likelihood's series terms for a chunk of points at once, on the widest vector
// unit the CPU has (Google Highway's run-time dispatch, as dem/pair_pass.hpp). Near q = 1, where
// most fits land, every point of a chunk takes the series of stats/qgaussian_fit.cpp; this
// computes each point's terms of the likelihood's sums there, lane by lane with the one-point
// code's IEEE operations in its order (no fused multiply-adds: compiled with -ffp-contract=off),
// so that every dispatch target gives the one-point code's digits
// (tests/stats/likelihood_series_kernel_test.cpp).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace anomdiff::stats::detail {

// Below |(1-q) w| = 1e-2 the closed forms of L_q and dL_q/d(1-q) lose digits to cancellation;
// the series -w sum_{k>=1} a^(k-1)/k (a = (1-q) w) has terms below 1e-20 after k = 10 there.
inline constexpr double kSeriesBelow = 1e-2;
inline constexpr int kSeriesTerms = 11;

// The series' coefficients, lowest power first: 1/k (k >= 1), (k-1)/k (k >= 2) and
// (k-1)(k-2)/k (k >= 3), kSeriesTerms of each.
template <int kSkip>
constexpr std::array<double, kSeriesTerms> series_coefficients() {
  std::array<double, kSeriesTerms> c{};
  for (int i = 0; i < kSeriesTerms; ++i) {
    const double k = i + 1 + kSkip;
    c[static_cast<std::size_t>(i)] = (kSkip == 0   ? 1.0
                                      : kSkip == 1 ? k - 1.0
                                                   : (k - 1.0) * (k - 2.0)) /
                                     k;
  }
  return c;
}
inline constexpr std::array<double, kSeriesTerms> kSeriesL = series_coefficients<0>();
inline constexpr std::array<double, kSeriesTerms> kSeriesD = series_coefficients<1>();
inline constexpr std::array<double, kSeriesTerms> kSeriesH = series_coefficients<2>();

// sum_i c[i] a^i by Horner's rule, highest power first.
inline double horner(const std::array<double, kSeriesTerms>& c, double a) {
  double sum = c.back();
  for (std::size_t i = c.size() - 1; i-- > 0;) sum = sum * a + c[i];
  return sum;
}

inline constexpr std::size_t kChunk = 64;

// One chunk's points (u = (x - mu)/s, w = u^2, a = (1 - q) w) and each point's terms of the
// likelihood's sums; the Hessian's only when asked for.
struct SeriesChunk {
  std::array<double, kChunk> u, w, a;
  std::array<double, kChunk> L, dL_deps, dL_dw, u_dL_dw, w_dL_dw;
  std::array<double, kChunk> d2L_deps2, w_r2, uw_r2, ww_r2;
};

// The terms of points [0, n) (n <= kChunk), each |a| < kSeriesBelow:
//   L = -w horner(kSeriesL, a), dL_deps = -w w horner(kSeriesD, a), dL_dw = -1/(1 - a),
//   u_dL_dw = u dL_dw, w_dL_dw = w dL_dw, and with the Hessian d2L_deps2 = -w w w
//   horner(kSeriesH, a), r2 = dL_dw dL_dw, w_r2 = w r2, uw_r2 = u w r2, ww_r2 = w w r2.
void series_chunk_terms(std::size_t n, bool with_hessian, SeriesChunk& c);

// The dispatch targets compiled in and supported here, best first; the name of the one in use;
// a test's mock restricting the choice to `target` (0 undoes it).
[[nodiscard]] std::vector<std::int64_t> series_kernel_targets();
[[nodiscard]] std::string series_kernel_target();
void force_series_kernel_target(std::int64_t target);

}  // namespace anomdiff::stats::detail
