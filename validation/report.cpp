#include "validation/report.hpp"

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/atomic_file.hpp"

namespace anomdiff::validation {

namespace {

std::string format_number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", value);
  return buffer;
}

// Markdown table cells must not contain a bare '|'.
std::string cell(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '|') {
      out += "\\|";
    } else if (c == '\n') {
      out += ' ';
    } else {
      out += c;
    }
  }
  return out;
}

// "50" or "20-50": %g, so that 5000 grains are not written 5e+03.
std::string range(double low, double high) {
  char buffer[64];
  if (low == high) {
    std::snprintf(buffer, sizeof buffer, "%g", low);
  } else {
    std::snprintf(buffer, sizeof buffer, "%g-%g", low, high);
  }
  return buffer;
}

}  // namespace

std::string describe(const CampaignSettings& settings) {
  std::string text;
  for (const OrificeRuns& o : settings.orifices) {
    text += (text.empty() ? "" : "; ") + range(o.orifice, o.orifice) +
            " d: " + std::to_string(o.runs) + (o.runs == 1 ? " run" : " runs");
    if (o.planned > 0) text += " (of " + std::to_string(o.planned) + " planned)";
    text += " of " + range(static_cast<double>(o.grains_min), static_cast<double>(o.grains_max)) +
            " grains, " + range(o.duration_min, o.duration_max) + " tau of discharge";
    if (o.lammps_runs > 0) {
      text += o.lammps_runs == o.runs ? ", made by LAMMPS"
                                      : ", " + std::to_string(o.lammps_runs) + " made by LAMMPS";
    }
  }
  return text;
}

std::string to_markdown(const Report& report) {
  std::ostringstream md;
  md << "# " << report.title << "\n\n";
  if (!report.mode.empty()) md << "Mode: **" << report.mode << "**.\n\n";
  if (!report.commit.empty()) md << "Code: commit `" << report.commit << "`.\n\n";
  if (!report.campaign.orifices.empty()) {
    md << "Silo runs (claims 6-14) from `" << report.campaign.source
       << "`: " << describe(report.campaign) << ".\n\n";
  }

  md << "## Verification\n\n"
     << "Each check compares a computed value with an exact or independent reference. "
        "`digits` is -log10 of the relative error (capped at the reference's precision).\n\n"
     << "| section | check | reference | measured | tolerance | digits | verdict | basis |\n"
     << "|---|---|---|---|---|---|---|---|\n";
  for (const Check& c : report.checks) {
    md << "| " << cell(c.section) << " | " << cell(c.name) << " | " << cell(c.reference) << " | "
       << format_number(c.measured) << " | " << format_number(c.tolerance) << " | "
       << format_number(c.digits) << " | " << to_string(c.verdict) << " | " << cell(c.basis)
       << " |\n";
  }

  md << "\n## Validation against the seed paper\n\n"
     << "| # | claim | our result | verdict | reason |\n|---|---|---|---|---|\n";
  for (const Claim& c : report.claims) {
    md << "| " << c.id << " | " << cell(c.claim) << " | " << cell(c.result) << " | **"
       << to_string(c.verdict) << "** | " << cell(c.reason) << " |\n";
  }
  // The figures, each shown once, under the first claim that rests on it; the later claims
  // that use it are named in its caption.
  std::vector<std::string> shown;
  bool heading = false;
  for (const Claim& c : report.claims) {
    std::vector<std::string> fresh;
    for (const std::string& figure : c.figures) {
      if (std::find(shown.begin(), shown.end(), figure) == shown.end()) fresh.push_back(figure);
    }
    if (fresh.empty()) continue;
    if (!heading) {
      md << "\n### Figures\n";
      heading = true;
    }
    md << "\n**Claim " << c.id << "** (" << to_string(c.verdict) << ")\n";
    for (const std::string& figure : fresh) {
      std::string users;
      for (const Claim& other : report.claims) {
        if (std::find(other.figures.begin(), other.figures.end(), figure) != other.figures.end()) {
          users += (users.empty() ? "" : ", ") + std::to_string(other.id);
        }
      }
      md << "\n![claims " << users << ": " << figure << "](" << figure << ")\n";
      shown.push_back(figure);
    }
  }
  return md.str();
}

std::string claims_json(const Report& report) {
  nlohmann::json orifices = nlohmann::json::array();
  for (const OrificeRuns& o : report.campaign.orifices) {
    orifices.push_back({{"orifice", o.orifice},
                        {"runs", o.runs},
                        {"planned_runs", o.planned > 0 ? nlohmann::json(o.planned) : nullptr},
                        {"grains_min", o.grains_min},
                        {"grains_max", o.grains_max},
                        {"discharge_time_min", o.duration_min},
                        {"discharge_time_max", o.duration_max},
                        {"lammps_runs", o.lammps_runs}});
  }
  nlohmann::json array = nlohmann::json::array();
  for (const Claim& c : report.claims) {
    array.push_back({{"id", c.id},
                     {"claim", c.claim},
                     {"result", c.result},
                     {"verdict", std::string(to_string(c.verdict))},
                     {"reason", c.reason},
                     {"figures", c.figures}});
  }
  nlohmann::json out = {{"mode", report.mode},
                        {"commit", report.commit},
                        {"campaign", {{"source", report.campaign.source}, {"orifices", orifices}}},
                        {"claims", array}};
  if (!report.provenance.is_null()) out["provenance"] = report.provenance;
  return out.dump(2) + "\n";
}

std::string checks_json(const Report& report) {
  nlohmann::json array = nlohmann::json::array();
  for (const Check& c : report.checks) {
    array.push_back({{"section", c.section},
                     {"name", c.name},
                     {"reference", c.reference},
                     {"measured", c.measured},
                     {"tolerance", c.tolerance},
                     {"basis", c.basis},
                     {"digits", c.digits},
                     {"verdict", std::string(to_string(c.verdict))}});
  }
  return array.dump(2) + "\n";
}

void write_report(const Report& report, const std::filesystem::path& directory) {
  std::filesystem::create_directories(directory);
  core::write_file_atomically(directory / "checks.json", checks_json(report));
  core::write_file_atomically(directory / "claims.json", claims_json(report));
  core::write_file_atomically(directory / "report.md", to_markdown(report));
}

}  // namespace anomdiff::validation
