// The contact kernel, Eqs. (1)-(3) of the seed paper: both tangential regimes, the clamp, and
// the conservative part as the derivative of the contact energy.
#include "dem/contact.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "tests/testing/near.hpp"

namespace anomdiff::dem {
namespace {

using testing::kEps;
using testing::relative_error;

// A handful of operations on O(1) numbers: rounding only.
constexpr double kRounding = 16 * kEps;

TEST(ContactForce, NormalIsHertzMinusDamping) {
  const ContactParams p;  // paper defaults
  const double xi = 1e-3, vn = -0.2;
  const ContactForce f = contact_force(p, xi, vn, 0.0);
  EXPECT_LE(relative_error(f.normal, 1e5 * std::pow(xi, 1.5) + 100.0 * 0.2), kRounding);
  EXPECT_EQ(f.tangential, 0.0);  // v_s = 0 -> sign(0) = 0
}

TEST(ContactForce, IsEquationOneAsPrintedUnlessClamped) {
  ContactParams p;
  const double xi = 1e-4, vn = 1.0;  // separating fast: damping outweighs the Hertz term
  const double expected = 1e5 * std::pow(xi, 1.5) - 100.0;  // < 0: attractive
  EXPECT_LE(relative_error(contact_force(p, xi, vn, 0.0).normal, expected), kRounding);
  p.clamp_normal_force = true;
  EXPECT_EQ(contact_force(p, xi, vn, 0.0).normal, 0.0);
}

TEST(ContactForce, TangentialIsViscousBelowTheCoulombCap) {
  const ContactParams p;
  const double xi = 1e-3;
  const double fn = 1e5 * std::pow(xi, 1.5);        // 3.162
  const double vs = 0.5 * (p.mu * fn / p.gamma_s);  // half the crossover speed
  const ContactForce f = contact_force(p, xi, 0.0, vs);
  EXPECT_LE(relative_error(f.tangential, -p.gamma_s * vs), kRounding);
  EXPECT_GT(contact_force(p, xi, 0.0, -vs).tangential, 0.0);  // opposes v_s
}

TEST(ContactForce, TangentialIsCappedAtMuFnAboveTheCrossover) {
  const ContactParams p;
  const double xi = 1e-3;
  const double fn = 1e5 * std::pow(xi, 1.5);
  const double vs = 3.0 * (p.mu * fn / p.gamma_s);
  EXPECT_LE(relative_error(contact_force(p, xi, 0.0, vs).tangential, -p.mu * fn), kRounding);
  EXPECT_LE(relative_error(contact_force(p, xi, 0.0, -vs).tangential, p.mu * fn), kRounding);
}

TEST(ContactForce, CapUsesTheAbsoluteNormalForceWhenAttractive) {
  const ContactParams p;  // the default: no clamp
  const double xi = 1e-4, vn = 1.0;
  const double fn = 1e5 * std::pow(xi, 1.5) - 100.0;  // < 0
  const ContactForce f = contact_force(p, xi, vn, 10.0);
  EXPECT_LE(relative_error(f.tangential, -p.mu * std::fabs(fn)), kRounding);
}

// With damping off, F_n = -dU/d|r| = dU/dxi: a central difference of U(xi) = (2/5) k xi^{5/2}
// with step h = 1e-3 xi has truncation error U''' h^2 / 6.
TEST(ContactForce, NormalForceIsMinusTheEnergyGradient) {
  ContactParams p;
  p.gamma_n = 0.0;
  // U''' = (3/4) k xi^{-1/2}: relative truncation (h/xi)^2 / 8; rounding eps (2/5)(xi/h).
  constexpr double kDifferenceError = 0.125e-6 + 1e-12;
  for (double xi : {1e-5, 1e-4, 1e-3, 1e-2}) {
    const double h = 1e-3 * xi;
    const double dudxi = (contact_energy(p, xi + h) - contact_energy(p, xi - h)) / (2 * h);
    EXPECT_LE(relative_error(contact_force(p, xi, 0.0, 0.0).normal, dudxi), kDifferenceError)
        << "xi = " << xi;
  }
}

TEST(LeverArm, RadiusOrContactPoint) {
  EXPECT_EQ(lever_arm(LeverArm::kRadius, 0.5, 0.01), 0.5);
  EXPECT_EQ(lever_arm(LeverArm::kContactPoint, 0.5, 0.01), 0.495);
  EXPECT_EQ(torque_arm(LeverArm::kContactPoint, 0.5, 0.01), 0.495);
  EXPECT_EQ(lever_arm(LeverArm::kLammps, 0.5, 0.01), 0.5);     // LAMMPS: R in v_s,
  EXPECT_EQ(torque_arm(LeverArm::kLammps, 0.5, 0.01), 0.495);  // R - xi/2 in the torque
  EXPECT_EQ(lever_arm_from_string("lammps"), LeverArm::kLammps);
  EXPECT_THROW((void)lever_arm_from_string("centre"), std::invalid_argument);
}

}  // namespace
}  // namespace anomdiff::dem
