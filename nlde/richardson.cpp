#include "nlde/richardson.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <string>

#include "core/errors.hpp"

namespace anomdiff::nlde {

bool is_nested(const Grid& coarse, const Grid& fine) noexcept {
  if (fine.cells() != 2 * coarse.cells() || fine.half_line() != coarse.half_line()) return false;
  const auto fc = coarse.faces();
  const auto ff = fine.faces();
  const double scale = std::max(std::abs(fc.front()), std::abs(fc.back()));
  for (std::size_t i = 0; i < fc.size(); ++i) {
    if (std::abs(fc[i] - ff[2 * i]) > 1e-12 * scale) return false;
  }
  return true;
}

std::vector<double> restrict_to_coarse(const Grid& fine, std::span<const double> v) {
  if (static_cast<int>(v.size()) != fine.cells() || fine.cells() % 2 != 0) {
    throw InvalidParameter("restrict_to_coarse", "fine cells", fine.cells(),
                           "need an even number of cells and one value per cell, got " +
                               std::to_string(v.size()) + " values");
  }
  const auto h = fine.widths();
  std::vector<double> out(v.size() / 2);
  for (std::size_t i = 0; i < out.size(); ++i) {
    const double a = h[2 * i];
    const double b = h[2 * i + 1];
    out[i] = (a * v[2 * i] + b * v[2 * i + 1]) / (a + b);
  }
  return out;
}

std::vector<double> richardson_extrapolate(std::span<const double> coarse,
                                           std::span<const double> fine,
                                           double order) {
  if (coarse.size() != fine.size()) {
    throw InvalidParameter("richardson_extrapolate", "fine_restricted.size()",
                           static_cast<double>(fine.size()),
                           "must equal coarse.size() = " + std::to_string(coarse.size()));
  }
  if (!(order > 0.0))
    throw InvalidParameter("richardson_extrapolate", "order", order, "must be > 0");
  const double factor = 1.0 / (std::exp2(order) - 1.0);
  std::vector<double> out(coarse.size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = fine[i] + (fine[i] - coarse[i]) * factor;
  return out;
}

double l1_distance(const Grid& grid, std::span<const double> a, std::span<const double> b) {
  assert(static_cast<int>(a.size()) == grid.cells() && a.size() == b.size());
  const auto h = grid.widths();
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += h[i] * std::abs(a[i] - b[i]);
  return grid.half_line() ? 2.0 * sum : sum;
}

}  // namespace anomdiff::nlde
