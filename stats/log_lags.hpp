// Log-spaced lags: the one generator behind fit's automatic lags, `--lags A:B` and the
// validation's MSD grids.
#pragma once

#include <vector>

namespace anomdiff::stats {

// round(lo (hi/lo)^(i/(count-1))) for i = 0 .. count-1, repeats dropped (short ranges give
// fewer than `count`); {hi} when count == 1; empty unless 1 <= lo <= hi and count >= 1.
[[nodiscard]] std::vector<long> log_spaced_lags(long lo, long hi, long count);

}  // namespace anomdiff::stats
