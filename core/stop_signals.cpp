#include "core/stop_signals.hpp"

#include <signal.h>

#include <atomic>
#include <csignal>

namespace anomdiff::core {

namespace {

volatile std::sig_atomic_t g_stop_signal = 0;
std::atomic<int> g_depth{0};  // StopSignals scopes alive

extern "C" void record_stop_signal(int sig) { g_stop_signal = sig; }

struct Handlers {
  struct sigaction old_int {
  }, old_term{};

  explicit Handlers(void (*handler)(int)) {
    struct sigaction sa {};
    sa.sa_handler = handler;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int);
    sigaction(SIGTERM, &sa, &old_term);
  }
  void restore() const {
    sigaction(SIGINT, &old_int, nullptr);
    sigaction(SIGTERM, &old_term, nullptr);
  }
};

}  // namespace

struct StopSignals::Saved : Handlers {
  using Handlers::Handlers;
};
struct DefaultSignals::Saved : Handlers {
  using Handlers::Handlers;
};

StopSignals::StopSignals() {
  if (g_depth.fetch_add(1) == 0) g_stop_signal = 0;
  saved_ = new Saved(record_stop_signal);
}

StopSignals::~StopSignals() {
  saved_->restore();
  delete saved_;
  g_depth.fetch_sub(1);
}

int stop_requested() noexcept { return static_cast<int>(g_stop_signal); }

DefaultSignals::DefaultSignals() : saved_(new Saved(SIG_DFL)) {}

DefaultSignals::~DefaultSignals() {
  saved_->restore();
  delete saved_;
}

}  // namespace anomdiff::core
