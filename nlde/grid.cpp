#include "nlde/grid.hpp"

#include <cassert>
#include <cmath>
#include <string>

#include "core/errors.hpp"

namespace anomdiff::nlde {

const char* to_string(MeshKind kind) noexcept {
  return kind == MeshKind::kUniform ? "uniform" : "sinh";
}

Grid::Grid(std::vector<double> faces, bool half_line)
    : faces_(std::move(faces)), half_line_(half_line) {
  if (faces_.size() < 2) {
    throw InvalidParameter("Grid", "faces", static_cast<double>(faces_.size()),
                           "need at least 2 faces (one cell)");
  }
  for (std::size_t i = 0; i < faces_.size(); ++i) {
    const std::string name = "faces[" + std::to_string(i) + "]";
    require_finite("Grid", name.c_str(), faces_[i]);
    if (i > 0 && !(faces_[i] > faces_[i - 1])) {
      throw InvalidParameter("Grid", name, faces_[i], "faces must be strictly increasing");
    }
  }
  if (half_line_ && faces_[0] != 0.0) {
    throw InvalidParameter("Grid", "faces[0]", faces_[0], "a half-line mesh must start at 0");
  }
  centres_.resize(faces_.size() - 1);
  widths_.resize(faces_.size() - 1);
  for (std::size_t i = 0; i + 1 < faces_.size(); ++i) {
    centres_[i] = 0.5 * (faces_[i] + faces_[i + 1]);
    widths_[i] = faces_[i + 1] - faces_[i];
  }
}

void validate(const MeshSpec& spec) {
  const int minimum = spec.half_line ? 2 : 3;
  if (spec.cells < minimum) {
    throw InvalidParameter("MeshSpec", "cells", spec.cells,
                           spec.half_line ? "must be >= 2 on a half line" : "must be >= 3");
  }
  require_finite("MeshSpec", "half_width", spec.half_width);
  require_finite("MeshSpec", "sinh_width", spec.sinh_width);
  if (!(spec.half_width > 0.0)) {
    throw InvalidParameter("MeshSpec", "half_width", spec.half_width, "must be > 0");
  }
  if (!(spec.sinh_width > 0.0)) {
    throw InvalidParameter("MeshSpec", "sinh_width", spec.sinh_width, "must be > 0");
  }
}

Grid make_grid(const MeshSpec& spec) {
  validate(spec);
  const double lo = spec.half_line ? 0.0 : -spec.half_width;
  const double hi = spec.half_width;
  std::vector<double> faces(spec.cells + 1);
  if (spec.kind == MeshKind::kUniform) {
    for (int i = 0; i <= spec.cells; ++i) faces[i] = lo + (hi - lo) * i / spec.cells;
  } else {
    const double w = spec.sinh_width;
    const double s_hi = std::asinh(hi / w);
    const double s_lo = spec.half_line ? 0.0 : -s_hi;
    for (int i = 0; i <= spec.cells; ++i) {
      faces[i] = w * std::sinh(s_lo + (s_hi - s_lo) * i / spec.cells);
    }
  }
  // Exact ends and exact symmetry, so that even data stay even to rounding.
  faces.front() = lo;
  faces.back() = hi;
  if (!spec.half_line) {
    for (int i = 0; i < (spec.cells + 1) / 2; ++i) faces[i] = -faces[spec.cells - i];
    if (spec.cells % 2 == 0) faces[spec.cells / 2] = 0.0;
  }
  return Grid(std::move(faces), spec.half_line);
}

double total_mass(const Grid& grid, std::span<const double> p) {
  assert(static_cast<int>(p.size()) == grid.cells());
  double sum = 0.0;
  const auto h = grid.widths();
  for (std::size_t i = 0; i < p.size(); ++i) sum += h[i] * p[i];
  return grid.half_line() ? 2.0 * sum : sum;
}

double second_moment(const Grid& grid, std::span<const double> p) {
  assert(static_cast<int>(p.size()) == grid.cells());
  double sum = 0.0;
  const auto h = grid.widths();
  const auto c = grid.centres();
  for (std::size_t i = 0; i < p.size(); ++i) sum += h[i] * p[i] * (c[i] * c[i] + h[i] * h[i] / 12);
  return grid.half_line() ? 2.0 * sum : sum;
}

}  // namespace anomdiff::nlde
