// Highway's dynamic dispatch (hwy/foreach_target.h): this file is compiled once per target,
// each time into the namespace N_<TARGET>, with that target's instruction set enabled for the
// functions between HWY_BEFORE_NAMESPACE and HWY_AFTER_NAMESPACE.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "dem/pair_pass.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include "dem/pair_pass.hpp"

#include <utility>

HWY_BEFORE_NAMESPACE();
namespace anomdiff::dem::HWY_NAMESPACE {

namespace hn = hwy::HWY_NAMESPACE;

using Doubles = hn::ScalableTag<double>;
using Indices = hn::RebindToSigned<Doubles>;            // int64 lanes, as a gather wants them
using ListIndices = hn::Rebind<std::int32_t, Doubles>;  // the list's int indices

// The lane type of dem/pair_kernel.hpp's templates for this target: each operation is the
// IEEE operation of its double twin in dem/lanes.hpp, lane by lane. (Plain inline, not
// Highway's always-inline: the kernel templates are defined outside this target's region, so
// they are inlined into the flattened evaluate_pairs_lanes, and these into it there.)
struct Lanes {
  hn::Vec<Doubles> v;
};

inline hn::Vec<Doubles> splat(double a) { return hn::Set(Doubles(), a); }

inline Lanes operator+(Lanes a, Lanes b) { return {hn::Add(a.v, b.v)}; }
inline Lanes operator-(Lanes a, Lanes b) { return {hn::Sub(a.v, b.v)}; }
inline Lanes operator*(Lanes a, Lanes b) { return {hn::Mul(a.v, b.v)}; }
inline Lanes operator*(double a, Lanes b) { return {hn::Mul(splat(a), b.v)}; }
inline Lanes operator/(double a, Lanes b) { return {hn::Div(splat(a), b.v)}; }
inline Lanes operator-(Lanes a) { return {hn::Xor(a.v, splat(-0.0))}; }  // the sign bit, as -x
inline Lanes square_root(Lanes a) { return {hn::Sqrt(a.v)}; }
inline Lanes magnitude(Lanes a) { return {hn::AndNot(splat(-0.0), a.v)}; }
// std::max(a, 0.0) = (a < 0) ? 0 : a
inline Lanes clamp_below_zero(Lanes a) {
  const hn::Vec<Doubles> zero = hn::Zero(Doubles());
  return {hn::IfThenElse(hn::Lt(a.v, zero), zero, a.v)};
}
// std::min(a, b) = (b < a) ? b : a
inline Lanes smaller(Lanes a, Lanes b) { return {hn::IfThenElse(hn::Lt(b.v, a.v), b.v, a.v)}; }
// std::copysign(m, -v): m's bits without the sign, the sign bit of -v.
inline Lanes copysign_of_minus(Lanes m, Lanes v) {
  const hn::Vec<Doubles> sign = splat(-0.0);
  return {hn::Or(hn::AndNot(sign, m.v), hn::AndNot(v.v, sign))};
}
inline Lanes contact_mask(Lanes a, Lanes b) {
  return {hn::IfThenElseZero(hn::Lt(a.v, b.v), splat(1.0))};
}

// Grains at[l] of g, one per lane (the radius broadcast when every grain has the same: the
// same value in every lane as the gather would load, with two gathers of twelve fewer).
inline GrainLanes<Lanes> gather(const PairInputs& g, hn::Vec<Indices> at, bool common) {
  auto field = [&](const double* a) { return Lanes{hn::GatherIndex(Doubles(), a, at)}; };
  const Lanes radius = common ? Lanes{splat(g.common_radius)} : field(g.radius);
  return {field(g.x), field(g.y), field(g.vx), field(g.vy), field(g.omega), radius};
}

// The same lanes when the grains at[l] lie within one vector's width of `base` = at[0] (the
// half list is sorted by first grain, so a chunk's first grains mostly do): one contiguous load
// per field from `base`, the lanes moved into place by a table lookup. The values are those the
// gather loads, bit for bit; a table lookup costs a fraction of a gather.
inline GrainLanes<Lanes> load_near(const PairInputs& g,
                                   hn::Vec<Indices> at,
                                   std::int64_t base,
                                   bool common) {
  const Doubles d;
  const auto lane = hn::IndicesFromVec(d, hn::Sub(at, hn::Set(Indices(), base)));
  auto field = [&](const double* a) {
    return Lanes{hn::TableLookupLanes(hn::LoadU(d, a + base), lane)};
  };
  const Lanes radius = common ? Lanes{splat(g.common_radius)} : field(g.radius);
  return {field(g.x), field(g.y), field(g.vx), field(g.vy), field(g.omega), radius};
}

// The list's int indices as int64 lanes.
inline hn::Vec<Indices> list_indices(const int* index) {
  return hn::PromoteTo(Indices(), hn::LoadU(ListIndices(), index));
}

__attribute__((flatten)) void evaluate_pairs_lanes(const ContactParams& c,
                                                   const PairInputs& g,
                                                   const int* first,
                                                   const int* second,
                                                   std::size_t begin,
                                                   std::size_t end,
                                                   PairForce* out) {
  const Doubles d;
  const std::size_t lanes = hn::Lanes(d);
  const bool common = g.common_radius == g.common_radius;  // not NaN
  const auto width = static_cast<std::int64_t>(lanes);
  const auto grains = static_cast<std::int64_t>(g.grains);
  // The pairs [at, at + lanes).
  auto evaluate = [&](std::size_t at) {
    const hn::Vec<Indices> firsts = list_indices(first + at);
    const std::int64_t base = first[at];
    const bool near = first[at + lanes - 1] - base < width && base + width <= grains;
    const GrainLanes<Lanes> gi =
        near ? load_near(g, firsts, base, common) : gather(g, firsts, common);
    return pair_force(c, gi, gather(g, list_indices(second + at), common));
  };
  // PairForce is (fx, fy, torque_first, torque_second): four doubles per pair, interleaved.
  static_assert(offsetof(PairForce, torque_second) == 3 * sizeof(double));
  auto store = [&](const BasicPairForce<Lanes>& f, std::size_t at) {
    hn::StoreInterleaved4(f.fx.v, f.fy.v, f.torque_first.v, f.torque_second.v, d, &out[at].fx);
  };
  // kUnroll vectors of pairs evaluated side by side before any is stored: each one's chain of
  // dependent operations (gathers, a square root, a division, another square root) is long,
  // and written out side by side the compiler interleaves the chains where the out-of-order
  // window alone overlapped too little of them (AVX-512, 32 registers: 4 vectors, +10 % for the
  // silo's step; the 16 registers of AVX2 and SSE4 spill with more than one).
#if HWY_TARGET <= HWY_AVX3
  constexpr std::size_t kUnroll = 4;
#else
  constexpr std::size_t kUnroll = 1;
#endif
  auto side_by_side = [&]<std::size_t... U>(std::size_t at, std::index_sequence<U...>) {
    const BasicPairForce<Lanes> f[] = {evaluate(at + U * lanes)...};
    (store(f[U], at + U * lanes), ...);
  };
  std::size_t k = begin;
  for (; k + kUnroll * lanes <= end; k += kUnroll * lanes) {
    side_by_side(k, std::make_index_sequence<kUnroll>());
  }
  for (; k + lanes <= end; k += lanes) store(evaluate(k), k);
  for (; k < end; ++k) out[k] = half_pair_force(c, g, first[k], second[k]);
}

// The wall pairs: the same kernel with a wall grain at rest (its velocity and spin exactly +0,
// as grain_at_rest gives them) as the second grain.
__attribute__((flatten)) void evaluate_wall_pairs_lanes(const ContactParams& c,
                                                        const PairInputs& g,
                                                        const WallInputs& w,
                                                        const int* grain,
                                                        const int* wall,
                                                        std::size_t begin,
                                                        std::size_t end,
                                                        PairForce* out) {
  const Doubles d;
  const std::size_t lanes = hn::Lanes(d);
  const bool common = g.common_radius == g.common_radius;  // not NaN
  const auto width = static_cast<std::int64_t>(lanes);
  const auto grains = static_cast<std::int64_t>(g.grains);
  const Lanes rest{hn::Zero(d)};
  std::size_t k = begin;
  for (; k + lanes <= end; k += lanes) {
    const hn::Vec<Indices> at = list_indices(grain + k);
    const std::int64_t base = grain[k];
    const bool near = grain[k + lanes - 1] - base < width && base + width <= grains;
    const GrainLanes<Lanes> gi = near ? load_near(g, at, base, common) : gather(g, at, common);
    const hn::Vec<Indices> wj = list_indices(wall + k);
    auto field = [&](const double* a) { return Lanes{hn::GatherIndex(d, a, wj)}; };
    const GrainLanes<Lanes> gw{field(w.x), field(w.y), rest, rest, rest, field(w.radius)};
    const BasicPairForce<Lanes> f = pair_force(c, gi, gw);
    hn::StoreInterleaved4(f.fx.v, f.fy.v, f.torque_first.v, f.torque_second.v, d, &out[k].fx);
  }
  for (; k < end; ++k) {
    const int j = wall[k];
    const BasicPairForce<double> f =
        pair_force(c, g.grain(grain[k]), grain_at_rest(w.x[j], w.y[j], w.radius[j]));
    out[k] = {f.fx, f.fy, f.torque_first, f.torque_second};
  }
}

}  // namespace anomdiff::dem::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace anomdiff::dem {

HWY_EXPORT(evaluate_pairs_lanes);
HWY_EXPORT(evaluate_wall_pairs_lanes);

void evaluate_wall_pairs(const ContactParams& c,
                         const PairInputs& g,
                         const WallInputs& w,
                         const int* grain,
                         const int* wall,
                         std::size_t begin,
                         std::size_t end,
                         PairForce* out) {
  HWY_DYNAMIC_DISPATCH(evaluate_wall_pairs_lanes)(c, g, w, grain, wall, begin, end, out);
}

void evaluate_pairs(const ContactParams& c,
                    const PairInputs& g,
                    const int* first,
                    const int* second,
                    std::size_t begin,
                    std::size_t end,
                    PairForce* out) {
  HWY_DYNAMIC_DISPATCH(evaluate_pairs_lanes)(c, g, first, second, begin, end, out);
}

std::vector<std::int64_t> pair_pass_targets() { return hwy::SupportedAndGeneratedTargets(); }

std::string pair_pass_target() { return hwy::TargetName(pair_pass_targets().front()); }

void force_pair_pass_target(std::int64_t target) { hwy::SetSupportedTargetsForTest(target); }

}  // namespace anomdiff::dem
#endif
