#include "dem/flow_intermittency.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>

namespace anomdiff::dem {

long FlowBins::count() const noexcept {
  return std::max(1L, static_cast<long>(std::ceil(t_end / bin - 1e-9)));
}

long FlowBins::bin_of(double t) const noexcept {
  return std::max(0L, std::min(count() - 1, static_cast<long>((t - 1e-12) / bin)));
}

double FlowBins::end(long b) const noexcept {
  return std::min(t_end, static_cast<double>(b + 1) * bin);
}

namespace {

[[noreturn]] void bad_line(const std::filesystem::path& file, long line, const std::string& why) {
  throw std::invalid_argument(file.string() + ":" + std::to_string(line) + ": " + why);
}

void require(bool ok, const char* name, double value, const char* rule) {
  if (ok) return;
  char msg[160];
  std::snprintf(msg, sizeof msg, "flow_intermittency: %s = %.17g: %s", name, value, rule);
  throw std::invalid_argument(msg);
}

}  // namespace

std::vector<double> read_exit_times(const std::filesystem::path& exits_csv) {
  std::ifstream in(exits_csv);
  if (!in) throw std::invalid_argument(exits_csv.string() + ": cannot open");
  std::string line;
  if (!std::getline(in, line) || line != "t,id") bad_line(exits_csv, 1, "expected the header t,id");
  std::vector<double> times;
  long number = 1;
  while (std::getline(in, line)) {
    ++number;
    double t = 0.0;
    long long id = 0;
    char tail = 0;
    if (std::sscanf(line.c_str(), "%lf,%lld%c", &t, &id, &tail) != 2 || !std::isfinite(t)) {
      bad_line(exits_csv, number, "expected t,id (a number and an integer), got '" + line + "'");
    }
    if (!times.empty() && t < times.back()) {
      bad_line(exits_csv, number, "exit times must not decrease");
    }
    times.push_back(t);
  }
  return times;
}

Intermittency flow_intermittency(
    std::span<const double> exit_times, double t0, double t1, double bin, double pause) {
  require(std::isfinite(t0), "t0", t0, "must be finite");
  require(std::isfinite(t1) && t1 > t0, "t1", t1, "must be finite and > t0");
  require(std::isfinite(bin) && bin > 0.0, "bin", bin, "must be finite and > 0");
  require(std::isfinite(pause) && pause > 0.0, "pause", pause, "must be finite and > 0");
  const double span = t1 - t0;
  const auto first = std::lower_bound(exit_times.begin(), exit_times.end(), t0);
  const auto last = std::lower_bound(first, exit_times.end(), t1);
  const std::span<const double> e(first, last);

  Intermittency r;
  r.exits = static_cast<long>(e.size());
  r.rate = static_cast<double>(r.exits) / span;
  r.bin = bin;
  r.pause = pause;

  // Gaps, with the boundary gaps for longest_gap and the pauses.
  double paused = 0.0;
  auto gap = [&](double g) {
    r.longest_gap = std::max(r.longest_gap, g);
    if (g > pause) {
      ++r.pauses;
      paused += g;
    }
  };
  if (e.empty()) {
    gap(span);
  } else {
    gap(e.front() - t0);
    for (std::size_t k = 1; k < e.size(); ++k) gap(e[k] - e[k - 1]);
    gap(t1 - e.back());
    if (e.size() >= 2) r.mean_gap = (e.back() - e.front()) / static_cast<double>(e.size() - 1);
  }
  r.paused_fraction = paused / span;

  // Counts in whole bins; the bin index of t is floor((t - t0)/bin).
  constexpr double kBinRounding = 1e-9;  // a span of exactly M bins is M bins, not M - 1
  r.bins = static_cast<long>(std::floor(span / bin + kBinRounding));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (r.bins < 2) {
    r.fano_factor = r.fano_factor_err = nan;
    return r;
  }
  std::vector<double> counts(static_cast<std::size_t>(r.bins), 0.0);
  for (double t : e) {
    const auto b = static_cast<long>(std::floor((t - t0) / bin));
    if (b < r.bins) counts[static_cast<std::size_t>(b)] += 1.0;
  }
  const double M = static_cast<double>(r.bins);
  double mean = 0.0;
  for (double c : counts) mean += c;
  mean /= M;
  if (!(mean > 0.0)) {
    r.fano_factor = r.fano_factor_err = nan;
    return r;
  }
  double m2 = 0.0, m3 = 0.0, m4 = 0.0;  // central moments (1/M)
  for (double c : counts) {
    const double d = c - mean;
    m2 += d * d;
    m3 += d * d * d;
    m4 += d * d * d * d;
  }
  m2 /= M;
  m3 /= M;
  m4 /= M;
  const double s2 = m2 * M / (M - 1.0);
  r.fano_factor = s2 / mean;
  // Delta method (header): Var s^2 = [mu4 - sigma^4 (M-3)/(M-1)]/M, Var m = sigma^2/M,
  // Cov(s^2, m) = mu3/M, for F = s^2/m.
  const double var_s2 = std::max(0.0, (m4 - s2 * s2 * (M - 3.0) / (M - 1.0)) / M);
  const double var = var_s2 / (mean * mean) + s2 * s2 * (s2 / M) / std::pow(mean, 4) -
                     2.0 * s2 * (m3 / M) / std::pow(mean, 3);
  r.fano_factor_err = std::sqrt(std::max(0.0, var));
  return r;
}

}  // namespace anomdiff::dem
