// estimate_solve_memory() (nlde/memory_estimate.hpp): an upper bound on solve()'s memory that
// grows with the cells, the order-4 pair and the output times, and puts --cells 1e9 far beyond
// any machine we run on.
#include "nlde/memory_estimate.hpp"

#include <gtest/gtest.h>

namespace anomdiff::nlde {
namespace {

constexpr double kGiB = 1024.0 * 1024.0 * 1024.0;
// Measured peak RSS (GNU time, `anomdiff nlde --cells N --t 1.01`): 266 MB at 1e6 cells,
// 2.59 GB at 1e7; the estimate must lie above both (it is an upper bound).
constexpr double kMeasuredBytes1e6 = 266e6;
constexpr double kMeasuredBytes1e7 = 2.59e9;

NldeProblem problem_with(int cells, int order = 2) {
  NldeProblem p;
  p.cells = cells;
  p.order = order;
  p.nu = 0.5;
  return p;
}

TEST(EstimateSolveMemory, BoundsTheMeasuredPeaks) {
  EXPECT_GT(estimate_solve_memory(problem_with(1000000), {}), kMeasuredBytes1e6);
  EXPECT_GT(estimate_solve_memory(problem_with(10000000), {}), kMeasuredBytes1e7);
  // ... and not by more than the documented factor ~2 (plus the output arrays).
  EXPECT_LT(estimate_solve_memory(problem_with(10000000), {}), 2.5 * kMeasuredBytes1e7);
}

TEST(EstimateSolveMemory, AThousandMillionCellsNeedHundredsOfGiB) {
  EXPECT_GT(estimate_solve_memory(problem_with(1000000000), {}), 400.0 * kGiB);
}

TEST(EstimateSolveMemory, OrderFourAndOutputTimesCount) {
  const double two = estimate_solve_memory(problem_with(1000), {});
  EXPECT_GT(estimate_solve_memory(problem_with(1000, 4), {}), 1.9 * two);
  NldeProblem many = problem_with(1000);
  many.times = {2.0, 3.0, 4.0, 5.0, 10.0};
  EXPECT_GT(estimate_solve_memory(many, {}), two);
}

TEST(EstimateSolveMemory, TheAccuracyControllerIsBoundedByMaxCells) {
  SolverOptions o;
  o.accuracy = 1e-6;
  // The cells of the problem are ignored under the controller: its largest mesh counts.
  EXPECT_EQ(estimate_solve_memory(problem_with(1000000000), o),
            estimate_solve_memory(problem_with(40), o));
  EXPECT_LT(estimate_solve_memory(problem_with(40), o), 1.0 * kGiB);
}

}  // namespace
}  // namespace anomdiff::nlde
