// The JSON forms of dem/silo_summary.hpp's results (declared in dem/config_json.hpp).
#include <string>

#include "dem/detail/json_forms.hpp"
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

// Each result's keys, in one table for both directions: fields(x, visit) calls visit(key,
// member) for every member that summary.json (timing.json, the pile's record) holds as is.
template <class T, class Fields>
nlohmann::json object_of(const T& x, Fields fields) {
  nlohmann::json j = nlohmann::json::object();
  fields(x, [&](const char* key, const auto& value) { j[key] = value; });
  return j;
}

template <class T, class Fields>
void read_object(const nlohmann::json& j, T& x, Fields fields) {
  fields(x, [&](const char* key, auto& value) { j.at(key).get_to(value); });
}

constexpr auto kScalarFields = [](auto& s, auto&& v) {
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
};

constexpr auto kIntermittencyFields = [](auto& im, auto&& v) {
  v("exits", im.exits);
  v("rate", im.rate);
  v("mean_gap", im.mean_gap);
  v("longest_gap", im.longest_gap);
  v("bin", im.bin);
  v("bins", im.bins);
  v("fano_factor", im.fano_factor);
  v("fano_factor_err", im.fano_factor_err);
  v("pause_threshold", im.pause);
  v("pauses", im.pauses);
  v("paused_fraction", im.paused_fraction);
};

constexpr auto kSampleDisplacementFields = [](auto& d, auto&& v) {
  v("sample_dt", d.sample_dt);
  v("pairs_stationary", d.pairs_stationary);
  v("pairs_all", d.pairs_all);
  v("mean_stationary", d.mean_stationary);
  v("mean_all", d.mean_all);
  v("target", d.target);
  v("sample_dt_for_target", d.sample_dt_for_target);
};

constexpr auto kTrajectoryWindowFields = [](auto& w, auto&& v) {
  v("x0", w.x0);
  v("x1", w.x1);
  v("y0", w.y0);
  v("y1", w.y1);
  v("follow_time", w.follow_time);
};

constexpr auto kPileFields = [](auto& p, auto&& v) {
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
};

constexpr auto kTimingFields = [](auto& t, auto&& v) {
  v("wall_seconds", t.wall_seconds);
  v("discharge_wall_seconds", t.discharge_wall_seconds);
  v("particle_steps_per_second", t.particle_steps_per_second);
  v("threads", t.threads);
};

constexpr auto kPileSummaryFields = [](auto& p, auto&& v) {
  v("preparation_time", p.preparation_time);
  v("settled", p.settled);
  v("ke_per_grain_at_opening", p.ke_per_grain_at_opening);
  v("grains", p.grains);
  v("seed", p.seed);
  v("width", p.width);
  v("steps", p.steps);
  v("wall_seconds", p.wall_seconds);
};

nlohmann::json window_json(FlowWindow w) { return {w.t0, w.t1}; }
FlowWindow window_from(const nlohmann::json& j) {
  return {j.at(0).get<double>(), j.at(1).get<double>()};
}

}  // namespace

nlohmann::json to_json(const SiloSummary& s) {
  nlohmann::json j = object_of(s, kScalarFields);
  j["flow_rate_defined"] = s.flow.has_value();
  j["flow_rate"] = s.flow ? nlohmann::json(s.flow->rate) : nlohmann::json();
  j["flow_rate_err"] = s.flow ? nlohmann::json(s.flow->error) : nlohmann::json();
  if (!s.flow)
    j["flow_rate_note"] = "no grain left in the flow-rate window: the flow rate is undefined";
  j["flow_rate_window"] = window_json(s.flow_window);
  if (s.intermittency) {
    nlohmann::json& im = j["intermittency"] = object_of(*s.intermittency, kIntermittencyFields);
    im["window"] = window_json(s.flow_window);
    im["pause_multiple_of_mean_gap"] = kPauseMultiple;
  }
  j["trajectory_window"] = object_of(s.trajectory_window, kTrajectoryWindowFields);
  nlohmann::json& d = j["sample_displacement"] =
      object_of(s.sample_displacement, kSampleDisplacementFields);
  d["window"] = window_json(s.sample_displacement.window);
  j["pile"] = object_of(s.pile, kPileFields);
  j["settings"] = summary_settings(s.settings);
  return j;
}

SiloSummary silo_summary_from_json(const nlohmann::json& j) {
  SiloSummary s;
  read_object(j, s, kScalarFields);
  if (j.at("flow_rate_defined").get<bool>()) {
    FlowRate f;
    j.at("flow_rate").get_to(f.rate);
    j.at("flow_rate_err").get_to(f.error);
    // f.count stays 0: the count is not part of summary.json (the optional says "defined")
    s.flow = f;
  }
  s.flow_window = window_from(j.at("flow_rate_window"));
  if (j.contains("intermittency")) {
    Intermittency im;
    read_object(j.at("intermittency"), im, kIntermittencyFields);
    s.intermittency = im;
  }
  read_object(j.at("trajectory_window"), s.trajectory_window, kTrajectoryWindowFields);
  const nlohmann::json& d = j.at("sample_displacement");
  read_object(d, s.sample_displacement, kSampleDisplacementFields);
  s.sample_displacement.window = window_from(d.at("window"));
  read_object(j.at("pile"), s.pile, kPileFields);
  return s;
}

nlohmann::json to_json(const SiloTiming& t) {
  nlohmann::json j = object_of(t, kTimingFields);
  if (!t.from_pile.empty()) j["from_pile"] = t.from_pile;
  return j;
}

SiloTiming silo_timing_from_json(const nlohmann::json& j) {
  SiloTiming t;
  read_object(j, t, kTimingFields);
  if (j.contains("from_pile")) j.at("from_pile").get_to(t.from_pile);
  return t;
}

nlohmann::json to_json(const PileSummary& p) { return object_of(p, kPileSummaryFields); }

}  // namespace anomdiff::dem
