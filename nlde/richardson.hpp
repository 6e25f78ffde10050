// Richardson extrapolation of cell averages on nested meshes: a mesh of 2N cells made by
// halving every cell of an N-cell mesh (make_grid does so exactly for uniform and sinh meshes:
// the faces of 2N cells include those of N cells bit for bit).
//
// With coarse averages C_i = p_i + a(x_i) H^p + O(H^(p+2)) and fine ones restricted to the
// coarse cells F_i = p_i + a(x_i) (H/2)^p + O(H^(p+2)) (an error expansion in even powers of the
// cell size, as for the symmetric cell-centred schemes of nlde/mol_rhs.hpp on smooth meshes),
//
//   R_i = (2^p F_i - C_i)/(2^p - 1) = p_i + O(H^(p+2)),
//
// so p = 2 turns the second-order scheme into a fourth-order one. Exact for the mass: sum H_i R_i
// = (4 M_F - M_C)/3 = M when both solutions carry the mass M.
#pragma once

#include <span>
#include <vector>

#include "nlde/grid.hpp"

namespace anomdiff::nlde {

// True when `fine` has 2 cells in each cell of `coarse` (faces equal to 1e-12 relative).
[[nodiscard]] bool is_nested(const Grid& coarse, const Grid& fine) noexcept;

// The averages over the coarse cells (pairs of fine cells) of the fine cell averages.
// Throws InvalidParameter when fine does not have an even number of cells or sizes mismatch.
[[nodiscard]] std::vector<double> restrict_to_coarse(const Grid& fine,
                                                     std::span<const double> fine_values);

// (2^order F - C)/(2^order - 1) cell by cell; order > 0. Throws InvalidParameter on a size
// mismatch.
[[nodiscard]] std::vector<double> richardson_extrapolate(std::span<const double> coarse,
                                                         std::span<const double> fine_restricted,
                                                         double order);

// sum H_i |a_i - b_i| on `grid` (the full-line value on a half line).
[[nodiscard]] double l1_distance(const Grid& grid,
                                 std::span<const double> a,
                                 std::span<const double> b);

}  // namespace anomdiff::nlde
