#include "validation/campaign/campaign_merge.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/atomic_file.hpp"
#include "dem/velocity_field_average.hpp"

namespace anomdiff::validation {

namespace {

nlohmann::json read_json(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("campaign merge: cannot read " + path.string());
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument("campaign merge: " + path.string() + ": " + e.what());
  }
}

template <class T>
T field(const nlohmann::json& j, const char* key, const std::filesystem::path& from) {
  try {
    return j.at(key).get<T>();
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument("campaign merge: " + from.string() + ": key '" + key +
                                "': " + e.what());
  }
}

// The summary figures campaign.json keeps per run (all deterministic, docs/dem_output_format.md).
nlohmann::json run_entry(const CampaignRun& run,
                         const std::filesystem::path& dir,
                         const nlohmann::json& s,
                         const std::filesystem::path& from) {
  nlohmann::json e;
  e["name"] = run_name(run);
  e["orifice"] = run.orifice;
  e["run"] = run.run;
  e["seed"] = run.seed;
  e["dir"] = std::filesystem::relative(run.dir, dir).generic_string();
  e["discharged"] = field<long>(s, "discharged", from);
  // null where no grain left in the window (the rate is undefined; dem/run_silo.cpp).
  const bool defined = s.at("flow_rate").is_number();
  e["flow_rate"] = defined ? nlohmann::json(field<double>(s, "flow_rate", from)) : nlohmann::json();
  e["flow_rate_err"] =
      defined ? nlohmann::json(field<double>(s, "flow_rate_err", from)) : nlohmann::json();
  e["flow_rate_window"] = s.at("flow_rate_window");
  e["simulated_time"] = field<double>(s, "simulated_time", from);
  e["preparation_time"] = field<double>(s, "preparation_time", from);
  e["settled"] = field<bool>(s, "settled", from);
  e["ke_per_grain_at_opening"] = field<double>(s, "ke_per_grain_at_opening", from);
  e["first_exit"] = field<double>(s, "first_exit", from);
  e["longest_gap_between_exits"] = field<double>(s, "longest_gap_between_exits", from);
  return e;
}

}  // namespace

MeanError mean_and_error(const std::vector<double>& values) {
  MeanError m;
  m.n = static_cast<long>(values.size());
  if (values.empty()) return m;
  double sum = 0.0;
  for (double v : values) sum += v;
  m.mean = sum / static_cast<double>(m.n);
  if (m.n < 2) return m;
  double ss = 0.0;
  for (double v : values) ss += (v - m.mean) * (v - m.mean);
  m.error = std::sqrt(ss / static_cast<double>(m.n - 1) / static_cast<double>(m.n));
  return m;
}

// NAME_mean and NAME_sem (the standard error of the mean over the runs).
void put_mean_and_sem(nlohmann::json& o, const std::string& name, const MeanError& m) {
  o[name + "_mean"] = m.mean;
  o[name + "_sem"] = m.error;
}

nlohmann::json merge_campaign(const CampaignSpec& spec,
                              const std::filesystem::path& dir,
                              const nlohmann::json& provenance) {
  validate(spec);
  const std::vector<CampaignRun> runs = campaign_runs(spec, dir);
  for (const CampaignRun& run : runs) {
    if (!std::filesystem::exists(run.dir / "summary.json")) {
      throw std::runtime_error("campaign merge: run " + run_name(run) + " (" + run.dir.string() +
                               ") is not finished");
    }
  }
  const std::filesystem::path partial = dir / "merged.partial", merged = dir / "merged";
  std::filesystem::remove_all(partial);
  std::filesystem::create_directories(partial);

  nlohmann::json campaign;
  campaign["spec"] = to_json(spec);
  campaign["spec"]["silo"]["output"].erase("checkpoint_every");  // changes no result
  campaign["runs"] = nlohmann::json::array();
  std::string flow_csv =
      "orifice,run,seed,flow_rate,flow_rate_err,discharged,preparation_time,settled\n";
  for (const CampaignRun& run : runs) {
    const std::filesystem::path from = run.dir / "summary.json";
    const nlohmann::json s = read_json(from);
    if (field<std::uint64_t>(s, "seed", from) != run.seed ||
        field<double>(s, "orifice", from) != run.orifice) {
      throw std::invalid_argument("campaign merge: " + from.string() +
                                  ": seed or orifice differs from the run's");
    }
    const nlohmann::json e = run_entry(run, dir, s, from);
    char line[256], rate[64] = "", rate_err[64] = "";  // empty fields: undefined rate
    if (e["flow_rate"].is_number()) {
      std::snprintf(rate, sizeof rate, "%.10g", e["flow_rate"].get<double>());
      std::snprintf(rate_err, sizeof rate_err, "%.10g", e["flow_rate_err"].get<double>());
    }
    std::snprintf(line, sizeof line, "%g,%d,%llu,%s,%s,%ld,%.10g,%d\n", run.orifice, run.run,
                  static_cast<unsigned long long>(run.seed), rate, rate_err,
                  e["discharged"].get<long>(), e["preparation_time"].get<double>(),
                  e["settled"].get<bool>() ? 1 : 0);
    flow_csv += line;
    campaign["runs"].push_back(e);
  }
  core::write_file_atomically(partial / "flow_rates.csv", flow_csv);

  campaign["orifices"] = nlohmann::json::array();
  for (double orifice : spec.orifices) {
    std::vector<double> rates, prep;
    std::vector<std::filesystem::path> fields;
    long settled = 0;
    double longest_gap = 0.0;
    for (std::size_t k = 0; k < runs.size(); ++k) {
      if (runs[k].orifice != orifice) continue;
      const nlohmann::json& e = campaign["runs"][k];
      if (e["flow_rate"].is_number()) rates.push_back(e["flow_rate"].get<double>());
      prep.push_back(e["preparation_time"].get<double>());
      settled += e["settled"].get<bool>() ? 1 : 0;
      longest_gap = std::max(longest_gap, e["longest_gap_between_exits"].get<double>());
      fields.push_back(runs[k].dir / "velocity_field.csv");
    }
    const std::string stem = orifice_name(orifice) + "_velocity_field";
    dem::VelocityFieldPlot plot;
    char title[128];
    std::snprintf(title, sizeof title, "D = %g d: v_y [d/tau] averaged over %zu runs", orifice,
                  fields.size());
    plot.title = title;
    const std::vector<dem::VelocityFieldRow> rows =
        dem::write_velocity_field_average(fields, partial, stem, plot);
    plot.windows = dem::evolution_windows(rows, dem::kDefaultFieldPanels);  // those drawn

    const MeanError fr = mean_and_error(rates), pt = mean_and_error(prep);
    nlohmann::json o = {{"orifice", orifice},
                        {"runs", fr.n},
                        {"settled_runs", settled},
                        {"longest_gap_between_exits", longest_gap},
                        {"velocity_field_csv", stem + ".csv"}};
    put_mean_and_sem(o, "flow_rate", fr);
    put_mean_and_sem(o, "preparation_time", pt);
    o["velocity_field_png"] = std::filesystem::exists(partial / (stem + ".png"))
                                  ? nlohmann::json(stem + ".png")
                                  : nlohmann::json();  // null: gnuplot missing or failed
    o["velocity_field_windows_plotted"] = plot.windows;
    campaign["orifices"].push_back(o);
  }
  campaign["notes"] =
      "flow_rate_sem: standard error of the mean over runs (sample sd / sqrt(runs)); the "
      "velocity fields are sample-weighted averages over runs (dem/velocity_field_average.hpp); "
      "wall-clock figures are in campaign_timing.json, outside merged/";
  if (!provenance.is_null()) campaign["provenance"] = provenance;
  core::write_file_atomically(partial / "campaign.json", campaign.dump(2) + "\n");

  std::filesystem::remove_all(merged);
  std::filesystem::rename(partial, merged);
  return campaign;
}

}  // namespace anomdiff::validation
