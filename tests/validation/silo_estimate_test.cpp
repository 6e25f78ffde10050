#include "validation/cases/silo_estimate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace anomdiff::validation {
namespace {

constexpr double kRounding = 1e-12;  // a few ulps of the O(1) numbers below

Estimate make(double v, double e) {
  Estimate x;
  x.value = v;
  x.err = e;
  return x;
}

TEST(Combine, TakesTheLargerOfFitErrorAndRunScatter) {
  const std::vector<double> runs = {1.0, 2.0};  // sd = 1/sqrt(2), se = 0.5
  const Estimate wide = combine(1.5, 0.1, runs);
  EXPECT_NEAR(wide.err, 0.5, kRounding);
  EXPECT_EQ(wide.runs, 2);
  const Estimate narrow = combine(1.5, 0.9, runs);
  EXPECT_NEAR(narrow.err, 0.9, kRounding);
  const std::vector<double> one = {1.0};
  EXPECT_NEAR(combine(1.5, 0.2, one).err, 0.2, kRounding);  // one run: no scatter
  EXPECT_TRUE(std::isnan(combine(1.5, std::nan(""), one).err));
  const std::vector<double> with_nan = {1.0, std::nan(""), 2.0};
  EXPECT_EQ(combine(1.5, 0.0, with_nan).runs, 2);  // NaN runs are skipped
}

TEST(Band, InsideOutsideUndecided) {
  EXPECT_EQ(in_band(make(2.2, 0.05), 2.0, 2.4), Band::kInside);
  EXPECT_EQ(in_band(make(2.2, 0.15), 2.0, 2.4), Band::kUndecided);  // interval too wide
  EXPECT_EQ(in_band(make(3.0, 0.2), 2.0, 2.4), Band::kOutside);
  EXPECT_EQ(in_band(make(3.0, 0.4), 2.0, 2.4), Band::kUndecided);  // reaches the band
  EXPECT_EQ(in_band(Estimate{}, 2.0, 2.4), Band::kUndecided);
  EXPECT_EQ(above(make(1.5, 0.1), 1.0), Band::kInside);
  EXPECT_EQ(above(make(0.5, 0.1), 1.0), Band::kOutside);
  EXPECT_EQ(above(make(1.1, 0.1), 1.0), Band::kUndecided);
}

TEST(AllOf, FailsOnAnyOutsideHoldsOnlyWhenAllInside) {
  const std::vector<Band> holds = {Band::kInside, Band::kInside};
  const std::vector<Band> undecided = {Band::kInside, Band::kUndecided};
  const std::vector<Band> fails = {Band::kUndecided, Band::kOutside};
  EXPECT_EQ(all_of(holds), Verdict::kHolds);
  EXPECT_EQ(all_of(undecided), Verdict::kInconclusive);
  EXPECT_EQ(all_of(fails), Verdict::kFails);
  EXPECT_EQ(all_of(std::vector<Band>{}), Verdict::kInconclusive);
}

}  // namespace
}  // namespace anomdiff::validation
