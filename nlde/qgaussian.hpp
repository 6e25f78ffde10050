// The q-Gaussian family, the shared mathematical core of anomdiff.
//
// With location mu and scale s (beta = 1/s^2 in Tsallis' notation), for every q < 3:
//
//   pdf(x) = e_q(-u^2) / (C_q s),   u = (x - mu)/s,
//
//   C_q = 2 sqrt(pi) G(1/(1-q)) / ((3-q) sqrt(1-q) G((3-q)/(2(1-q))))   q < 1 (compact support
//                                                                         |u| < 1/sqrt(1-q))
//   C_1 = sqrt(pi)                                                        q = 1 (Gaussian,
//                                                                         variance s^2/2)
//   C_q = sqrt(pi) G((3-q)/(2(q-1))) / (sqrt(q-1) G(1/(q-1)))            1 < q < 3 (tails
//                                                                         ~ |x|^(-2/(q-1)))
//
// Both Gamma quotients are Gamma(a)/Gamma(a + 1/2) with a = 1/|1-q| (+-1/2), evaluated by
// Boost.Math's tgamma_delta_ratio, which stays accurate as a -> infinity, i.e. q -> 1.
//
// Variance s^2/(5 - 3q) for q < 5/3, infinite for 5/3 <= q < 3.
// Exact equivalences used for the CDF, quantile and sampling (docs/qgaussian.md):
//   1 < q < 3:  sqrt(3-q) u ~ Student-t with n = (3-q)/(q-1) degrees of freedom;
//   q < 1:      (1 + sqrt(1-q) u)/2 ~ Beta(a, a), a = (2-q)/(1-q);
//   q = 1:      sqrt(2) u ~ N(0, 1).
#pragma once

#include <utility>

namespace anomdiff::nlde {

// A validated member of the family; the operations are free functions (Boost.Math style).
class QGaussian {
 public:
  // Throws InvalidParameter for q >= 3, scale <= 0, or any non-finite argument.
  explicit QGaussian(double q, double location = 0.0, double scale = 1.0);

  [[nodiscard]] double q() const noexcept { return q_; }
  [[nodiscard]] double location() const noexcept { return location_; }
  [[nodiscard]] double scale() const noexcept { return scale_; }

 private:
  double q_;
  double location_;
  double scale_;
};

// The member of the family with zero mean and unit variance: scale = sqrt(5 - 3q).
// At q = 3/2 its density is (2/pi)/(1 + x^2)^2 (seed paper, Eq. 14).
// Throws InvalidParameter for q >= 5/3, where the variance is infinite.
[[nodiscard]] QGaussian unit_variance_qgaussian(double q);

// C_q of the header comment (the normalisation for location 0 and scale 1).
[[nodiscard]] double normalisation(double q);
[[nodiscard]] double log_normalisation(double q);

[[nodiscard]] double pdf(const QGaussian& g, double x);
// log pdf(x); -infinity outside the support (q < 1).
[[nodiscard]] double log_pdf(const QGaussian& g, double x);
[[nodiscard]] double cdf(const QGaussian& g, double x);
// P(X > x), accurate in the upper tail where 1 - cdf would cancel.
[[nodiscard]] double cdf_complement(const QGaussian& g, double x);
// The inverse of cdf for p in [0, 1]; quantile(0) and quantile(1) are the support's ends
// (+-infinity for q >= 1). Throws InvalidParameter for p outside [0, 1] or NaN.
[[nodiscard]] double quantile(const QGaussian& g, double p);
// The closed support [lower, upper]; infinite ends for q >= 1.
[[nodiscard]] std::pair<double, double> support(const QGaussian& g);

// A second moment that may be infinite, reported as such rather than as NaN.
class Variance {
 public:
  static Variance finite(double value) noexcept { return Variance(value, true); }
  static Variance infinite() noexcept;

  [[nodiscard]] bool is_finite() const noexcept { return finite_; }
  // The value; +infinity when !is_finite().
  [[nodiscard]] double value() const noexcept { return value_; }

 private:
  Variance(double value, bool finite) noexcept : value_(value), finite_(finite) {}
  double value_;
  bool finite_;
};

// s^2/(5 - 3q) for q < 5/3, Variance::infinite() for 5/3 <= q < 3.
[[nodiscard]] Variance variance(const QGaussian& g);

}  // namespace anomdiff::nlde
