#include "dem/neighbor_list.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "dem/loop_team.hpp"

namespace anomdiff::dem {

namespace {

// Insertion sort: lists hold about a dozen entries, already nearly ordered by the cell sweep.
void sort_small(int* a, int n) {
  for (int k = 1; k < n; ++k) {
    const int v = a[k];
    int m = k - 1;
    while (m >= 0 && a[m] > v) {
      a[m + 1] = a[m];
      --m;
    }
    a[m + 1] = v;
  }
}

// Grids larger than this many cells per side mean a grain escaped: clamp instead.
constexpr int kMaxCellsPerSide = 4096;

}  // namespace

NeighborList::NeighborList(double skin) : skin_(skin) {}

int NeighborList::Grid::cell_x(double x) const noexcept {
  // Clamping is monotone and 1-Lipschitz in cell units, so two grains closer than one cell
  // still land in the same or adjacent cells.
  const double c = std::floor((x - x0) * inv_cell);
  return c < 0 ? 0 : (c >= nx ? nx - 1 : static_cast<int>(c));
}

int NeighborList::Grid::cell_y(double y) const noexcept {
  const double c = std::floor((y - y0) * inv_cell);
  return c < 0 ? 0 : (c >= ny ? ny - 1 : static_cast<int>(c));
}

void NeighborList::Grid::bin(std::span<const double> x, std::span<const double> y) {
  const std::size_t n = x.size();
  start.assign(static_cast<std::size_t>(nx) * ny + 1, 0);
  std::vector<int> cell(n);
  for (std::size_t i = 0; i < n; ++i) {
    cell[i] = cell_y(y[i]) * nx + cell_x(x[i]);
    ++start[cell[i] + 1];
  }
  for (std::size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
  items.resize(n);
  std::vector<int> next(start.begin(), start.end() - 1);
  for (std::size_t i = 0; i < n; ++i) items[next[cell[i]]++] = static_cast<int>(i);  // stable
}

bool NeighborList::needs_rebuild(const Particles& p) const {
  if (!valid_ || p.size() != built_size_) return true;
  const std::size_t n = p.size();
  const double* x = p.x.data();
  const double* y = p.y.data();
  const double* x0 = x0_.data();
  const double* y0 = y0_.data();
  // Serial: a few microseconds for thousands of grains, less than waking a thread team.
  double max2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double dx = x[i] - x0[i];
    const double dy = y[i] - y0[i];
    max2 = std::max(max2, dx * dx + dy * dy);
  }
  return needs_rebuild(n, max2);
}

bool NeighborList::fill(const Particles& p, const WallGrains& w) {
  const std::size_t n = p.size();
  mobile_count_.assign(n, 0);
  wall_count_.assign(n, 0);
  mobile_.resize(n * mobile_cap_);
  wall_.resize(n * wall_cap_);
  const double* x = p.x.data();
  const double* y = p.y.data();
  const double* r = p.radius.data();
  const double skin = skin_;
  const int mcap = mobile_cap_, wcap = wall_cap_;
  core::ThreadTeam& team = loop_team();
  std::vector<char> overflowed(team.threads(), 0);  // per thread
  team.for_each_range(n, [&](std::size_t first, std::size_t last, std::size_t t) {
    bool overflow = false;
    for (std::size_t i = first; i < last; ++i) {
      int* mlist = mobile_.data() + i * mcap;
      int* wlist = wall_.data() + i * wcap;
      int mc = 0, wc = 0;
      mobile_grid_.for_each_near(x[i], y[i], [&](int j) {
        if (static_cast<std::size_t>(j) == i) return;
        const double dx = x[i] - x[j], dy = y[i] - y[j];
        const double cut = r[i] + r[j] + skin;
        if (dx * dx + dy * dy < cut * cut) {
          if (mc < mcap) mlist[mc] = j;
          ++mc;
        }
      });
      wall_grid_.for_each_near(x[i], y[i], [&](int j) {
        const double dx = x[i] - w.x[j], dy = y[i] - w.y[j];
        const double cut = r[i] + w.radius[j] + skin;
        if (dx * dx + dy * dy < cut * cut) {
          if (wc < wcap) wlist[wc] = j;
          ++wc;
        }
      });
      mobile_count_[i] = std::min(mc, mcap);
      wall_count_[i] = std::min(wc, wcap);
      if (mc > mcap || wc > wcap) {
        overflow = true;
        mobile_count_[i] = mc;  // remembered to size the next try
        wall_count_[i] = wc;
      } else {
        sort_small(mlist, mc);
        sort_small(wlist, wc);
      }
    }
    overflowed[t] = overflow;
  });
  const bool overflow = std::find(overflowed.begin(), overflowed.end(), 1) != overflowed.end();
  if (overflow) {
    mobile_cap_ =
        std::max(mobile_cap_, *std::max_element(mobile_count_.begin(), mobile_count_.end()) + 4);
    wall_cap_ = std::max(wall_cap_, *std::max_element(wall_count_.begin(), wall_count_.end()) + 4);
  }
  return !overflow;
}

void NeighborList::build(const Particles& p, const WallGrains& w) {
  double rmax = 0.0;
  for (double r : p.radius) rmax = std::max(rmax, r);
  double wrmax = 0.0;
  for (double r : w.radius) wrmax = std::max(wrmax, r);
  // Bounding box of the walls (which enclose the grains) with one cell of margin.
  double xlo = std::numeric_limits<double>::max(), xhi = -xlo, ylo = xlo, yhi = -xlo;
  auto extend = [&](std::span<const double> xs, std::span<const double> ys) {
    for (std::size_t k = 0; k < xs.size(); ++k) {
      xlo = std::min(xlo, xs[k]);
      xhi = std::max(xhi, xs[k]);
      ylo = std::min(ylo, ys[k]);
      yhi = std::max(yhi, ys[k]);
    }
  };
  extend(w.x, w.y);
  if (w.size() == 0) extend(p.x, p.y);
  if (p.size() == 0 && w.size() == 0) xlo = xhi = ylo = yhi = 0.0;

  auto setup = [&](Grid& g, double cell) {
    g.x0 = xlo - cell;
    g.y0 = ylo - cell;
    g.inv_cell = 1.0 / cell;
    g.nx = std::clamp(static_cast<int>(std::ceil((xhi - xlo) / cell)) + 3, 1, kMaxCellsPerSide);
    g.ny = std::clamp(static_cast<int>(std::ceil((yhi - ylo) / cell)) + 3, 1, kMaxCellsPerSide);
  };
  // A cell at least as wide as the largest cutoff keeps every neighbour in the 3x3 block.
  setup(mobile_grid_, std::max(2.0 * rmax + skin_, 1e-3));
  setup(wall_grid_, std::max(rmax + wrmax + skin_, 1e-3));
  mobile_grid_.bin(p.x, p.y);
  wall_grid_.bin(w.x, w.y);
  while (!fill(p, w)) {
  }
  make_half_list();
  make_wall_pairs();
  x0_ = p.x;
  y0_ = p.y;
  built_size_ = p.size();
  const bool one_radius =
      !p.radius.empty() && std::all_of(p.radius.begin(), p.radius.end(),
                                       [&](double r) { return r == p.radius.front(); });
  common_radius_ = one_radius ? p.radius.front() : std::numeric_limits<double>::quiet_NaN();
  valid_ = true;
  ++builds_;
}

void NeighborList::make_half_list() {
  const std::size_t n = mobile_count_.size();
  lower_count_.assign(n, 0);
  pair_start_.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::span<const int> nb = mobile_neighbors(i);
    const auto upper = std::upper_bound(nb.begin(), nb.end(), static_cast<int>(i));
    lower_count_[i] = static_cast<int>(upper - nb.begin());
    pair_start_[i + 1] = pair_start_[i] + static_cast<int>(nb.end() - upper);
  }
  const auto pairs = static_cast<std::size_t>(pair_start_[n]);
  lower_start_.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) lower_start_[i + 1] = lower_start_[i] + lower_count_[i];
  lower_pair_.resize(static_cast<std::size_t>(lower_start_[n]));
  pair_i_.resize(pairs);
  pair_j_.resize(pairs);
  pair_index_.resize(mobile_.size());
  const int cap = mobile_cap_;
  core::ThreadTeam& team = loop_team();
  std::vector<char> asymmetric(team.threads(), 0);  // per thread
  team.for_each_range(n, [&](std::size_t first, std::size_t last, std::size_t t) {
    for (std::size_t i = first; i < last; ++i) {
      const std::span<const int> nb = mobile_neighbors(i);
      int* index = pair_index_.data() + i * cap;
      const int lower = lower_count_[i];
      for (int m = lower; m < static_cast<int>(nb.size()); ++m) {
        const int k = pair_start_[i] + (m - lower);
        pair_i_[k] = static_cast<int>(i);
        pair_j_[k] = nb[m];
        index[m] = k;
      }
      for (int m = 0; m < lower; ++m) {
        // The pair {j, i} with j < i sits in j's part of the half list, at i's place among j's
        // upper neighbours (the cutoff test is symmetric in i and j, so i is there).
        const int j = nb[m];
        const std::span<const int> nj = mobile_neighbors(static_cast<std::size_t>(j));
        const auto at =
            std::lower_bound(nj.begin() + lower_count_[j], nj.end(), static_cast<int>(i));
        if (at == nj.end() || *at != static_cast<int>(i)) asymmetric[t] = 1;
        index[m] = pair_start_[j] + static_cast<int>(at - (nj.begin() + lower_count_[j]));
        lower_pair_[static_cast<std::size_t>(lower_start_[i] + m)] = index[m];
      }
    }
  });
  if (std::find(asymmetric.begin(), asymmetric.end(), 1) != asymmetric.end())
    throw std::logic_error("NeighborList: the Verlet list is not symmetric");
}

void NeighborList::make_wall_pairs() {
  const std::size_t n = wall_count_.size();
  wall_pair_start_.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i)
    wall_pair_start_[i + 1] = wall_pair_start_[i] + wall_count_[i];
  const auto pairs = static_cast<std::size_t>(wall_pair_start_[n]);
  wall_pair_i_.resize(pairs);
  wall_pair_j_.resize(pairs);
  for (std::size_t i = 0; i < n; ++i) {
    const std::span<const int> walls = wall_neighbors(i);
    std::fill_n(wall_pair_i_.begin() + wall_pair_start_[i], walls.size(), static_cast<int>(i));
    std::copy(walls.begin(), walls.end(), wall_pair_j_.begin() + wall_pair_start_[i]);
  }
}

std::vector<std::pair<int, int>> NeighborList::mobile_pairs(const Particles& p,
                                                            double extra) const {
  std::vector<std::pair<int, int>> pairs;
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (int j : mobile_neighbors(i)) {
      if (static_cast<std::size_t>(j) <= i) continue;
      const double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j];
      const double cut = p.radius[i] + p.radius[j] + extra;
      if (dx * dx + dy * dy < cut * cut) pairs.emplace_back(static_cast<int>(i), j);
    }
  }
  return pairs;
}

}  // namespace anomdiff::dem
