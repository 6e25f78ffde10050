// The time-step check: dt must resolve the shortest contact of the chosen stiffness.
//
// For F = k_n xi^{3/2} without damping, energy conservation gives the maximum overlap
// xi_max = (5 m* v^2 / (4 k_n))^{2/5} at impact speed v, and the contact lasts
//   t_c = 2 (xi_max / v) \int_0^1 du / sqrt(1 - u^{5/2}) = (4/5) B(2/5, 1/2) xi_max / v,
// (substitute w = u^{5/2}); (4/5) B(2/5, 1/2) = 2.9432. The shortest contact is between the two
// lightest grains (m* = m_min / 2) at the fastest impact. The explicit damping terms add a
// second limit: the per-step velocity change from damping, dt gamma / m_eff, must stay small,
// with 1/m_eff = 2 (1/m + a^2/I) = 6/m for the tangential direction of two disks.
#pragma once

#include "dem/params.hpp"

namespace anomdiff::dem {

struct TimeStepReport {
  double contact_time;       // t_c at the reference impact speed [tau]
  double steps_per_contact;  // t_c / dt [-]
  double damping_factor;     // max(2 gamma_n, 6 gamma_s) dt / m_min [-]
};

// The undamped Hertz contact time for effective mass m_eff and impact speed v.
[[nodiscard]] double hertz_contact_time(double kn, double m_eff, double v);

[[nodiscard]] TimeStepReport time_step_report(const ContactParams& contact,
                                              const IntegratorParams& integrator,
                                              double min_mass);

// Throws std::invalid_argument naming dt, t_c and the limit unless integrator.force_dt.
void check_time_step(const ContactParams& contact,
                     const IntegratorParams& integrator,
                     double min_mass);

}  // namespace anomdiff::dem
