// The CVODE method-of-lines solver (nlde/mol_solver.hpp) and solve() (nlde/nlde_solve.hpp):
// conservation, positivity, statistics, the failure and exception paths, and a Dirichlet case
// with a closed-form solution.
#include "nlde/mol_solver.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "nlde/nlde_solve.hpp"
#include "tests/testing/near.hpp"

namespace anomdiff::nlde {
namespace {

struct ConservationCase {
  double nu;
  bool half_line;
  MeshKind mesh;
};

class Conservation : public ::testing::TestWithParam<ConservationCase> {};

// Issue requirement: mass conserved to <= 1e-12 relative with zero-flux boundaries, and
// p >= 0 at every output.
TEST_P(Conservation, MassToRoundingAndNonnegativeOutputs) {
  constexpr double kMassTolerance = 1e-12;  // the bound; measured ~1e-15
  const ConservationCase c = GetParam();
  NldeProblem problem;
  problem.nu = c.nu;
  problem.times = {1.5, 3.0, 10.0, 30.0};
  problem.cells = 200;
  problem.half_line = c.half_line;
  problem.mesh = c.mesh;
  SolverOptions options;
  options.rtol = 1e-7;
  const NldeResult r = solve(problem, options);
  ASSERT_EQ(r.status, SolveStatus::kSuccess) << r.message;
  ASSERT_EQ(r.outputs.size(), 4u);
  for (const NldeOutput& out : r.outputs) {
    EXPECT_LT(std::abs(out.mass / r.mass_initial - 1.0), kMassTolerance) << "t = " << out.t;
    EXPECT_GE(out.min_p, 0.0) << "t = " << out.t;
  }
  EXPECT_GT(r.stats.steps, 0);
  EXPECT_GE(r.stats.rhs_evals, r.stats.steps);
  EXPECT_GT(r.stats.jacobian_evals, 0);
  EXPECT_GT(r.stats.nonlinear_iterations, 0);
}

INSTANTIATE_TEST_SUITE_P(Regimes,
                         Conservation,
                         ::testing::Values(ConservationCase{0.5, false, MeshKind::kSinh},
                                           ConservationCase{0.5, true, MeshKind::kSinh},
                                           ConservationCase{1.0, false, MeshKind::kUniform},
                                           ConservationCase{2.0, false, MeshKind::kUniform},
                                           ConservationCase{3.0, true, MeshKind::kSinh},
                                           ConservationCase{3.0, false, MeshKind::kUniform}));

TEST(MolSolver, ConstraintOptionKeepsEveryValueNonnegative) {
  NldeProblem problem;
  problem.nu = 3.0;
  problem.times = {2.0, 10.0};
  problem.cells = 100;
  SolverOptions options;
  options.nonnegative = true;
  const NldeResult r = solve(problem, options);
  ASSERT_EQ(r.status, SolveStatus::kSuccess) << r.message;
  for (const NldeOutput& out : r.outputs) EXPECT_GE(out.min_p, 0.0);
}

TEST(MolSolver, StepLimitGivesAFailureNamingTheFlagTimeAndStep) {
  NldeProblem problem;
  problem.nu = 2.0;
  problem.times = {100.0};
  problem.cells = 50;
  problem.mode = SolveMode::kPhysical;  // the moving front needs far more than 5 steps
  SolverOptions options;
  options.max_steps = 5;
  const NldeResult r = solve(problem, options);
  EXPECT_EQ(r.status, SolveStatus::kFailure);
  EXPECT_NE(r.message.find("CV_TOO_MUCH_WORK"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("at t = "), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("step size h = "), std::string::npos) << r.message;
  EXPECT_TRUE(r.outputs.empty());
  EXPECT_EQ(r.stats.steps, 5);
}

TEST(MolSolver, ExceptionInTheRhsIsRethrownNotPropagatedThroughC) {
  const Grid g = make_grid({MeshKind::kUniform, 10, 1.0, 1.0, false});
  MolEquation e;
  e.source = [](double, double t) -> double {
    if (t > 0.5) throw std::runtime_error("source failed at t > 0.5");
    return 0.0;
  };
  const std::vector<double> p0(10, 1.0);
  const std::vector<double> t_out = {1.0};
  try {
    (void)integrate(e, g, p0, 0.0, t_out);
    FAIL() << "expected the source's exception";
  } catch (const std::runtime_error& error) {
    EXPECT_STREQ(error.what(), "source failed at t > 0.5");
  }
}

// Heat equation on [0, 1] with p = 0 at both ends: p = exp(-pi^2 D t) sin(pi x) exactly.
TEST(MolSolver, DirichletHeatEquationDecaysAsTheFirstSineMode) {
  constexpr int kCells = 200;
  constexpr double kD = 0.3;
  std::vector<double> faces(kCells + 1);
  for (int i = 0; i <= kCells; ++i) faces[i] = static_cast<double>(i) / kCells;
  const Grid g(faces);
  MolEquation e;
  e.D = kD;
  e.left = {BoundaryKind::kDirichlet, 0.0};
  e.right = {BoundaryKind::kDirichlet, 0.0};
  std::vector<double> p0(kCells);
  auto cell_average = [&](int i, double amplitude) {
    return amplitude * (std::cos(M_PI * faces[i]) - std::cos(M_PI * faces[i + 1])) /
           (M_PI * (faces[i + 1] - faces[i]));
  };
  for (int i = 0; i < kCells; ++i) p0[i] = cell_average(i, 1.0);
  SolverOptions options;
  options.rtol = 1e-10;
  const std::vector<double> t_out = {1.0};
  const MolSolution s = integrate(e, g, p0, 0.0, t_out, options);
  ASSERT_EQ(s.status, SolveStatus::kSuccess) << s.message;
  double l1 = 0.0;
  for (int i = 0; i < kCells; ++i) {
    l1 += g.widths()[i] * std::abs(s.profiles[0][i] - cell_average(i, std::exp(-M_PI * M_PI * kD)));
  }
  // Second order: C h^2 with C ~ pi^2/12 * amplitude(0.052) ~ 0.05 at h = 1/200 is ~1e-6;
  // the boundary half-cell flux is first order locally, which stays within that budget.
  EXPECT_LT(l1, 1e-5);
}

TEST(MolSolver, OptionsValidateThemselves) {
  SolverOptions o;
  EXPECT_NO_THROW(validate(o, 10));
  o.rtol = 0.0;
  EXPECT_THROW(validate(o, 10), InvalidParameter);
  o = {};
  o.atol = -1.0;
  EXPECT_THROW(validate(o, 10), InvalidParameter);
  o = {};
  o.atol_vector = std::vector<double>(9, 1e-10);
  EXPECT_THROW(validate(o, 10), InvalidParameter);
  o.atol_vector = std::vector<double>(10, NAN);
  EXPECT_THROW(validate(o, 10), InvalidParameter);
  o = {};
  o.max_order = 6;
  EXPECT_THROW(validate(o, 10), InvalidParameter);
}

TEST(NldeProblem, RejectsBadInput) {
  NldeProblem p;
  EXPECT_NO_THROW(validate(p));
  p.nu = 0.0;
  EXPECT_THROW(validate(p), InvalidParameter);
  p = {};
  p.D = -1.0;
  EXPECT_THROW(validate(p), InvalidParameter);
  p = {};
  p.times = {0.5};  // <= t0 = 1
  EXPECT_THROW(validate(p), InvalidParameter);
  p = {};
  p.cells = 2;
  EXPECT_THROW(validate(p), InvalidParameter);
  p = {};
  p.t0 = INFINITY;
  EXPECT_THROW(validate(p), InvalidParameter);
  p = {};
  p.initial = InitialKind::kProfile;
  p.profile_x = {0.0, 1.0, 1.0};
  p.profile_p = {1.0, 1.0, 1.0};
  EXPECT_THROW(validate(p), InvalidParameter);
  p.profile_x = {0.0, 1.0, 2.0};
  p.profile_p = {1.0, -1.0, 1.0};
  EXPECT_THROW(validate(p), InvalidParameter);
  p.profile_p = {1.0, NAN, 1.0};
  EXPECT_THROW(validate(p), InvalidParameter);
}

TEST(NldeProblem, DefaultDomainFollowsTheExactSolution) {
  NldeProblem p;
  p.nu = 2.0;
  p.times = {8.0};
  p.mode = SolveMode::kPhysical;  // the domain in x
  const MeshSpec porous = resolve_mesh(p);
  EXPECT_EQ(porous.kind, MeshKind::kUniform);
  // Front at t = 8: sigma(8)/sqrt(1 - q) with sigma = s_q 8^(1/3); margin 1.1.
  NldeProblem fast = p;
  fast.nu = 0.5;
  const MeshSpec tails = resolve_mesh(fast);
  EXPECT_EQ(tails.kind, MeshKind::kSinh);
  EXPECT_GT(tails.half_width, 1e3 * porous.half_width);  // algebraic tails reach far
}

}  // namespace
}  // namespace anomdiff::nlde
