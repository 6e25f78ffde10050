// Two fits of one axis that must agree to the bit (one read or two, in turn or side by side):
// every result the report and the JSON give, compared exactly.
#pragma once

#include <gtest/gtest.h>

#include "stats/fit_analysis.hpp"

namespace anomdiff::stats {

inline void expect_same_axis(const AxisAnalysis& a, const AxisAnalysis& b) {
  EXPECT_EQ(a.axis, b.axis);
  EXPECT_EQ(a.msd.msd, b.msd.msd);
  EXPECT_EQ(a.msd.pairs, b.msd.pairs);
  EXPECT_EQ(a.mean_flow_displacement, b.mean_flow_displacement);
  EXPECT_EQ(a.exponent.lags, b.exponent.lags);
  EXPECT_EQ(a.exponent.gamma, b.exponent.gamma);
  EXPECT_EQ(a.exponent.gamma_err, b.exponent.gamma_err);
  EXPECT_EQ(a.fitted_msd, b.fitted_msd);
  EXPECT_EQ(a.displacement_count, b.displacement_count);
  EXPECT_EQ(a.displacement_sd, b.displacement_sd);
  EXPECT_EQ(a.q_fit.q, b.q_fit.q);
  EXPECT_EQ(a.q_fit.q_err, b.q_fit.q_err);
  EXPECT_EQ(a.q_fit.ks.statistic, b.q_fit.ks.statistic);
  EXPECT_EQ(a.q_fit.ad.statistic, b.q_fit.ad.statistic);
  EXPECT_EQ(a.histogram_fit.q, b.histogram_fit.q);
  EXPECT_EQ(a.bootstrap.gamma_err, b.bootstrap.gamma_err);
  EXPECT_EQ(a.bootstrap.q_err, b.bootstrap.q_err);
  EXPECT_EQ(a.bootstrap.gamma_q_correlation, b.bootstrap.gamma_q_correlation);
  EXPECT_EQ(a.gamma_err, b.gamma_err);
  EXPECT_EQ(a.q_err, b.q_err);
  EXPECT_EQ(a.link.z_score, b.link.z_score);
  EXPECT_EQ(a.link.consistent, b.link.consistent);
  EXPECT_EQ(a.link.undetermined_reason, b.link.undetermined_reason);
}

}  // namespace anomdiff::stats
