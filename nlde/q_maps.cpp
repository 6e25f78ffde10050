#include "nlde/q_maps.hpp"

#include <cmath>

#include "core/errors.hpp"

namespace anomdiff::nlde {

namespace {
void require_q_below_3(const char* where, double q) {
  require_finite(where, "q", q);
  if (!(q < 3.0)) throw InvalidParameter(where, "q", q, "must be < 3");
}
}  // namespace

double nu_from_q(double q) {
  require_q_below_3("nu_from_q", q);
  return 2.0 - q;
}

double q_from_nu(double nu) {
  require_finite("q_from_nu", "nu", nu);
  if (!(nu > -1.0)) throw InvalidParameter("q_from_nu", "nu", nu, "must be > -1 (q < 3)");
  return 2.0 - nu;
}

double student_t_dof_from_q(double q) {
  require_q_below_3("student_t_dof_from_q", q);
  if (!(q > 1.0)) {
    throw InvalidParameter("student_t_dof_from_q", "q", q, "must be > 1 for a Student-t");
  }
  return (3.0 - q) / (q - 1.0);
}

double q_from_student_t_dof(double n) {
  if (std::isnan(n) || !(n > 0.0)) {
    throw InvalidParameter("q_from_student_t_dof", "n", n, "must be > 0");
  }
  if (std::isinf(n)) return 1.0;
  return (n + 3.0) / (n + 1.0);
}

double beta_shape_from_q(double q) {
  require_finite("beta_shape_from_q", "q", q);
  if (!(q < 1.0)) throw InvalidParameter("beta_shape_from_q", "q", q, "must be < 1 for a Beta");
  return (2.0 - q) / (1.0 - q);
}

double msd_exponent_from_q(double q) {
  require_q_below_3("msd_exponent_from_q", q);
  return 2.0 / (3.0 - q);
}

double q_from_msd_exponent(double gamma) {
  require_finite("q_from_msd_exponent", "gamma", gamma);
  if (!(gamma > 0.0)) throw InvalidParameter("q_from_msd_exponent", "gamma", gamma, "must be > 0");
  return 3.0 - 2.0 / gamma;
}

}  // namespace anomdiff::nlde
