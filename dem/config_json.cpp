#include "dem/config_json.hpp"
#include "dem/detail/json_forms.hpp"

#include <stdexcept>
#include <string>

namespace anomdiff::dem {

nlohmann::json to_json(const SiloConfig& c) {
  nlohmann::json j;
  j["contact"] = {{"kn", c.contact.kn},
                  {"gamma_n", c.contact.gamma_n},
                  {"gamma_s", c.contact.gamma_s},
                  {"mu", c.contact.mu},
                  {"clamp_normal_force", c.contact.clamp_normal_force},
                  {"lever_arm", to_string(c.contact.lever_arm)}};
  j["integrator"] = {{"dt", c.integrator.dt},
                     {"skin", c.integrator.skin},
                     {"min_steps_per_contact", c.integrator.min_steps_per_contact},
                     {"reference_impact_speed", c.integrator.reference_impact_speed},
                     {"force_dt", c.integrator.force_dt}};
  j["silo"] = {{"grains", c.silo.grains},
               {"width", c.silo.width},
               {"orifice", c.silo.orifice},
               {"wall_grain_diameter", c.silo.wall_grain_diameter},
               {"floor", to_string(c.silo.floor)},
               {"floor_spacing", c.silo.floor_spacing},
               {"polydispersity", c.silo.polydispersity},
               {"density", c.silo.density}};
  j["protocol"] = {{"seed", c.protocol.seed},
                   {"lattice_spacing", c.protocol.lattice_spacing},
                   {"initial_velocity_sigma", c.protocol.initial_velocity_sigma},
                   {"hopper_outlet_fraction", c.protocol.hopper_outlet_fraction},
                   {"settle_ke_per_grain", c.protocol.settle_ke_per_grain},
                   {"max_preparation_time", c.protocol.max_preparation_time},
                   {"discharge_time", c.protocol.discharge_time},
                   {"reinsert", c.protocol.reinsert},
                   {"reinsert_gap", c.protocol.reinsert_gap},
                   {"open_outlet", c.protocol.open_outlet},
                   {"exit_depth", c.protocol.exit_depth}};
  // threads, quiet and png do not change any result file: they are not part of the physics and
  // may differ on --resume.
  j["output"] = {{"window_width", c.output.window_width},
                 {"window_height", c.output.window_height},
                 {"window_centre_y", c.output.window_centre_y},
                 {"sample_dt", c.output.sample_dt},
                 {"follow_time", c.output.follow_time},
                 {"flow_bin", c.output.flow_bin},
                 {"energy_dt", c.output.energy_dt},
                 {"field_cell", c.output.field_cell},
                 {"field_window", c.output.field_window},
                 {"checkpoint_every", c.output.checkpoint_every},
                 {"lammps_dump", c.output.lammps_dump}};
  j["units"] = "reduced: d = m = g = 1, tau = sqrt(d/g)";
  return j;
}

namespace {
template <class T>
T get(const nlohmann::json& j, const char* section, const char* key) {
  try {
    return j.at(section).at(key).get<T>();
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("config.json: ") + section + "." + key + ": " +
                                e.what());
  }
}
}  // namespace

SiloConfig config_from_json(const nlohmann::json& j) {
  SiloConfig c;
  c.contact.kn = get<double>(j, "contact", "kn");
  c.contact.gamma_n = get<double>(j, "contact", "gamma_n");
  c.contact.gamma_s = get<double>(j, "contact", "gamma_s");
  c.contact.mu = get<double>(j, "contact", "mu");
  c.contact.clamp_normal_force = get<bool>(j, "contact", "clamp_normal_force");
  c.contact.lever_arm = lever_arm_from_string(get<std::string>(j, "contact", "lever_arm"));
  c.integrator.dt = get<double>(j, "integrator", "dt");
  c.integrator.skin = get<double>(j, "integrator", "skin");
  c.integrator.min_steps_per_contact = get<double>(j, "integrator", "min_steps_per_contact");
  c.integrator.reference_impact_speed = get<double>(j, "integrator", "reference_impact_speed");
  c.integrator.force_dt = get<bool>(j, "integrator", "force_dt");
  c.silo.grains = get<int>(j, "silo", "grains");
  c.silo.width = get<double>(j, "silo", "width");
  c.silo.orifice = get<double>(j, "silo", "orifice");
  c.silo.wall_grain_diameter = get<double>(j, "silo", "wall_grain_diameter");
  c.silo.floor = floor_layout_from_string(get<std::string>(j, "silo", "floor"));
  c.silo.floor_spacing = get<double>(j, "silo", "floor_spacing");
  c.silo.polydispersity = get<double>(j, "silo", "polydispersity");
  c.silo.density = get<double>(j, "silo", "density");
  c.protocol.seed = get<std::uint64_t>(j, "protocol", "seed");
  c.protocol.lattice_spacing = get<double>(j, "protocol", "lattice_spacing");
  c.protocol.initial_velocity_sigma = get<double>(j, "protocol", "initial_velocity_sigma");
  c.protocol.hopper_outlet_fraction = get<double>(j, "protocol", "hopper_outlet_fraction");
  c.protocol.settle_ke_per_grain = get<double>(j, "protocol", "settle_ke_per_grain");
  c.protocol.max_preparation_time = get<double>(j, "protocol", "max_preparation_time");
  c.protocol.discharge_time = get<double>(j, "protocol", "discharge_time");
  c.protocol.reinsert = get<bool>(j, "protocol", "reinsert");
  c.protocol.reinsert_gap = get<double>(j, "protocol", "reinsert_gap");
  c.protocol.open_outlet = get<bool>(j, "protocol", "open_outlet");
  c.protocol.exit_depth = get<double>(j, "protocol", "exit_depth");
  c.output.window_width = get<double>(j, "output", "window_width");
  c.output.window_height = get<double>(j, "output", "window_height");
  c.output.window_centre_y = get<double>(j, "output", "window_centre_y");
  c.output.sample_dt = get<double>(j, "output", "sample_dt");
  // Absent from runs written before the option existed: they followed no grain.
  c.output.follow_time = j.at("output").value("follow_time", 0.0);
  c.output.flow_bin = get<double>(j, "output", "flow_bin");
  c.output.energy_dt = get<double>(j, "output", "energy_dt");
  c.output.field_cell = get<double>(j, "output", "field_cell");
  c.output.field_window = get<double>(j, "output", "field_window");
  c.output.checkpoint_every = get<double>(j, "output", "checkpoint_every");
  c.output.lammps_dump = get<bool>(j, "output", "lammps_dump");
  return c;
}

}  // namespace anomdiff::dem

namespace anomdiff::dem {

namespace {
std::string file_text(const nlohmann::json& j) { return j.dump(2) + "\n"; }
}  // namespace

std::string config_json_text(const SiloConfig& config) { return file_text(to_json(config)); }

SiloConfig parse_config_json(std::string_view text) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("config.json: not JSON: ") + e.what());
  }
  return config_from_json(j);
}

std::string summary_json_text(const SiloSummary& summary) { return file_text(to_json(summary)); }
std::string timing_json_text(const SiloTiming& timing) { return file_text(to_json(timing)); }
std::string pile_json_text(const PileSummary& pile) { return file_text(to_json(pile)); }

}  // namespace anomdiff::dem
