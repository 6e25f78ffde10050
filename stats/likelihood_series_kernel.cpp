// Highway's dynamic dispatch (hwy/foreach_target.h): this file is compiled once per target, each
// time into the namespace N_<TARGET>, with that target's instruction set enabled between
// HWY_BEFORE_NAMESPACE and HWY_AFTER_NAMESPACE.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "stats/likelihood_series_kernel.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include "stats/likelihood_series_kernel.hpp"

HWY_BEFORE_NAMESPACE();
namespace anomdiff::stats::detail::HWY_NAMESPACE {

namespace hn = hwy::HWY_NAMESPACE;

using Doubles = hn::ScalableTag<double>;
using Vec = hn::Vec<Doubles>;

// horner() lane by lane: the same products and sums in the same order.
inline Vec horner_lanes(const std::array<double, kSeriesTerms>& c, Vec a) {
  const Doubles d;
  Vec sum = hn::Set(d, c.back());
  for (std::size_t i = c.size() - 1; i-- > 0;) sum = hn::Add(hn::Mul(sum, a), hn::Set(d, c[i]));
  return sum;
}

// One point as series_chunk_terms' header writes it: the lanes' code, one lane wide.
inline void one_point(std::size_t i, bool with_hessian, SeriesChunk& c) {
  const double u = c.u[i], w = c.w[i], a = c.a[i];
  c.L[i] = -w * horner(kSeriesL, a);
  c.dL_deps[i] = -w * w * horner(kSeriesD, a);
  const double dL_dw = -1.0 / (1.0 - a);
  c.dL_dw[i] = dL_dw;
  c.u_dL_dw[i] = u * dL_dw;
  c.w_dL_dw[i] = w * dL_dw;
  if (with_hessian) {
    c.d2L_deps2[i] = -w * w * w * horner(kSeriesH, a);
    const double r2 = dL_dw * dL_dw;
    c.w_r2[i] = w * r2;
    c.uw_r2[i] = u * w * r2;
    c.ww_r2[i] = w * w * r2;
  }
}

void series_chunk_terms_lanes(std::size_t n, bool with_hessian, SeriesChunk& c) {
  const Doubles d;
  const std::size_t lanes = hn::Lanes(d);
  const Vec one = hn::Set(d, 1.0), minus_one = hn::Set(d, -1.0);
  std::size_t i = 0;
  for (; i + lanes <= n; i += lanes) {
    const Vec u = hn::LoadU(d, &c.u[i]), w = hn::LoadU(d, &c.w[i]), a = hn::LoadU(d, &c.a[i]);
    const Vec minus_w = hn::Neg(w);  // -w exactly, as the scalar code's unary minus
    hn::StoreU(hn::Mul(minus_w, horner_lanes(kSeriesL, a)), d, &c.L[i]);
    hn::StoreU(hn::Mul(hn::Mul(minus_w, w), horner_lanes(kSeriesD, a)), d, &c.dL_deps[i]);
    const Vec dL_dw = hn::Div(minus_one, hn::Sub(one, a));
    hn::StoreU(dL_dw, d, &c.dL_dw[i]);
    hn::StoreU(hn::Mul(u, dL_dw), d, &c.u_dL_dw[i]);
    hn::StoreU(hn::Mul(w, dL_dw), d, &c.w_dL_dw[i]);
    if (with_hessian) {
      hn::StoreU(hn::Mul(hn::Mul(hn::Mul(minus_w, w), w), horner_lanes(kSeriesH, a)), d,
                 &c.d2L_deps2[i]);
      const Vec r2 = hn::Mul(dL_dw, dL_dw);
      hn::StoreU(hn::Mul(w, r2), d, &c.w_r2[i]);
      hn::StoreU(hn::Mul(hn::Mul(u, w), r2), d, &c.uw_r2[i]);
      hn::StoreU(hn::Mul(hn::Mul(w, w), r2), d, &c.ww_r2[i]);
    }
  }
  for (; i < n; ++i) one_point(i, with_hessian, c);
}

}  // namespace anomdiff::stats::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace anomdiff::stats::detail {

HWY_EXPORT(series_chunk_terms_lanes);

void series_chunk_terms(std::size_t n, bool with_hessian, SeriesChunk& c) {
  HWY_DYNAMIC_DISPATCH(series_chunk_terms_lanes)(n, with_hessian, c);
}

std::vector<std::int64_t> series_kernel_targets() { return hwy::SupportedAndGeneratedTargets(); }

std::string series_kernel_target() { return hwy::TargetName(series_kernel_targets().front()); }

void force_series_kernel_target(std::int64_t target) { hwy::SetSupportedTargetsForTest(target); }

}  // namespace anomdiff::stats::detail
#endif
