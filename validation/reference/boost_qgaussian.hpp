// Independent references for the q-Gaussian family, written with Boost.Math's distribution
// objects (students_t, beta, normal) through the exact equivalences of nlde/qgaussian.hpp.
// The library itself uses only special functions (incomplete beta, erfc), never these objects.
// Shared by the nlde tests and the validation report, so that both compare with one reference.
#pragma once

#include <boost/math/distributions/beta.hpp>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <vector>

namespace anomdiff::validation {

// The q grid of the issue, [-3, 2.95] in steps of 0.05, and the points next to q = 1.
inline std::vector<double> q_grid() {
  std::vector<double> grid;
  for (int i = 0; i <= 119; ++i) grid.push_back(-3.0 + 0.05 * i);
  for (double dq : {1e-9, 1e-4}) {
    grid.push_back(1.0 - dq);
    grid.push_back(1.0 + dq);
  }
  return grid;
}

// Location 0, scale s.
struct BoostQGaussian {
  double q;
  double s;

  [[nodiscard]] double pdf(double x) const {
    if (q > 1.0) {
      const double k = std::sqrt(3.0 - q) / s;
      return k * boost::math::pdf(boost::math::students_t((3.0 - q) / (q - 1.0)), k * x);
    }
    if (q == 1.0) return boost::math::pdf(boost::math::normal(0.0, s / std::sqrt(2.0)), x);
    const double k = std::sqrt(1.0 - q) / s;
    const double w = k * x;
    if (std::abs(w) >= 1.0) return 0.0;
    const double a = (2.0 - q) / (1.0 - q);
    return 0.5 * k * boost::math::pdf(boost::math::beta_distribution<>(a, a), 0.5 * (1.0 + w));
  }

  [[nodiscard]] double cdf(double x) const {
    if (q > 1.0) {
      const double k = std::sqrt(3.0 - q) / s;
      return boost::math::cdf(boost::math::students_t((3.0 - q) / (q - 1.0)), k * x);
    }
    if (q == 1.0) return boost::math::cdf(boost::math::normal(0.0, s / std::sqrt(2.0)), x);
    const double w = std::sqrt(1.0 - q) / s * x;
    if (w <= -1.0) return 0.0;
    if (w >= 1.0) return 1.0;
    const double a = (2.0 - q) / (1.0 - q);
    return boost::math::cdf(boost::math::beta_distribution<>(a, a), 0.5 * (1.0 + w));
  }

  [[nodiscard]] double quantile(double p) const {
    if (q > 1.0) {
      const double k = std::sqrt(3.0 - q) / s;
      return boost::math::quantile(boost::math::students_t((3.0 - q) / (q - 1.0)), p) / k;
    }
    if (q == 1.0) return boost::math::quantile(boost::math::normal(0.0, s / std::sqrt(2.0)), p);
    const double a = (2.0 - q) / (1.0 - q);
    const double y = boost::math::quantile(boost::math::beta_distribution<>(a, a), p);
    return (2.0 * y - 1.0) * s / std::sqrt(1.0 - q);
  }
};

}  // namespace anomdiff::validation
