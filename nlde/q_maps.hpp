// The maps between the entropic index q and the other parameters that describe the same
// family: the NLDE exponent nu = 2 - q (seed paper, after Eq. 13), the Student-t degrees of
// freedom n = (3 - q)/(q - 1) for 1 < q < 3, and the NLDE's MSD exponent gamma = 2/(3 - q).
#pragma once

namespace anomdiff::nlde {

// nu = 2 - q. Requires q < 3 (so nu > -1); the NLDE itself needs nu > 0, i.e. q < 2.
[[nodiscard]] double nu_from_q(double q);
// q = 2 - nu. Requires nu > -1 (q < 3).
[[nodiscard]] double q_from_nu(double nu);

// n = (3 - q)/(q - 1), the Student-t degrees of freedom of a q-Gaussian with 1 < q < 3.
[[nodiscard]] double student_t_dof_from_q(double q);
// q = (n + 3)/(n + 1), the inverse map, for n > 0 (infinite n gives q = 1).
[[nodiscard]] double q_from_student_t_dof(double n);
// a = (2 - q)/(1 - q), for a compact q-Gaussian (q < 1): (1 + sqrt(1 - q) u)/2 ~ Beta(a, a).
[[nodiscard]] double beta_shape_from_q(double q);

// gamma = 2/(3 - q): <x^2> ~ t^gamma for the NLDE's source solution (finite variance, q < 5/3).
[[nodiscard]] double msd_exponent_from_q(double q);
// q = 3 - 2/gamma, the inverse map, for gamma > 0.
[[nodiscard]] double q_from_msd_exponent(double gamma);

}  // namespace anomdiff::nlde
