#include "nlde/nlde_problem.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/errors.hpp"
#include "nlde/barenblatt.hpp"

namespace anomdiff::nlde {

namespace {

constexpr const char* kWhere = "NldeProblem";

void require_positive(const char* name, double value) {
  require_finite(kWhere, name, value);
  if (!(value > 0.0)) throw InvalidParameter(kWhere, name, value, "must be > 0");
}

void require_nonnegative(const char* name, double value) {
  require_finite(kWhere, name, value);
  if (!(value >= 0.0)) throw InvalidParameter(kWhere, name, value, "must be >= 0");
}

// The initial Gaussian's variance: the one given, else the exact solution's at t0.
double gaussian_variance(const NldeProblem& p) {
  if (p.gaussian_variance > 0.0) return p.gaussian_variance;
  const Barenblatt b(p.nu, p.D, p.mass);
  const Variance v = variance(profile(b, p.t0));
  return v.is_finite() ? v.value() : std::pow(scale(b, p.t0), 2);
}

// The half width closest to `target` whose uniform mesh of `cells` cells has a face at
// +-front: the cells inside the front, k = front/h on the half line (2 front/h on the full line,
// where it has the parity of `cells` so that the mesh stays symmetric), rounded from target.
double front_aligned_half_width(double front, double target, int cells, bool half_line) {
  if (half_line) {
    const double inside = std::max(1.0, std::round(cells * front / target));
    return cells * front / inside;
  }
  const int parity = cells % 2;
  const double half = std::max(1.0, std::round((cells * front / target - parity) / 2.0));
  const double inside = 2.0 * half + parity;  // cells between -front and +front
  return cells * front / inside;
}

}  // namespace

const char* to_string(SolveMode mode) noexcept {
  switch (mode) {
    case SolveMode::kAutomatic:
      return "automatic";
    case SolveMode::kPhysical:
      return "physical";
    case SolveMode::kSelfSimilar:
      return "self_similar";
  }
  return "unknown";
}

bool uses_self_similar(const NldeProblem& p) noexcept {
  switch (p.mode) {
    case SolveMode::kPhysical:
      return false;
    case SolveMode::kSelfSimilar:
      return true;
    case SolveMode::kAutomatic:
      break;
  }
  return p.initial == InitialKind::kExact && p.left.kind == BoundaryKind::kZeroFlux &&
         p.right.kind == BoundaryKind::kZeroFlux;
}

void validate(const NldeProblem& p) {
  require_positive("nu", p.nu);
  require_positive("D", p.D);
  require_positive("mass", p.mass);
  require_positive("t0", p.t0);
  if (p.times.empty()) throw InvalidParameter(kWhere, "times.size()", 0.0, "need an output time");
  for (std::size_t i = 0; i < p.times.size(); ++i) {
    const std::string name = i + 1 == p.times.size() ? "t" : "times[" + std::to_string(i) + "]";
    require_finite(kWhere, name.c_str(), p.times[i]);
    const double previous = i == 0 ? p.t0 : p.times[i - 1];
    if (!(p.times[i] > previous)) {
      throw InvalidParameter(
          kWhere, name, p.times[i],
          i == 0 ? "must be > t0 = " + format_double(p.t0) : "output times must increase");
    }
  }
  if (p.cells < 3) throw InvalidParameter(kWhere, "cells", p.cells, "must be >= 3");
  require_nonnegative("half_width", p.half_width);
  require_nonnegative("sinh_width", p.sinh_width);
  require_nonnegative("gaussian_variance", p.gaussian_variance);
  require_finite(kWhere, "tail_fraction", p.tail_fraction);
  if (!(p.tail_fraction > 0.0 && p.tail_fraction < 0.5)) {
    throw InvalidParameter(kWhere, "tail_fraction", p.tail_fraction, "must be in (0, 0.5)");
  }
  require_finite(kWhere, "moment_bias", p.moment_bias);
  if (!(p.moment_bias >= 0.0 && p.moment_bias < 1.0)) {
    throw InvalidParameter(kWhere, "moment_bias", p.moment_bias, "must be in [0, 1)");
  }
  require_finite(kWhere, "front_margin", p.front_margin);
  if (!(p.front_margin >= 1.0)) {
    throw InvalidParameter(kWhere, "front_margin", p.front_margin, "must be >= 1");
  }
  if (p.initial == InitialKind::kProfile) {
    if (p.profile_x.size() != p.profile_p.size()) {
      throw InvalidParameter(kWhere, "profile_p.size()", static_cast<double>(p.profile_p.size()),
                             "must equal profile_x.size() = " + std::to_string(p.profile_x.size()));
    }
    if (p.profile_x.size() < 2) {
      throw InvalidParameter(kWhere, "profile_x.size()", static_cast<double>(p.profile_x.size()),
                             "a profile needs at least 2 points");
    }
    bool any_positive = false;
    for (std::size_t i = 0; i < p.profile_x.size(); ++i) {
      const std::string xi = "profile point " + std::to_string(i + 1) + " x";
      const std::string pi = "profile point " + std::to_string(i + 1) + " p";
      require_finite(kWhere, xi.c_str(), p.profile_x[i]);
      require_finite(kWhere, pi.c_str(), p.profile_p[i]);
      if (i > 0 && !(p.profile_x[i] > p.profile_x[i - 1])) {
        throw InvalidParameter(kWhere, xi, p.profile_x[i], "x must be strictly increasing");
      }
      if (p.profile_p[i] < 0.0) throw InvalidParameter(kWhere, pi, p.profile_p[i], "must be >= 0");
      any_positive = any_positive || p.profile_p[i] > 0.0;
    }
    if (!any_positive) throw InvalidParameter(kWhere, "profile_p", 0.0, "all values are zero");
  }
  MolEquation e;
  e.nu = p.nu;
  e.D = p.D;
  e.left = p.left;
  e.right = p.right;
  validate(e);
  if (p.order != 2 && p.order != 4) {
    throw InvalidParameter(kWhere, "order", p.order, "must be 2 or 4");
  }
  if (p.order == 4 && p.nu > 1.0) {
    throw InvalidParameter(kWhere, "order", p.order,
                           "order 4 (Richardson extrapolation) needs a smooth solution, nu <= 1 "
                           "(nu = " +
                               format_double(p.nu) + " has a front)");
  }
  if (p.mode == SolveMode::kSelfSimilar &&
      (p.left.kind != BoundaryKind::kZeroFlux || p.right.kind != BoundaryKind::kZeroFlux)) {
    throw InvalidParameter(kWhere, "mode", 1.0,
                           "needs zero-flux boundaries (a Dirichlet value is not stationary)");
  }
}

MeshSpec resolve_mesh(const NldeProblem& p) {
  validate(p);
  const bool ss = uses_self_similar(p);
  const double t_last = p.times.back();
  // Self-similar: the stationary profile is the exact solution at D t = 1 in xi.
  const Barenblatt b(p.nu, ss ? 1.0 : p.D, p.mass);
  const double t_ref = ss ? 1.0 : t_last;
  const double length_scale = ss ? std::pow(p.D * p.t0, 1.0 / (p.nu + 1.0)) : 1.0;
  MeshSpec spec;
  spec.cells = p.cells;
  spec.half_line = p.half_line;
  spec.kind = p.mesh.value_or(p.nu < 1.0 ? MeshKind::kSinh : MeshKind::kUniform);
  if (p.half_width > 0.0) {
    spec.half_width = p.half_width;
  } else {
    double L = p.nu > 1.0 ? p.front_margin * front(b, t_ref)
                          : half_width_for_tail_mass(b, p.tail_fraction, t_ref);
    if (p.nu < 1.0 && p.nu > 1.0 / 3.0 && p.moment_bias > 0.0) {
      L = std::max(L, half_width_for_moment_bias(b, p.moment_bias, t_ref));
    }
    if (p.initial == InitialKind::kGaussian) {
      // 9 standard deviations leave a Gaussian mass of 2e-19 outside.
      L = std::max(L, 9.0 * std::sqrt(gaussian_variance(p)) / length_scale);
    } else if (p.initial == InitialKind::kProfile) {
      L = std::max(
          L, std::max(std::abs(p.profile_x.front()), std::abs(p.profile_x.back())) / length_scale);
    }
    spec.half_width = L;
    if (ss && p.nu > 1.0 && p.align_front && spec.kind == MeshKind::kUniform) {
      spec.half_width = front_aligned_half_width(front(b, t_ref), L, spec.cells, spec.half_line);
    }
  }
  spec.sinh_width = p.sinh_width > 0.0 ? p.sinh_width : ss ? scale(b, 1.0) : scale(b, p.t0);
  validate(spec);
  return spec;
}

}  // namespace anomdiff::nlde
