// Displacements at a lag and their histograms (seed paper figs. 2, 3 and 5: PDFs of the
// displacements normalised by their standard deviation, in semi-log axes).
#pragma once

#include <span>
#include <vector>

#include "stats/msd.hpp"
#include "stats/trajectory.hpp"

namespace anomdiff::stats {

// aging:          x(t_ref + lag) - x(t_ref), one per track present at both frames;
// time-averaged:  every x(k + lag) - x(k) of every track (overlapping windows, so neighbouring
//                 values are correlated: fine for the PDF's shape, but the q fit's standard
//                 error then assumes more independent data than there are; prefer aging or
//                 lag-spaced sampling for error bars).
[[nodiscard]] std::vector<double> displacements(const TrackSet& tracks,
                                                Axis axis,
                                                const MsdOptions& msd,
                                                long lag);
// The same into `out` (its contents replaced, its capacity kept): a caller that takes the
// displacements of both axes in turn touches the memory of one array only once (a fresh page
// costs microseconds on a virtual machine).
void displacements(
    const TrackSet& tracks, Axis axis, const MsdOptions& msd, long lag, std::vector<double>& out);

// (v - mean)/sd with the sample sd (n - 1). Throws InvalidParameter for < 2 values or sd = 0.
[[nodiscard]] std::vector<double> normalise_by_sd(std::span<const double> v);
// The same in v's own storage (the same digits): no second array of 10^5-10^6 values.
[[nodiscard]] std::vector<double> normalise_by_sd(std::vector<double>&& v);

struct Histogram {
  bool logarithmic = false;    // bins of |u|, log-spaced
  std::vector<double> edges;   // bins + 1
  std::vector<double> centre;  // arithmetic (linear) or geometric (log) centre
  std::vector<long> counts;
  std::vector<double> density;      // count / (n width) (log bins: / (2 n width), the density of u
                                    // at +-|u| for a symmetric law)
  std::vector<double> density_err;  // Poisson: sqrt(count) / (n width) (same factor)
  long total = 0;                   // n, including values outside the range
};

// `bins` equal bins on [lo, hi]. Throws InvalidParameter for bins < 1 or hi <= lo.
[[nodiscard]] Histogram linear_histogram(std::span<const double> v, int bins, double lo, double hi);
// `bins` log-spaced bins of |v| on [lo, hi], 0 < lo < hi.
[[nodiscard]] Histogram log_histogram(std::span<const double> v, int bins, double lo, double hi);

}  // namespace anomdiff::stats
