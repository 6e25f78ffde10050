#include "stats/displacement_pdf.hpp"

#include <gtest/gtest.h>

#include <span>
#include <utility>
#include <vector>

#include "core/errors.hpp"

namespace anomdiff::stats {
namespace {

// Tracks of unequal lengths starting at different frames, so that the aging kind skips some.
TrackSet ragged_tracks() {
  TrackSet set;
  set.n_frames = 40;
  for (int i = 0; i < 12; ++i) {
    Track t;
    t.id = i;
    t.first_frame = i % 3;
    const int n = 10 + 3 * i;
    for (int k = 0; k < n; ++k) {
      t.x.push_back(0.5 * i + 0.01 * k * k - 0.3 * (k % 5));
      t.y.push_back(-0.2 * i + 0.07 * k + 0.11 * (k % 7));
    }
    set.tracks.push_back(t);
  }
  return set;
}

TEST(Displacements, IntoAReusedArrayAreTheReturnedOnesInItsOwnStorage) {
  const TrackSet set = ragged_tracks();
  for (const MsdKind kind : {MsdKind::kAging, MsdKind::kTimeAveraged}) {
    MsdOptions msd;
    msd.kind = kind;
    std::vector<double> out;
    // The largest set first: the later calls then need no new storage.
    displacements(set, Axis::kX, msd, 1, out);
    const double* storage = out.data();
    for (const Axis axis : kAxes) {
      for (const long lag : {3L, 1L, 7L}) {
        displacements(set, axis, msd, lag, out);
        EXPECT_EQ(out, displacements(set, axis, msd, lag)) << msd_kind_name(kind) << " lag " << lag;
        EXPECT_EQ(out.data(), storage) << msd_kind_name(kind) << " lag " << lag;
      }
    }
  }
}

TEST(NormaliseBySd, InPlaceGivesTheCopysDigitsInTheSameStorage) {
  std::vector<double> v;
  for (int i = 0; i < 1001; ++i) v.push_back(1e3 + 0.37 * i - 1e-3 * i * i + (i % 9) * 0.123);
  const std::vector<double> copy = normalise_by_sd(std::span<const double>(v));
  const double* storage = v.data();
  const std::vector<double> in_place = normalise_by_sd(std::move(v));
  EXPECT_EQ(in_place, copy);  // bit for bit: the same operations in the same order
  EXPECT_EQ(in_place.data(), storage);
  EXPECT_THROW((void)normalise_by_sd(std::vector<double>{1.0}), InvalidParameter);
  EXPECT_THROW((void)normalise_by_sd(std::vector<double>(5, 2.0)), InvalidParameter);
}

}  // namespace
}  // namespace anomdiff::stats
