#include "nlde/q_maps.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/errors.hpp"

namespace anomdiff::nlde {
namespace {

TEST(QMaps, MatchTheSeedPaper) {
  EXPECT_EQ(nu_from_q(1.5), 0.5);
  EXPECT_EQ(q_from_nu(0.5), 1.5);
  // gamma = 4/3 gives q = 3/2 (seed paper, Sec. 4): 3 - 2/(4/3) = 3/2 exactly in binary?
  // 2/(4/3) rounds, so compare to a few ulps.
  EXPECT_NEAR(q_from_msd_exponent(4.0 / 3.0), 1.5, 4e-16);
  EXPECT_NEAR(msd_exponent_from_q(1.5), 4.0 / 3.0, 4e-16);
  EXPECT_EQ(student_t_dof_from_q(1.5), 3.0);  // q = 3/2 is Student-t with 3 dof
  EXPECT_EQ(student_t_dof_from_q(2.0), 1.0);  // q = 2 is Cauchy
}

TEST(QMaps, RoundTrip) {
  for (double q : {1.01, 1.2, 1.5, 2.0, 2.7}) {
    EXPECT_NEAR(q_from_student_t_dof(student_t_dof_from_q(q)), q, 8e-15 * q);
  }
  for (double q : {-3.0, 0.0, 0.9, 1.0, 1.6, 2.9}) {
    EXPECT_NEAR(q_from_nu(nu_from_q(q)), q, 1e-15);
    EXPECT_NEAR(q_from_msd_exponent(msd_exponent_from_q(q)), q, 1e-14);
  }
  EXPECT_EQ(q_from_student_t_dof(std::numeric_limits<double>::infinity()), 1.0);
}

TEST(QMaps, RejectOutOfDomainArguments) {
  EXPECT_THROW((void)nu_from_q(3.0), InvalidParameter);
  EXPECT_THROW((void)nu_from_q(std::nan("")), InvalidParameter);
  EXPECT_THROW((void)student_t_dof_from_q(1.0), InvalidParameter);
  EXPECT_THROW((void)q_from_student_t_dof(0.0), InvalidParameter);
  EXPECT_THROW((void)q_from_msd_exponent(-1.0), InvalidParameter);
  EXPECT_THROW((void)q_from_nu(-1.0), InvalidParameter);
  EXPECT_THROW((void)beta_shape_from_q(1.0), InvalidParameter);
  EXPECT_THROW((void)beta_shape_from_q(std::nan("")), InvalidParameter);
}

// q < 1: (1 + sqrt(1 - q) u)/2 ~ Beta(a, a), a = (2 - q)/(1 - q); q = 0 is the semicircle's
// relative, a = 2, and a grows without bound as q -> 1 (the Gaussian limit).
TEST(QMaps, BetaShapeOfACompactQGaussian) {
  EXPECT_EQ(beta_shape_from_q(0.0), 2.0);
  EXPECT_EQ(beta_shape_from_q(-1.0), 1.5);
  EXPECT_GT(beta_shape_from_q(0.999), 1000.0);
}

}  // namespace
}  // namespace anomdiff::nlde
