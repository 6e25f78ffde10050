// LONG (label `long`, minutes): the discharge of a 50 d wide silo (1000 grains, fill ~19 d,
// reinsertion on) through D = 11 d and 16 d follows the 2D Beverloo law
//   W = C sqrt(g) (D - k d)^{3/2}   [grains / tau]
// (Beverloo, Leniger & van de Velde, Chem. Eng. Sci. 15, 260 (1961), in its 2D form; for 2D
// silos see Mankoc et al., Granular Matter 9, 407 (2007), the seed paper's group, and Janda,
// Zuriguel & Maza, PRL 108, 248001 (2012)). Two orifices determine C and k exactly; the test
// checks them against the range below. (D = 3.8 d: intermittent flow was not observed in
// 10 tau for this seed -- longest pause 0.59 tau -- so no test asserts it; see the report.)
// The same runs: `anomdiff silo --orifice D --grains 1000 --time 10 --seed 2` (summary.json).
// The fill (19 d) is below the 1.2 W at which the bottom pressure saturates (Mankoc et al.):
// a compromise for run time, see docs/dem.md.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>

#include "dem/run_silo.hpp"
#include "dem/simulation.hpp"

namespace anomdiff::dem {
namespace {

struct Discharge {
  FlowRate rate;
  double longest_gap;
};

Discharge discharge(double orifice, int grains = 1000) {
  SiloConfig c;
  c.silo.grains = grains;
  c.silo.orifice = orifice;
  c.protocol.seed = 2;
  c.protocol.discharge_time = 10.0;
  omp_set_num_threads(2);
  SiloSimulation sim(c);
  while (!sim.finished()) sim.step();
  const double T = sim.discharge_time();
  Discharge d{flow_rate(sim.exit_times(), 0.25 * T, T), T};
  const auto& e = sim.exit_times();
  if (!e.empty()) {  // pauses between exits, from the first one on (not the start-up fall)
    d.longest_gap = T - e.back();
    for (std::size_t k = 1; k < e.size(); ++k)
      d.longest_gap = std::max(d.longest_gap, e[k] - e[k - 1]);
  }
  std::printf(
      "D = %.1f d: W = %.3f +- %.3f grains/tau (%ld exits in [T/4, T]), longest gap "
      "%.3f tau, settled %d at t = %.1f\n",
      orifice, d.rate.rate, d.rate.error, d.rate.count, d.longest_gap, sim.settled(),
      sim.open_time());
  return d;
}

// The range of the 2D Beverloo parameters taken from the references above, in reduced units
// (C includes the 2D number density, ~1.05 grains/d^2 at packing fraction 0.82): our reading,
// see docs/dem.md "Flow rate".
constexpr double kCMin = 0.4, kCMax = 1.6;
constexpr double kKMin = 0.0, kKMax = 3.0;
constexpr double kZ = 3.0;  // statistical margin: 3 standard errors of the fitted values

TEST(BeverlooLong, ElevenAndSixteenFollowTheTwoDimensionalLaw) {
  const Discharge a = discharge(11.0), b = discharge(16.0);
  auto solve = [](double w11, double w16, double& C, double& k) {
    const double r = std::pow(w11 / w16, 2.0 / 3.0);  // (11 - k) / (16 - k)
    k = (11.0 - 16.0 * r) / (1.0 - r);
    C = w16 / std::pow(16.0 - k, 1.5);
  };
  double C, k;
  solve(a.rate.rate, b.rate.rate, C, k);
  // Linear error propagation by finite differences of the exact solution.
  double C1, k1, C2, k2;
  solve(a.rate.rate + a.rate.error, b.rate.rate, C1, k1);
  solve(a.rate.rate, b.rate.rate + b.rate.error, C2, k2);
  const double sC = std::hypot(C1 - C, C2 - C), sk = std::hypot(k1 - k, k2 - k);
  std::printf("Beverloo 2D: C = %.3f +- %.3f, k = %.3f +- %.3f\n", C, sC, k, sk);
  EXPECT_GT(b.rate.rate, a.rate.rate);
  EXPECT_GE(C + kZ * sC, kCMin);
  EXPECT_LE(C - kZ * sC, kCMax);
  EXPECT_GE(k + kZ * sk, kKMin);
  EXPECT_LE(k - kZ * sk, kKMax);
}

}  // namespace
}  // namespace anomdiff::dem
