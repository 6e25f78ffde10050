// Displacement statistics of the grains that START inside the trajectory window.
//
// A silo run writes the grains inside a fixed window and, with follow_time > 0, keeps writing
// each grain for follow_time after it left (dem/params.hpp OutputParams::follow_time). Counting
// only pairs of samples that are both inside the window (the window-only tracks of earlier runs)
// keeps, at long lags, only the grains that lag behind the flow: the fast ones have left
// (survivor bias). Here a displacement over a lag L starts at a sample inside the window and ends
// wherever the grain is L later, inside or not; the start condition alone selects the sample, so
// it is unbiased as long as the grain is still written at the end. What is lost is reported: the
// survival of a lag is the share of the starts whose end is in the data among those whose end
// lies inside the run (a grain leaves the data when it exits through the outlet, or when
// follow_time has run out).
//
// The mean flow is removed in one of three readings (docs/validation.md "mean-flow removal"):
//   kStripVelocity  the tracks given were re-integrated without the mean one-frame velocity of
//                   their x strip (remove_flow_profile): displacement = removed(k+L) - removed(k);
//   kWindowMean     the tracks given were re-integrated without one mean velocity (the window's);
//   kPerLagStrip    the raw displacement minus the mean raw displacement over the same lag of
//                   the starts in the same x strip (strip of the start), i.e. the conditional
//                   variance: the mean flow removed at each lag, which is right for a flow that
//                   accelerates or changes along the path (the early regime, followed grains).
#pragma once

#include <cstddef>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "stats/msd.hpp"
#include "stats/trajectory.hpp"
#include "validation/cases/silo_tracks.hpp"

namespace anomdiff::validation {

enum class FlowRemoval { kStripVelocity, kWindowMean, kPerLagStrip };
inline constexpr FlowRemoval kFlowRemovals[] = {
    FlowRemoval::kStripVelocity, FlowRemoval::kWindowMean, FlowRemoval::kPerLagStrip};
[[nodiscard]] const char* flow_removal_name(FlowRemoval removal) noexcept;

// Which samples start a displacement: frames first, first + stride, ... <= last of the frame
// grid, where the raw position lies inside `window`. window_only: a pair counts only when every
// sample between start and end is inside too (the window-only tracks, kept to measure their
// survivor bias).
struct StartSelection {
  WindowBox window;
  long first = 0, last = 0, stride = 1;
  double strip = 2.0;  // [d] x strips of kPerLagStrip
  bool window_only = false;
};

struct WindowStartCurve {
  stats::MsdCurve curve;         // lags as given; msd, pairs, mean_displacement (signed)
  std::vector<double> survival;  // pairs / starts whose end lies inside the run
};

// The sums behind window_start_msd, to pool runs without holding them all: add() each run (the
// per-lag strip means are then the pooled ones), curve() at the end.
class WindowStartSums {
 public:
  WindowStartSums(stats::Axis axis,
                  FlowRemoval removal,
                  std::vector<long> lags,
                  const StartSelection& starts);
  void add(const stats::TrackSet& raw, const stats::TrackSet& removed);
  void add(const WindowStartSums& other);
  // Throws InvalidParameter when no pair was added.
  [[nodiscard]] WindowStartCurve curve(double frame_dt) const;

 private:
  struct Sums {
    double n = 0.0, sum = 0.0, sum_sq = 0.0;
  };
  stats::Axis axis_;
  FlowRemoval removal_;
  std::vector<long> lags_;
  StartSelection starts_;
  std::map<long, std::vector<Sums>> strips_;  // per strip of the start (one for no strips)
  std::vector<double> eligible_;
  std::vector<std::size_t> run_end_;  // reused buffer
};

// `raw` and `removed` have the same tracks and frames (removed = raw re-integrated without a
// mean flow, or raw itself for kPerLagStrip). Lags in frames, increasing, >= 1. Throws
// InvalidParameter for mismatched sets, a lag < 1, or no pair at all.
[[nodiscard]] WindowStartCurve window_start_msd(const stats::TrackSet& raw,
                                                const stats::TrackSet& removed,
                                                stats::Axis axis,
                                                FlowRemoval removal,
                                                const StartSelection& starts,
                                                std::span<const long> lags);

// The displacements over one lag of the same starts (for the PDFs), the strip mean removed for
// kPerLagStrip. window_only is ignored.
[[nodiscard]] std::vector<double> window_start_displacements(const stats::TrackSet& raw,
                                                             const stats::TrackSet& removed,
                                                             stats::Axis axis,
                                                             FlowRemoval removal,
                                                             const StartSelection& starts,
                                                             long lag);

// Re-integrates every track without the mean one-frame velocity (both components) of the steps
// that start inside `window`: the kWindowMean reading. Throws InvalidParameter when no step
// starts inside.
void remove_window_mean(stats::TrackSet& tracks, const WindowBox& window);

// The per-lag reading for displacements from one reference frame (the aging MSD from the
// opening): every track present at `reference` gets, at each later frame k, the mean
// displacement x(k) - x(reference) of the tracks of its cell (cell x cell square holding its
// position at `reference`) present at k subtracted, so that stats' aging <dx^2> of the result is
// the per-lag conditional variance (up to the factor (n-1)/n of a cell of n grains). Cells, not
// x strips: after the opening the flow accelerates first near the outlet, so grains of one strip
// at different heights move apart on average and a strip's mean would leave that in the
// variance. Tracks absent at `reference` are dropped; the others keep their order. Throws
// InvalidParameter for cell <= 0.
[[nodiscard]] stats::TrackSet remove_mean_displacement_per_lag(const stats::TrackSet& tracks,
                                                               long reference,
                                                               double cell);

}  // namespace anomdiff::validation
