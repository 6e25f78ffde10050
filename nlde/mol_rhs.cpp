#include "nlde/mol_rhs.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <utility>

#include "core/errors.hpp"

namespace anomdiff::nlde {

namespace {

// u = [p]_+^nu and du/dp, with the heat equation's u = p kept exact.
// The exponents of the benchmarks and tests get exact fast paths (sqrt and products
// instead of std::pow, which dominated the RHS); du/dp = nu u/p saves the second pow.
struct Power {
  double nu;
  [[nodiscard]] double u(double p) const noexcept {
    if (p <= 0.0) return 0.0;
    if (nu == 1.0) return p;
    if (nu == 2.0) return p * p;
    if (nu == 3.0) return p * p * p;
    if (nu == 0.5) return std::sqrt(p);
    return std::pow(p, nu);
  }
  [[nodiscard]] double du(double p) const noexcept {
    if (p <= 0.0) return 0.0;
    if (nu == 1.0) return 1.0;
    if (nu == 2.0) return 2.0 * p;
    if (nu == 3.0) return 3.0 * p * p;
    if (nu == 0.5) return 0.5 / std::sqrt(p);
    return nu * std::pow(p, nu - 1.0);
  }
};

// The mean mobility m(p_l, p_r) = (u_r - u_l)/(h'(p_r) - h'(p_l)) of the gradient-flow
// form, h'(p) = nu p^(nu-1)/(nu-1) (ln p at nu = 1), so that m * (h'_r - h'_l) = u_r - u_l
// exactly. Homogeneous of degree 1: m = p_l phi(a), a = ln(p_r/p_l),
// phi(a) = (expm1(nu a)/nu) / (expm1((nu-1) a)/(nu-1)), which is 1 at a = 0 and the
// logarithmic mean (e^a - 1)/a at nu = 1; written with expm1 so nu -> 1 and a -> 0 lose no
// digits. m = 0 when either side is <= 0: an empty cell is never a source of drift flux.
struct MeanMobility {
  double nu;
  [[nodiscard]] double phi(double a) const noexcept {
    if (a == 0.0) return 1.0;
    const double numerator = std::expm1(nu * a) / nu;
    const double b = (nu - 1.0) * a;
    const double denominator = b == 0.0 ? a : std::expm1(b) / (nu - 1.0);
    return numerator / denominator;
  }
  // nu = 1/2 (the fast-diffusion benchmark): h' = -p^(-1/2), so m = sqrt(p_l p_r), the
  // geometric mean, exactly and without the log/expm1 of the general form.
  [[nodiscard]] double m(double pl, double pr) const noexcept {
    if (pl <= 0.0 || pr <= 0.0) return 0.0;
    if (nu == 0.5) return std::sqrt(pl) * std::sqrt(pr);  // no underflow of pl * pr
    return pl * phi(std::log(pr / pl));
  }
  // dm/dp_l and dm/dp_r: phi'(a) by a central difference in a (step 1e-5: truncation ~1e-10
  // relative, enough for a Newton matrix).
  void gradient(double pl, double pr, double& dm_dl, double& dm_dr) const noexcept {
    dm_dl = 0.0;
    dm_dr = 0.0;
    if (pl <= 0.0 || pr <= 0.0) return;
    if (nu == 0.5) {
      const double ratio = std::sqrt(pr / pl);  // d sqrt(pl pr)/dpl = ratio/2, /dpr = 1/(2 ratio)
      dm_dl = 0.5 * ratio;
      dm_dr = 0.5 / ratio;
      return;
    }
    const double a = std::log(pr / pl);
    const double step = 1e-5 * std::max(1.0, std::abs(a));
    const double dphi = (phi(a + step) - phi(a - step)) / (2.0 * step);
    dm_dl = phi(a) - dphi;
    dm_dr = dphi * pl / pr;
  }
};

// For nu > 1: h'(p) = D nu p^(nu-1)/(nu-1), continuous at p = 0 (0 for p <= 0), and
// h''(p) = D nu p^(nu-2), taken as 0 below kFloor where it is not representable (nu < 2).
struct PorousChemical {
  double nu;
  double D;
  static constexpr double kFloor = 1e-300;
  [[nodiscard]] double h1(double p) const noexcept {
    return p <= 0.0 ? 0.0 : D * nu * std::pow(p, nu - 1.0) / (nu - 1.0);
  }
  [[nodiscard]] double h2(double p) const noexcept {
    return p <= kFloor ? 0.0 : D * nu * std::pow(p, nu - 2.0);
  }
};

// Boundary face data: the distance from the face to its cell centre, and the drift velocity.
struct FaceGeometry {
  double distance;
  double velocity;
};

}  // namespace

void validate(const MolEquation& e) {
  require_finite("MolEquation", "nu", e.nu);
  require_finite("MolEquation", "D", e.D);
  require_finite("MolEquation", "drift", e.drift);
  if (e.flux == FluxForm::kGradientFlow &&
      (e.left.kind != BoundaryKind::kZeroFlux || e.right.kind != BoundaryKind::kZeroFlux)) {
    throw InvalidParameter("MolEquation", "flux", 1.0,
                           "the gradient-flow form supports zero-flux boundaries only");
  }
  if (!(e.nu > 0.0)) throw InvalidParameter("MolEquation", "nu", e.nu, "must be > 0");
  if (!(e.D > 0.0)) throw InvalidParameter("MolEquation", "D", e.D, "must be > 0");
  if (!(e.drift >= 0.0)) throw InvalidParameter("MolEquation", "drift", e.drift, "must be >= 0");
  for (const auto* b : {&e.left, &e.right}) {
    const char* name = b == &e.left ? "left.value" : "right.value";
    require_finite("MolEquation", name, b->value);
    if (b->kind == BoundaryKind::kDirichlet && !(b->value >= 0.0)) {
      throw InvalidParameter("MolEquation", name, b->value, "a density must be >= 0");
    }
  }
}

namespace {

// dp_i/dt = -(F_{i+1/2} - F_{i-1/2}) / h_i + source(c_i, t) on every cell. The interior face
// fluxes come from a per-cell value w_i = cell(i), computed once per cell: F_{i+1/2} =
// interior(i, w_i, w_{i+1}); the outer faces carry `left` and right(w_{n-1}). Each interior
// flux is computed once and used by both its cells, so the telescoping sum of h_i dp_i/dt is
// exactly the boundary fluxes, which is what conserves the mass to rounding.
template <class Cell, class Interior, class Right>
void flux_divergence(const MolEquation& e,
                     const Grid& grid,
                     double t,
                     double left,
                     Cell cell,
                     Interior interior,
                     Right right,
                     std::span<double> dpdt) {
  const int n = grid.cells();
  const auto c = grid.centres();
  const auto h = grid.widths();
  double w_prev = cell(0);
  double flux_left = left;
  for (int i = 0; i < n; ++i) {
    double flux_right = 0.0;
    double w_next = 0.0;
    if (i + 1 < n) {
      w_next = cell(i + 1);
      flux_right = interior(i, w_prev, w_next);
    } else {
      flux_right = right(w_prev);
    }
    dpdt[i] = -(flux_right - flux_left) / h[i];
    if (e.source) dpdt[i] += e.source(c[i], t);
    flux_left = flux_right;
    w_prev = w_next;
  }
}

constexpr auto kNoFlux = [](double) { return 0.0; };

// The interior faces' part of the Jacobian: face(i, d) gives the derivatives (dF/dp_i,
// dF/dp_{i+1}) of the flux through the face between cells i and i+1, whose centres are d apart;
// cell i gets -dF/h_i, cell i+1 gets +dF/h_{i+1}.
template <class Face>
void add_interior_faces(const Grid& grid, Tridiagonal& jac, Face face) {
  const int n = grid.cells();
  const auto c = grid.centres();
  const auto h = grid.widths();
  for (int i = 0; i + 1 < n; ++i) {
    const auto [dF_dleft, dF_dright] = face(i, c[i + 1] - c[i]);
    jac.diagonal[i] -= dF_dleft / h[i];
    jac.upper[i] -= dF_dright / h[i];
    jac.lower[i + 1] += dF_dleft / h[i + 1];
    jac.diagonal[i + 1] += dF_dright / h[i + 1];
  }
}

// nu > 1: F = -p_up (mu_r - mu_l)/d, p_up = p_l if mu_r <= mu_l else p_r (upwind mobility).
void upwind_gradient_flow_rhs(const MolEquation& e,
                              const Grid& grid,
                              double t,
                              std::span<const double> p,
                              std::span<double> dpdt) {
  const auto c = grid.centres();
  const PorousChemical chem{e.nu, e.D};
  auto mu = [&](int i) { return chem.h1(p[i]) + 0.5 * e.drift * c[i] * c[i]; };
  auto flux = [&](int i, double mu_l, double mu_r) {
    const double dmu = mu_r - mu_l;
    const double mobility = std::max(dmu <= 0.0 ? p[i] : p[i + 1], 0.0);
    return -mobility * dmu / (c[i + 1] - c[i]);
  };
  flux_divergence(e, grid, t, 0.0, mu, flux, kNoFlux, dpdt);
}

void upwind_gradient_flow_jacobian(const MolEquation& e,
                                   const Grid& grid,
                                   std::span<const double> p,
                                   Tridiagonal jac) noexcept {
  const auto c = grid.centres();
  const PorousChemical chem{e.nu, e.D};
  add_interior_faces(grid, jac, [&](int i, double d) {
    const double dmu = chem.h1(p[i + 1]) + 0.5 * e.drift * c[i + 1] * c[i + 1] -
                       (chem.h1(p[i]) + 0.5 * e.drift * c[i] * c[i]);
    const bool up_left = dmu <= 0.0;
    const double up = up_left ? p[i] : p[i + 1];
    const double mobility = std::max(up, 0.0);
    const double slope = up > 0.0 ? 1.0 : 0.0;
    // F = -m dmu/d: dF/dp_l = -(dm/dp_l dmu - m h''(p_l))/d, dF/dp_r = -(dm/dp_r dmu + m
    // h''(p_r))/d
    return std::pair(-((up_left ? slope : 0.0) * dmu - mobility * chem.h2(p[i])) / d,
                     -((up_left ? 0.0 : slope) * dmu + mobility * chem.h2(p[i + 1])) / d);
  });
}

// F = -D (u_r - u_l)/d - m(p_l, p_r) drift (c_r^2 - c_l^2)/(2 d) = -m (mu_r - mu_l)/d.
void gradient_flow_rhs(const MolEquation& e,
                       const Grid& grid,
                       double t,
                       std::span<const double> p,
                       std::span<double> dpdt) {
  const auto c = grid.centres();
  const Power pw{e.nu};
  const MeanMobility mob{e.nu};
  auto u = [&](int i) { return pw.u(p[i]); };
  auto flux = [&](int i, double u_l, double u_r) {
    const double d = c[i + 1] - c[i];
    const double k = e.drift * (c[i + 1] + c[i]) * 0.5;  // drift (c_r^2 - c_l^2)/(2 d)
    return -e.D * (u_r - u_l) / d - mob.m(p[i], p[i + 1]) * k;
  };
  flux_divergence(e, grid, t, 0.0, u, flux, kNoFlux, dpdt);
}

void gradient_flow_jacobian(const MolEquation& e,
                            const Grid& grid,
                            std::span<const double> p,
                            Tridiagonal jac) noexcept {
  const auto c = grid.centres();
  const Power pw{e.nu};
  const MeanMobility mob{e.nu};
  add_interior_faces(grid, jac, [&](int i, double d) {
    const double k = e.drift * (c[i + 1] + c[i]) * 0.5;
    double dm_dl = 0.0;
    double dm_dr = 0.0;
    mob.gradient(p[i], p[i + 1], dm_dl, dm_dr);
    return std::pair(e.D * pw.du(p[i]) / d - dm_dl * k, -e.D * pw.du(p[i + 1]) / d - dm_dr * k);
  });
}

}  // namespace

void mol_rhs(const MolEquation& e,
             const Grid& grid,
             double t,
             std::span<const double> p,
             std::span<double> dpdt) {
  if (e.flux == FluxForm::kGradientFlow) {
    (e.nu > 1.0 ? upwind_gradient_flow_rhs : gradient_flow_rhs)(e, grid, t, p, dpdt);
    return;
  }
  const int n = grid.cells();
  assert(static_cast<int>(p.size()) == n && static_cast<int>(dpdt.size()) == n);
  const auto f = grid.faces();
  const auto c = grid.centres();
  const Power pw{e.nu};

  auto dirichlet_flux = [&](const Boundary& b, double u_inside, double p_inside, double distance,
                            double velocity, bool is_left) {
    const double u_b = pw.u(b.value);
    const double diffusive =
        is_left ? -e.D * (u_inside - u_b) / distance : -e.D * (u_b - u_inside) / distance;
    // Upwind drift: the boundary value enters when the flow comes from outside.
    const bool inflow = is_left ? velocity > 0.0 : velocity < 0.0;
    return diffusive + velocity * (inflow ? b.value : p_inside);
  };
  double left = 0.0;
  if (!grid.half_line() && e.left.kind == BoundaryKind::kDirichlet) {
    left = dirichlet_flux(e.left, pw.u(p[0]), p[0], c[0] - f[0], -e.drift * f[0], true);
  }
  auto u = [&](int i) { return pw.u(p[i]); };
  auto flux = [&](int i, double u_l, double u_r) {
    const double v = -e.drift * f[i + 1];
    return -e.D * (u_r - u_l) / (c[i + 1] - c[i]) + v * (v > 0.0 ? p[i] : p[i + 1]);
  };
  auto right = [&](double u_last) {
    if (e.right.kind != BoundaryKind::kDirichlet) return 0.0;
    return dirichlet_flux(e.right, u_last, p[n - 1], f[n] - c[n - 1], -e.drift * f[n], false);
  };
  flux_divergence(e, grid, t, left, u, flux, right, dpdt);
}

void mol_jacobian(const MolEquation& e,
                  const Grid& grid,
                  std::span<const double> p,
                  Tridiagonal jac) noexcept {
  const int n = grid.cells();
  assert(static_cast<int>(p.size()) == n);
  const auto f = grid.faces();
  const auto c = grid.centres();
  const auto h = grid.widths();
  const Power pw{e.nu};
  for (int i = 0; i < n; ++i) {
    jac.lower[i] = 0.0;
    jac.diagonal[i] = 0.0;
    jac.upper[i] = 0.0;
  }
  if (e.flux == FluxForm::kGradientFlow) {
    (e.nu > 1.0 ? upwind_gradient_flow_jacobian : gradient_flow_jacobian)(e, grid, p, jac);
    return;
  }
  // Interior face between cells i and i+1: F = -D (u_{i+1} - u_i)/d + v p_up.
  add_interior_faces(grid, jac, [&](int i, double d) {
    const double v = -e.drift * f[i + 1];
    return std::pair(e.D * pw.du(p[i]) / d + (v > 0.0 ? v : 0.0),
                     -e.D * pw.du(p[i + 1]) / d + (v > 0.0 ? 0.0 : v));
  });
  if (!grid.half_line() && e.left.kind == BoundaryKind::kDirichlet) {
    const double v = -e.drift * f[0];
    const double dF = -e.D * pw.du(p[0]) / (c[0] - f[0]) + (v > 0.0 ? 0.0 : v);
    jac.diagonal[0] += dF / h[0];
  }
  if (e.right.kind == BoundaryKind::kDirichlet) {
    const double v = -e.drift * f[n];
    const double dF = e.D * pw.du(p[n - 1]) / (f[n] - c[n - 1]) + (v < 0.0 ? 0.0 : v);
    jac.diagonal[n - 1] -= dF / h[n - 1];
  }
}

}  // namespace anomdiff::nlde
