#include "stats/log_lags.hpp"

#include <cmath>

namespace anomdiff::stats {

std::vector<long> log_spaced_lags(long lo, long hi, long count) {
  std::vector<long> lags;
  if (lo < 1 || hi < lo || count < 1) return lags;
  for (long i = 0; i < count; ++i) {
    const double f = count == 1 ? 1.0 : static_cast<double>(i) / static_cast<double>(count - 1);
    const long lag = std::lround(static_cast<double>(lo) *
                                 std::pow(static_cast<double>(hi) / static_cast<double>(lo), f));
    if (lags.empty() || lag > lags.back()) lags.push_back(lag);
  }
  return lags;
}

}  // namespace anomdiff::stats
