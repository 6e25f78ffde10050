#include "dem/params.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace anomdiff::dem {

namespace {

[[noreturn]] void fail(const char* where, const char* name, double value, const char* rule) {
  std::ostringstream os;
  os.precision(17);
  os << where << '.' << name << " = " << value << ": " << rule;
  throw std::invalid_argument(os.str());
}

void positive(const char* where, const char* name, double v) {
  if (!(std::isfinite(v) && v > 0.0)) fail(where, name, v, "must be finite and > 0");
}
void non_negative(const char* where, const char* name, double v) {
  if (!(std::isfinite(v) && v >= 0.0)) fail(where, name, v, "must be finite and >= 0");
}

}  // namespace

void validate(const ContactParams& p) {
  positive("ContactParams", "kn", p.kn);
  non_negative("ContactParams", "gamma_n", p.gamma_n);
  non_negative("ContactParams", "gamma_s", p.gamma_s);
  non_negative("ContactParams", "mu", p.mu);
}

void validate(const IntegratorParams& p) {
  positive("IntegratorParams", "dt", p.dt);
  positive("IntegratorParams", "skin", p.skin);
  positive("IntegratorParams", "min_steps_per_contact", p.min_steps_per_contact);
  positive("IntegratorParams", "reference_impact_speed", p.reference_impact_speed);
}

void validate(const SiloParams& p) {
  if (p.grains < 1) fail("SiloParams", "grains", p.grains, "must be >= 1");
  positive("SiloParams", "width", p.width);
  positive("SiloParams", "orifice", p.orifice);
  positive("SiloParams", "wall_grain_diameter", p.wall_grain_diameter);
  positive("SiloParams", "density", p.density);
  if (!(p.polydispersity >= 0.0 && p.polydispersity < 0.5)) {
    fail("SiloParams", "polydispersity", p.polydispersity, "must be in [0, 0.5)");
  }
  if (!(p.width >= 4.0)) fail("SiloParams", "width", p.width, "must be >= 4 d");
  if (!(p.orifice <= p.width - 2.0)) {
    fail("SiloParams", "orifice", p.orifice, "must leave >= 1 d of bottom on each side");
  }
  positive("SiloParams", "floor_spacing", p.floor_spacing);
  if (p.floor == FloorLayout::kRough) return;  // any orifice: its edges are laid first
  if (!(p.floor_spacing <= p.wall_grain_diameter)) {
    fail("SiloParams", "floor_spacing", p.floor_spacing,
         "must be <= wall_grain_diameter (no grain may fall through the floor)");
  }
  // The orifice is cut out of the floor lattice: its edges must be lattice points.
  const double edges = 0.5 * (p.orifice + p.wall_grain_diameter) / p.floor_spacing;
  constexpr double kLatticeTolerance = 1e-6;  // a decimal D such as 3.8 is not exact in binary
  if (std::abs(edges - std::round(edges)) > kLatticeTolerance) {
    std::ostringstream rule;
    rule << "(D + wall_grain_diameter)/2 must be a multiple of floor_spacing = " << p.floor_spacing
         << " d (orifices of the floor lattice: D = 2 k floor_spacing - " << p.wall_grain_diameter
         << ")";
    fail("SiloParams", "orifice", p.orifice, rule.str().c_str());
  }
}

void validate(const ProtocolParams& p) {
  if (!(std::isfinite(p.lattice_spacing) && p.lattice_spacing >= 1.0 + 1e-9)) {
    fail("ProtocolParams", "lattice_spacing", p.lattice_spacing, "must be > 1 d (no overlaps)");
  }
  non_negative("ProtocolParams", "initial_velocity_sigma", p.initial_velocity_sigma);
  if (!(p.hopper_outlet_fraction > 0.0 && p.hopper_outlet_fraction <= 1.0)) {
    fail("ProtocolParams", "hopper_outlet_fraction", p.hopper_outlet_fraction, "must be in (0, 1]");
  }
  positive("ProtocolParams", "settle_ke_per_grain", p.settle_ke_per_grain);
  positive("ProtocolParams", "max_preparation_time", p.max_preparation_time);
  non_negative("ProtocolParams", "discharge_time", p.discharge_time);
  positive("ProtocolParams", "exit_depth", p.exit_depth);
  non_negative("ProtocolParams", "reinsert_gap", p.reinsert_gap);
}

void validate(const OutputParams& p) {
  positive("OutputParams", "window_width", p.window_width);
  positive("OutputParams", "window_height", p.window_height);
  if (!std::isfinite(p.window_centre_y)) {
    fail("OutputParams", "window_centre_y", p.window_centre_y, "must be finite");
  }
  positive("OutputParams", "sample_dt", p.sample_dt);
  non_negative("OutputParams", "follow_time", p.follow_time);
  positive("OutputParams", "flow_bin", p.flow_bin);
  positive("OutputParams", "energy_dt", p.energy_dt);
  positive("OutputParams", "field_cell", p.field_cell);
  positive("OutputParams", "field_window", p.field_window);
  non_negative("OutputParams", "checkpoint_every", p.checkpoint_every);
  if (p.threads < 1) fail("OutputParams", "threads", p.threads, "must be >= 1");
  if (p.threads > kMaxThreads) {
    fail("OutputParams", "threads", p.threads, "must be <= 1024 (kMaxThreads)");
  }
}

void validate(const SiloConfig& c) {
  validate(c.contact);
  validate(c.integrator);
  validate(c.silo);
  validate(c.protocol);
  validate(c.output);
  // Sampling faster than the time step would write the same state again and again (and a
  // sample_dt of 1e-6 wrote 625 MB for 400 grains x 2 tau).
  const double dt = c.integrator.dt;
  auto at_least_dt = [&](const char* name, double v) {
    if (v < dt * (1.0 - 1e-9)) {
      std::ostringstream rule;
      rule.precision(17);
      rule << "must be >= IntegratorParams.dt = " << dt << " (at most one sample per step)";
      fail("OutputParams", name, v, rule.str().c_str());
    }
  };
  at_least_dt("sample_dt", c.output.sample_dt);
  at_least_dt("energy_dt", c.output.energy_dt);
  at_least_dt("field_window", c.output.field_window);
}

std::string to_string(LeverArm arm) {
  switch (arm) {
    case LeverArm::kRadius:
      return "radius";
    case LeverArm::kContactPoint:
      return "contact_point";
    case LeverArm::kLammps:
      return "lammps";
  }
  return "radius";
}

std::string to_string(FloorLayout floor) {
  return floor == FloorLayout::kUniform ? "uniform" : "rough";
}

FloorLayout floor_layout_from_string(const std::string& name) {
  if (name == "rough") return FloorLayout::kRough;
  if (name == "uniform") return FloorLayout::kUniform;
  throw std::invalid_argument("SiloParams.floor = \"" + name +
                              "\": must be \"rough\" or \"uniform\"");
}

LeverArm lever_arm_from_string(const std::string& name) {
  if (name == "radius") return LeverArm::kRadius;
  if (name == "contact_point") return LeverArm::kContactPoint;
  if (name == "lammps") return LeverArm::kLammps;
  throw std::invalid_argument("ContactParams.lever_arm = \"" + name +
                              "\": must be \"radius\", \"contact_point\" or \"lammps\"");
}

}  // namespace anomdiff::dem
