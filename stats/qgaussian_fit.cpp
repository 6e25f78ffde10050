#include "stats/qgaussian_fit.hpp"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_multimin.h>
#include <boost/sort/pdqsort/pdqsort.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "core/errors.hpp"
#include "core/portable_random.hpp"
#include "nlde/qgaussian.hpp"
#include "stats/likelihood_series_kernel.hpp"
#include "stats/qgaussian_cdf_table.hpp"
#include "stats/worker_pool.hpp"

namespace anomdiff::stats {

const char* fit_status_name(FitStatus s) noexcept {
  switch (s) {
    case FitStatus::kConverged:
      return "converged";
    case FitStatus::kAtBound:
      return "at the search bound of q";
    case FitStatus::kMaxIterations:
      return "iteration limit reached";
    case FitStatus::kTooFewPoints:
      return "too few points for the parameters";
  }
  return "unknown";
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
using detail::horner;
using detail::kSeriesBelow;
using detail::kSeriesD;
using detail::kSeriesH;
using detail::kSeriesL;
struct Sums {
  double L = 0.0, dL_deps = 0.0, u_dL_dw = 0.0, w_dL_dw = 0.0;
  // The Hessian's sums, with r = 1/(1 - a): sum of d2L/deps2, of r, and of w r^2, u w r^2 and
  // w^2 r^2 (negative_log_likelihood's chain rule turns them into the second derivatives).
  double d2L_deps2 = 0.0, r = 0.0, w_r2 = 0.0, uw_r2 = 0.0, ww_r2 = 0.0;
  bool feasible = true;
};

// Per point, with u = (x - mu)/s, w = u^2, eps = 1 - q, a = eps w and L = log(1 - a)/eps the
// log-density's w-dependence: dL/dw = -1/(1 - a), d2L/dw2 = -eps/(1 - a)^2,
// d2L/(dw deps) = -w/(1 - a)^2 and d2L/deps2 = (2a/(1 - a) - a^2/(1 - a)^2 + 2 log(1 - a))/eps^3.
// `t` holds one point's L, dL/deps and d2L/deps2 (0 without the Hessian); adds the point's terms.
struct PointTerms {
  double L, dL_deps, d2L_deps2;
};
template <bool kWithHessian>
void add_point(Sums& s, double u, double w, double a, const PointTerms& t) {
  const double dL_dw = -1.0 / (1.0 - a);
  s.L += t.L;
  s.dL_deps += t.dL_deps;
  s.u_dL_dw += u * dL_dw;
  s.w_dL_dw += w * dL_dw;
  if constexpr (kWithHessian) {
    const double r2 = dL_dw * dL_dw;
    s.d2L_deps2 += t.d2L_deps2;
    s.r -= dL_dw;
    s.w_r2 += w * r2;
    s.uw_r2 += u * w * r2;
    s.ww_r2 += w * w * r2;
  }
}

// L and its eps-derivatives of a point with |a| < kSeriesBelow:
// L = -w sum_{k>=1} a^(k-1)/k,  dL/deps = -w^2 sum_{k>=2} (k-1)/k a^(k-2),
// d2L/deps2 = -w^3 sum_{k>=3} (k-1)(k-2)/k a^(k-3), each by Horner's rule.
template <bool kWithHessian>
PointTerms series_terms(double w, double a) {
  PointTerms t{-w * horner(kSeriesL, a), -w * w * horner(kSeriesD, a), 0.0};
  if constexpr (kWithHessian) t.d2L_deps2 = -w * w * w * horner(kSeriesH, a);
  return t;
}

// The same by the closed forms, for |a| >= kSeriesBelow (and a < 1).
template <bool kWithHessian>
PointTerms closed_terms(double eps, double a) {
  const double l1p = std::log1p(-a);
  PointTerms t{l1p / eps, (-a / (1.0 - a) - l1p) / (eps * eps), 0.0};
  if constexpr (kWithHessian) {
    // Cancellation costs ~1e-16 (2a)/(2a^3/3) = 3e-16/a^2 relative: <= 3e-12 for |a| >= 1e-2.
    const double ar = a / (1.0 - a);
    t.d2L_deps2 = (2.0 * ar - ar * ar + 2.0 * l1p) / (eps * eps * eps);
  }
  return t;
}

// Points are taken kChunk at a time. Near q = 1 (the Gaussian, where most fits land) every point
// of a chunk usually takes the series; the chunk's terms, each point's products for the sums
// included, are then computed several points to an instruction (stats/likelihood_series_kernel.hpp,
// the one-point code's digits on every target), and only the sums themselves are taken one point
// at a time, in the points' order: the digits are those of one point at a time. A chunk with any
// other point goes one point at a time.
using detail::kChunk;
using Chunk = detail::SeriesChunk;

// Fills c.u, c.w, c.a for the n points at x; true when all take the series.
bool chunk_points(const double* x, std::size_t n, double eps, double mu, double inv_s, Chunk& c) {
  bool all_series = true;
  for (std::size_t i = 0; i < n; ++i) {
    const double u = (x[i] - mu) * inv_s;
    c.u[i] = u;
    c.w[i] = u * u;
    c.a[i] = eps * c.w[i];
    all_series &= std::abs(c.a[i]) < kSeriesBelow;
  }
  return all_series;
}

// The chunk's terms added to s in the points' order, as add_point adds them.
template <bool kWithHessian>
void add_chunk(Sums& s, std::size_t n, const Chunk& c) {
  for (std::size_t i = 0; i < n; ++i) {
    s.L += c.L[i];
    s.dL_deps += c.dL_deps[i];
    s.u_dL_dw += c.u_dL_dw[i];
    s.w_dL_dw += c.w_dL_dw[i];
    if constexpr (kWithHessian) {
      s.d2L_deps2 += c.d2L_deps2[i];
      s.r -= c.dL_dw[i];
      s.w_r2 += c.w_r2[i];
      s.uw_r2 += c.uw_r2[i];
      s.ww_r2 += c.ww_r2[i];
    }
  }
}

// The Hessian sums are taken only when asked for; they do not change the first-order ones, so the
// likelihood and its gradient have the same digits with or without them.
template <bool kWithHessian>
Sums block_sums(std::span<const double> x, double eps, double mu, double inv_s) {
  Sums s;
  Chunk c;
  for (std::size_t begin = 0; begin < x.size(); begin += kChunk) {
    const std::size_t n = std::min(kChunk, x.size() - begin);
    if (chunk_points(x.data() + begin, n, eps, mu, inv_s, c)) {
      detail::series_chunk_terms(n, kWithHessian, c);
      add_chunk<kWithHessian>(s, n, c);
      continue;
    }
    for (std::size_t i = 0; i < n; ++i) {
      const double u = c.u[i], w = c.w[i], a = c.a[i];
      if (a >= 1.0) {
        s.feasible = false;
        return s;
      }
      add_point<kWithHessian>(s, u, w, a,
                              std::abs(a) < kSeriesBelow ? series_terms<kWithHessian>(w, a)
                                                         : closed_terms<kWithHessian>(eps, a));
    }
  }
  return s;
}

// d log C_q / dq by a central difference (step 1e-6: truncation ~1e-12 times the third
// derivative, rounding ~1e-16/1e-6 = 1e-10 of log C_q, both far below the Newton tolerance).
double dlogc_dq(double q) {
  constexpr double kH = 1e-6;
  const double hi = std::min(q + kH, 3.0 - 1e-9);
  const double lo = q - kH;
  return (nlde::log_normalisation(hi) - nlde::log_normalisation(lo)) / (hi - lo);
}

// d2 log C_q / dq2 by a central second difference (step 2e-4: truncation ~3e-9 times the fourth
// derivative, rounding ~4e-16/4e-8 = 1e-8 of log C_q; the Hessian needs a few digits).
double d2logc_dq2(double q) {
  constexpr double kH = 2e-4;
  const double hi = std::min(q + kH, 3.0 - 1e-9);
  const double h = hi - q;  // = kH except within kH of q = 3
  const double lo = q - h;
  return (nlde::log_normalisation(hi) - 2.0 * nlde::log_normalisation(q) +
          nlde::log_normalisation(lo)) /
         (h * h);
}

}  // namespace

namespace {

// -log L, its gradient and (when `hessian` is given) its Hessian; the sums over fixed blocks
// (kBlocks, by index) reduced in order: the same digits whatever the thread count. The blocks
// run on `pool` when there is one and the sample is large enough to repay the hand-off (else on
// the calling thread).
double negative_log_likelihood(std::span<const double> x,
                               const Eigen::Vector3d& theta,
                               Eigen::Vector3d* gradient,
                               detail::WorkerPool* pool,
                               Eigen::Matrix3d* hessian = nullptr) {
  const double q = theta(0), mu = theta(1), log_s = theta(2);
  if (!(q < 3.0) || !std::isfinite(q) || !std::isfinite(mu) || !std::isfinite(log_s)) return kInf;
  const double eps = 1.0 - q;
  const double inv_s = std::exp(-log_s);
  constexpr std::size_t kBlocks = 16;
  constexpr std::size_t kParallelFrom = 20000;  // below, a hand-off costs more than it saves
  std::array<Sums, kBlocks> parts{};
  const std::size_t n = x.size();
  auto block = [&](std::size_t b) {
    const auto part = x.subspan(n * b / kBlocks, n * (b + 1) / kBlocks - n * b / kBlocks);
    parts[b] = hessian != nullptr ? block_sums<true>(part, eps, mu, inv_s)
                                  : block_sums<false>(part, eps, mu, inv_s);
  };
  if (pool != nullptr && pool->threads() > 1 && n >= kParallelFrom) {
    pool->run(kBlocks, block);
  } else {
    for (std::size_t b = 0; b < kBlocks; ++b) block(b);
  }
  Sums s;
  for (const Sums& p : parts) {
    if (!p.feasible) return kInf;
    s.L += p.L;
    s.dL_deps += p.dL_deps;
    s.u_dL_dw += p.u_dL_dw;
    s.w_dL_dw += p.w_dL_dw;
    s.d2L_deps2 += p.d2L_deps2;
    s.r += p.r;
    s.w_r2 += p.w_r2;
    s.uw_r2 += p.uw_r2;
    s.ww_r2 += p.ww_r2;
  }
  const double nd = static_cast<double>(n);
  const double nll = nd * (nlde::log_normalisation(q) + log_s) - s.L;
  if (gradient != nullptr) {
    (*gradient)(0) = nd * dlogc_dq(q) + s.dL_deps;
    (*gradient)(1) = 2.0 * inv_s * s.u_dL_dw;
    (*gradient)(2) = nd + 2.0 * s.w_dL_dw;
  }
  if (hessian != nullptr) {
    // The chain rule through w = (x - mu)^2 exp(-2 log s) (dw/dmu = -2u/s, dw/dlog s = -2w,
    // d2w/dmu2 = 2/s^2, d2w/dmu dlog s = 4u/s, d2w/dlog s2 = 4w) and d/dq = -d/deps.
    Eigen::Matrix3d& H = *hessian;
    H(0, 0) = nd * d2logc_dq2(q) - s.d2L_deps2;
    H(0, 1) = 2.0 * inv_s * s.uw_r2;
    H(0, 2) = 2.0 * s.ww_r2;
    H(1, 1) = inv_s * inv_s * (4.0 * eps * s.w_r2 + 2.0 * s.r);
    H(1, 2) = 4.0 * inv_s * (eps * s.uw_r2 - s.u_dL_dw);
    H(2, 2) = 4.0 * (eps * s.ww_r2 - s.w_dL_dw);
    H(1, 0) = H(0, 1);
    H(2, 0) = H(0, 2);
    H(2, 1) = H(1, 2);
  }
  return nll;
}

}  // namespace

double qgaussian_negative_log_likelihood(std::span<const double> x,
                                         const Eigen::Vector3d& theta,
                                         Eigen::Vector3d* gradient,
                                         int threads,
                                         Eigen::Matrix3d* hessian) {
  const int nthreads = core::resolve_thread_count(threads);
  if (nthreads <= 1 || x.size() < 20000) {
    return negative_log_likelihood(x, theta, gradient, nullptr, hessian);
  }
  detail::WorkerPool pool(nthreads);
  return negative_log_likelihood(x, theta, gradient, &pool, hessian);
}

namespace {

struct Problem {
  std::span<const double> x;
  const QFitOptions& options;
  detail::WorkerPool* pool = nullptr;  // for the likelihood's blocks; none: serial
};

double nll(const Problem& p,
           const Eigen::Vector3d& theta,
           Eigen::Vector3d* g = nullptr,
           Eigen::Matrix3d* H = nullptr) {
  if (theta(0) < p.options.q_min || theta(0) > p.options.q_max) return kInf;
  return negative_log_likelihood(p.x, theta, g, p.pool, H);
}

// The analytic Hessian at theta is used only strictly inside q's search bounds: on a bound the
// likelihood is not smooth in the search's q (as when the Hessian was formed by differences,
// whose q probes then left the bounds), so Newton stops there and no errors are given.
bool usable_hessian(const Problem& p, const Eigen::Vector3d& theta, const Eigen::Matrix3d& H) {
  return theta(0) > p.options.q_min && theta(0) < p.options.q_max && H.allFinite();
}

struct NewtonResult {
  Eigen::Vector3d theta;
  double f = kInf;
  // -log L's Hessian at theta, as nll gave it with f (unset when f is infinite): the observed
  // information, without another pass over the sample.
  Eigen::Matrix3d hessian = Eigen::Matrix3d::Zero();
  int iterations = 0;
  bool converged = false;
  bool at_bound = false;
};

NewtonResult newton(const Problem& p, Eigen::Vector3d theta, int max_iterations = 100) {
  NewtonResult r;
  Eigen::Vector3d g;
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  double f = nll(p, theta, &g, &H);
  for (int it = 0; it < max_iterations; ++it) {
    r.iterations = it + 1;
    if (!(f < kInf) || !usable_hessian(p, theta, H)) break;
    // Saddle-free Newton: |eigenvalues| floored, so the step always descends.
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(H);
    Eigen::Vector3d lambda = eig.eigenvalues().cwiseAbs();
    const double floor = std::max(1e-12 * lambda.maxCoeff(), 1e-300);
    lambda = lambda.cwiseMax(floor);
    Eigen::Vector3d step =
        -eig.eigenvectors() * (eig.eigenvectors().transpose() * g).cwiseQuotient(lambda);
    const double decrement = -g.dot(step);  // Newton decrement squared, >= 0
    // Converged: the expected gain of a full Newton step is below 1e-10 in log-likelihood
    // units (far below the 0.5 that separates likelihood intervals). Tested before the step, so
    // that a converged point costs no line search over steps lost in rounding.
    if (decrement < 1e-10) {
      r.converged = true;
      break;
    }
    // Trust limits: the quadratic model is not trusted beyond these.
    const double s = std::exp(theta(2));
    const double limit =
        std::max({std::abs(step(0)) / 0.5, std::abs(step(1)) / s, std::abs(step(2)) / 1.0, 1.0});
    step /= limit;
    bool accepted = false;
    for (double t = 1.0; t > 1e-12; t *= 0.5) {
      Eigen::Vector3d cand = theta + t * step;
      cand(0) = std::clamp(cand(0), p.options.q_min, p.options.q_max);
      Eigen::Vector3d gc;
      Eigen::Matrix3d Hc;
      const double fc = nll(p, cand, &gc, &Hc);
      if (fc < f || (fc == f && t == 1.0)) {
        theta = cand;
        f = fc;
        g = gc;
        H = Hc;
        accepted = true;
        break;
      }
    }
    // No step improves: the optimum within rounding.
    if (!accepted) {
      r.converged = true;
      break;
    }
  }
  r.theta = theta;
  r.f = f;
  r.hessian = H;
  const bool low = theta(0) <= p.options.q_min + 1e-12 && g(0) > 0.0;
  const bool high = theta(0) >= p.options.q_max - 1e-12 && g(0) < 0.0;
  r.at_bound = low || high;
  return r;
}

// Order statistics of `v`, which they reorder: the k-th smallest value does not depend on the
// order it is found in, so one scratch copy serves every call.
double median_of(std::vector<double>& v) {
  const auto mid = v.begin() + static_cast<long>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

double quantile_of(std::vector<double>& v, double p) {
  const auto k = static_cast<long>(p * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[static_cast<std::size_t>(k)];
}

// Every k-th value of x, from the first.
std::vector<double> every_kth(std::span<const double> x, std::size_t k) {
  std::vector<double> out;
  out.reserve((x.size() + k - 1) / k);
  for (std::size_t i = 0; i < x.size(); i += k) out.push_back(x[i]);
  return out;
}

// A feasible scale for q < 1: every point strictly inside the support.
double feasible_log_scale(std::span<const double> x, double q, double mu, double log_s) {
  if (q >= 1.0) return log_s;
  double reach = 0.0;
  for (double v : x) reach = std::max(reach, std::abs(v - mu));
  const double needed = 1.01 * std::sqrt(1.0 - q) * reach;  // 1% inside the edge
  return std::max(log_s, std::log(std::max(needed, 1e-300)));
}

// Newton on `data` from theta, its scale first made feasible there.
NewtonResult refine(std::span<const double> data,
                    const QFitOptions& options,
                    detail::WorkerPool* pool,
                    Eigen::Vector3d theta) {
  theta(2) = feasible_log_scale(data, theta(0), theta(1), theta(2));
  return newton(Problem{data, options, pool}, theta);
}

NewtonResult fit_from_starts(std::span<const double> x,
                             const QFitOptions& options,
                             detail::WorkerPool* pool) {
  // Starting points: a subsample (every k-th value), several q, mu = median, s from the
  // interquartile range matched to the member's own.
  const std::size_t k =
      std::max<std::size_t>(1, (x.size() + options.start_subsample - 1) / options.start_subsample);
  const std::vector<double> sub = every_kth(x, k);
  std::vector<double> scratch = sub;
  const double mu0 = median_of(scratch);
  const double iqr = quantile_of(scratch, 0.75) - quantile_of(scratch, 0.25);
  scratch = {};
  // The starts are ranked, and Newton run from the best two, on every kc-th value of the
  // subsample, at most kRankingPoints of them: far from q = 1 a pass costs ~13 ns a point (the
  // closed forms), and the ranking and the basin need no more (the starts' log-likelihoods
  // differ by O(n), their optima by O(1/sqrt(n))). Newton then goes on from the best on the
  // subsample, and from there on the whole sample: each tier starts within the next one's
  // statistical error of its optimum, a step or two of Newton.
  constexpr std::size_t kRankingPoints = 10000;
  const std::size_t kc =
      std::max<std::size_t>(1, (sub.size() + kRankingPoints - 1) / kRankingPoints);
  const std::vector<double> coarse = kc > 1 ? every_kth(sub, kc) : std::vector<double>{};
  const std::span<const double> ranked = kc > 1 ? std::span<const double>(coarse) : sub;
  const Problem pr{ranked, options, pool};
  // Rank the starts by their likelihood and run Newton from the best two (a third never won
  // in the tests' q range, and each run costs ~7 passes over the sample per iteration).
  std::vector<std::pair<double, Eigen::Vector3d>> starts;
  for (double q0 : {0.5, 1.0, 1.5, 2.0, 2.5}) {
    if (q0 < options.q_min || q0 > options.q_max) continue;
    const double unit_q3 = nlde::quantile(nlde::QGaussian(q0), 0.75);
    double log_s = std::log(std::max(iqr, 1e-300) / (2.0 * unit_q3));
    log_s = feasible_log_scale(ranked, q0, mu0, log_s);
    const Eigen::Vector3d theta(q0, mu0, log_s);
    starts.emplace_back(nll(pr, theta), theta);
  }
  std::sort(starts.begin(), starts.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  NewtonResult best;
  for (std::size_t i = 0; i < std::min<std::size_t>(2, starts.size()); ++i) {
    const NewtonResult r = newton(pr, starts[i].second);
    if (r.f < best.f) best = r;
  }
  if (kc > 1) best = refine(sub, options, pool, best.theta);
  if (k == 1) return best;
  return refine(x, options, pool, best.theta);
}

void check_sample(std::span<const double> x) {
  constexpr std::size_t kMinimum = 10;  // three parameters need a few points each
  if (x.size() < kMinimum) {
    throw InvalidParameter("fit_qgaussian_ml", "sample size", static_cast<double>(x.size()),
                           "must be >= 10");
  }
  double lo = x[0], hi = x[0];
  for (double v : x) {
    if (!std::isfinite(v))
      throw InvalidParameter("fit_qgaussian_ml", "sample value", v, "must be finite");
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  if (!(hi > lo))
    throw InvalidParameter("fit_qgaussian_ml", "sample range", hi - lo, "must be > 0");
}

}  // namespace

void validate(const QFitOptions& options) {
  if (!(options.q_min < options.q_max && options.q_max < 3.0)) {
    throw InvalidParameter("fit_qgaussian_ml", "q_max", options.q_max, "must be in (q_min, 3)");
  }
  if (options.start_subsample < 1) {
    throw InvalidParameter("fit_qgaussian_ml", "start_subsample", 0.0, "must be >= 1");
  }
  if (options.goodness_of_fit_max < 1) {
    throw InvalidParameter("fit_qgaussian_ml", "goodness_of_fit_max", 0.0, "must be >= 1");
  }
  if (options.bootstrap < 0) {
    throw InvalidParameter("fit_qgaussian_ml", "bootstrap", options.bootstrap, "must be >= 0");
  }
  if (options.threads < 0) {
    throw InvalidParameter("fit_qgaussian_ml", "threads", options.threads, "must be >= 0");
  }
}

QGaussianFit fit_qgaussian_ml(std::span<const double> x, const QFitOptions& options) {
  check_sample(x);
  validate(options);
  detail::WorkerPool pool(core::resolve_thread_count(options.threads));
  const NewtonResult r = fit_from_starts(x, options, &pool);
  QGaussianFit fit;
  fit.sample_size = static_cast<long>(x.size());
  fit.iterations = r.iterations;
  fit.q = r.theta(0);
  fit.location = r.theta(1);
  fit.scale = std::exp(r.theta(2));
  fit.log_likelihood = -r.f;
  fit.status = r.at_bound ? FitStatus::kAtBound
                          : (r.converged ? FitStatus::kConverged : FitStatus::kMaxIterations);
  const Eigen::Matrix3d& H = r.hessian;
  const Problem p{x, options, &pool};
  if (r.f < kInf && usable_hessian(p, r.theta, H) && H.llt().info() == Eigen::Success) {
    fit.covariance = H.inverse();
    fit.q_err = std::sqrt(fit.covariance(0, 0));
    fit.location_err = std::sqrt(fit.covariance(1, 1));
    fit.scale_err = fit.scale * std::sqrt(fit.covariance(2, 2));
    fit.message = fit_status_name(fit.status);
  } else {
    fit.q_err = fit.location_err = fit.scale_err = kInf;
    fit.message = std::string(fit_status_name(fit.status)) +
                  "; observed information not positive definite: no standard errors";
  }

  if (options.bootstrap > 0) {
    // The resamples are drawn in order from one generator (as one at a time would draw them)
    // and refitted a group at a time, one per thread, each with a serial likelihood; q_b is
    // summed in the order of b: the same digits whatever the thread count.
    std::mt19937_64 rng(options.seed);
    const auto group = static_cast<std::size_t>(pool.threads());
    std::vector<std::vector<double>> resamples(group, std::vector<double>(x.size()));
    std::vector<double> qb(group);
    double sum = 0.0, sum2 = 0.0;
    for (int first = 0; first < options.bootstrap; first += static_cast<int>(group)) {
      const auto count =
          std::min<std::size_t>(group, static_cast<std::size_t>(options.bootstrap - first));
      for (std::size_t j = 0; j < count; ++j) {
        for (double& v : resamples[j]) {
          const auto i =
              static_cast<std::size_t>(core::uniform_open01(rng) * static_cast<double>(x.size()));
          v = x[std::min(i, x.size() - 1)];
        }
      }
      pool.run(count, [&](std::size_t j) {
        qb[j] = refine(resamples[j], options, nullptr, r.theta).theta(0);
      });
      for (std::size_t j = 0; j < count; ++j) {
        sum += qb[j];
        sum2 += qb[j] * qb[j];
      }
    }
    const double nb = options.bootstrap;
    fit.bootstrap_resamples = options.bootstrap;
    fit.q_err_bootstrap = options.bootstrap > 1
                              ? std::sqrt(std::max(0.0, (sum2 - sum * sum / nb) / (nb - 1.0)))
                              : 0.0;
  }

  // The Gaussian's maximum likelihood in closed form: mean and the 1/n variance.
  const double n = static_cast<double>(x.size());
  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= n;
  double ss = 0.0;
  for (double v : x) ss += (v - mean) * (v - mean);
  const double var = ss / n;
  fit.gaussian_log_likelihood = -0.5 * n * std::log(2.0 * std::numbers::pi * var) - 0.5 * n;
  fit.lr_statistic = std::max(0.0, 2.0 * (fit.log_likelihood - fit.gaussian_log_likelihood));
  fit.lr_p_value = gsl_cdf_chisq_Q(fit.lr_statistic, 1.0);

  if (options.goodness_of_fit) {
    const nlde::QGaussian g(fit.q, fit.location, fit.scale);
    // Every k-th value, at most options.goodness_of_fit_max of them: a test on millions of
    // points rejects any model for its tiniest imperfection.
    const std::size_t k = std::max<std::size_t>(
        1, (x.size() + options.goodness_of_fit_max - 1) / options.goodness_of_fit_max);
    std::vector<double> tested = every_kth(x, k);
    // pdqsort: std::sort's order by operator<, ~2.5x faster on doubles (no branch to mispredict).
    boost::sort::pdqsort_branchless(tested.begin(), tested.end());
    const detail::CdfTable cdf = detail::tabulate_cdf(g, tested, pool);
    fit.ks = kolmogorov_smirnov_test_sorted(cdf.lower);
    fit.ad = anderson_darling_test_sorted(cdf.lower, cdf.upper);
  }
  return fit;
}

QRefit refit_qgaussian_ml(std::span<const double> x,
                          const Eigen::Vector3d& start,
                          const QFitOptions& options) {
  check_sample(x);
  const NewtonResult r = refine(x, options, nullptr, start);
  QRefit out;
  out.theta = r.theta;
  out.converged = r.converged && !r.at_bound;
  out.at_bound = r.at_bound;
  return out;
}

namespace {

struct HistogramData {
  std::vector<double> x, h, sigma;
};

double chi2(const gsl_vector* v, void* params) {
  const auto* d = static_cast<const HistogramData*>(params);
  const double q = gsl_vector_get(v, 0), mu = gsl_vector_get(v, 1), log_s = gsl_vector_get(v, 2);
  if (!(q < 2.999) || !std::isfinite(mu) || !(std::abs(log_s) < 50.0)) return 1e300;
  // pdf = exp(L_q(u^2)) / (C_q s), with C_q computed once per evaluation rather than per bin.
  const double inv_s = std::exp(-log_s);
  const double log_norm = nlde::log_normalisation(q) + log_s;
  const double eps = 1.0 - q;
  double sum = 0.0;
  for (std::size_t i = 0; i < d->x.size(); ++i) {
    const double u = (d->x[i] - mu) * inv_s;
    const double a = eps * u * u;
    double density = 0.0;
    if (a < 1.0)
      density = std::exp((std::abs(eps) < 1e-12 ? -u * u : std::log1p(-a) / eps) - log_norm);
    const double r = (d->h[i] - density) / d->sigma[i];
    sum += r * r;
  }
  return sum;
}

}  // namespace

HistogramQFit fit_qgaussian_histogram(const Histogram& hist) {
  if (hist.logarithmic) throw std::invalid_argument("fit_qgaussian_histogram: needs linear bins");
  HistogramData d;
  double mean = 0.0, weight = 0.0;
  for (std::size_t b = 0; b < hist.counts.size(); ++b) {
    if (hist.counts[b] == 0) continue;
    d.x.push_back(hist.centre[b]);
    d.h.push_back(hist.density[b]);
    d.sigma.push_back(hist.density_err[b]);
    mean += hist.centre[b] * static_cast<double>(hist.counts[b]);
    weight += static_cast<double>(hist.counts[b]);
  }
  HistogramQFit out;
  if (d.x.size() < 4) return out;  // three parameters need more than three bins
  mean /= weight;
  gsl_multimin_function fn{&chi2, 3, &d};
  gsl_vector* x0 = gsl_vector_alloc(3);
  gsl_vector* step = gsl_vector_alloc(3);
  // Start at q = 1.2 with the scale of unit variance, sqrt(5 - 3q): the histograms we fit are
  // of normalised displacements.
  gsl_vector_set(x0, 0, 1.2);
  gsl_vector_set(x0, 1, mean);
  gsl_vector_set(x0, 2, 0.5 * std::log(5.0 - 3.6));
  gsl_vector_set_all(step, 0.1);
  gsl_multimin_fminimizer* m = gsl_multimin_fminimizer_alloc(gsl_multimin_fminimizer_nmsimplex2, 3);
  gsl_multimin_fminimizer_set(m, &fn, x0, step);
  out.status = FitStatus::kMaxIterations;
  out.message = "the simplex did not shrink below 1e-9 in 5000 iterations";
  for (int it = 0; it < 5000; ++it) {
    if (gsl_multimin_fminimizer_iterate(m) != GSL_SUCCESS) {
      out.message = "the simplex could not improve (GSL)";
      break;
    }
    if (gsl_multimin_test_size(gsl_multimin_fminimizer_size(m), 1e-9) == GSL_SUCCESS) {
      out.converged = true;
      out.status = FitStatus::kConverged;
      out.message = fit_status_name(out.status);
      break;
    }
  }
  out.q = gsl_vector_get(m->x, 0);
  out.location = gsl_vector_get(m->x, 1);
  out.scale = std::exp(gsl_vector_get(m->x, 2));
  out.chi2 = m->fval;
  out.dof = static_cast<int>(d.x.size()) - 3;
  gsl_multimin_fminimizer_free(m);
  gsl_vector_free(x0);
  gsl_vector_free(step);
  return out;
}

}  // namespace anomdiff::stats
