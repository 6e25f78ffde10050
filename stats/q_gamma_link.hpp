// The test of the seed paper's link gamma = 2/(3 - q) between the MSD exponent and the
// entropic index of the displacement PDF (the NLDE's source solution, Eq. 12 with nu = 2 - q).
//
//   gamma_pred = 2/(3 - q),  sigma_pred = 2 sigma_q/(3 - q)^2     (first-order propagation)
//   z = (gamma - gamma_pred)/sqrt(sigma_gamma^2 + sigma_pred^2)
//   consistent  <=>  |z| <= z_{(1+level)/2}    (two-sided, normal)
// gamma and q come from the same tracks: with their correlation rho (from the same track
// resamples, stats/track_bootstrap.hpp), Var(gamma - gamma_pred) = sigma_gamma^2 +
// sigma_pred^2 - 2 rho sigma_gamma sigma_pred (gamma_pred increases with q). The verdict depends on
// which MSD kind, lag range and displacement lag were used: LinkTest carries them as `basis`. No
// verdict without errors: a gamma or q whose standard error is not finite and positive, or a q fit
// that ended at its search bound or did not converge (mark_undetermined), gives the verdict
// "undetermined" with the reason, and consistent = false.
#pragma once

#include <string>

namespace anomdiff::stats {

enum class LinkVerdict { kConsistent, kRejected, kUndetermined };
[[nodiscard]] const char* link_verdict_name(LinkVerdict v) noexcept;

struct LinkTest {
  double gamma = 0.0, gamma_err = 0.0;
  double q = 1.0, q_err = 0.0;
  double gamma_predicted = 1.0, gamma_predicted_err = 0.0;
  double gamma_q_correlation = 0.0;
  double z_score = 0.0;
  double level = 0.95;
  double critical_z = 1.959963984540054;
  bool consistent = true;  // verdict == kConsistent
  LinkVerdict verdict = LinkVerdict::kConsistent;
  std::string undetermined_reason;  // why no verdict (verdict == kUndetermined)
  std::string note;                 // e.g. infinite variance for q >= 5/3
  std::string basis;                // what the verdict rests on (filled in by the caller)
};

// Throws InvalidParameter for q >= 3, negative errors, level outside (0, 1) or a correlation
// outside [-1, 1].
[[nodiscard]] LinkTest test_q_gamma_link(double gamma,
                                         double gamma_err,
                                         double q,
                                         double q_err,
                                         double level = 0.95,
                                         double gamma_q_correlation = 0.0);

// Withdraws the verdict: undetermined, for `reason` (appended to any reason given before).
void mark_undetermined(LinkTest& t, const std::string& reason);

}  // namespace anomdiff::stats
