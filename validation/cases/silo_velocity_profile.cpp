#include "validation/cases/silo_velocity_profile.hpp"

#include <gsl/gsl_cdf.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace anomdiff::validation {

namespace {

struct Accumulator {
  double weighted = 0.0, samples = 0.0, sum = 0.0, sum_sq = 0.0;
  long windows = 0;
};

struct Point {
  double x, w, se;
};

// Weighted Levenberg-Marquardt for w = A exp(-x^2/(2V)) in (A, V); returns false when no
// positive-width fit exists.
bool fit_row(const std::vector<Point>& points, ProfileRow& row) {
  double a = 0.0, m0 = 0.0, m2 = 0.0;
  for (const Point& p : points) {
    a = std::max(a, p.w);
    if (p.w > 0.0) {
      m0 += p.w;
      m2 += p.w * p.x * p.x;
    }
  }
  if (a <= 0.0 || m0 <= 0.0) return false;
  double v = std::max(m2 / m0, 0.25);
  auto chi2_of = [&](double amp, double var) {
    double c = 0.0;
    for (const Point& p : points) {
      const double r = (p.w - amp * std::exp(-p.x * p.x / (2.0 * var))) / p.se;
      c += r * r;
    }
    return c;
  };
  double chi2 = chi2_of(a, v);
  double lambda = 1e-3;
  double jtj[2][2] = {{0, 0}, {0, 0}};
  for (int iter = 0; iter < 200; ++iter) {
    double g[2] = {0, 0};
    jtj[0][0] = jtj[0][1] = jtj[1][1] = 0.0;
    for (const Point& p : points) {
      const double e = std::exp(-p.x * p.x / (2.0 * v));
      const double r = p.w - a * e;
      const double ja = e, jv = a * e * p.x * p.x / (2.0 * v * v);
      const double wt = 1.0 / (p.se * p.se);
      jtj[0][0] += wt * ja * ja;
      jtj[0][1] += wt * ja * jv;
      jtj[1][1] += wt * jv * jv;
      g[0] += wt * ja * r;
      g[1] += wt * jv * r;
    }
    bool improved = false;
    for (int attempt = 0; attempt < 30 && !improved; ++attempt) {
      const double m00 = jtj[0][0] * (1 + lambda), m11 = jtj[1][1] * (1 + lambda);
      const double det = m00 * m11 - jtj[0][1] * jtj[0][1];
      if (!(det > 0.0)) {
        lambda *= 10;
        continue;
      }
      const double da = (m11 * g[0] - jtj[0][1] * g[1]) / det;
      const double dv = (m00 * g[1] - jtj[0][1] * g[0]) / det;
      const double na = a + da, nv = v + dv;
      const double nc = nv > 0.0 ? chi2_of(na, nv) : INFINITY;
      if (nc <= chi2) {
        const bool converged = chi2 - nc <= 1e-12 * (1.0 + chi2);
        a = na;
        v = nv;
        chi2 = nc;
        lambda = std::max(lambda / 10, 1e-12);
        improved = true;
        if (converged) iter = 200;
      } else {
        lambda *= 10;
      }
    }
    if (!improved) break;
  }
  const double det = jtj[0][0] * jtj[1][1] - jtj[0][1] * jtj[0][1];
  if (!(det > 0.0) || !(v > 0.0)) return false;
  const int dof = static_cast<int>(points.size()) - 2;
  const double scale = dof > 0 ? std::max(1.0, chi2 / dof) : 1.0;
  row.amplitude = a;
  row.variance = v;
  row.amplitude_err = std::sqrt(scale * jtj[1][1] / det);
  row.variance_err = std::sqrt(scale * jtj[0][0] / det);
  row.chi2 = chi2;
  row.cells = static_cast<int>(points.size());
  return true;
}

}  // namespace

std::vector<AveragedCell> average_field(std::span<const std::vector<FieldCell>> runs,
                                        double t_from) {
  std::map<std::pair<double, double>, Accumulator> acc;
  for (const std::vector<FieldCell>& run : runs) {
    for (const FieldCell& c : run) {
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

VelocityProfileFit fit_velocity_profile(std::span<const AveragedCell> cells,
                                        double y_low,
                                        double y_high,
                                        double x_max) {
  VelocityProfileFit fit;
  std::map<double, std::vector<Point>> rows;
  for (const AveragedCell& c : cells) {
    if (c.y < y_low || c.y > y_high || std::abs(c.x) > x_max) continue;
    if (c.windows < 2 || !(c.vy_err > 0.0)) continue;
    rows[c.y].push_back({c.x, -c.vy, c.vy_err});
  }
  for (const auto& [y, points] : rows) {
    if (points.size() < 4) continue;
    ProfileRow row;
    row.y = y;
    if (!fit_row(points, row)) continue;
    fit.rows.push_back(row);
    fit.chi2 += row.chi2;
    fit.dof += row.cells - 2;
  }
  if (fit.rows.size() < 3) {
    fit.message = "fewer than 3 rows with a Gaussian fit (need >= 2 stationary windows per cell)";
    return fit;
  }
  // V = c0 + c1 y, weights 1/V_err^2; B = c1/2, y0 = -c0/c1.
  double s = 0, sy = 0, syy = 0, sv = 0, syv = 0, s_fixed_num = 0, s_fixed_den = 0;
  for (const ProfileRow& r : fit.rows) {
    const double w = 1.0 / (r.variance_err * r.variance_err);
    s += w;
    sy += w * r.y;
    syy += w * r.y * r.y;
    sv += w * r.variance;
    syv += w * r.y * r.variance;
    s_fixed_num += w * r.y * r.variance;
    s_fixed_den += w * r.y * r.y;
  }
  const double det = s * syy - sy * sy;
  const double c1 = (s * syv - sy * sv) / det;
  const double c0 = (syy * sv - sy * syv) / det;
  double line_chi2 = 0.0;
  for (const ProfileRow& r : fit.rows) {
    const double res = (r.variance - c0 - c1 * r.y) / r.variance_err;
    line_chi2 += res * res;
  }
  const double line_dof = static_cast<double>(fit.rows.size()) - 2.0;
  const double scale = std::max(1.0, line_chi2 / line_dof);
  const double var_c1 = scale * s / det, var_c0 = scale * syy / det, cov = -scale * sy / det;
  fit.B = c1 / 2.0;
  fit.B_err = std::sqrt(var_c1) / 2.0;
  fit.y0 = -c0 / c1;
  // y0 = -c0/c1: gradient (-1/c1, c0/c1^2).
  const double g0 = -1.0 / c1, g1 = c0 / (c1 * c1);
  fit.y0_err = std::sqrt(std::max(0.0, g0 * g0 * var_c0 + g1 * g1 * var_c1 + 2 * g0 * g1 * cov));
  fit.B_origin_at_outlet = s_fixed_num / (2.0 * s_fixed_den);
  fit.B_origin_at_outlet_err = std::sqrt(scale / s_fixed_den) / 2.0;
  fit.p_value = fit.dof > 0 ? gsl_cdf_chisq_Q(fit.chi2, fit.dof) : 0.0;
  fit.ok = c1 > 0.0;
  if (!fit.ok) fit.message = "the profile does not widen with height (V(y) slope <= 0)";
  return fit;
}

}  // namespace anomdiff::validation
