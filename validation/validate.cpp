#include "validation/validate.hpp"

#include <algorithm>

#include "validation/cases/dem_verification.hpp"
#include "validation/cases/nlde_claims_cases.hpp"
#include "validation/cases/nlde_printed_solution_case.hpp"
#include "validation/cases/nlde_verification.hpp"
#include "validation/cases/qgaussian_cases.hpp"
#include "validation/cases/stats_verification.hpp"

namespace anomdiff::validation {

void validate(const ValidationOptions& /*options*/) {}

Report run_validation(const ValidationOptions& options) {
  validate(options);
  Report report;
  report.mode = options.full ? "full" : "quick";
  for (Check& check : qgaussian_verification()) report.checks.push_back(std::move(check));
  for (Check& check : nlde_verification()) report.checks.push_back(std::move(check));
  const GammaTable gamma_table = nlde_gamma_table(options.full);
  for (Check& check : nlde_gamma_checks(gamma_table)) report.checks.push_back(std::move(check));
  for (Check& check : stats_verification(options.seed)) report.checks.push_back(std::move(check));
  for (Check& check : dem_verification()) report.checks.push_back(std::move(check));
  report.claims.push_back(claim_gamma_four_thirds_gives_q_three_halves());
  report.claims.push_back(claim_unit_variance_profile());
  report.claims.push_back(claim_printed_solution_solves_nlde());
  report.claims.push_back(claim_msd_scaling(gamma_table));
  report.claims.push_back(claim_tends_to_gaussian(options.full));
  std::sort(report.claims.begin(), report.claims.end(),
            [](const Claim& a, const Claim& b) { return a.id < b.id; });
  return report;
}

}  // namespace anomdiff::validation
