#include "dem/run_start.hpp"

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <system_error>
#include <utility>
#include <vector>

#include "core/atomic_file.hpp"
#include "dem/detail/json_forms.hpp"
#include "dem/pile.hpp"

namespace anomdiff::dem {

namespace {

std::string describe_difference(const nlohmann::json& a, const nlohmann::json& b) {
  std::string diffs;
  for (auto it = a.begin(); it != a.end(); ++it) {
    if (!it->is_object()) continue;
    for (auto kt = it->begin(); kt != it->end(); ++kt) {
      const auto& other = b.contains(it.key()) ? b[it.key()] : nlohmann::json();
      if (!other.contains(kt.key()) || other[kt.key()] != kt.value()) {
        diffs += " " + it.key() + "." + kt.key() + " (run: " + kt.value().dump() +
                 ", given: " + (other.contains(kt.key()) ? other[kt.key()].dump() : "-") + ")";
      }
    }
  }
  return diffs;
}

// What a fresh run writes before its first checkpoint: config.json and the .part streams.
void remove_unstarted_run(const std::filesystem::path& dir) {
  std::error_code ignored;
  std::filesystem::remove(dir / "config.json", ignored);
  std::filesystem::remove(dir / "checkpoint.bin.tmp", ignored);
  for (const auto& entry : std::filesystem::directory_iterator(dir, ignored)) {
    if (entry.path().extension() == ".part") std::filesystem::remove(entry.path(), ignored);
  }
}

[[noreturn]] void refuse_existing_run(const std::filesystem::path& dir) {
  throw std::invalid_argument("RunSiloOptions.out_dir " + dir.string() +
                              ": already holds a run (config.json); use RunSiloOptions.resume " +
                              dir.string() + " or another directory");
}

}  // namespace

std::optional<RunSiloResult> finished_run(const std::filesystem::path& dir,
                                          const SiloConfig& config) {
  if (!std::filesystem::is_directory(dir)) {
    throw std::invalid_argument("RunSiloOptions.resume " + dir.string() + ": not a directory");
  }
  if (!std::filesystem::exists(dir / "summary.json")) return std::nullopt;
  std::ifstream sin(dir / "summary.json"), tin(dir / "timing.json");
  const nlohmann::json summary = nlohmann::json::parse(sin);
  if (summary.at("settings") != summary_settings(config)) {
    throw std::invalid_argument("RunSiloOptions.resume " + dir.string() +
                                ": settings differ from the finished run's");
  }
  RunSiloResult done;
  done.completed = true;
  done.summary = silo_summary_from_json(summary);
  done.summary.settings = config;  // equal to the run's, as checked
  if (tin) done.timing = silo_timing_from_json(nlohmann::json::parse(tin));
  if (!config.output.quiet) std::fprintf(stderr, "silo: %s is already complete\n", dir.c_str());
  return done;
}

Checkpoint start_fresh_run(const std::filesystem::path& dir,
                           const std::string& config_text,
                           const std::filesystem::path& from_pile,
                           const SiloConfig& config,
                           SiloSimulation& sim,
                           SiloOutputs& outputs) {
  if (std::filesystem::exists(dir / "config.json")) refuse_existing_run(dir);
  Checkpoint pile;
  if (!from_pile.empty()) pile = read_pile(from_pile, config);  // or throws
  std::filesystem::create_directories(dir);
  // config.json claims the directory: created only if absent (link(2)), so of two runs
  // started into one --out at once exactly one goes on and the other is refused here, before
  // it writes anything (a check of exists() and a rename let both through, or broke one with
  // an I/O error on the shared temporary name).
  if (!core::create_file_exclusively(dir / "config.json", config_text)) refuse_existing_run(dir);
  // Until its first checkpoint exists the directory holds no run that --resume could
  // continue: a failure before then (a full disk) removes what was written, so that --out
  // can use the directory again (issue 14, item 11).
  try {
    Checkpoint ck;
    outputs.start();
    ck.config_json = config_text;
    if (from_pile.empty()) {
      outputs.observe(sim);  // t = 0 of the kinetic-energy series
    } else {
      // Exactly where a run that prepared the pile itself stands after its settling step,
      // before that step's observe(): its earlier energy rows, its state, the opening.
      outputs.append_energy_rows(pile.energy_rows);
      sim.restore(pile.simulation);
      sim.open_outlet();
      outputs.observe(sim);
      if (!config.output.quiet) {
        std::fprintf(stderr, "silo: opened the pile %s (prepared for %.2f tau)\n",
                     from_pile.c_str(), sim.open_time());
      }
    }
    ck.simulation = sim.state();
    ck.outputs = outputs.checkpoint_state();
    write_checkpoint(dir, ck);  // from here on the run is resumable
    return ck;
  } catch (...) {
    remove_unstarted_run(dir);
    throw;
  }
}

// The streams a resume continues must be what the checkpoint wrote (SiloOutputs::resume
// verifies length and checksum). The newest checkpoint whose streams match is used: a stream
// cut back after checkpoint.bin may still hold all that checkpoint.prev.bin wrote.
Checkpoint resume_run(const std::filesystem::path& dir,
                      const std::string& config_text,
                      const SiloConfig& config,
                      SiloSimulation& sim,
                      SiloOutputs& outputs) {
  std::vector<std::pair<std::string, Checkpoint>> found = read_checkpoints(dir);
  if (found.front().second.config_json != config_text) {
    nlohmann::json old;
    try {
      old = nlohmann::json::parse(found.front().second.config_json);
    } catch (const nlohmann::json::exception& e) {
      throw std::invalid_argument("RunSiloOptions.resume " + dir.string() + ": " +
                                  found.front().first + ": bad configuration: " + e.what());
    }
    throw std::invalid_argument(
        "RunSiloOptions.resume " + dir.string() +
        ": settings differ from the run's:" + describe_difference(old, to_json(config)));
  }
  const bool quiet = config.output.quiet;
  std::string first_reason;
  for (auto& [name, c] : found) {
    if (c.config_json != config_text) continue;
    try {
      outputs.resume(c.outputs);
    } catch (const std::invalid_argument& e) {
      if (first_reason.empty()) first_reason = e.what();
      continue;
    }
    if (!quiet && name != found.front().first) {
      std::fprintf(stderr, "silo: warning: %s; resumed from %s instead\n", first_reason.c_str(),
                   name.c_str());
    }
    sim.restore(c.simulation);
    if (!quiet) {
      std::fprintf(stderr, "silo: resumed %s at t = %.4f tau\n", dir.c_str(), sim.time());
    }
    return std::move(c);
  }
  throw std::invalid_argument(first_reason);
}

}  // namespace anomdiff::dem
