// Highway's dynamic dispatch (hwy/foreach_target.h), as in dem/pair_pass.cpp.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "dem/drift_pass.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include <algorithm>

#include "dem/drift_pass.hpp"

HWY_BEFORE_NAMESPACE();
namespace anomdiff::dem::HWY_NAMESPACE {

namespace hn = hwy::HWY_NAMESPACE;

using Doubles = hn::ScalableTag<double>;
using Vec = hn::Vec<Doubles>;

// HalfKick's operations on one grain, in double.
inline void kick_one(const DriftArrays& a, std::size_t i, double h, double g) {
  a.vx[i] += h * (a.fx[i] * a.inv_mass[i]);
  a.vy[i] += h * (a.fy[i] * a.inv_mass[i] - g);
  a.omega[i] += h * (a.torque[i] * a.inv_inertia[i]);
}

// One grain's step in double, in HalfKick's and the drift's operation order.
inline DriftExtent drift_one(const DriftArrays& a, std::size_t i, double dt, double h, double g) {
  kick_one(a, i, h, g);
  a.x[i] += dt * a.vx[i];
  a.y[i] += dt * a.vy[i];
  if (!a.x0) return {0.0, a.y[i]};
  const double dx = a.x[i] - a.x0[i], dy = a.y[i] - a.y0[i];
  return {dx * dx + dy * dy, a.y[i]};
}

// HalfKick's operations on the grains [i, i + lanes), lane by lane: the new velocities and spins
// (not stored).
struct Kicked {
  Vec vx, vy, omega;
};
inline Kicked kick_vector(const DriftArrays& a, std::size_t i, Vec vh, Vec vg) {
  const Doubles d;
  const Vec im = hn::LoadU(d, a.inv_mass + i);
  return {
      hn::Add(hn::LoadU(d, a.vx + i), hn::Mul(vh, hn::Mul(hn::LoadU(d, a.fx + i), im))),
      hn::Add(hn::LoadU(d, a.vy + i),
              hn::Mul(vh, hn::Sub(hn::Mul(hn::LoadU(d, a.fy + i), im), vg))),
      hn::Add(hn::LoadU(d, a.omega + i),
              hn::Mul(vh, hn::Mul(hn::LoadU(d, a.torque + i), hn::LoadU(d, a.inv_inertia + i))))};
}

// HalfKick's operations for grains [begin, end), lane by lane, then the scalar tail.
void kick_lanes(
    const DriftArrays& a, std::size_t begin, std::size_t end, double h, double gravity) {
  const Doubles d;
  const std::size_t lanes = hn::Lanes(d);
  const Vec vh = hn::Set(d, h), vg = hn::Set(d, gravity);
  std::size_t i = begin;
  for (; i + lanes <= end; i += lanes) {
    const Kicked k = kick_vector(a, i, vh, vg);
    hn::StoreU(k.vx, d, a.vx + i);
    hn::StoreU(k.vy, d, a.vy + i);
    hn::StoreU(k.omega, d, a.omega + i);
  }
  for (; i < end; ++i) kick_one(a, i, h, gravity);
}

DriftExtent drift_lanes(
    const DriftArrays& a, std::size_t begin, std::size_t end, double dt, double h, double gravity) {
  const hn::ScalableTag<double> d;
  const std::size_t lanes = hn::Lanes(d);
  const auto vdt = hn::Set(d, dt), vh = hn::Set(d, h), vg = hn::Set(d, gravity);
  auto largest = hn::Zero(d);
  auto lowest = hn::Set(d, std::numeric_limits<double>::infinity());
  std::size_t i = begin;
  for (; i + lanes <= end; i += lanes) {
    const Kicked k = kick_vector(a, i, vh, vg);
    const Vec vx = k.vx, vy = k.vy, om = k.omega;
    const auto x = hn::Add(hn::LoadU(d, a.x + i), hn::Mul(vdt, vx));
    const auto y = hn::Add(hn::LoadU(d, a.y + i), hn::Mul(vdt, vy));
    hn::StoreU(vx, d, a.vx + i);
    hn::StoreU(vy, d, a.vy + i);
    hn::StoreU(om, d, a.omega + i);
    hn::StoreU(x, d, a.x + i);
    hn::StoreU(y, d, a.y + i);
    // y < lowest, or y NaN (a lane that holds a NaN keeps it: NaN < anything is false)
    lowest = hn::IfThenElse(hn::Or(hn::Lt(y, lowest), hn::IsNaN(y)), y, lowest);
    if (a.x0) {
      const auto dx = hn::Sub(x, hn::LoadU(d, a.x0 + i));
      const auto dy = hn::Sub(y, hn::LoadU(d, a.y0 + i));
      const auto r2 = hn::Add(hn::Mul(dx, dx), hn::Mul(dy, dy));
      largest = hn::IfThenElse(hn::Lt(largest, r2), r2, largest);  // std::max(largest, r2)
    }
  }
  DriftExtent out;
  for (std::size_t l = 0; l < lanes; ++l) {
    out = both(out, {hn::ExtractLane(largest, l), hn::ExtractLane(lowest, l)});
  }
  for (; i < end; ++i) out = both(out, drift_one(a, i, dt, h, gravity));
  return out;
}

}  // namespace anomdiff::dem::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace anomdiff::dem {

HWY_EXPORT(drift_lanes);
HWY_EXPORT(kick_lanes);

void half_kick_grains(
    const DriftArrays& a, std::size_t begin, std::size_t end, double h, double gravity) {
  HWY_DYNAMIC_DISPATCH(kick_lanes)(a, begin, end, h, gravity);
}

DriftExtent drift_grains(
    const DriftArrays& a, std::size_t begin, std::size_t end, double dt, double h, double gravity) {
  return HWY_DYNAMIC_DISPATCH(drift_lanes)(a, begin, end, dt, h, gravity);
}

}  // namespace anomdiff::dem
#endif
