// Neighbour finding in O(N): a cell list bins the grains, then a Verlet list with a skin keeps,
// for each mobile grain i, the mobile grains j != i and the wall grains within
// R_i + R_j + skin. The list stays valid until some grain has moved more than skin/2 since the
// build (two grains approaching each other then close at most the whole skin).
//
// Each grain's list is *full* (both i->j and j->i are stored) and sorted by index. Besides it,
// the build makes the *half* list of the same pairs, i < j, ordered by (i, j), and for every
// entry of the full list the index of its pair in the half list: the force loop evaluates each
// pair once (dem/forces.cpp) and then gathers, for each grain, the pair results in the order of
// its full list. So there are no write conflicts between threads, and the sum does not depend
// on when the list was built (docs/dem.md "Determinism").
#pragma once

#include <algorithm>
#include <cstddef>
#include <limits>
#include <span>
#include <utility>
#include <vector>

#include "dem/particles.hpp"

namespace anomdiff::dem {

class NeighborList {
 public:
  explicit NeighborList(double skin = 0.25);

  void build(const Particles& p, const WallGrains& w);
  // True when the largest displacement since the last build exceeds skin/2, when the number of
  // grains changed, or before the first build.
  [[nodiscard]] bool needs_rebuild(const Particles& p) const;
  // The same test with the largest squared displacement since the build already known (the
  // drift computes it, dem/integrator.hpp): no pass over the grains.
  [[nodiscard]] bool needs_rebuild(std::size_t grains, double max_displacement2) const noexcept {
    return !valid_ || grains != built_size_ || max_displacement2 > 0.25 * skin_ * skin_;
  }
  // The positions at the last build (empty before the first).
  [[nodiscard]] std::span<const double> built_x() const noexcept { return x0_; }
  [[nodiscard]] std::span<const double> built_y() const noexcept { return y0_; }
  // Forces a rebuild at the next needs_rebuild() (the walls changed).
  void invalidate() noexcept { valid_ = false; }

  [[nodiscard]] std::span<const int> mobile_neighbors(std::size_t i) const noexcept {
    return {mobile_.data() + i * mobile_cap_, static_cast<std::size_t>(mobile_count_[i])};
  }
  [[nodiscard]] std::span<const int> wall_neighbors(std::size_t i) const noexcept {
    return {wall_.data() + i * wall_cap_, static_cast<std::size_t>(wall_count_[i])};
  }
  // The half list: pair k joins pair_first(k) < pair_second(k); pairs ordered by (first, second).
  [[nodiscard]] std::size_t pair_count() const noexcept { return pair_i_.size(); }
  [[nodiscard]] std::span<const int> pair_first() const noexcept { return pair_i_; }
  [[nodiscard]] std::span<const int> pair_second() const noexcept { return pair_j_; }
  // For entry m of mobile_neighbors(i): the index k of the pair {i, mobile_neighbors(i)[m]}.
  [[nodiscard]] std::span<const int> mobile_pair_index(std::size_t i) const noexcept {
    return {pair_index_.data() + i * mobile_cap_, static_cast<std::size_t>(mobile_count_[i])};
  }
  // The number of entries of mobile_neighbors(i) below i (they come first: the list is sorted).
  [[nodiscard]] int lower_count(std::size_t i) const noexcept { return lower_count_[i]; }
  // The grain-wall pairs: pair k joins mobile grain wall_pair_grain(k) and wall grain
  // wall_pair_wall(k), ordered by grain, then as in wall_neighbors(grain) (ascending); the
  // force loop evaluates them at vector width like the mobile pairs.
  [[nodiscard]] std::size_t wall_pair_count() const noexcept { return wall_pair_i_.size(); }
  [[nodiscard]] std::span<const int> wall_pair_grain() const noexcept { return wall_pair_i_; }
  [[nodiscard]] std::span<const int> wall_pair_wall() const noexcept { return wall_pair_j_; }
  // Grain i's wall pairs, [begin, end).
  [[nodiscard]] std::pair<std::size_t, std::size_t> wall_pairs_of(std::size_t i) const noexcept {
    return {static_cast<std::size_t>(wall_pair_start_[i]),
            static_cast<std::size_t>(wall_pair_start_[i + 1])};
  }
  // The pairs {j, i} of grain i's neighbours j < i (the first lower_count(i) entries of
  // mobile_pair_index(i)), packed one grain after another: what the force loop's sums read,
  // a fifth of the rows of mobile_pair_index in memory.
  [[nodiscard]] std::span<const int> lower_pairs_of(std::size_t i) const noexcept {
    return {lower_pair_.data() + lower_start_[i], static_cast<std::size_t>(lower_count_[i])};
  }
  // The half list's pairs whose first grain is i, [begin, end): i's entries of
  // mobile_neighbors(i) above i, in their order.
  [[nodiscard]] std::pair<std::size_t, std::size_t> pairs_of(std::size_t i) const noexcept {
    return {static_cast<std::size_t>(pair_start_[i]), static_cast<std::size_t>(pair_start_[i + 1])};
  }
  // The half list's pairs whose first grain is below i, and the wall pairs of the grains below
  // i (0 <= i <= the grains of the build): where grain i's pairs begin, and where the pairs of
  // grains [0, i) end.
  [[nodiscard]] std::size_t pairs_below(std::size_t i) const noexcept {
    return static_cast<std::size_t>(pair_start_[i]);
  }
  [[nodiscard]] std::size_t wall_pairs_below(std::size_t i) const noexcept {
    return static_cast<std::size_t>(wall_pair_start_[i]);
  }

  [[nodiscard]] double skin() const noexcept { return skin_; }
  // The radius every mobile grain had at the build, or NaN when they differ (or none). The
  // list is valid only while the grains' radii are those of its build (its cutoffs are
  // R_i + R_j + skin), so this holds as long as the list does.
  [[nodiscard]] double common_radius() const noexcept { return common_radius_; }
  [[nodiscard]] long builds() const noexcept { return builds_; }

  // Unordered pairs (i < j) of mobile grains in the list that are within R_i + R_j + extra.
  [[nodiscard]] std::vector<std::pair<int, int>> mobile_pairs(const Particles& p,
                                                              double extra) const;

 private:
  struct Grid {
    double x0 = 0, y0 = 0, inv_cell = 1;
    int nx = 1, ny = 1;
    std::vector<int> start;  // nx*ny + 1 offsets into items
    std::vector<int> items;  // grain indices, by cell, ascending within a cell
    void bin(std::span<const double> x, std::span<const double> y);
    [[nodiscard]] int cell_x(double x) const noexcept;
    [[nodiscard]] int cell_y(double y) const noexcept;
    // visit(j) for every item j of the 3 x 3 block of cells around (x, y), cell rows bottom to
    // top, each row left to right, each cell in ascending order (the order the lists keep).
    template <class Visit>
    void for_each_near(double x, double y, Visit&& visit) const {
      const int cx = cell_x(x), cy = cell_y(y);
      for (int gy = std::max(cy - 1, 0); gy <= std::min(cy + 1, ny - 1); ++gy) {
        for (int gx = std::max(cx - 1, 0); gx <= std::min(cx + 1, nx - 1); ++gx) {
          const int c = gy * nx + gx;
          for (int k = start[c]; k < start[c + 1]; ++k) visit(items[k]);
        }
      }
    }
  };
  bool fill(const Particles& p, const WallGrains& w);
  void make_half_list();
  void make_wall_pairs();

  double skin_;
  double common_radius_ = std::numeric_limits<double>::quiet_NaN();
  bool valid_ = false;
  long builds_ = 0;
  std::size_t built_size_ = 0;
  int mobile_cap_ = 16, wall_cap_ = 8;
  std::vector<int> mobile_count_, wall_count_, mobile_, wall_;
  std::vector<int> lower_count_, pair_start_, pair_i_, pair_j_, pair_index_;
  std::vector<int> wall_pair_start_, wall_pair_i_, wall_pair_j_;
  std::vector<int> lower_start_, lower_pair_;
  std::vector<double> x0_, y0_;  // positions at the last build
  Grid mobile_grid_, wall_grid_;
};

}  // namespace anomdiff::dem
