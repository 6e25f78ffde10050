#include "dem/free_surface.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace anomdiff::dem {

namespace {
bool overlap(double dx, double dy, double reach) { return dx * dx + dy * dy < reach * reach; }
}  // namespace

std::vector<int> pile_grains(const Particles& p,
                             const WallGrains& w,
                             const NeighborList& list,
                             const std::vector<std::int32_t>& excluded,
                             double gap) {
  std::vector<int> in(p.size(), 0);
  for (const std::int32_t k : excluded) in[k] = -1;  // never visited
  std::vector<int> queue;
  for (std::size_t i = 0; i < p.size(); ++i) {  // the seeds: grains touching the floor
    if (in[i] != 0) continue;
    for (int k : list.wall_neighbors(i)) {
      if (w.group[k] == WallGroup::kBottom &&
          overlap(p.x[i] - w.x[k], p.y[i] - w.y[k], p.radius[i] + w.radius[k] + gap)) {
        in[i] = 1;
        queue.push_back(static_cast<int>(i));
        break;
      }
    }
  }
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const int i = queue[head];
    for (int j : list.mobile_neighbors(i)) {
      if (in[j] == 0 &&
          overlap(p.x[i] - p.x[j], p.y[i] - p.y[j], p.radius[i] + p.radius[j] + gap)) {
        in[j] = 1;
        queue.push_back(j);
      }
    }
  }
  for (int& v : in) v = std::max(v, 0);
  return in;
}

FreeSurface free_surface(const Particles& p,
                         const std::vector<int>& contacts,
                         double width,
                         double column) {
  FreeSurface s;
  s.x0 = -0.5 * width;
  s.column = column;
  const int columns = std::max(1, static_cast<int>(std::ceil(width / column - 1e-9)));
  s.top.assign(columns, 0.0);
  auto column_of = [&](double x) {
    return std::clamp(static_cast<int>(std::floor((x - s.x0) / column)), 0, columns - 1);
  };
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (contacts[i] == 0) continue;
    double& top = s.top[column_of(p.x[i])];
    top = std::max(top, p.y[i] + p.radius[i]);
  }
  double sum = 0.0;
  for (double t : s.top) sum += t;
  s.fill_height = sum / columns;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (contacts[i] == 0 && p.y[i] > s.top[column_of(p.x[i])]) ++s.airborne;
  }
  return s;
}

double bulk_packing_fraction(const Particles& p, double width, double height, double margin) {
  const double x1 = 0.5 * width - margin, y0 = margin, y1 = height - margin;
  if (!(x1 > 0.0 && y1 > y0)) return 0.0;
  double area = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (std::abs(p.x[i]) < x1 && p.y[i] > y0 && p.y[i] < y1) {
      area += std::numbers::pi * p.radius[i] * p.radius[i];
    }
  }
  return area / (2.0 * x1 * (y1 - y0));
}

}  // namespace anomdiff::dem
