// One-sample Kolmogorov-Smirnov test against a continuous CDF.
#pragma once

#include <functional>
#include <span>

namespace anomdiff::stats {

struct KsResult {
  double statistic = 0.0;  // D_n = sup |F_n(x) - F(x)|
  double p_value = 1.0;    // P(D_n >= observed) under the null, asymptotic (see below)
  long sample_size = 0;
};

// Survival function of the Kolmogorov distribution, Q(lambda) = P(K > lambda) =
// 2 sum_{k>=1} (-1)^(k-1) exp(-2 k^2 lambda^2); for small lambda the Jacobi-transformed series
// 1 - sqrt(2 pi)/lambda sum_{k>=1} exp(-(2k-1)^2 pi^2 / (8 lambda^2)) converges faster.
[[nodiscard]] double kolmogorov_survival(double lambda);

// D_n of the sample against `cdf`, with the p-value Q((sqrt(n) + 0.12 + 0.11/sqrt(n)) D_n)
// (Stephens 1970's finite-n correction, accurate to about 1e-2 in p for n >= 5, better for
// the small p-values that matter). The sample need not be sorted.
[[nodiscard]] KsResult kolmogorov_smirnov_test(std::span<const double> sample,
                                               const std::function<double(double)>& cdf);

// The same test from F(x_(1)) <= ... <= F(x_(n)), the CDF at the sorted sample already
// evaluated (as a fit tabulates it for several tests).
[[nodiscard]] KsResult kolmogorov_smirnov_test_sorted(std::span<const double> cdf_at_sorted);

}  // namespace anomdiff::stats
