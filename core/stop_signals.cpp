#include "core/stop_signals.hpp"

#include <atomic>
#include <csignal>

namespace anomdiff::core {

namespace {

volatile std::sig_atomic_t g_stop_signal = 0;
std::atomic<int> g_depth{0};  // StopSignals scopes alive

extern "C" void record_stop_signal(int sig) { g_stop_signal = sig; }

// The outermost scope clears the record before its handler is installed.
void (*entered_scope())(int) {
  if (g_depth.fetch_add(1) == 0) g_stop_signal = 0;
  return record_stop_signal;
}

}  // namespace

SignalActions::SignalActions(void (*handler)(int)) {
  struct sigaction sa {};
  sa.sa_handler = handler;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, &old_int_);
  sigaction(SIGTERM, &sa, &old_term_);
}

SignalActions::~SignalActions() {
  sigaction(SIGINT, &old_int_, nullptr);
  sigaction(SIGTERM, &old_term_, nullptr);
}

StopSignals::StopSignals() : actions_(entered_scope()) {}

StopSignals::~StopSignals() { g_depth.fetch_sub(1); }

int stop_requested() noexcept { return static_cast<int>(g_stop_signal); }

}  // namespace anomdiff::core
