// One-sample Anderson-Darling test against a continuous CDF:
//   A^2 = -n - (1/n) sum_{i=1}^n (2i - 1) [ln F(x_(i)) + ln(1 - F(x_(n+1-i)))],
// more sensitive in the tails than Kolmogorov-Smirnov, which matters for q-Gaussians.
// p-value from the asymptotic distribution of A^2 for a fully specified F (Marsaglia &
// Marsaglia, J. Stat. Softw. 9(2), 2004, "ADinf", accurate to about 1e-6 for n >= 5 after their
// small finite-n correction, which we omit: it is below 1e-3 for n >= 100). With parameters
// estimated from the same sample the true p-value is smaller than reported (conservative).
#pragma once

#include <functional>
#include <span>

namespace anomdiff::stats {

struct AdResult {
  double statistic = 0.0;  // A^2
  double p_value = 1.0;
  long sample_size = 0;
};

// P(A^2 <= z) in the large-n limit (Marsaglia & Marsaglia's ADinf).
[[nodiscard]] double anderson_darling_cdf(double z);

// `cdf` and `survival` (= 1 - cdf, passed separately so the upper tail keeps its digits).
[[nodiscard]] AdResult anderson_darling_test(std::span<const double> sample,
                                             const std::function<double(double)>& cdf,
                                             const std::function<double(double)>& survival);

// The same test from F and 1 - F at the sorted sample, already evaluated.
[[nodiscard]] AdResult anderson_darling_test_sorted(std::span<const double> cdf_at_sorted,
                                                    std::span<const double> survival_at_sorted);

}  // namespace anomdiff::stats
