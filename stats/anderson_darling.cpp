#include "stats/anderson_darling.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace anomdiff::stats {

double anderson_darling_cdf(double z) {
  if (!(z > 0.0)) return 0.0;
  // Marsaglia & Marsaglia (2004), eqs. for ADinf(z), two ranges.
  if (z < 2.0) {
    return std::exp(-1.2337141 / z) / std::sqrt(z) *
           (2.00012 +
            (0.247105 - (0.0649821 - (0.0347962 - (0.011672 - 0.00168691 * z) * z) * z) * z) * z);
  }
  return std::exp(-std::exp(
      1.0776 - (2.30695 - (0.43424 - (0.082433 - (0.008056 - 0.0003146 * z) * z) * z) * z) * z));
}

AdResult anderson_darling_test(std::span<const double> sample,
                               const std::function<double(double)>& cdf,
                               const std::function<double(double)>& survival) {
  if (sample.empty()) throw std::invalid_argument("anderson_darling_test: empty sample");
  std::vector<double> x(sample.begin(), sample.end());
  std::sort(x.begin(), x.end());
  std::vector<double> f(x.size()), s(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    f[i] = cdf(x[i]);
    s[i] = survival(x[i]);
  }
  return anderson_darling_test_sorted(f, s);
}

AdResult anderson_darling_test_sorted(std::span<const double> cdf_at_sorted,
                                      std::span<const double> survival_at_sorted) {
  if (cdf_at_sorted.empty() || cdf_at_sorted.size() != survival_at_sorted.size()) {
    throw std::invalid_argument(
        "anderson_darling_test_sorted: needs F and 1 - F at the same, non-empty sample");
  }
  const std::size_t n = cdf_at_sorted.size();
  // F = 0 or 1 happens at the ends of a compact support (q < 1) or in underflow; the clamp
  // keeps the logarithms finite (a point there is a gross misfit and A^2 becomes huge).
  // (The logarithms are taken as the sum needs them, not stored: two arrays of n fewer.)
  constexpr double kFloor = 1e-300;
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double log_f = std::log(std::max(cdf_at_sorted[i], kFloor));
    const double log_s = std::log(std::max(survival_at_sorted[n - 1 - i], kFloor));
    sum += (2.0 * static_cast<double>(i) + 1.0) * (log_f + log_s);
  }
  const double nd = static_cast<double>(n);
  AdResult r;
  r.statistic = -nd - sum / nd;
  r.sample_size = static_cast<long>(n);
  r.p_value = std::clamp(1.0 - anderson_darling_cdf(r.statistic), 0.0, 1.0);
  return r;
}

}  // namespace anomdiff::stats
