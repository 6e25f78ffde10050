#include "validation/campaign/campaign_runner.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <fstream>
#include <ios>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "core/stop_signals.hpp"
#include "dem/config_json.hpp"
#include "dem/floor.hpp"
#include "dem/pile.hpp"
#include "dem/run_silo.hpp"
#include "validation/campaign/campaign_merge.hpp"
#include "validation/campaign/campaign_mpi.hpp"

namespace anomdiff::validation {

namespace {

using Clock = std::chrono::steady_clock;

// A worker's outcome is one kind byte and the message of its exception, cut to this length so
// that it always fits the pipe's buffer (the worker writes it before it exits, the parent reads
// it after).
constexpr std::size_t kMaxOutcome = 4000;
constexpr auto kPollInterval = std::chrono::milliseconds(200);  // jobs parent: child status

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

long count_finished(const std::vector<CampaignRun>& runs) {
  long n = 0;
  for (const CampaignRun& r : runs) n += std::filesystem::exists(r.dir / "summary.json") ? 1 : 0;
  return n;
}

// "campaign: 4/6 runs done, ETA 1m10s" from the runs finished during this invocation.
class Progress {
 public:
  Progress(const std::vector<CampaignRun>& runs, bool quiet, std::string who)
      : runs_(runs), quiet_(quiet), who_(std::move(who)), at_start_(count_finished(runs)) {}

  long report(const std::string& event) const {
    const long done = count_finished(runs_);
    if (quiet_) return done;
    const long total = static_cast<long>(runs_.size()), now_done = done - at_start_;
    std::string eta = "ETA unknown";
    if (now_done > 0 && done < total) {
      const double left = seconds_since(start_) / now_done * (total - done);
      char buf[64];
      std::snprintf(buf, sizeof buf, "ETA %ldm%02lds", static_cast<long>(left) / 60,
                    static_cast<long>(left) % 60);
      eta = buf;
    } else if (done == total) {
      eta = "all done";
    }
    std::fprintf(stderr, "campaign%s: %s%s%ld/%ld runs done, %s\n", who_.c_str(), event.c_str(),
                 event.empty() ? "" : "; ", done, total, eta.c_str());
    return done;
  }
  [[nodiscard]] long finished_at_start() const { return at_start_; }

 private:
  const std::vector<CampaignRun>& runs_;
  bool quiet_;
  std::string who_;
  long at_start_;
  Clock::time_point start_ = Clock::now();
};

// Rethrows the exception in flight with the run named, keeping its kind (and so its exit code).
[[noreturn]] void rethrow_named(const CampaignRun& run) {
  const std::string p = "campaign run " + run_name(run) + " (" + run.dir.string() + "): ";
  try {
    throw;
  } catch (const CampaignInterrupted&) {
    throw;
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(p + e.what());
  } catch (const std::domain_error& e) {
    throw std::domain_error(p + e.what());
  } catch (const NumericalFailure& e) {
    throw NumericalFailure(p + e.what());
  } catch (const std::filesystem::filesystem_error& e) {
    throw std::ios_base::failure(p + e.what());
  } catch (const std::ios_base::failure& e) {
    throw std::ios_base::failure(p + e.what());
  } catch (const std::exception& e) {
    throw std::runtime_error(p + e.what());
  }
}

// The prepared pile of one seed, shared by every orifice of it whose closed floor is the
// shared one (dem/floor.hpp: 3.8, 11, 16 d; a run from the pile is byte-identical to one that
// prepared itself): DIR/piles/seed0001.pile, with its preparation figures (wall clock
// included, hence outside merged/) in seed0001.json. An orifice with a floor of its own has
// its own pile, DIR/piles/seed0001_D4.pile.
std::filesystem::path pile_path(const CampaignSpec& spec,
                                const std::filesystem::path& dir,
                                const CampaignRun& run) {
  char name[64];
  const auto seed = static_cast<unsigned long long>(run.seed);
  if (dem::floor_is_shared(run_config(spec, run).silo)) {
    std::snprintf(name, sizeof name, "seed%04llu.pile", seed);
  } else {
    std::snprintf(name, sizeof name, "seed%04llu_%s.pile", seed, orifice_name(run.orifice).c_str());
  }
  return dir / "piles" / name;
}

void ensure_pile(const CampaignSpec& spec,
                 const CampaignRun& run,
                 const std::filesystem::path& pile,
                 const CampaignOptions& exec,
                 bool show_progress) {
  if (std::filesystem::exists(pile)) return;
  dem::SiloConfig config = run_config(spec, run);
  config.output.threads = exec.threads_per_run;
  config.output.quiet = !show_progress;
  std::filesystem::create_directories(pile.parent_path());
  dem::PileSummary info;
  {
    // Stopped at once: prepare_pile writes no checkpoint and its file appears whole or not at
    // all, so a signal loses at most the preparation and leaves nothing half-written.
    const core::DefaultSignals stop_at_once;
    info = dem::prepare_pile(config, pile);
  }
  std::filesystem::path record = pile;
  record.replace_extension(".json");
  core::write_file_atomically(record, dem::pile_json_text(info));
}

// Runs, resumes or skips one run. Returns false when a signal interrupted it (checkpointed).
bool run_one(const CampaignSpec& spec,
             const CampaignRun& run,
             const std::filesystem::path& pile,
             const CampaignOptions& exec,
             bool show_run_progress) {
  try {
    const RunState state = inspect_run(spec, run);
    if (state == RunState::kFinished) return true;
    dem::SiloConfig config = run_config(spec, run);
    config.output.threads = exec.threads_per_run;
    config.output.quiet = !show_run_progress;
    dem::RunSiloOptions options;
    options.out_dir = run.dir;
    options.resume = state == RunState::kInterrupted;
    // Killed before its first checkpoint: nothing of it can be kept; start it again.
    if (state == RunState::kStarted) std::filesystem::remove_all(run.dir);
    if (!options.resume) {
      ensure_pile(spec, run, pile, exec, show_run_progress);
      options.from_pile = pile;
    }
    return dem::run_silo(config, options).completed;
  } catch (...) {
    rethrow_named(run);
  }
}

struct ShareOutcome {
  bool interrupted = false;
  std::exception_ptr failure;  // the first failed run's exception (named), if any
};

// The unit of work is a seed (all orifices of it: one pile serves them); seed u goes to
// process u mod n. Stops at the first failure or signal.
ShareOutcome run_share(const CampaignSpec& spec,
                       const std::filesystem::path& dir,
                       const std::vector<CampaignRun>& runs,
                       const CampaignOptions& exec,
                       int k,
                       int n,
                       const Progress& progress,
                       bool show_run_progress) {
  ShareOutcome out;
  const core::StopSignals signals;
  for (const CampaignRun& run : runs) {
    if (run.run % n != k) continue;
    if (inspect_run(spec, run) == RunState::kFinished) continue;
    const auto t0 = Clock::now();
    try {
      if (!run_one(spec, run, pile_path(spec, dir, run), exec, show_run_progress)) {
        out.interrupted = true;
        break;
      }
    } catch (...) {
      out.failure = std::current_exception();
      break;
    }
    char event[160];
    std::snprintf(event, sizeof event, "%s done in %.0f s", run_name(run).c_str(),
                  seconds_since(t0));
    progress.report(event);
    if (core::stop_requested() != 0) {  // arrived between two runs
      out.interrupted = true;
      break;
    }
  }
  return out;
}

void write_spec(const CampaignSpec& spec, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  core::write_file_atomically(dir / "campaign_spec.json", to_json(spec).dump(2) + "\n");
}

// Wall-clock figures, kept out of merged/ (which must not depend on how the runs were made).
void write_timing(const CampaignSpec& spec,
                  const std::vector<CampaignRun>& runs,
                  const std::filesystem::path& dir,
                  const std::string& mode,
                  int processes,
                  const CampaignOptions& exec,
                  long computed,
                  double wall) {
  nlohmann::json t;
  t["wall_seconds"] = wall;
  t["mode"] = mode;
  t["processes"] = processes;
  t["threads_per_run"] = exec.threads_per_run;
  t["runs_computed_now"] = computed;
  t["runs"] = nlohmann::json::array();
  double total = 0.0;
  for (const CampaignRun& run : runs) {
    std::ifstream in(run.dir / "timing.json");
    if (!in) continue;
    nlohmann::json rt = nlohmann::json::parse(in, nullptr, false);
    if (rt.is_discarded()) continue;
    nlohmann::json e;
    e["name"] = run_name(run);
    e["wall_seconds"] = rt.value("wall_seconds", 0.0);
    e["discharge_wall_seconds"] = rt.value("discharge_wall_seconds", 0.0);
    e["particle_steps_per_second"] = rt.value("particle_steps_per_second", 0.0);
    e["threads"] = rt.value("threads", 0);
    total += e["wall_seconds"].get<double>();
    t["runs"].push_back(e);
  }
  t["run_wall_seconds_total"] = total;
  t["piles"] = nlohmann::json::array();
  double piles = 0.0;
  std::set<std::filesystem::path> seen;  // one shared pile per seed, one per own-floor orifice
  for (const CampaignRun& run : runs) {
    std::filesystem::path record = pile_path(spec, dir, run);
    if (!seen.insert(record).second) continue;
    record.replace_extension(".json");
    std::ifstream in(record);
    if (!in) continue;
    nlohmann::json p = nlohmann::json::parse(in, nullptr, false);
    if (p.is_discarded()) continue;
    piles += p.value("wall_seconds", 0.0);
    t["piles"].push_back({{"seed", run.seed},
                          {"wall_seconds", p.value("wall_seconds", 0.0)},
                          {"preparation_time", p.value("preparation_time", 0.0)},
                          {"settled", p.value("settled", false)}});
  }
  t["pile_wall_seconds_total"] = piles;
  core::write_file_atomically(dir / "campaign_timing.json", t.dump(2) + "\n");
}

}  // namespace

void validate(const CampaignOptions& exec) {
  if (exec.jobs < 1) {
    throw std::invalid_argument("CampaignOptions.jobs = " + std::to_string(exec.jobs) +
                                ": must be >= 1");
  }
  if (exec.threads_per_run < 1) {
    throw std::invalid_argument("CampaignOptions.threads_per_run = " +
                                std::to_string(exec.threads_per_run) + ": must be >= 1");
  }
}

namespace {

// The names of the unfinished runs of worker k of n, for its failure message.
std::string unfinished_of(const std::vector<CampaignRun>& runs, int k, int n) {
  std::string names;
  for (const CampaignRun& run : runs) {
    if (run.run % n == k && !std::filesystem::exists(run.dir / "summary.json")) {
      names += (names.empty() ? "" : ", ") + run_name(run);
    }
  }
  return names.empty() ? "none" : names;
}

// How a worker's share ended, as it sends it to the parent: "0" done, "i" interrupted (its
// running run wrote a checkpoint), else a kind byte (u: invalid input, n: numerical failure,
// o: I/O, e: anything else) and the message.
std::string run_share_outcome(const CampaignSpec& spec,
                              const std::filesystem::path& dir,
                              const std::vector<CampaignRun>& runs,
                              const CampaignOptions& exec,
                              int k,
                              int n) {
  try {
    const Progress quiet(runs, true, "");
    const ShareOutcome mine = run_share(spec, dir, runs, exec, k, n, quiet, false);
    if (mine.failure) std::rethrow_exception(mine.failure);
    return mine.interrupted ? "i" : "0";
  } catch (const std::invalid_argument& e) {
    return std::string("u") + e.what();
  } catch (const NumericalFailure& e) {
    return std::string("n") + e.what();
  } catch (const std::filesystem::filesystem_error& e) {
    return std::string("o") + e.what();
  } catch (const std::ios_base::failure& e) {
    return std::string("o") + e.what();
  } catch (const std::exception& e) {
    return std::string("e") + e.what();
  } catch (...) {
    return "eunknown exception";
  }
}

// The child of fork(): runs share k of n, writes its outcome to fd and leaves without the
// parent's exit handlers or buffered output.
[[noreturn]] void run_worker_child(int fd,
                                   const CampaignSpec& spec,
                                   const std::filesystem::path& dir,
                                   const std::vector<CampaignRun>& runs,
                                   const CampaignOptions& exec,
                                   int k,
                                   int n) {
  std::string outcome = run_share_outcome(spec, dir, runs, exec, k, n);
  outcome.resize(std::min(outcome.size(), kMaxOutcome));
  std::size_t written = 0;
  while (written < outcome.size()) {
    const ssize_t w = ::write(fd, outcome.data() + written, outcome.size() - written);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) break;
    written += static_cast<std::size_t>(w);
  }
  ::close(fd);
  std::fflush(stderr);
  ::_exit(0);
}

std::string read_outcome(int fd) {
  std::string outcome;
  char buffer[512];
  while (true) {
    const ssize_t r = ::read(fd, buffer, sizeof buffer);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) break;
    outcome.append(buffer, static_cast<std::size_t>(r));
  }
  ::close(fd);
  return outcome;
}

struct Worker {
  pid_t pid = -1;
  int fd = -1;
  std::string outcome;  // empty: it died without saying (a signal)
  int signal = 0;
};

// `jobs` local worker processes (fork), each running its share of the runs (k, k + K, ...);
// waits for all of them, forwarding SIGINT/SIGTERM, and rethrows the first failure as the
// exception kind the worker met.
void run_jobs(const CampaignSpec& spec,
              const std::vector<CampaignRun>& runs,
              const std::filesystem::path& dir,
              const CampaignOptions& exec,
              const Progress& progress) {
  const int n = exec.jobs;
  const core::StopSignals signals;
  std::vector<Worker> workers(static_cast<std::size_t>(n));
  std::fflush(nullptr);  // nothing buffered is written twice by the children
  for (int k = 0; k < n; ++k) {
    int fds[2];
    pid_t pid = -1;
    if (::pipe(fds) == 0) {
      pid = ::fork();
      if (pid == 0) {
        ::close(fds[0]);
        run_worker_child(fds[1], spec, dir, runs, exec, k, n);
      }
      ::close(fds[1]);
      if (pid < 0) ::close(fds[0]);
    }
    if (pid < 0) {
      const int error = errno;
      for (int j = 0; j < k; ++j) ::kill(workers[static_cast<std::size_t>(j)].pid, SIGTERM);
      for (int j = 0; j < k; ++j) ::waitpid(workers[static_cast<std::size_t>(j)].pid, nullptr, 0);
      throw std::runtime_error(std::string("campaign: cannot start a worker: ") +
                               std::strerror(error));
    }
    workers[static_cast<std::size_t>(k)].pid = pid;
    workers[static_cast<std::size_t>(k)].fd = fds[0];
  }
  int running = n;
  long last_done = progress.finished_at_start();
  bool forwarded = false;
  while (running > 0) {
    for (Worker& w : workers) {
      if (w.pid < 0) continue;
      int status = 0;
      const pid_t r = ::waitpid(w.pid, &status, WNOHANG);
      if (r == w.pid) {
        w.outcome = read_outcome(w.fd);
        if (WIFSIGNALED(status)) w.signal = WTERMSIG(status);
        w.pid = -1;
        --running;
      } else if (r < 0 && errno != EINTR) {
        throw std::runtime_error(std::string("campaign: waitpid: ") + std::strerror(errno));
      }
    }
    if (core::stop_requested() != 0 && !forwarded) {
      // A terminal's Ctrl-C reached the workers already; a kill of this process alone did not.
      for (const Worker& w : workers) {
        if (w.pid > 0) ::kill(w.pid, SIGTERM);
      }
      forwarded = true;
    }
    if (running > 0) std::this_thread::sleep_for(kPollInterval);
    if (const long done = count_finished(runs); done != last_done) {
      last_done = progress.report("");
    }
  }
  bool interrupted = forwarded;
  for (int k = 0; k < n; ++k) {
    const Worker& w = workers[static_cast<std::size_t>(k)];
    if (w.outcome == "0") continue;
    if (w.outcome == "i" || (w.outcome.empty() && (w.signal == SIGTERM || w.signal == SIGINT))) {
      interrupted = true;
      continue;
    }
    const std::string why =
        w.outcome.empty() ? "killed by signal " + std::to_string(w.signal) : w.outcome.substr(1);
    const std::string msg = "campaign: worker " + std::to_string(k) + "/" + std::to_string(n) +
                            " failed: " + why +
                            "; its unfinished runs: " + unfinished_of(runs, k, n) +
                            "; finished runs are kept, run the same command again to continue";
    const char kind = w.outcome.empty() ? 'e' : w.outcome[0];
    if (kind == 'u') throw std::invalid_argument(msg);
    if (kind == 'n') throw NumericalFailure(msg);
    if (kind == 'o') throw std::ios_base::failure(msg);
    throw std::runtime_error(msg);
  }
  if (interrupted) {
    throw CampaignInterrupted(
        "campaign interrupted: the running runs wrote checkpoints; run the same command again "
        "to resume");
  }
}

// Checks every run directory against the spec before anything runs (exit 2 on a mismatch).
void inspect_all(const CampaignSpec& spec, const std::vector<CampaignRun>& runs) {
  for (const CampaignRun& run : runs) static_cast<void>(inspect_run(spec, run));
}

}  // namespace

void run_campaign(const CampaignSpec& spec,
                  const std::filesystem::path& dir,
                  const CampaignOptions& execution) {
  const auto t0 = Clock::now();
  validate(spec);
  validate(execution);
  const MpiWorld world = mpi_world();
  const std::vector<CampaignRun> runs = campaign_runs(spec, dir);
  inspect_all(spec, runs);

  if (world.active) {
    const std::string who =
        "[rank " + std::to_string(world.rank) + "/" + std::to_string(world.size) + "]";
    if (world.rank == 0) write_spec(spec, dir);
    const Progress progress(runs, execution.quiet, who);
    if (world.rank == 0 && !execution.quiet) {
      progress.report("starting on " + std::to_string(world.size) + " MPI ranks");
    }
    const ShareOutcome mine =
        run_share(spec, dir, runs, execution, world.rank, world.size, progress, false);
    // The barrier before the merge, and the vote: every rank learns whether any run failed or
    // was interrupted, so that all ranks end the same way (none waits for a dead partner).
    const long failed = mpi_sum(mine.failure ? 1 : 0);
    const long interrupted = mpi_sum(mine.interrupted ? 1 : 0);
    if (mine.failure) std::rethrow_exception(mine.failure);
    if (failed > 0) {
      throw std::runtime_error("campaign: " + std::to_string(failed) +
                               " rank(s) had a failed run (their messages are on stderr)");
    }
    if (interrupted > 0) {
      throw CampaignInterrupted(
          "campaign interrupted: the running runs wrote checkpoints; run the same command again "
          "to resume");
    }
    if (world.rank == 0) {
      merge_campaign(spec, dir, execution.provenance);
      write_timing(spec, runs, dir, "mpi", world.size, execution,
                   static_cast<long>(runs.size()) - progress.finished_at_start(),
                   seconds_since(t0));
      if (!execution.quiet) progress.report("merged into " + (dir / "merged").string());
    }
    return;
  }

  write_spec(spec, dir);
  const Progress progress(runs, execution.quiet, "");
  if (execution.jobs > 1) {
    if (!execution.quiet) {
      progress.report("starting " + std::to_string(execution.jobs) + " worker processes");
    }
    run_jobs(spec, runs, dir, execution, progress);
  } else {
    const ShareOutcome all =
        run_share(spec, dir, runs, execution, 0, 1, progress, !execution.quiet);
    if (all.failure) std::rethrow_exception(all.failure);
    if (all.interrupted) {
      throw CampaignInterrupted(
          "campaign interrupted: the running run wrote a checkpoint; run the same command again "
          "to resume");
    }
  }
  merge_campaign(spec, dir, execution.provenance);
  write_timing(spec, runs, dir, execution.jobs > 1 ? "jobs" : "serial", execution.jobs, execution,
               static_cast<long>(runs.size()) - progress.finished_at_start(), seconds_since(t0));
  if (!execution.quiet) progress.report("merged into " + (dir / "merged").string());
}

}  // namespace anomdiff::validation
