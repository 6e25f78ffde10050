// Finite-volume meshes for the method of lines: N cells [f_i, f_{i+1}] with centres at the face
// midpoints. Uniform, or stretched as x = w sinh(s) with s uniform (cells grow geometrically
// once |x| >> w), which reaches the algebraic tails of fast diffusion with few cells while
// keeping a resolution ~ w ds near the peak. A half-line mesh starts at x = 0, where the
// solver imposes the symmetry (zero-flux) condition of even data.
#pragma once

#include <span>
#include <vector>

namespace anomdiff::nlde {

enum class MeshKind { kUniform, kSinh };

// Returns "uniform" or "sinh".
[[nodiscard]] const char* to_string(MeshKind kind) noexcept;

class Grid {
 public:
  // From the faces, which must be finite and strictly increasing, at least 2 (one cell).
  // Throws InvalidParameter naming the first bad face. `half_line` requires faces[0] == 0.
  explicit Grid(std::vector<double> faces, bool half_line = false);

  [[nodiscard]] int cells() const noexcept { return static_cast<int>(widths_.size()); }
  [[nodiscard]] std::span<const double> faces() const noexcept { return faces_; }
  [[nodiscard]] std::span<const double> centres() const noexcept { return centres_; }
  [[nodiscard]] std::span<const double> widths() const noexcept { return widths_; }
  // True when the mesh covers [0, L] and represents the even extension to [-L, L].
  [[nodiscard]] bool half_line() const noexcept { return half_line_; }

 private:
  std::vector<double> faces_;
  std::vector<double> centres_;
  std::vector<double> widths_;
  bool half_line_;
};

struct MeshSpec {
  MeshKind kind = MeshKind::kUniform;
  int cells = 400;          // cells on the mesh (on the half line when half_line)
  double half_width = 1.0;  // the mesh covers [-L, L] (or [0, L])
  double sinh_width = 1.0;  // w of x = w sinh(s); the cell size near 0 is ~ w ds
  bool half_line = false;
};

// Throws InvalidParameter for cells < 1 (< 3 on the full line), or non-positive widths.
void validate(const MeshSpec& spec);
[[nodiscard]] Grid make_grid(const MeshSpec& spec);

// Sum of widths * values: the mass of a cell-average profile (twice that on a half line, so it
// is always the full-line mass).
[[nodiscard]] double total_mass(const Grid& grid, std::span<const double> cell_values);
// Full-line integral of x^2 p for cell averages, cell by cell as p_i (c_i^2 + h_i^2/12),
// the exact second moment of the piecewise-constant profile.
[[nodiscard]] double second_moment(const Grid& grid, std::span<const double> cell_values);

}  // namespace anomdiff::nlde
