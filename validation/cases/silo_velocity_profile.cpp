#include "validation/cases/silo_velocity_profile.hpp"

#include <gsl/gsl_cdf.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <map>
#include <numbers>
#include <utility>

#include "validation/cases/silo_estimate.hpp"

namespace anomdiff::validation {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Accumulator {
  double weighted = 0.0, samples = 0.0, sum = 0.0, sum_sq = 0.0;
  long windows = 0;
};

struct Point {
  double x, w, se;
  long windows;  // behind se
};

// The goodness of fit of `model` as a chi^2 with the points' count as degrees of freedom (the
// caller subtracts the fitted parameters). A residual over an se estimated from n windows
// follows Student's t with n - 1 degrees of freedom, not the unit normal, so the plain sum of
// squares is inflated ((n-1)/(n-3) on average: 1.29 for 10 windows) and true Gaussians would be
// rejected too often; each residual is mapped to the normal score of its t tail probability.
template <class Model>
double score_chi2(const std::vector<Point>& points, Model model) {
  double c = 0.0;
  for (const Point& p : points) {
    const double r = std::abs(p.w - model(p.x)) / p.se;
    const double tail = gsl_cdf_tdist_Q(r, static_cast<double>(p.windows - 1));
    const double z = tail > 0.0 ? gsl_cdf_ugaussian_Qinv(tail) : INFINITY;
    c += z * z;
  }
  return c;
}

template <std::size_t N>
using Vec = std::array<double, N>;
template <std::size_t N>
using Mat = std::array<Vec<N>, N>;

// a x = b by Gaussian elimination with partial pivoting; false when a is singular.
template <std::size_t N>
bool solve(Mat<N> a, Vec<N> b, Vec<N>& x) {
  for (std::size_t c = 0; c < N; ++c) {
    std::size_t pivot = c;
    for (std::size_t r = c + 1; r < N; ++r) {
      if (std::abs(a[r][c]) > std::abs(a[pivot][c])) pivot = r;
    }
    if (!(std::abs(a[pivot][c]) > 0.0)) return false;
    std::swap(a[c], a[pivot]);
    std::swap(b[c], b[pivot]);
    for (std::size_t r = c + 1; r < N; ++r) {
      const double f = a[r][c] / a[c][c];
      for (std::size_t k = c; k < N; ++k) a[r][k] -= f * a[c][k];
      b[r] -= f * b[c];
    }
  }
  for (std::size_t c = N; c-- > 0;) {
    double s = b[c];
    for (std::size_t k = c + 1; k < N; ++k) s -= a[c][k] * x[k];
    x[c] = s / a[c][c];
  }
  return std::all_of(x.begin(), x.end(), [](double v) { return std::isfinite(v); });
}

template <std::size_t N>
struct LeastSquares {
  Vec<N> p{};
  Vec<N> err{};  // scaled by sqrt(chi^2/dof) when that exceeds 1; NaN when singular
  double chi2 = 0.0;
};

// Weighted Levenberg-Marquardt: minimises sum ((w - model(x, p)) / se)^2 from `start`.
// model(x, p, grad) returns the value and fills d model / d p; valid(p) rejects steps outside
// the model's domain. Returns false when no finite fit was reached.
template <std::size_t N, class Model, class Valid>
bool least_squares(const std::vector<Point>& points,
                   const Vec<N>& start,
                   Model model,
                   Valid valid,
                   LeastSquares<N>& out) {
  Vec<N> p = start;
  Vec<N> grad{};
  auto chi2_of = [&](const Vec<N>& q) {
    double c = 0.0;
    for (const Point& pt : points) {
      const double r = (pt.w - model(pt.x, q, grad)) / pt.se;
      c += r * r;
    }
    return c;
  };
  double chi2 = chi2_of(p);
  if (!std::isfinite(chi2)) return false;
  double lambda = 1e-3;
  Mat<N> jtj{};
  for (int iter = 0; iter < 400; ++iter) {
    Vec<N> g{};
    jtj = Mat<N>{};
    for (const Point& pt : points) {
      const double r = pt.w - model(pt.x, p, grad);
      const double wt = 1.0 / (pt.se * pt.se);
      for (std::size_t i = 0; i < N; ++i) {
        g[i] += wt * grad[i] * r;
        for (std::size_t j = 0; j < N; ++j) jtj[i][j] += wt * grad[i] * grad[j];
      }
    }
    bool improved = false, converged = false;
    for (int attempt = 0; attempt < 30 && !improved; ++attempt) {
      Mat<N> m = jtj;
      for (std::size_t i = 0; i < N; ++i) m[i][i] *= 1.0 + lambda;
      Vec<N> step{};
      if (!solve(m, g, step)) {
        lambda *= 10;
        continue;
      }
      Vec<N> next = p;
      for (std::size_t i = 0; i < N; ++i) next[i] += step[i];
      const double nc = valid(next) ? chi2_of(next) : INFINITY;
      if (nc <= chi2) {
        converged = chi2 - nc <= 1e-12 * (1.0 + chi2);
        p = next;
        chi2 = nc;
        lambda = std::max(lambda / 10, 1e-12);
        improved = true;
      } else {
        lambda *= 10;
      }
    }
    if (!improved || converged) break;
  }
  out.p = p;
  out.chi2 = chi2;
  const int dof = static_cast<int>(points.size()) - static_cast<int>(N);
  const double scale = dof > 0 ? std::max(1.0, chi2 / dof) : 1.0;
  for (std::size_t k = 0; k < N; ++k) {
    Vec<N> unit{}, column{};
    unit[k] = 1.0;
    out.err[k] = solve(jtj, unit, column) && column[k] > 0.0 ? std::sqrt(scale * column[k]) : kNaN;
  }
  return std::isfinite(chi2);
}

// w = A exp(-x^2 / (2V)), p = (A, V).
double gaussian(double x, const Vec<2>& p, Vec<2>& grad) {
  const double e = std::exp(-x * x / (2.0 * p[1]));
  grad[0] = e;
  grad[1] = p[0] * e * x * x / (2.0 * p[1] * p[1]);
  return p[0] * e;
}

// w = (A/2) [erf((L - x)/(sqrt2 s)) + erf((L + x)/(sqrt2 s))], p = (A, L, s).
double plug(double x, const Vec<3>& p, Vec<3>& grad) {
  const double c = std::numbers::sqrt2 * p[2];
  const double u1 = (p[1] - x) / c, u2 = (p[1] + x) / c;
  const double e1 = std::exp(-u1 * u1), e2 = std::exp(-u2 * u2);
  const double sum = std::erf(u1) + std::erf(u2);
  const double k = p[0] * std::numbers::inv_sqrtpi;  // (A/2) (2/sqrt(pi))
  grad[0] = sum / 2.0;
  grad[1] = k * (e1 + e2) / c;
  grad[2] = -k * (e1 * u1 + e2 * u2) / p[2];
  return p[0] * sum / 2.0;
}

void fit_row(const std::vector<Point>& points, ProfileRow& row) {
  row.cells = static_cast<int>(points.size());
  if (row.cells < kMinRowCells) return;
  double a = 0.0, m0 = 0.0, m2 = 0.0, zero_chi2 = 0.0;
  for (const Point& p : points) {
    a = std::max(a, p.w);
    zero_chi2 += (p.w / p.se) * (p.w / p.se);
    if (p.w > 0.0) {
      m0 += p.w;
      m2 += p.w * p.x * p.x;
    }
  }
  double gaussian_chi2 = zero_chi2;  // no Gaussian fit: the A -> 0 limit
  if (a > 0.0 && m0 > 0.0) {
    const double variance = std::max(m2 / m0, 0.25);
    LeastSquares<2> g;
    if (least_squares<2>(
            points, {a, variance}, gaussian, [](const Vec<2>& p) { return p[1] > 0.0; }, g) &&
        std::isfinite(g.err[0]) && std::isfinite(g.err[1])) {
      row.fitted = true;
      row.amplitude = g.p[0];
      row.variance = g.p[1];
      row.amplitude_err = g.err[0];
      row.variance_err = g.err[1];
      row.chi2 = g.chi2;
      row.dof = row.cells - 2;
      Vec<2> unused{};
      row.score_chi2 = score_chi2(points, [&](double x) { return gaussian(x, g.p, unused); });
      row.p_value = gsl_cdf_chisq_Q(row.score_chi2, row.dof);
      double sum_sq = 0.0;
      for (const Point& p : points) {
        const double r = p.w - gaussian(p.x, g.p, unused);
        sum_sq += r * r;
      }
      row.misfit = std::sqrt(sum_sq / row.cells) / g.p[0];
      gaussian_chi2 = g.chi2;
    }
    // The plug from a flat top of the same variance (L^2/3 = V) and 1 d shear layers.
    LeastSquares<3> q;
    if (least_squares<3>(
            points, {a, std::sqrt(3.0 * variance) / 2.0, 1.0}, plug,
            [](const Vec<3>& p) { return p[2] > 1e-6; }, q)) {
      row.plug_fitted = true;
      const double sign = q.p[1] < 0.0 ? -1.0 : 1.0;  // (A, -L) and (-A, L) are the same plug
      row.plug_amplitude = sign * q.p[0];
      row.plug_half_width = sign * q.p[1];
      row.plug_edge = q.p[2];
      row.plug_chi2 = q.chi2;
      row.plug_dof = row.cells - 3;
    }
  }
  if (row.fitted && row.p_value >= kRowGaussianP) {
    row.shape = RowShape::kGaussian;
  } else if (row.plug_fitted &&
             gaussian_chi2 - row.plug_chi2 >
                 kPlugLikelihoodRatio * std::max(1.0, row.plug_chi2 / row.plug_dof)) {
    row.shape = RowShape::kPlug;
  } else {
    row.shape = RowShape::kOther;
  }
}

std::string range_text(double low, double high) {
  return low == high ? "y = " + format_number(low) + " d"
                     : "y = " + format_number(low) + "-" + format_number(high) + " d";
}

}  // namespace

const char* shape_name(RowShape shape) {
  switch (shape) {
    case RowShape::kUntested:
      return "untested";
    case RowShape::kGaussian:
      return "Gaussian";
    case RowShape::kPlug:
      return "plug";
    case RowShape::kOther:
      return "other";
  }
  return "other";
}

std::vector<AveragedCell> average_field(std::span<const std::vector<dem::VelocityFieldRow>> runs,
                                        double t_from) {
  std::map<std::pair<double, double>, Accumulator> acc;
  for (const std::vector<dem::VelocityFieldRow>& run : runs) {
    for (const dem::VelocityFieldRow& c : run) {
      if (c.t_start < t_from - 1e-9 || c.samples <= 0) continue;
      Accumulator& a = acc[{c.y, c.x}];
      a.weighted += c.vy * static_cast<double>(c.samples);
      a.samples += static_cast<double>(c.samples);
      a.sum += c.vy;
      a.sum_sq += c.vy * c.vy;
      ++a.windows;
    }
  }
  std::vector<AveragedCell> out;
  for (const auto& [key, a] : acc) {
    AveragedCell c;
    c.y = key.first;
    c.x = key.second;
    c.vy = a.weighted / a.samples;
    c.windows = a.windows;
    if (a.windows >= 2) {
      const double n = static_cast<double>(a.windows);
      const double var = std::max(0.0, (a.sum_sq - a.sum * a.sum / n) / (n - 1.0));
      c.vy_err = std::sqrt(var / n);
    }
    out.push_back(c);
  }
  return out;
}

std::vector<ProfileRow> fit_profile_rows(std::span<const AveragedCell> cells, double x_max) {
  std::map<double, std::vector<Point>> by_row;
  for (const AveragedCell& c : cells) {
    if (std::abs(c.x) > x_max) continue;
    std::vector<Point>& points = by_row[c.y];
    if (c.windows < 2 || !(c.vy_err > 0.0)) continue;
    points.push_back({c.x, -c.vy, c.vy_err, c.windows});
  }
  std::vector<ProfileRow> rows;
  for (const auto& [y, points] : by_row) {
    ProfileRow row;
    row.y = y;
    fit_row(points, row);
    rows.push_back(row);
  }
  return rows;
}

WidthGrowthFit fit_width_growth(std::span<const ProfileRow> rows, double y_low, double y_high) {
  WidthGrowthFit fit;
  fit.y_low = y_low;
  fit.y_high = y_high;
  std::vector<const ProfileRow*> used;
  for (const ProfileRow& r : rows) {
    if (r.y < y_low - 1e-9 || r.y > y_high + 1e-9 || !r.fitted || !(r.variance_err > 0.0)) {
      continue;
    }
    used.push_back(&r);
    fit.chi2 += r.score_chi2;
    fit.dof += r.dof;
  }
  fit.rows = static_cast<int>(used.size());
  if (used.size() < 3) {
    fit.message = "fewer than 3 rows with a Gaussian fit in y = " + format_number(y_low) + " to " +
                  format_number(y_high) + " d";
    return fit;
  }
  // V = c0 + c1 y, weights 1/V_err^2; B = c1/2, y0 = -c0/c1.
  double s = 0, sy = 0, syy = 0, sv = 0, syv = 0;
  for (const ProfileRow* r : used) {
    const double w = 1.0 / (r->variance_err * r->variance_err);
    s += w;
    sy += w * r->y;
    syy += w * r->y * r->y;
    sv += w * r->variance;
    syv += w * r->y * r->variance;
  }
  const double det = s * syy - sy * sy;
  const double c1 = (s * syv - sy * sv) / det;
  const double c0 = (syy * sv - sy * syv) / det;
  for (const ProfileRow* r : used) {
    const double res = (r->variance - c0 - c1 * r->y) / r->variance_err;
    fit.line_chi2 += res * res;
  }
  fit.line_dof = fit.rows - 2;
  const double scale = std::max(1.0, fit.line_chi2 / fit.line_dof);
  const double var_c1 = scale * s / det, var_c0 = scale * syy / det, cov = -scale * sy / det;
  fit.B = c1 / 2.0;
  fit.B_err = std::sqrt(var_c1) / 2.0;
  fit.y0 = c1 != 0.0 ? -c0 / c1 : kNaN;
  // y0 = -c0/c1: gradient (-1/c1, c0/c1^2).
  const double g0 = -1.0 / c1, g1 = c0 / (c1 * c1);
  fit.y0_err = std::sqrt(std::max(0.0, g0 * g0 * var_c0 + g1 * g1 * var_c1 + 2 * g0 * g1 * cov));
  // y0 = 0: V = 2 B y, one parameter, its own scale factor.
  const double b2 = syv / syy;
  double fixed_chi2 = 0.0;
  for (const ProfileRow* r : used) {
    const double res = (r->variance - b2 * r->y) / r->variance_err;
    fixed_chi2 += res * res;
  }
  const double fixed_scale = std::max(1.0, fixed_chi2 / (fit.rows - 1));
  fit.B_origin_at_outlet = b2 / 2.0;
  fit.B_origin_at_outlet_err = std::sqrt(fixed_scale / syy) / 2.0;
  fit.p_value = fit.dof > 0 ? gsl_cdf_chisq_Q(fit.chi2, fit.dof) : 0.0;
  fit.ok = true;
  if (!(c1 > 0.0)) fit.message = "the profile does not widen with height (V(y) slope <= 0)";
  return fit;
}

VelocityProfileFit fit_velocity_profile(std::span<const AveragedCell> cells,
                                        double x_max,
                                        double near_outlet) {
  VelocityProfileFit fit;
  fit.near_outlet = near_outlet;
  fit.rows = fit_profile_rows(cells, x_max);
  for (const ProfileRow& r : fit.rows) {
    if (r.shape == RowShape::kGaussian) ++fit.gaussian_rows;
    if (r.shape == RowShape::kOther) ++fit.other_rows;
    if (r.shape == RowShape::kPlug) {
      if (fit.plug_rows++ == 0) fit.plug_low = r.y;
    }
  }
  if (fit.gaussian_rows + fit.plug_rows + fit.other_rows == 0) {
    fit.message =
        "no row with " + std::to_string(kMinRowCells) + " cells holding >= 2 stationary windows";
    return fit;
  }
  fit.ok = true;
  // Scan up from the outlet: the first Gaussian row at or below near_outlet opens the band, the
  // first row above it that is not Gaussian closes it.
  const std::size_t n = fit.rows.size();
  std::size_t first = 0;
  while (first < n && fit.rows[first].y <= near_outlet + 1e-9 &&
         fit.rows[first].shape != RowShape::kGaussian) {
    ++first;
  }
  if (first < n && fit.rows[first].y <= near_outlet + 1e-9) {
    std::size_t last = first;
    while (last + 1 < n && fit.rows[last + 1].shape == RowShape::kGaussian) ++last;
    fit.band_rows = static_cast<int>(last - first + 1);
    fit.band_low = fit.rows[first].y;
    fit.band_high = fit.rows[last].y;
    if (last + 1 < n) fit.rejected_above = fit.rows[last + 1].y;
  }
  fit.band_ok = fit.band_rows >= kMinGaussianBandRows;
  if (fit.band_rows >= 3) {
    fit.width = fit_width_growth(fit.rows, fit.band_low, fit.band_high);
    fit.width_from_band = true;
  } else {
    fit.width = fit_width_growth(fit.rows, -std::numeric_limits<double>::infinity(), near_outlet);
  }
  return fit;
}

std::string describe(const VelocityProfileFit& fit) {
  if (!fit.ok) return "no profile (" + fit.message + ")";
  std::string s;
  const double bottom = fit.rows.empty() ? fit.band_low : fit.rows.front().y;
  if (fit.band_rows > 0) {
    s = "Gaussian (row chi2 p >= " + format_number(kRowGaussianP) + ") at " +
        range_text(fit.band_low, fit.band_high) + " (" + std::to_string(fit.band_rows) + " rows)";
    std::string rejected;
    if (fit.band_low > bottom) {
      double below = bottom;
      for (const ProfileRow& r : fit.rows) {
        if (r.y < fit.band_low) below = r.y;
      }
      rejected = range_text(bottom, below);
    }
    if (std::isfinite(fit.rejected_above)) {
      rejected += (rejected.empty() ? "" : " and ") + std::string("from y = ") +
                  format_number(fit.rejected_above) + " d up";
    }
    if (!rejected.empty()) s += ", rejected at " + rejected;
  } else {
    s = "no Gaussian row at or below y = " + format_number(fit.near_outlet) +
        " d (the near-outlet band is empty)";
  }
  double misfit_low = INFINITY, misfit_high = 0.0;
  for (const ProfileRow& r : fit.rows) {
    if (!r.fitted || r.y > fit.near_outlet + 1e-9) continue;
    misfit_low = std::min(misfit_low, r.misfit);
    misfit_high = std::max(misfit_high, r.misfit);
  }
  if (misfit_high > 0.0) {
    s += "; rms Gaussian misfit at y <= " + format_number(fit.near_outlet) +
         " d: " + format_number(100 * misfit_low) + "-" + format_number(100 * misfit_high) +
         "% of the peak";
  }
  s += "; whole silo: " + std::to_string(fit.gaussian_rows) + " Gaussian, " +
       std::to_string(fit.plug_rows) + " plug, " + std::to_string(fit.other_rows) + " other rows";
  if (fit.plug_rows > 0) {
    s += ", plug (flat top, shear layers) from y = " + format_number(fit.plug_low) + " d";
    for (const ProfileRow& r : fit.rows) {
      if (r.y != fit.plug_low) continue;
      s += " (L = " + format_number(r.plug_half_width) + " d, s = " + format_number(r.plug_edge) +
           " d)";
    }
  }
  const WidthGrowthFit& w = fit.width;
  if (w.ok) {
    s += fit.width_from_band
             ? std::string("; over the band")
             : "; for information only, over the rows y <= " + format_number(w.y_high) + " d";
    s += ": B = " + format_number(w.B) + " +- " + format_number(w.B_err) +
         " d (virtual origin y0 = " + format_number(w.y0) + " +- " + format_number(w.y0_err) +
         " d; z from the outlet plane: B = " + format_number(w.B_origin_at_outlet) + " +- " +
         format_number(w.B_origin_at_outlet_err) +
         " d), Gaussian chi2/dof = " + format_number(w.chi2) + "/" + std::to_string(w.dof) +
         " (p = " + format_number(w.p_value) + ")";
  }
  return s;
}

}  // namespace anomdiff::validation
