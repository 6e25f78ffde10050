#include "validation/sensitivity.hpp"

#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <span>
#include <stdexcept>

#include "core/atomic_file.hpp"
#include "validation/cases/silo_evidence.hpp"
#include "validation/cases/silo_readings.hpp"
#include "validation/validate.hpp"

namespace anomdiff::validation {

namespace {

using RunsByOrifice = std::map<double, std::vector<std::filesystem::path>>;

RunsByOrifice runs_of(const std::filesystem::path& dir) {
  RunsByOrifice runs = find_silo_runs(dir);
  if (runs.empty()) {
    throw std::invalid_argument("sensitivity: no anomdiff silo runs (summary.json) under " +
                                dir.string());
  }
  return runs;
}

// "5000 grains, 50 tau, rough floor, Eq. 1 as printed" from a run's config.json.
std::string settings_of(const std::filesystem::path& run) {
  std::ifstream in(run / "config.json");
  try {
    const nlohmann::json c = nlohmann::json::parse(in);
    return std::to_string(c.at("silo").at("grains").get<long>()) + " grains, " +
           format_number(c.at("protocol").at("discharge_time").get<double>()) + " tau, " +
           c.at("silo").at("floor").get<std::string>() + " floor, " +
           (c.at("contact").at("clamp_normal_force").get<bool>() ? "F_n clamped at 0"
                                                                 : "Eq. 1 as printed");
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument((run / "config.json").string() + ": " + e.what());
  }
}

std::vector<OrificeEvidence> analyse(const RunsByOrifice& runs,
                                     int count,
                                     const std::string& name,
                                     bool quiet) {
  std::vector<OrificeEvidence> evidence;
  for (const auto& [orifice, dirs] : runs) {
    const std::vector<std::filesystem::path> first(
        dirs.begin(), dirs.begin() + std::min<std::ptrdiff_t>(count, std::ssize(dirs)));
    if (!quiet) {
      std::fprintf(stderr, "sensitivity: %s, D = %g d (%zu runs)\n", name.c_str(), orifice,
                   first.size());
    }
    evidence.push_back(analyse_orifice(orifice, first));
  }
  return evidence;
}

}  // namespace

void validate(const SensitivityOptions& options) {
  if (options.runs < 0) {
    throw std::invalid_argument("sensitivity: SensitivityOptions.runs " +
                                std::to_string(options.runs) + ": must be >= 0");
  }
}

SensitivityTable run_sensitivity(const SensitivityOptions& options) {
  validate(options);
  const RunsByOrifice base = runs_of(options.default_campaign);
  std::vector<RunsByOrifice> alts;
  int fewest = std::numeric_limits<int>::max();
  for (const auto& [o, dirs] : base) fewest = std::min(fewest, static_cast<int>(dirs.size()));
  for (const SensitivityCampaign& c : options.alternatives) {
    alts.push_back(runs_of(c.dir));
    for (const auto& [o, dirs] : base) {
      const auto it = alts.back().find(o);
      if (it == alts.back().end()) {
        throw std::invalid_argument("sensitivity: " + c.dir.string() + " (" + c.name +
                                    ") has no runs of the " + format_number(o) + " d orifice");
      }
      fewest = std::min(fewest, static_cast<int>(it->second.size()));
    }
  }
  SensitivityTable t;
  t.runs = options.runs > 0 ? std::min(options.runs, fewest) : fewest;

  std::vector<std::vector<Claim>> columns;
  const std::vector<OrificeEvidence> ev = analyse(base, t.runs, "default", options.quiet);
  t.columns.push_back("default");
  t.settings.push_back(settings_of(base.begin()->second.front()) + ", x-strip velocity");
  columns.push_back(silo_claim_verdicts(default_reading(ev)));
  for (std::size_t k = 0; k < alts.size(); ++k) {
    const std::vector<OrificeEvidence> alt =
        analyse(alts[k], t.runs, options.alternatives[k].name, options.quiet);
    t.columns.push_back(options.alternatives[k].name);
    t.settings.push_back(settings_of(alts[k].begin()->second.front()));
    columns.push_back(silo_claim_verdicts(default_reading(alt)));
  }
  for (FlowRemoval removal : {FlowRemoval::kWindowMean, FlowRemoval::kPerLagStrip}) {
    t.columns.push_back(std::string("mean flow: ") + flow_removal_name(removal));
    t.settings.push_back(std::string("default runs; claim 9 ") +
                         (removal == FlowRemoval::kPerLagStrip ? "per lag (its default)"
                                                               : "with one velocity per strip"));
    columns.push_back(silo_claim_verdicts(under_reading(ev, removal)));
  }
  for (std::size_t i = 0; i < columns[0].size(); ++i) {
    SensitivityRow row;
    row.id = columns[0][i].id;
    row.claim = columns[0][i].claim;
    std::vector<Verdict> judged;  // the columns that may flip it
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const Verdict v = columns[c][i].verdict;
      row.verdicts.push_back(v);
      // Claim 9's static reading leaves the acceleration in its MSD (silo_readings.hpp): shown,
      // not judged.
      const bool static_early =
          row.id == 9 &&
          t.columns[c] == std::string("mean flow: ") + flow_removal_name(FlowRemoval::kWindowMean);
      if (!static_early) judged.push_back(v);
    }
    row.flips = decided_verdicts_conflict(judged);
    t.rows.push_back(std::move(row));
  }
  return t;
}

void write_sensitivity(const SensitivityTable& t,
                       const std::filesystem::path& dir,
                       const nlohmann::json& provenance) {
  std::filesystem::create_directories(dir);
  std::string md =
      "# How each silo verdict depends on the readings\n\n"
      "Produced by `anomdiff sensitivity` (docs/validation.md \"Sensitivity\"). Each column is "
      "the verdict of claims 6-14 on " +
      std::to_string(t.runs) +
      " runs per orifice (the first in seed order) under one reading; only the reading "
      "differs between columns. A claim **flips** when one reading holds and another fails; "
      "such a claim is marked *depends on the reading* in the main report when the report is "
      "given this table (docs/validation.md \"Sensitivity\"). An inconclusive cell "
      "contradicts nothing.\n\n";
  md += "| column | settings |\n|---|---|\n";
  for (std::size_t c = 0; c < t.columns.size(); ++c) {
    md += "| " + t.columns[c] + " | " + t.settings[c] + " |\n";
  }
  md += "\n| claim |";
  for (const std::string& c : t.columns) md += " " + c + " |";
  md += " flips? |\n|---|";
  for (std::size_t c = 0; c < t.columns.size(); ++c) md += "---|";
  md += "---|\n";
  nlohmann::json j;
  j["runs_per_orifice"] = t.runs;
  j["columns"] = t.columns;
  j["settings"] = t.settings;
  j["claims"] = nlohmann::json::array();
  for (const SensitivityRow& r : t.rows) {
    md.append("| ").append(std::to_string(r.id)).append(" |");
    nlohmann::json verdicts = nlohmann::json::object();
    for (std::size_t c = 0; c < r.verdicts.size(); ++c) {
      md.append(" ").append(to_string(r.verdicts[c])).append(" |");
      verdicts[t.columns[c]] = std::string(to_string(r.verdicts[c]));
    }
    md += r.flips ? " **yes** |\n" : " no |\n";
    j["claims"].push_back(
        {{"id", r.id}, {"claim", r.claim}, {"verdicts", verdicts}, {"flips", r.flips}});
  }
  md +=
      "\nClaim 9's column \"mean flow: window mean velocity\" uses one velocity per x strip for "
      "the early MSD (the static reading), which leaves the flow's acceleration in the MSD; it "
      "is shown but cannot flip the claim, which is decided on the per-lag reading.\n";
  core::write_file_atomically(dir / "sensitivity.md", md);
  if (!provenance.is_null()) j["provenance"] = provenance;
  core::write_file_atomically(dir / "sensitivity.json", j.dump(2) + "\n");
}

void apply_sensitivity(std::vector<Claim>& claims, const std::filesystem::path& json) {
  std::ifstream in(json);
  if (!in)
    throw std::invalid_argument("ValidationOptions.sensitivity " + json.string() +
                                ": cannot be read");
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    const int runs = j.at("runs_per_orifice").get<int>();
    for (const nlohmann::json& row : j.at("claims")) {
      const int id = row.at("id").get<int>();
      std::string list;
      for (const auto& [column, verdict] : row.at("verdicts").items()) {
        list += (list.empty() ? "" : "; ") + column + ": " + verdict.get<std::string>();
      }
      for (Claim& c : claims) {
        if (c.id != id) continue;
        if (row.at("flips").get<bool>()) {
          c.verdict = Verdict::kDependsOnReading;
          c.reason = "the readings disagree on " + std::to_string(runs) +
                     " runs per orifice (docs/results/sensitivity.md: " + list + "). " + c.reason;
        } else {
          c.reason += " Sensitivity (" + std::to_string(runs) + " runs per orifice): " + list + ".";
        }
      }
    }
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument("ValidationOptions.sensitivity " + json.string() + ": " + e.what());
  }
}

}  // namespace anomdiff::validation
