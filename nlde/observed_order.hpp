// Observed order of accuracy from errors on a sequence of meshes (the convergence tests and
// the validation report's tables).
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

namespace anomdiff::nlde {

// Least-squares slope of -ln(error) against ln(cells): the observed order p in error ~ N^-p.
inline double observed_order(const std::vector<int>& cells, const std::vector<double>& errors) {
  const std::size_t n = cells.size();
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = std::log(static_cast<double>(cells[i]));
    const double y = -std::log(errors[i]);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

// Order between two consecutive meshes.
inline double pairwise_order(int n0, double e0, int n1, double e1) {
  return std::log(e0 / e1) / std::log(static_cast<double>(n1) / n0);
}

}  // namespace anomdiff::nlde
