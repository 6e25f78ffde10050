#include "nlde/mol_solver.hpp"

#include <cvode/cvode.h>
#include <cvode/cvode_ls.h>
#include <sunlinsol/sunlinsol_band.h>
#include <sunmatrix/sunmatrix_band.h>

#include <chrono>
#include <cmath>
#include <exception>
#include <string>

#include "core/errors.hpp"
#include "nlde/cvode_handle.hpp"

namespace anomdiff::nlde {

namespace {

// What the C callbacks see: the problem, scratch for the Jacobian, and the first exception.
struct CallbackData {
  const MolEquation* equation;
  const Grid* grid;
  std::vector<double> lower, diagonal, upper;
  std::exception_ptr error;
  std::string last_cvode_message;
};

int rhs_callback(sunrealtype t, N_Vector y, N_Vector ydot, void* user_data) noexcept {
  auto* data = static_cast<CallbackData*>(user_data);
  try {
    const auto n = static_cast<std::size_t>(data->grid->cells());
    mol_rhs(*data->equation, *data->grid, t, {N_VGetArrayPointer(y), n},
            {N_VGetArrayPointer(ydot), n});
    return 0;
  } catch (...) {
    data->error = std::current_exception();
    return -1;  // unrecoverable: CVODE stops with CV_RHSFUNC_FAIL
  }
}

int jacobian_callback(sunrealtype /*t*/,
                      N_Vector y,
                      N_Vector /*fy*/,
                      SUNMatrix jac,
                      void* user_data,
                      N_Vector /*tmp1*/,
                      N_Vector /*tmp2*/,
                      N_Vector /*tmp3*/) noexcept {
  auto* data = static_cast<CallbackData*>(user_data);
  const int n = data->grid->cells();
  mol_jacobian(*data->equation, *data->grid, {N_VGetArrayPointer(y), static_cast<std::size_t>(n)},
               {data->lower, data->diagonal, data->upper});
  // CVODE hands over a zeroed band matrix; only the three diagonals are set.
  for (int j = 0; j < n; ++j) {
    sunrealtype* col = SUNBandMatrix_Column(jac, j);
    SM_COLUMN_ELEMENT_B(col, j, j) = data->diagonal[j];
    if (j > 0) SM_COLUMN_ELEMENT_B(col, j - 1, j) = data->upper[j - 1];
    if (j + 1 < n) SM_COLUMN_ELEMENT_B(col, j + 1, j) = data->lower[j + 1];
  }
  return 0;
}

// CVODE's own error text (which names the condition in more detail than the flag) is kept for
// the message instead of being printed to stderr.
void error_handler(
    int /*code*/, const char* module, const char* function, char* msg, void* eh_data) noexcept {
  auto* data = static_cast<CallbackData*>(eh_data);
  try {
    data->last_cvode_message = std::string(module) + "::" + function + ": " + msg;
  } catch (...) {  // an allocation failure while recording a message: drop the message
  }
}

SolverStats read_stats(void* mem) {
  SolverStats s;
  detail::check_flag(CVodeGetNumSteps(mem, &s.steps), "CVodeGetNumSteps");
  detail::check_flag(CVodeGetNumRhsEvals(mem, &s.rhs_evals), "CVodeGetNumRhsEvals");
  detail::check_flag(CVodeGetNumJacEvals(mem, &s.jacobian_evals), "CVodeGetNumJacEvals");
  detail::check_flag(CVodeGetNumLinSolvSetups(mem, &s.linear_setups), "CVodeGetNumLinSolvSetups");
  detail::check_flag(CVodeGetNumErrTestFails(mem, &s.error_test_fails), "CVodeGetNumErrTestFails");
  detail::check_flag(CVodeGetNumNonlinSolvIters(mem, &s.nonlinear_iterations),
                     "CVodeGetNumNonlinSolvIters");
  detail::check_flag(CVodeGetNumNonlinSolvConvFails(mem, &s.nonlinear_conv_fails),
                     "CVodeGetNumNonlinSolvConvFails");
  detail::check_flag(CVodeGetLastOrder(mem, &s.last_order), "CVodeGetLastOrder");
  sunrealtype h = 0.0;
  detail::check_flag(CVodeGetLastStep(mem, &h), "CVodeGetLastStep");
  s.last_step = h;
  return s;
}

}  // namespace

const char* to_string(SolveStatus status) noexcept {
  switch (status) {
    case SolveStatus::kNotRun:
      return "not_run";
    case SolveStatus::kSuccess:
      return "success";
    case SolveStatus::kFailure:
      return "failure";
  }
  return "unknown";
}

void validate(const SolverOptions& o, int cells) {
  constexpr const char* kWhere = "SolverOptions";
  require_finite(kWhere, "rtol", o.rtol);
  require_finite(kWhere, "atol", o.atol);
  if (!(o.rtol > 0.0 && o.rtol <= 0.1))
    throw InvalidParameter(kWhere, "rtol", o.rtol, "must be in (0, 0.1]");
  if (!(o.atol >= 0.0)) throw InvalidParameter(kWhere, "atol", o.atol, "must be >= 0");
  if (!o.atol_vector.empty()) {
    if (static_cast<int>(o.atol_vector.size()) != cells) {
      throw InvalidParameter(kWhere, "atol_vector.size()",
                             static_cast<double>(o.atol_vector.size()),
                             "must equal the number of cells, " + std::to_string(cells));
    }
    for (std::size_t i = 0; i < o.atol_vector.size(); ++i) {
      // The name is only built for a bad entry: a 1e6-cell mesh would otherwise spend more
      // time here than in a step.
      if (std::isfinite(o.atol_vector[i]) && o.atol_vector[i] > 0.0) continue;
      const std::string name = "atol_vector[" + std::to_string(i) + "]";
      require_finite(kWhere, name.c_str(), o.atol_vector[i]);
      throw InvalidParameter(kWhere, name, o.atol_vector[i], "must be > 0");
    }
  }
  if (o.max_steps <= 0)
    throw InvalidParameter(kWhere, "max_steps", static_cast<double>(o.max_steps), "must be > 0");
  if (o.max_order < 1 || o.max_order > 5)
    throw InvalidParameter(kWhere, "max_order", o.max_order, "must be in 1..5");
  require_finite(kWhere, "accuracy", o.accuracy);
  if (!(o.accuracy >= 0.0 && o.accuracy < 0.5)) {
    throw InvalidParameter(kWhere, "accuracy", o.accuracy,
                           "must be in [0, 0.5) (an L1 error; 0 turns the control off)");
  }
  if (o.max_cells < 16) throw InvalidParameter(kWhere, "max_cells", o.max_cells, "must be >= 16");
  require_finite(kWhere, "initial_step", o.initial_step);
  require_finite(kWhere, "max_step", o.max_step);
  if (!(o.initial_step >= 0.0))
    throw InvalidParameter(kWhere, "initial_step", o.initial_step, "must be >= 0");
  if (!(o.max_step >= 0.0)) throw InvalidParameter(kWhere, "max_step", o.max_step, "must be >= 0");
}

MolSolution integrate(const MolEquation& equation,
                      const Grid& grid,
                      std::span<const double> p0,
                      double t0,
                      std::span<const double> t_out,
                      const SolverOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const int n = grid.cells();
  validate(equation);
  validate(options, n);
  if (static_cast<int>(p0.size()) != n) {
    throw InvalidParameter("integrate", "p0.size()", static_cast<double>(p0.size()),
                           "must equal the number of cells, " + std::to_string(n));
  }
  require_finite("integrate", "t0", t0);
  for (std::size_t i = 0; i < p0.size(); ++i) {
    if (std::isfinite(p0[i]) && (!options.nonnegative || p0[i] >= 0.0)) continue;
    const std::string name = "p0[" + std::to_string(i) + "]";
    require_finite("integrate", name.c_str(), p0[i]);
    if (options.nonnegative && p0[i] < 0.0) {
      throw InvalidParameter("integrate", name, p0[i], "must be >= 0 (nonnegative is set)");
    }
  }
  if (t_out.empty()) throw InvalidParameter("integrate", "t_out.size()", 0.0, "must be >= 1");
  for (std::size_t i = 0; i < t_out.size(); ++i) {
    const std::string name = "t_out[" + std::to_string(i) + "]";
    require_finite("integrate", name.c_str(), t_out[i]);
    const double previous = i == 0 ? t0 : t_out[i - 1];
    if (!(t_out[i] > previous)) {
      throw InvalidParameter("integrate", name, t_out[i], "output times must increase from t0");
    }
  }

  CallbackData data{
      &equation, &grid, std::vector<double>(n), std::vector<double>(n), std::vector<double>(n),
      nullptr,   {}};
  detail::Context ctx = detail::make_context();
  detail::Vector y(N_VNew_Serial(n, ctx.get()));
  detail::Vector abstol(N_VNew_Serial(n, ctx.get()));
  detail::Vector constraints(N_VNew_Serial(n, ctx.get()));
  if (!y || !abstol || !constraints) throw NumericalFailure("N_VNew_Serial failed (out of memory)");
  // Fused vector operations (linear combinations in one pass over memory) for y and the
  // vectors CVODE clones from it: fewer passes per step on large meshes.
  detail::check_flag(N_VEnableFusedOps_Serial(y.get(), SUNTRUE), "N_VEnableFusedOps_Serial");
  std::copy(p0.begin(), p0.end(), N_VGetArrayPointer(y.get()));
  for (int i = 0; i < n; ++i) {
    N_VGetArrayPointer(abstol.get())[i] =
        options.atol_vector.empty() ? options.atol : options.atol_vector[i];
  }
  N_VConst(1.0, constraints.get());  // 1.0: component must be >= 0

  detail::CvodeMemory mem(CVodeCreate(CV_BDF, ctx.get()));
  if (!mem) throw NumericalFailure("CVodeCreate failed (out of memory)");
  void* cv = mem.get();
  detail::check_flag(CVodeSetErrHandlerFn(cv, error_handler, &data), "CVodeSetErrHandlerFn");
  detail::check_flag(CVodeInit(cv, rhs_callback, t0, y.get()), "CVodeInit");
  detail::check_flag(CVodeSVtolerances(cv, options.rtol, abstol.get()), "CVodeSVtolerances");
  detail::check_flag(CVodeSetUserData(cv, &data), "CVodeSetUserData");
  detail::check_flag(CVodeSetMaxNumSteps(cv, options.max_steps), "CVodeSetMaxNumSteps");
  detail::check_flag(CVodeSetMaxOrd(cv, options.max_order), "CVodeSetMaxOrd");
  if (options.initial_step > 0.0)
    detail::check_flag(CVodeSetInitStep(cv, options.initial_step), "CVodeSetInitStep");
  if (options.max_step > 0.0)
    detail::check_flag(CVodeSetMaxStep(cv, options.max_step), "CVodeSetMaxStep");
  if (options.nonnegative)
    detail::check_flag(CVodeSetConstraints(cv, constraints.get()), "CVodeSetConstraints");

  // Band matrix with half-bandwidths 1 (tridiagonal); the band LU needs no extra storage
  // beyond smu = mu + ml, which SUNBandMatrix allocates.
  detail::Matrix jac(SUNBandMatrix(n, 1, 1, ctx.get()));
  if (!jac) throw NumericalFailure("SUNBandMatrix failed (out of memory)");
  detail::LinearSolver ls(SUNLinSol_Band(y.get(), jac.get(), ctx.get()));
  if (!ls) throw NumericalFailure("SUNLinSol_Band failed");
  detail::check_flag(CVodeSetLinearSolver(cv, ls.get(), jac.get()), "CVodeSetLinearSolver");
  detail::check_flag(CVodeSetJacFn(cv, jacobian_callback), "CVodeSetJacFn");

  MolSolution solution;
  solution.status = SolveStatus::kSuccess;
  solution.message = "reached the last output time";
  for (double tout : t_out) {
    detail::check_flag(CVodeSetStopTime(cv, tout), "CVodeSetStopTime");
    sunrealtype t_reached = 0.0;
    const int flag = CVode(cv, tout, y.get(), &t_reached, CV_NORMAL);
    if (data.error) std::rethrow_exception(data.error);
    if (flag < 0) {
      solution.status = SolveStatus::kFailure;
      solution.message = "CVode failed: " + detail::describe_flag(flag, cv);
      if (!data.last_cvode_message.empty()) solution.message += "; " + data.last_cvode_message;
      break;
    }
    solution.times.push_back(t_reached);
    const double* py = N_VGetArrayPointer(y.get());
    solution.profiles.emplace_back(py, py + n);
  }
  solution.stats = read_stats(cv);
  solution.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return solution;
}

}  // namespace anomdiff::nlde
