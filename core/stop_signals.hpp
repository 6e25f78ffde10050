// SIGINT and SIGTERM for long computations that can stop where they can resume (a silo run
// writes a checkpoint, a campaign finishes its running runs' checkpoints), and for work that
// must rather stop at once (a pile's preparation writes nothing until it is done). One flag for
// the whole process, so that scopes nest: a campaign's scope around its runs' scopes.
#pragma once

#include <signal.h>

namespace anomdiff::core {

// SIGINT's and SIGTERM's actions set to `handler` for a scope, the old ones put back after.
class SignalActions {
 public:
  explicit SignalActions(void (*handler)(int));
  ~SignalActions();
  SignalActions(const SignalActions&) = delete;
  SignalActions& operator=(const SignalActions&) = delete;

 private:
  struct sigaction old_int_ {
  }, old_term_{};
};

// While one lives, SIGINT and SIGTERM only record the signal (stop_requested()); the outermost
// scope clears the record when it starts, nested ones keep it (a signal between two runs stops
// the next one at its first step), and each restores the handlers it replaced.
class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  SignalActions actions_;
};

// The signal recorded since the outermost StopSignals began (0: none).
[[nodiscard]] int stop_requested() noexcept;

// SIGINT and SIGTERM at their default action (the process stops at once) for a scope, inside
// or outside a StopSignals; the handlers are restored after.
class DefaultSignals {
 public:
  DefaultSignals() : actions_(SIG_DFL) {}

 private:
  SignalActions actions_;
};

}  // namespace anomdiff::core
