// The thread team of dem's parallel loops (core/thread_team.hpp): each thread runs the body once
// with its own index, a barrier orders every thread's writes before every thread's reads, waits
// that outlast the spin block and are woken, and a forked child gets a team of its own.
#include "core/thread_team.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstddef>
#include <thread>
#include <vector>

namespace anomdiff::core {
namespace {

TEST(ThreadTeam, EveryThreadRunsTheBodyOnceWithItsOwnIndex) {
  for (const int threads : {1, 2, 4}) {
    ThreadTeam team(threads);
    ASSERT_EQ(team.threads(), static_cast<std::size_t>(threads));
    std::vector<std::atomic<int>> calls(static_cast<std::size_t>(threads));
    constexpr int kRuns = 2000;
    for (int r = 0; r < kRuns; ++r) {
      team.run([&](std::size_t t) { calls.at(t).fetch_add(1); });
    }
    for (const auto& c : calls) EXPECT_EQ(c.load(), kRuns) << threads << " threads";
  }
}

// Every thread writes its slot, meets the others, reads every slot, meets them again: a read
// before a write of the same round, or a write of the next round before a read, would show.
// Four threads on a two-core machine also take the blocking path of the waits.
TEST(ThreadTeam, ABarrierOrdersEveryWriteBeforeItBeforeEveryReadAfterIt) {
  constexpr int kThreads = 4, kRounds = 500;
  ThreadTeam team(kThreads);
  std::vector<long> slot(kThreads, -1);
  std::vector<long> wrong(kThreads, 0);
  for (int run = 0; run < 3; ++run) {
    team.run([&](std::size_t t) {
      for (long round = 0; round < kRounds; ++round) {
        slot[t] = round * kThreads + static_cast<long>(t);
        team.barrier();
        for (std::size_t u = 0; u < kThreads; ++u) {
          if (slot[u] != round * kThreads + static_cast<long>(u)) ++wrong[t];
        }
        team.barrier();
      }
    });
  }
  for (const long w : wrong) EXPECT_EQ(w, 0);
}

// Waits longer than the spin (~100 us): the workers between two runs, the others at a barrier
// that one thread reaches late. Each must be woken, and the run's results must be complete.
TEST(ThreadTeam, WaitersThatBlockedAreWoken) {
  ThreadTeam team(3);
  std::vector<int> seen(3, 0);
  for (int run = 0; run < 5; ++run) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));  // the workers block
    std::vector<int> before(3, 0);
    team.run([&](std::size_t t) {
      if (t == 1) std::this_thread::sleep_for(std::chrono::milliseconds(5));
      before[t] = run + 1;
      team.barrier();  // threads 0 and 2 block here
      seen[t] = before[(t + 1) % 3];
    });
    for (const int s : seen) EXPECT_EQ(s, run + 1);
  }
}

TEST(ThreadTeam, ForEachRangeSplitsEveryIndexIntoContiguousRangesInThreadOrder) {
  ThreadTeam team(3);
  for (const std::size_t n : {0UL, 1UL, 2UL, 3UL, 10UL, 1000UL}) {
    std::vector<std::pair<std::size_t, std::size_t>> range(3);
    team.for_each_range(n, [&](std::size_t begin, std::size_t end, std::size_t t) {
      range[t] = {begin, end};
    });
    EXPECT_EQ(range.front().first, 0U) << n;
    EXPECT_EQ(range.back().second, n) << n;
    for (std::size_t t = 0; t < 3; ++t) {
      EXPECT_LE(range[t].first, range[t].second) << n;
      if (t > 0) {
        EXPECT_EQ(range[t].first, range[t - 1].second) << n;
      }
      // An even split: no range longer than another by more than one.
      EXPECT_LE(range[t].second - range[t].first, n / 3 + 1) << n;
    }
  }
}

TEST(ThreadTeam, TheCallersTeamIsKeptForOneCountAndMadeAnewForAnother) {
  ThreadTeam& two = thread_team(2);
  EXPECT_EQ(two.threads(), 2U);
  EXPECT_EQ(&thread_team(2), &two);
  EXPECT_EQ(thread_team(3).threads(), 3U);
  EXPECT_EQ(thread_team(0).threads(), 1U);  // at least the caller
  // Another thread has a team of its own.
  const ThreadTeam* here = &thread_team(2);
  const ThreadTeam* there = nullptr;
  std::thread([&] { there = &thread_team(2); }).join();
  EXPECT_NE(here, there);
}

// The campaign forks its workers (validation/campaign): a child whose parent had a team runs
// on a team of its own instead of waiting for workers that stayed in the parent.
TEST(ThreadTeam, AForkedChildGetsATeamOfItsOwn) {
  ThreadTeam& parent = thread_team(2);
  parent.run([](std::size_t) {});
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    std::atomic<int> calls{0};
    thread_team(2).run([&](std::size_t) { calls.fetch_add(1); });
    ::_exit(calls.load() == 2 ? 0 : 1);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
}

}  // namespace
}  // namespace anomdiff::core
