#include "dem/time_step.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace anomdiff::dem {

namespace {
// Explicit damping is stable and non-oscillatory for dt gamma / m_eff < 1; half of that keeps
// the damping force a smooth function of time step to step.
constexpr double kMaxDampingFactor = 0.5;
}  // namespace

double hertz_contact_time(double kn, double m_eff, double v) {
  const double xi_max = std::pow(5.0 * m_eff * v * v / (4.0 * kn), 0.4);
  const double beta = std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9);  // B(2/5, 1/2)
  return 0.8 * beta * xi_max / v;
}

TimeStepReport time_step_report(const ContactParams& contact,
                                const IntegratorParams& integrator,
                                double min_mass) {
  TimeStepReport r{};
  r.contact_time =
      hertz_contact_time(contact.kn, 0.5 * min_mass, integrator.reference_impact_speed);
  r.steps_per_contact = r.contact_time / integrator.dt;
  r.damping_factor =
      std::max(2.0 * contact.gamma_n, 6.0 * contact.gamma_s) * integrator.dt / min_mass;
  return r;
}

void check_time_step(const ContactParams& contact,
                     const IntegratorParams& integrator,
                     double min_mass) {
  const TimeStepReport r = time_step_report(contact, integrator, min_mass);
  if (integrator.force_dt) return;
  std::ostringstream os;
  os.precision(6);
  if (r.steps_per_contact < integrator.min_steps_per_contact) {
    os << "IntegratorParams.dt = " << integrator.dt << ": too large for the Hertz contact time "
       << r.contact_time << " tau (k_n = " << contact.kn << ", impact speed "
       << integrator.reference_impact_speed << " d/tau): " << r.steps_per_contact
       << " steps per contact < " << integrator.min_steps_per_contact
       << " (use a smaller dt, or force it)";
    throw std::invalid_argument(os.str());
  }
  if (r.damping_factor > kMaxDampingFactor) {
    os << "IntegratorParams.dt = " << integrator.dt
       << ": too large for the explicit damping terms: max(2 gamma_n, 6 gamma_s) dt / m = "
       << r.damping_factor << " > " << kMaxDampingFactor << " (use a smaller dt, or force it)";
    throw std::invalid_argument(os.str());
  }
}

}  // namespace anomdiff::dem
