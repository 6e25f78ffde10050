#include "stats/kolmogorov_smirnov.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace anomdiff::stats {

double kolmogorov_survival(double lambda) {
  if (std::isnan(lambda)) throw std::invalid_argument("kolmogorov_survival: lambda is NaN");
  if (lambda <= 0.0) return 1.0;
  constexpr double kPi = std::numbers::pi;
  if (lambda < 1.0) {
    // Terms fall like exp(-pi^2 (2k-1)^2 / (8 lambda^2)): five terms reach rounding for
    // lambda < 1.
    double sum = 0.0;
    for (int k = 1; k <= 6; ++k) {
      const double m = 2.0 * k - 1.0;
      sum += std::exp(-m * m * kPi * kPi / (8.0 * lambda * lambda));
    }
    return 1.0 - std::sqrt(2.0 * kPi) / lambda * sum;
  }
  double sum = 0.0;
  for (int k = 1; k <= 100; ++k) {
    const double term = std::exp(-2.0 * k * k * lambda * lambda);
    sum += (k % 2 == 1 ? term : -term);
    if (term < 1e-18) break;
  }
  return std::clamp(2.0 * sum, 0.0, 1.0);
}

KsResult kolmogorov_smirnov_test(std::span<const double> sample,
                                 const std::function<double(double)>& cdf) {
  if (sample.empty()) throw std::invalid_argument("kolmogorov_smirnov_test: empty sample");
  std::vector<double> f(sample.begin(), sample.end());
  std::sort(f.begin(), f.end());
  for (double& v : f) v = cdf(v);
  return kolmogorov_smirnov_test_sorted(f);
}

KsResult kolmogorov_smirnov_test_sorted(std::span<const double> cdf_at_sorted) {
  if (cdf_at_sorted.empty()) {
    throw std::invalid_argument("kolmogorov_smirnov_test_sorted: empty sample");
  }
  const double n = static_cast<double>(cdf_at_sorted.size());
  double d = 0.0;
  for (std::size_t i = 0; i < cdf_at_sorted.size(); ++i) {
    const double f = cdf_at_sorted[i];
    d = std::max({d, f - static_cast<double>(i) / n, static_cast<double>(i + 1) / n - f});
  }
  const double root_n = std::sqrt(n);
  KsResult result;
  result.statistic = d;
  result.sample_size = static_cast<long>(cdf_at_sorted.size());
  result.p_value = kolmogorov_survival((root_n + 0.12 + 0.11 / root_n) * d);
  return result;
}

}  // namespace anomdiff::stats
