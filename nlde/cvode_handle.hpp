// RAII owners for the SUNDIALS 6.4 objects the method-of-lines solver uses, and the one
// return-flag check every SUNDIALS call goes through. Only nlde/mol_solver.cpp includes this.
#pragma once

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>

#include <memory>
#include <string>

namespace anomdiff::nlde::detail {

struct ContextDeleter {
  void operator()(SUNContext ctx) const noexcept { SUNContext_Free(&ctx); }
};
struct VectorDeleter {
  void operator()(N_Vector v) const noexcept { N_VDestroy(v); }
};
struct MatrixDeleter {
  void operator()(SUNMatrix m) const noexcept { SUNMatDestroy(m); }
};
struct LinearSolverDeleter {
  void operator()(SUNLinearSolver s) const noexcept { SUNLinSolFree(s); }
};
struct CvodeDeleter {
  void operator()(void* mem) const noexcept { CVodeFree(&mem); }
};

using Context = std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextDeleter>;
using Vector = std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorDeleter>;
using Matrix = std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixDeleter>;
using LinearSolver = std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, LinearSolverDeleter>;
using CvodeMemory = std::unique_ptr<void, CvodeDeleter>;

// Creates a SUNContext; throws NumericalFailure naming the flag on failure.
[[nodiscard]] Context make_context();

// Throws NumericalFailure "CVODE <call> failed: <FLAG_NAME> (<flag>)" when flag < 0; the
// CVODE memory, when given, adds the current t and step size to the message.
void check_flag(int flag, const char* call, void* cvode_mem = nullptr);

// "CV_CONV_FAILURE (-4) at t = ..., step size h = ..." for a CVode() return flag.
[[nodiscard]] std::string describe_flag(int flag, void* cvode_mem);

}  // namespace anomdiff::nlde::detail
