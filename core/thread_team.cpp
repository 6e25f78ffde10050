#include "core/thread_team.hpp"

#include <unistd.h>

#include <algorithm>
#include <memory>

namespace anomdiff::core {

namespace {

// A wait spins on pause instructions for a few microseconds, then yields the CPU between looks
// for up to ~100 us more (with more threads than CPUs, the thread it waits for may need this
// one's CPU: a spin that only paused held it for nothing), then blocks.
constexpr int kPauses = 256;  // ~6 us
constexpr int kYields = 128;  // ~0.5-1 us each when no other thread wants the CPU

void pause() noexcept {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

// Returns once `counter` no longer holds `seen`: spins, then blocks on it. A waiter counts itself
// in `sleepers` before its last look, and publish() looks at `sleepers` after its increment
// (both sequentially consistent), so either the waiter sees the new value or the publisher sees
// the waiter and wakes it.
void await_change(std::atomic<std::uint32_t>& counter,
                  std::uint32_t seen,
                  std::atomic<std::uint32_t>& sleepers) noexcept {
  for (int i = 0; i < kPauses; ++i) {
    if (counter.load(std::memory_order_acquire) != seen) return;
    pause();
  }
  for (int i = 0; i < kYields; ++i) {
    if (counter.load(std::memory_order_acquire) != seen) return;
    std::this_thread::yield();
  }
  sleepers.fetch_add(1);
  while (counter.load() == seen) counter.wait(seen);
  sleepers.fetch_sub(1);
}

void publish(std::atomic<std::uint32_t>& counter, std::atomic<std::uint32_t>& sleepers) noexcept {
  counter.fetch_add(1);
  if (sleepers.load() > 0) counter.notify_all();
}

}  // namespace

ThreadTeam::ThreadTeam(int threads) {
  const int workers = std::max(1, threads) - 1;
  workers_.reserve(static_cast<std::size_t>(workers));
  for (int t = 1; t <= workers; ++t) {
    workers_.emplace_back([this, t] { work(static_cast<std::size_t>(t)); });
  }
}

ThreadTeam::~ThreadTeam() {
  stop_.store(true);
  publish(job_, sleepers_);
  for (std::thread& w : workers_) w.join();
}

void ThreadTeam::run_erased(const void* body, Call call) {
  if (workers_.empty()) {
    call(body, 0);
    return;
  }
  body_ = body;
  call_ = call;
  running_.store(static_cast<std::uint32_t>(workers_.size()));
  const std::uint32_t done = done_.load();
  publish(job_, sleepers_);  // releases body_, call_ and running_ to the workers
  call(body, 0);             // noexcept: the workers use the body, it must not leave by a throw
  await_change(done_, done, sleepers_);
  body_ = nullptr;
  call_ = nullptr;
}

void ThreadTeam::barrier() noexcept {
  if (workers_.empty()) return;
  const std::uint32_t passed = passed_.load();
  if (arrived_.fetch_add(1) + 1 == threads()) {
    arrived_.store(0);
    publish(passed_, sleepers_);
  } else {
    await_change(passed_, passed, sleepers_);
  }
}

void ThreadTeam::work(std::size_t t) noexcept {
  std::uint32_t seen = 0;
  for (;;) {
    await_change(job_, seen, sleepers_);
    seen = job_.load();
    if (stop_.load()) return;
    call_(body_, t);  // noexcept: an exception here terminates the program
    if (running_.fetch_sub(1) == 1) publish(done_, sleepers_);
  }
}

ThreadTeam& thread_team(int threads) {
  thread_local std::unique_ptr<ThreadTeam> team;
  thread_local pid_t made_in = 0;
  if (team && made_in != ::getpid()) {
    // The child of a fork(): the team's workers stayed in the parent; its object is left as is
    // (destroying it would wait for them).
    static_cast<void>(team.release());
  }
  if (!team || team->threads() != static_cast<std::size_t>(std::max(1, threads))) {
    team.reset();
    team = std::make_unique<ThreadTeam>(threads);
    made_in = ::getpid();
  }
  return *team;
}

}  // namespace anomdiff::core
