#include "tests/testing/near.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace anomdiff::testing {
namespace {

TEST(RelativeError, IsZeroForEqualValuesAndPositiveOtherwise) {
  EXPECT_EQ(relative_error(2.0, 2.0), 0.0);
  EXPECT_NEAR(relative_error(2.2, 2.0), 0.1, 1e-15);  // 2.2 - 2.0 rounds
  EXPECT_NEAR(relative_error(1.8, 2.0), 0.1, 1e-15);
  EXPECT_EQ(relative_error(1e-3, 0.0), 1e-3);  // absolute at a zero reference
}

TEST(RelativeError, RejectsNanAndMismatchedInfinities) {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(relative_error(nan, 1.0), inf);
  EXPECT_EQ(relative_error(1.0, nan), inf);
  EXPECT_EQ(relative_error(inf, -inf), inf);
  EXPECT_EQ(relative_error(inf, 1.0), inf);
  EXPECT_EQ(relative_error(inf, inf), 0.0);
}

TEST(DigitsOfAgreement, CountsDigitsAndIsCapped) {
  EXPECT_NEAR(digits_of_agreement(1.001, 1.0), 3.0, 1e-9);
  EXPECT_EQ(digits_of_agreement(1.0, 1.0, 11.0), 11.0);
  EXPECT_EQ(digits_of_agreement(5.0, 1.0), 0.0);
}

}  // namespace
}  // namespace anomdiff::testing
