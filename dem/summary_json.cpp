// The JSON forms of dem/silo_summary.hpp's results (declared in dem/config_json.hpp).
#include <string>

#include "dem/config_json.hpp"
#include "dem/floor.hpp"

namespace anomdiff::dem {

nlohmann::json summary_settings(const SiloConfig& config) {
  nlohmann::json s = to_json(config);
  s["output"].erase("checkpoint_every");
  return s;
}

nlohmann::json preparation_settings(const SiloConfig& config) {
  nlohmann::json j = to_json(config);
  j["silo"].erase("orifice");
  // The closed floor is the same for every shared orifice; any other orifice has its own
  // (dem/floor.hpp), and a pile prepared on it belongs to that orifice only.
  j["silo"]["closed_floor"] = floor_owner(config.silo);
  j["protocol"].erase("discharge_time");
  j["protocol"].erase("reinsert");
  j["protocol"].erase("reinsert_gap");
  j["protocol"].erase("exit_depth");
  j["output"] = {{"energy_dt", config.output.energy_dt}};
  j.erase("units");
  return j;
}

namespace {

nlohmann::json window_json(FlowWindow w) { return {w.t0, w.t1}; }
FlowWindow window_from(const nlohmann::json& j) {
  return {j.at(0).get<double>(), j.at(1).get<double>()};
}

nlohmann::json intermittency_json(const Intermittency& im, FlowWindow w) {
  return {{"window", window_json(w)},
          {"exits", im.exits},
          {"rate", im.rate},
          {"mean_gap", im.mean_gap},
          {"longest_gap", im.longest_gap},
          {"bin", im.bin},
          {"bins", im.bins},
          {"fano_factor", im.fano_factor},
          {"fano_factor_err", im.fano_factor_err},
          {"pause_threshold", im.pause},
          {"pause_multiple_of_mean_gap", kPauseMultiple},
          {"pauses", im.pauses},
          {"paused_fraction", im.paused_fraction}};
}

Intermittency intermittency_from(const nlohmann::json& j) {
  Intermittency im;
  j.at("exits").get_to(im.exits);
  j.at("rate").get_to(im.rate);
  j.at("mean_gap").get_to(im.mean_gap);
  j.at("longest_gap").get_to(im.longest_gap);
  j.at("bin").get_to(im.bin);
  j.at("bins").get_to(im.bins);
  j.at("fano_factor").get_to(im.fano_factor);
  j.at("fano_factor_err").get_to(im.fano_factor_err);
  j.at("pause_threshold").get_to(im.pause);
  j.at("pauses").get_to(im.pauses);
  j.at("paused_fraction").get_to(im.paused_fraction);
  return im;
}

nlohmann::json sample_displacement_json(const SampleDisplacement& d) {
  return {{"sample_dt", d.sample_dt},
          {"window", window_json(d.window)},
          {"pairs_stationary", d.pairs_stationary},
          {"pairs_all", d.pairs_all},
          {"mean_stationary", d.mean_stationary},
          {"mean_all", d.mean_all},
          {"target", d.target},
          {"sample_dt_for_target", d.sample_dt_for_target}};
}

SampleDisplacement sample_displacement_from(const nlohmann::json& j) {
  SampleDisplacement d;
  j.at("sample_dt").get_to(d.sample_dt);
  d.window = window_from(j.at("window"));
  j.at("pairs_stationary").get_to(d.pairs_stationary);
  j.at("pairs_all").get_to(d.pairs_all);
  j.at("mean_stationary").get_to(d.mean_stationary);
  j.at("mean_all").get_to(d.mean_all);
  j.at("target").get_to(d.target);
  j.at("sample_dt_for_target").get_to(d.sample_dt_for_target);
  return d;
}

// The pile checks' keys, in one table for both directions.
template <class Pile, class Visit>
void visit_pile(Pile& p, Visit&& v) {
  v("samples", p.samples);
  v("packing_fraction_at_opening", p.packing_fraction_at_opening);
  v("packing_fraction_min", p.packing_fraction_min);
  v("area_balance_max_deviation", p.area_balance_max_deviation);
  v("fill_height_at_opening", p.fill_height_at_opening);
  v("fill_height_min", p.fill_height_min);
  v("fill_height_max", p.fill_height_max);
  v("fill_height_max_relative_change", p.fill_height_max_relative_change);
  v("airborne_max", p.airborne_max);
  v("airborne_max_fraction", p.airborne_max_fraction);
  v("airborne_max_t", p.airborne_max_t);
  v("in_flight_max", p.in_flight_max);
  v("largest_landing_speed", p.largest_landing_speed);
  v("longest_flight_time", p.longest_flight_time);
  v("largest_grain_speed_sampled", p.largest_grain_speed_sampled);
  v("reference_impact_speed", p.reference_impact_speed);
}

// The summary's scalar keys, in one table for both directions.
template <class Summary, class Visit>
void visit_scalars(Summary& s, Visit&& v) {
  v("seed", s.seed);
  v("grains", s.grains);
  v("orifice", s.orifice);
  v("width", s.width);
  v("simulated_time", s.simulated_time);
  v("preparation_time", s.preparation_time);
  v("settled", s.settled);
  v("ke_per_grain_at_opening", s.ke_per_grain_at_opening);
  v("discharged", s.discharged);
  v("first_exit", s.first_exit);
  v("longest_gap_between_exits", s.longest_gap_between_exits);
  v("contact_time", s.contact_time);
  v("steps_per_contact", s.steps_per_contact);
}

}  // namespace

nlohmann::json to_json(const SiloSummary& s) {
  nlohmann::json j;
  visit_scalars(s, [&](const char* key, const auto& value) { j[key] = value; });
  j["flow_rate_defined"] = s.flow.has_value();
  j["flow_rate"] = s.flow ? nlohmann::json(s.flow->rate) : nlohmann::json();
  j["flow_rate_err"] = s.flow ? nlohmann::json(s.flow->error) : nlohmann::json();
  if (!s.flow)
    j["flow_rate_note"] = "no grain left in the flow-rate window: the flow rate is undefined";
  j["flow_rate_window"] = window_json(s.flow_window);
  if (s.intermittency) j["intermittency"] = intermittency_json(*s.intermittency, s.flow_window);
  const TrajectoryWindow& w = s.trajectory_window;
  j["trajectory_window"] = {
      {"x0", w.x0}, {"x1", w.x1}, {"y0", w.y0}, {"y1", w.y1}, {"follow_time", w.follow_time}};
  j["sample_displacement"] = sample_displacement_json(s.sample_displacement);
  nlohmann::json& pile = j["pile"];
  visit_pile(s.pile, [&](const char* key, const auto& value) { pile[key] = value; });
  j["settings"] = summary_settings(s.settings);
  return j;
}

SiloSummary silo_summary_from_json(const nlohmann::json& j) {
  SiloSummary s;
  visit_scalars(s, [&](const char* key, auto& value) { j.at(key).get_to(value); });
  if (j.at("flow_rate_defined").get<bool>()) {
    FlowRate f;
    j.at("flow_rate").get_to(f.rate);
    j.at("flow_rate_err").get_to(f.error);
    // f.count stays 0: the count is not part of summary.json (the optional says "defined")
    s.flow = f;
  }
  s.flow_window = window_from(j.at("flow_rate_window"));
  if (j.contains("intermittency")) s.intermittency = intermittency_from(j.at("intermittency"));
  const nlohmann::json& w = j.at("trajectory_window");
  s.trajectory_window = {w.at("x0").get<double>(), w.at("x1").get<double>(),
                         w.at("y0").get<double>(), w.at("y1").get<double>(),
                         w.at("follow_time").get<double>()};
  s.sample_displacement = sample_displacement_from(j.at("sample_displacement"));
  const nlohmann::json& pile = j.at("pile");
  visit_pile(s.pile, [&](const char* key, auto& value) { pile.at(key).get_to(value); });
  return s;
}

nlohmann::json to_json(const SiloTiming& t) {
  nlohmann::json j;
  j["wall_seconds"] = t.wall_seconds;
  j["discharge_wall_seconds"] = t.discharge_wall_seconds;
  j["particle_steps_per_second"] = t.particle_steps_per_second;
  j["threads"] = t.threads;
  if (!t.from_pile.empty()) j["from_pile"] = t.from_pile;
  return j;
}

SiloTiming silo_timing_from_json(const nlohmann::json& j) {
  SiloTiming t;
  j.at("wall_seconds").get_to(t.wall_seconds);
  j.at("discharge_wall_seconds").get_to(t.discharge_wall_seconds);
  j.at("particle_steps_per_second").get_to(t.particle_steps_per_second);
  j.at("threads").get_to(t.threads);
  if (j.contains("from_pile")) j.at("from_pile").get_to(t.from_pile);
  return t;
}

nlohmann::json to_json(const PileSummary& p) {
  return {{"preparation_time", p.preparation_time},
          {"settled", p.settled},
          {"ke_per_grain_at_opening", p.ke_per_grain_at_opening},
          {"grains", p.grains},
          {"seed", p.seed},
          {"width", p.width},
          {"steps", p.steps},
          {"wall_seconds", p.wall_seconds}};
}

}  // namespace anomdiff::dem
