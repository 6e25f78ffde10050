#include "validation/cases/dem_verification.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "dem/forces.hpp"
#include "dem/neighbor_list.hpp"
#include "validation/reference/random_packing.hpp"
#include "validation/reference/two_disk_collision.hpp"

namespace anomdiff::validation {

namespace {

const std::string kSection = "DEM";
constexpr double kPaperDt = 1.25e-4;
constexpr double kEps = std::numeric_limits<double>::epsilon();

// Damped collision at v0 = 0.5, 2, 8 (tests/dem/collision_test.cpp): the damping force is
// evaluated at the half-step velocity, a first-order error bounded by one step's relative
// damping increment h = gamma_n dt / m*; Richardson 2 X(dt/2) - X(dt) leaves O(h^2).
// The clamped law, whose collisions end at every speed; printed_law_check below covers the
// default (Eq. 1 as printed), under which slow contacts stick.
void collision_checks(std::vector<Check>& checks) {
  dem::ContactParams c;  // the paper's values
  c.clamp_normal_force = true;
  const double h = c.gamma_n * kPaperDt / 0.5;
  double e_err = 0, t_err = 0, e_rich = 0, t_rich = 0, order_dev = 0;
  for (double v0 : {0.5, 2.0, 8.0}) {
    const CollisionOutcome ref = contact_ode_collision(c, v0);
    const CollisionOutcome a = simulated_collision(c, v0, kPaperDt);
    const CollisionOutcome b = simulated_collision(c, v0, kPaperDt / 2);
    const double ea = std::abs(a.restitution - ref.restitution) / ref.restitution;
    const double eb = std::abs(b.restitution - ref.restitution) / ref.restitution;
    const double ta = std::abs(a.contact_time - ref.contact_time) / ref.contact_time;
    const double tb = std::abs(b.contact_time - ref.contact_time) / ref.contact_time;
    e_err = std::max(e_err, ea);
    t_err = std::max(t_err, ta);
    e_rich = std::max(
        e_rich, std::abs(2 * b.restitution - a.restitution - ref.restitution) / ref.restitution);
    t_rich = std::max(t_rich, std::abs(2 * b.contact_time - a.contact_time - ref.contact_time) /
                                  ref.contact_time);
    order_dev = std::max(
        {order_dev, std::abs(std::log2(ea / eb) - 1.0), std::abs(std::log2(ta / tb) - 1.0)});
  }
  const std::string ref = "GSL rk8pd of the contact ODE (rtol 1e-12), clamped F_n, v0 = 0.5, 2, 8";
  checks.push_back(relative_error_check(kSection, "two-disk restitution, paper dt (worst over v0)",
                                        ref, e_err, h, "first order: h = gamma_n dt / m* = 0.025"));
  checks.push_back(relative_error_check(kSection, "two-disk contact time, paper dt (worst over v0)",
                                        ref, t_err, h, "first order: h = gamma_n dt / m* = 0.025"));
  checks.push_back(relative_error_check(kSection,
                                        "restitution, Richardson dt and dt/2 (worst over v0)", ref,
                                        e_rich, h * h, "second-order residual h^2"));
  checks.push_back(relative_error_check(kSection,
                                        "contact time, Richardson dt and dt/2 (worst over v0)", ref,
                                        t_rich, h * h, "second-order residual h^2"));
  checks.push_back(order_check(order_dev, order_dev, 1.0, kSection,
                               "observed order in dt of e and t_c, |order - 1| (worst)", ref,
                               "damping at the half-step velocity: order 1; O(h) shifts it"));
}

// Eq. (1) as printed: slow contacts stick in both codes (no separation within
// kMaxContactTime at v0 = 0.5, 2, 4); above, the restitution agrees to O(h) absolute.
void printed_law_check(std::vector<Check>& checks) {
  const dem::ContactParams c;
  const double h = c.gamma_n * kPaperDt / 0.5;
  double worst = 0.0;
  long disagree = 0;
  for (double v0 : {0.5, 2.0, 4.0}) {
    disagree +=
        contact_ode_collision(c, v0).separated || simulated_collision(c, v0, kPaperDt).separated;
  }
  for (double v0 : {8.0, 12.0, 16.0}) {
    const CollisionOutcome ref = contact_ode_collision(c, v0);
    const CollisionOutcome a = simulated_collision(c, v0, kPaperDt);
    if (!ref.separated || !a.separated) ++disagree;
    worst = std::max(worst, std::abs(a.restitution - ref.restitution));
  }
  const double measured = disagree > 0 ? std::numeric_limits<double>::infinity() : worst;
  checks.push_back(relative_error_check(
      kSection, "printed Eq. 1: restitution, absolute error (worst over v0 = 8, 12, 16)",
      "GSL rk8pd of the contact ODE; both stick (no separation in 1 tau) at v0 = 0.5, 2, 4",
      measured, h, "first order in h = gamma_n dt / m* relative to v0"));
}

// Damping off: velocity Verlet's energy error during the contact is O(dt^2).
void energy_check(std::vector<Check>& checks) {
  dem::ContactParams c;
  c.gamma_n = 0.0;
  c.gamma_s = 0.0;
  double prev = 0.0, worst = 0.0;
  for (int k = 0; k < 4; ++k) {
    const CollisionOutcome o = simulated_collision(c, 2.0, kPaperDt / (1 << k));
    if (k > 0) worst = std::max(worst, std::abs(std::log2(prev / o.max_energy_error) - 2.0));
    prev = o.max_energy_error;
  }
  checks.push_back(order_check(
      worst, worst, 2.0, kSection, "energy error order without damping, |order - 2| (dt/1..8)",
      "2 (velocity Verlet, symplectic)", "asymptotic regime, (omega dt)^2 < 1e-3"));
}

// The Verlet list against the O(N^2) sweep: 800 disks in 25 x 25 (packing fraction ~1), 5
// seeds, mono- and polydisperse, three cut-off extensions; then the forces through the list.
void neighbor_list_checks(std::vector<Check>& checks) {
  long mismatched = 0, pairs = 0;
  double force_dev = 0.0;
  for (double poly : {0.0, 0.3}) {
    for (unsigned seed = 1; seed <= 5; ++seed) {
      dem::Particles p = random_packing(800, 25.0, poly, seed);
      const dem::WallGrains w;
      dem::NeighborList list(0.3);
      list.build(p, w);
      for (double extra : {0.0, 0.15, 0.3}) {
        auto got = list.mobile_pairs(p, extra);
        std::sort(got.begin(), got.end());
        const auto want = brute_force_pairs(p, extra);
        std::vector<std::pair<int, int>> diff;
        std::set_symmetric_difference(got.begin(), got.end(), want.begin(), want.end(),
                                      std::back_inserter(diff));
        mismatched += static_cast<long>(diff.size());
        pairs += static_cast<long>(want.size());
      }
      dem::Particles q = p;
      compute_forces(dem::ContactParams{}, p, w, list);
      compute_forces_brute_force(dem::ContactParams{}, q, w);
      double scale = 0.0, dev = 0.0;
      for (std::size_t i = 0; i < p.size(); ++i) {
        scale = std::max({scale, std::abs(q.fx[i]), std::abs(q.fy[i])});
        dev = std::max({dev, std::abs(p.fx[i] - q.fx[i]), std::abs(p.fy[i] - q.fy[i])});
      }
      force_dev = std::max(force_dev, dev / scale);
    }
  }
  Check c;
  c.section = kSection;
  c.name = "Verlet-list pairs vs O(N^2) sweep, 10 packings x 3 cut-offs (mismatched pairs)";
  c.reference = "brute-force pairs (" + std::to_string(pairs) + " in all)";
  c.measured = static_cast<double>(mismatched);
  c.tolerance = 0.0;
  c.basis = "the pair sets must be identical";
  c.digits = mismatched == 0 ? 15.9 : 0.0;
  c.verdict = mismatched == 0 ? Verdict::kHolds : Verdict::kFails;
  checks.push_back(c);
  checks.push_back(relative_error_check(
      kSection, "contact forces through the list vs O(N^2) sweep (max |dF| / max |F|)",
      "compute_forces_brute_force", force_dev, 64 * kEps,
      "summation order only: at most a few dozen terms per grain, 64 eps"));
}

}  // namespace

std::vector<Check> dem_verification() {
  std::vector<Check> checks;
  collision_checks(checks);
  printed_law_check(checks);
  energy_check(checks);
  neighbor_list_checks(checks);
  return checks;
}

}  // namespace anomdiff::validation
