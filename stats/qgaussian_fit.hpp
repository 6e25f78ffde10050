// Maximum-likelihood fit of the q-Gaussian family (nlde/qgaussian.hpp) to a sample, for every
// q < 3 (below q = 1 too, where the support is compact and scipy's Student-t fit cannot go),
// with location mu and scale s:
//
//   log L(q, mu, s) = sum_i [ -log C_q - log s + L_q(u_i^2) ],   u_i = (x_i - mu)/s,
//   L_q(w) = log(1 - (1-q) w)/(1-q)   (-> -w as q -> 1; series used for |(1-q) w| < 1e-2),
//
// which is -infinity when a point lies outside the support (q < 1, |u_i| >= 1/sqrt(1-q)).
// The maximum is found by Newton's method in (q, mu, log s) with the analytic gradient and a
// Hessian by central differences of it, with step-halving that also rejects infeasible points
// (so the compact-support boundary is never crossed), first on a subsample from several
// starting q, then on the whole sample. For 0 < q < 1 the likelihood vanishes smoothly at the
// support's ends and the maximum is interior and regular (the Beta(a, a) equivalent has
// a = (2-q)/(1-q) > 2); for q <= 0 it is not regular, and a maximum on the search bound
// q_min is flagged.
//
// Standard errors from the observed information: Cov = H^-1, H the Hessian of -log L at the
// maximum (s's error by the delta method from log s). An optional nonparametric bootstrap
// refits resamples. Goodness of fit: Kolmogorov-Smirnov and Anderson-Darling against the
// fitted law (parameters estimated: the p-values are conservative; on at most
// goodness_of_fit_max values, see QFitOptions), and the likelihood-ratio
// test of the Gaussian (q = 1, an interior point): 2 (log L - log L_G) ~ chi^2_1.
#pragma once

#include <Eigen/Dense>
#include <cstdint>
#include <span>
#include <string>

#include "stats/anderson_darling.hpp"
#include "stats/displacement_pdf.hpp"
#include "stats/kolmogorov_smirnov.hpp"

namespace anomdiff::stats {

struct QFitOptions {
  double q_min = -5.0;  // search bound below (the family is defined for every q < 3)
  double q_max = 2.99;  // search bound above (keeps C_q finite)
  std::size_t start_subsample = 100000;  // starting fits use every k-th point, at most this many
  int bootstrap = 0;                     // resamples for the bootstrap error of q (0: none)
  std::uint64_t seed = 1;                // for the bootstrap
  int threads = 0;                       // 0: hardware concurrency
  bool goodness_of_fit = true;           // KS, AD (sorting: O(n log n))
  std::size_t goodness_of_fit_max = 100000;  // KS and AD use every k-th value, at most this many
};

// Throws InvalidParameter naming the first field outside its domain: q_min < q_max < 3,
// start_subsample and goodness_of_fit_max >= 1, bootstrap and threads >= 0.
void validate(const QFitOptions& options);

enum class FitStatus { kConverged, kAtBound, kMaxIterations, kTooFewPoints };
[[nodiscard]] const char* fit_status_name(FitStatus s) noexcept;

struct QGaussianFit {
  double q = 1.0, location = 0.0, scale = 1.0;
  double q_err = 0.0, location_err = 0.0, scale_err = 0.0;  // observed information
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();     // of (q, mu, log s)
  double q_err_bootstrap = 0.0;                             // 0 when not requested
  int bootstrap_resamples = 0;
  double log_likelihood = 0.0;
  long sample_size = 0;
  int iterations = 0;
  FitStatus status = FitStatus::kMaxIterations;
  std::string message = "fit_qgaussian_ml was not run";
  // Goodness of fit and the comparison with the Gaussian.
  KsResult ks;
  AdResult ad;
  double gaussian_log_likelihood = 0.0;
  double lr_statistic = 0.0;  // 2 (log L - log L_Gaussian)
  double lr_p_value = 1.0;    // chi^2_1 survival
};

// Throws InvalidParameter for fewer than 10 values, non-finite values, or zero spread.
[[nodiscard]] QGaussianFit fit_qgaussian_ml(std::span<const double> x,
                                            const QFitOptions& options = {});

// Newton's method from `start` = (q, mu, log s) alone, without the starting search: for the
// resamples of stats/track_bootstrap.hpp, whose maximum lies near the full sample's. The
// scale is first widened if some point lies outside the start's compact support (q < 1).
struct QRefit {
  Eigen::Vector3d theta = Eigen::Vector3d::Zero();
  bool converged = false;
  bool at_bound = false;
};
[[nodiscard]] QRefit refit_qgaussian_ml(std::span<const double> x,
                                        const Eigen::Vector3d& start,
                                        const QFitOptions& options = {});

// The seed's way, for comparison only: weighted least squares of the q-Gaussian density on a
// histogram, chi^2 = sum over non-empty bins ((h_b - pdf(x_b))/sigma_b)^2 with Poisson sigma,
// minimised by GSL's Nelder-Mead (nmsimplex2) over (q, mu, log s). Its "errors" are not
// reported: the bins' errors are not Gaussian in the tails and the bin choice moves q.
struct HistogramQFit {
  double q = 1.0, location = 0.0, scale = 1.0;
  double chi2 = 0.0;
  int dof = 0;
  bool converged = false;  // status == kConverged
  FitStatus status = FitStatus::kTooFewPoints;
  std::string message = "fewer than four non-empty bins for three parameters";
};
[[nodiscard]] HistogramQFit fit_qgaussian_histogram(const Histogram& h);

// -log L, its gradient and its Hessian in (q, mu, log s) (exposed for tests): +infinity when a
// point is outside the support or q is outside (-inf, 3).
[[nodiscard]] double qgaussian_negative_log_likelihood(std::span<const double> x,
                                                       const Eigen::Vector3d& theta,
                                                       Eigen::Vector3d* gradient = nullptr,
                                                       int threads = 1,
                                                       Eigen::Matrix3d* hessian = nullptr);

}  // namespace anomdiff::stats
