// One rule for every module's `threads` option (core/thread_count.hpp).
#include "core/thread_count.hpp"

#include <gtest/gtest.h>

#include <thread>

namespace anomdiff::core {
namespace {

TEST(ThreadCount, AUserRequestIsKept) {
  EXPECT_EQ(resolve_thread_count(1), 1);
  EXPECT_EQ(resolve_thread_count(7), 7);
}

TEST(ThreadCount, ZeroOrLessMeansEveryHardwareThreadAndAtLeastOne) {
  const unsigned hw = std::thread::hardware_concurrency();
  const int expected = hw == 0 ? 1 : static_cast<int>(hw);
  EXPECT_EQ(resolve_thread_count(0), expected);
  EXPECT_EQ(resolve_thread_count(-3), expected);
  EXPECT_GE(resolve_thread_count(0), 1);
}

}  // namespace
}  // namespace anomdiff::core
