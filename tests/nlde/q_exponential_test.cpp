#include "nlde/q_exponential.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/errors.hpp"
#include "tests/testing/near.hpp"

namespace anomdiff::nlde {
namespace {

using testing::kEps;
using testing::relative_error;

TEST(QExp, IsTheOrdinaryExponentialAtQOne) {
  for (double x : {-30.0, -1.0, 0.0, 0.5, 3.0}) EXPECT_EQ(q_exp(1.0, x), std::exp(x));
}

TEST(QExp, MatchesThePowerFormAwayFromQOne) {
  // Reference: the definition [1 + (1-q) x]^(1/(1-q)) by std::pow; both sides round a few
  // operations, and exp/pow amplify the exponent's relative error by |log result| (<= 10 here).
  constexpr double kTol = 64 * kEps;
  for (double q : {-2.0, 0.0, 0.5, 1.5, 2.0, 2.9}) {
    for (double x : {-1.5, -0.7, -0.1, 0.0, 0.3}) {
      const double base = 1.0 + (1.0 - q) * x;
      if (base <= 0.0) continue;
      EXPECT_LE(relative_error(q_exp(q, x), std::pow(base, 1.0 / (1.0 - q))), kTol)
          << "q = " << q << ", x = " << x;
    }
  }
}

TEST(QExp, VanishesOutsideTheCompactSupportAndDivergesAtThePole) {
  EXPECT_EQ(q_exp(0.5, -2.0), 0.0);  // 1 + 0.5 * (-2) = 0
  EXPECT_EQ(q_exp(0.5, -5.0), 0.0);
  EXPECT_EQ(q_exp(1.5, 2.0), std::numeric_limits<double>::infinity());  // pole at 1/(q-1) = 2
}

TEST(QExp, IsContinuousAcrossQOne) {
  // e_q(x) = exp(x - (1-q) x^2/2 + O((1-q)^2)): the relative step from q = 1 is (1-q) x^2/2.
  for (double dq : {1e-9, -1e-9, 1e-4, -1e-4}) {
    for (double x : {-3.0, -1.0, 0.5}) {
      const double expected_step = std::abs(dq) * x * x / 2.0;
      const double step = relative_error(q_exp(1.0 + dq, x), std::exp(x));
      EXPECT_NEAR(step, expected_step, 1e-3 * expected_step + 16 * kEps) << dq << " " << x;
    }
  }
}

TEST(QLog, InvertsQExp) {
  constexpr double kTol = 64 * kEps;  // a round trip of exp/log1p and expm1/log, |y| <= 10
  for (double q : {-1.0, 0.3, 1.0, 1.0 + 1e-9, 1.7}) {
    for (double x : {-2.0, -0.4, 0.0, 0.2}) {
      const double y = q_exp(q, x);
      if (y == 0.0 || std::isinf(y)) continue;
      EXPECT_NEAR(q_log(q, y), x, kTol * (1.0 + std::abs(x))) << "q = " << q << ", x = " << x;
    }
  }
}

TEST(QLog, RejectsNegativeArgumentsNamingThem) {
  try {
    (void)q_log(1.5, -1.0);
    FAIL() << "q_log(1.5, -1) did not throw";
  } catch (const InvalidParameter& e) {
    EXPECT_EQ(e.name(), "x");
    EXPECT_EQ(e.value(), -1.0);
  }
}

}  // namespace
}  // namespace anomdiff::nlde
