// A number with its standard error, and the three-way decisions the silo claims are made of:
// an estimate is inside a band, outside it, or too uncertain to say, at about 95% (z = 2).
#pragma once

#include <limits>
#include <span>
#include <string>

#include "validation/verdict.hpp"

namespace anomdiff::validation {

struct Estimate {
  double value = std::numeric_limits<double>::quiet_NaN();
  double err = std::numeric_limits<double>::quiet_NaN();  // standard error
  int runs = 0;                                           // per-run values behind err (0: none)
  [[nodiscard]] bool known() const noexcept;
};

// The error bar of a quantity measured on the pooled tracks of several runs. Tracks within a
// run move together (collective rearrangements), so a fit's error that treats them as
// independent is too small; the runs are independent, so the standard error of the per-run
// values, sd/sqrt(runs), is honest but itself uncertain for few runs. We take the larger of
// the two; with fewer than two per-run values only the fit's error is available.
[[nodiscard]] Estimate combine(double pooled_value,
                               double pooled_err,
                               std::span<const double> per_run_values);

// The z of every decision below: two standard errors, about a 95% interval.
inline constexpr double kDecisionZ = 2.0;

enum class Band { kInside, kOutside, kUndecided };
// kInside: [v - z e, v + z e] within [low, high]; kOutside: it misses [low, high] entirely;
// kUndecided otherwise (or the estimate is unknown).
[[nodiscard]] Band in_band(const Estimate& e, double low, double high);
// kInside: v - z e > threshold; kOutside: v + z e < threshold; else kUndecided.
[[nodiscard]] Band above(const Estimate& e, double threshold);

// Several conditions that must all hold: kFails if any is kOutside, kHolds if all are kInside,
// else kInconclusive.
[[nodiscard]] Verdict all_of(std::span<const Band> conditions);

// "1.23 +- 0.04" with 3 significant digits (and "(n runs)" when the error is a scatter).
[[nodiscard]] std::string format_estimate(const Estimate& e);
[[nodiscard]] std::string format_number(double v);

}  // namespace anomdiff::validation
