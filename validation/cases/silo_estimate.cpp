#include "validation/cases/silo_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace anomdiff::validation {

bool Estimate::known() const noexcept { return std::isfinite(value) && std::isfinite(err); }

Estimate combine(double pooled_value, double pooled_err, std::span<const double> per_run_values) {
  Estimate e;
  e.value = pooled_value;
  e.err = pooled_err;
  int n = 0;
  double sum = 0.0, sum_sq = 0.0;
  for (double v : per_run_values) {
    if (!std::isfinite(v)) continue;
    ++n;
    sum += v;
    sum_sq += v * v;
  }
  if (n >= 2) {
    const double mean = sum / n;
    const double var = std::max(0.0, (sum_sq - n * mean * mean) / (n - 1));
    const double scatter = std::sqrt(var / n);
    e.runs = n;
    e.err = std::isfinite(pooled_err) ? std::max(pooled_err, scatter) : scatter;
  }
  return e;
}

Band in_band(const Estimate& e, double low, double high) {
  if (!e.known()) return Band::kUndecided;
  const double lo = e.value - kDecisionZ * e.err, hi = e.value + kDecisionZ * e.err;
  if (lo >= low && hi <= high) return Band::kInside;
  if (hi < low || lo > high) return Band::kOutside;
  return Band::kUndecided;
}

Band above(const Estimate& e, double threshold) {
  if (!e.known()) return Band::kUndecided;
  if (e.value - kDecisionZ * e.err > threshold) return Band::kInside;
  if (e.value + kDecisionZ * e.err < threshold) return Band::kOutside;
  return Band::kUndecided;
}

Verdict all_of(std::span<const Band> conditions) {
  bool all_inside = !conditions.empty();
  for (Band b : conditions) {
    if (b == Band::kOutside) return Verdict::kFails;
    if (b != Band::kInside) all_inside = false;
  }
  return all_inside ? Verdict::kHolds : Verdict::kInconclusive;
}

std::string format_number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", v);
  return buffer;
}

std::string format_estimate(const Estimate& e) {
  if (!std::isfinite(e.value)) return "n/a";
  std::string s = format_number(e.value);
  if (std::isfinite(e.err)) s += " +- " + format_number(e.err);
  if (e.runs >= 2) s += " (" + std::to_string(e.runs) + " runs)";
  return s;
}

}  // namespace anomdiff::validation
