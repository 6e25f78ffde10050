#include "stats/q_gamma_link.hpp"

#include <algorithm>
#include <boost/math/distributions/normal.hpp>
#include <cmath>

#include "core/errors.hpp"
#include "nlde/q_maps.hpp"

namespace anomdiff::stats {

const char* link_verdict_name(LinkVerdict v) noexcept {
  switch (v) {
    case LinkVerdict::kConsistent:
      return "consistent";
    case LinkVerdict::kRejected:
      return "rejected";
    case LinkVerdict::kUndetermined:
      return "undetermined";
  }
  return "undetermined";
}

void mark_undetermined(LinkTest& t, const std::string& reason) {
  t.undetermined_reason += (t.undetermined_reason.empty() ? "" : "; ") + reason;
  t.verdict = LinkVerdict::kUndetermined;
  t.consistent = false;
}

LinkTest test_q_gamma_link(double gamma,
                           double gamma_err,
                           double q,
                           double q_err,
                           double level,
                           double gamma_q_correlation) {
  require_finite("test_q_gamma_link", "gamma", gamma);
  if (!(gamma_err >= 0.0))
    throw InvalidParameter("test_q_gamma_link", "gamma_err", gamma_err, "must be >= 0");
  if (!(q_err >= 0.0)) throw InvalidParameter("test_q_gamma_link", "q_err", q_err, "must be >= 0");
  if (!(level > 0.0 && level < 1.0))
    throw InvalidParameter("test_q_gamma_link", "level", level, "must be in (0, 1)");
  if (!(gamma_q_correlation >= -1.0 && gamma_q_correlation <= 1.0)) {
    throw InvalidParameter("test_q_gamma_link", "gamma_q_correlation", gamma_q_correlation,
                           "must be in [-1, 1]");
  }
  LinkTest t;
  t.gamma_q_correlation = gamma_q_correlation;
  t.gamma = gamma;
  t.gamma_err = gamma_err;
  t.q = q;
  t.q_err = q_err;
  t.level = level;
  t.gamma_predicted = nlde::msd_exponent_from_q(q);  // throws for q >= 3
  t.gamma_predicted_err = 2.0 * q_err / ((3.0 - q) * (3.0 - q));
  const double variance = gamma_err * gamma_err + t.gamma_predicted_err * t.gamma_predicted_err -
                          2.0 * gamma_q_correlation * gamma_err * t.gamma_predicted_err;
  const double sigma = std::sqrt(std::max(variance, 0.0));
  t.z_score =
      sigma > 0.0
          ? (gamma - t.gamma_predicted) / sigma
          : (gamma == t.gamma_predicted ? 0.0 : std::copysign(INFINITY, gamma - t.gamma_predicted));
  t.critical_z = boost::math::quantile(boost::math::normal(), 0.5 + 0.5 * level);
  t.consistent = std::abs(t.z_score) <= t.critical_z;
  t.verdict = t.consistent ? LinkVerdict::kConsistent : LinkVerdict::kRejected;
  // An error of 0 or infinity (no estimate) would make z = +-inf or 0: no test was possible.
  const auto usable = [](double e) { return std::isfinite(e) && e > 0.0; };
  if (!usable(gamma_err)) mark_undetermined(t, "gamma has no finite, positive standard error");
  if (!usable(q_err)) mark_undetermined(t, "q has no finite, positive standard error");
  if (q >= 5.0 / 3.0) {
    t.note =
        "q >= 5/3: the fitted law has infinite variance, while gamma = 2/(3-q) is derived for the "
        "NLDE's finite-variance source solution";
  }
  return t;
}

}  // namespace anomdiff::stats
