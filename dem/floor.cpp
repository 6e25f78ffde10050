#include "dem/floor.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace anomdiff::dem {

namespace {

constexpr double kSame = 1e-9;  // [d] two orifices (or positions) this close are the same

bool is_shared(double orifice) {
  return std::any_of(kSharedOrifices.begin(), kSharedOrifices.end(),
                     [&](double d) { return std::abs(d - orifice) < kSame; });
}

// An orifice fits when it leaves >= 1 d of floor on each side (validate(SiloParams)).
bool fits(double orifice, const SiloParams& silo) { return orifice <= silo.width - 2.0 + kSame; }

std::vector<double> rough_half(const SiloParams& silo) {
  const double rw = 0.5 * silo.wall_grain_diameter, dw = silo.wall_grain_diameter;
  std::vector<double> edges;  // centres of the edge grains, x > 0
  if (is_shared(silo.orifice)) {
    for (double d : kSharedOrifices) {
      if (fits(d, silo)) edges.push_back(0.5 * d + rw);
    }
  } else {
    edges.push_back(0.5 * silo.orifice + rw);
  }
  std::sort(edges.begin(), edges.end());
  std::vector<double> half = {0.0};
  double from = 0.0;
  for (double to : edges) {
    const long n = std::max(1L, static_cast<long>(std::ceil((to - from) / dw - kSame)));
    for (long k = 1; k < n; ++k) half.push_back(from + (to - from) * k / n);
    half.push_back(to);  // exactly the edge
    from = to;
  }
  // Outwards every d_w, strictly inside the side-wall column at W/2 + r_w.
  const double wall = 0.5 * silo.width + rw;
  for (long k = 1; from + k * dw < wall - kSame; ++k) half.push_back(from + k * dw);
  return half;
}

std::vector<double> uniform_half(const SiloParams& silo) {
  const double rw = 0.5 * silo.wall_grain_diameter, s = silo.floor_spacing;
  const long k_max = static_cast<long>(std::ceil((0.5 * silo.width + rw) / s - kSame)) - 1;
  std::vector<double> half;
  for (long k = 0; k <= k_max; ++k) half.push_back(static_cast<double>(k) * s);
  return half;
}

}  // namespace

bool floor_is_shared(const SiloParams& silo) {
  return silo.floor == FloorLayout::kUniform || is_shared(silo.orifice);
}

std::vector<double> floor_centres(const SiloParams& silo) {
  const std::vector<double> half =
      silo.floor == FloorLayout::kRough ? rough_half(silo) : uniform_half(silo);
  std::vector<double> all;
  all.reserve(2 * half.size());
  for (auto it = half.rbegin(); it != half.rend(); ++it) {
    if (*it > 0.0) all.push_back(-*it);
  }
  all.insert(all.end(), half.begin(), half.end());
  return all;
}

std::string floor_owner(const SiloParams& silo) {
  if (floor_is_shared(silo)) return "shared";
  std::ostringstream os;
  os.precision(17);
  os << "orifice " << silo.orifice;
  return os.str();
}

}  // namespace anomdiff::dem
