#include "nlde/cvode_handle.hpp"

#include "core/errors.hpp"

namespace anomdiff::nlde::detail {

Context make_context() {
  SUNContext ctx = nullptr;
  const int flag = SUNContext_Create(nullptr, &ctx);
  if (flag != 0 || ctx == nullptr) {
    throw NumericalFailure("SUNContext_Create failed with flag " + std::to_string(flag));
  }
  return Context(ctx);
}

std::string describe_flag(int flag, void* cvode_mem) {
  // CVodeGetReturnFlagName returns a malloc'ed string that the caller frees.
  char* name = CVodeGetReturnFlagName(flag);
  std::string text = name != nullptr ? name : "unknown flag";
  free(name);  // NOLINT: C API contract
  text += " (" + std::to_string(flag) + ")";
  if (cvode_mem != nullptr) {
    sunrealtype t = 0.0;
    sunrealtype h = 0.0;
    // Both getters only read CVODE's state; if they fail there is nothing more to say.
    if (CVodeGetCurrentTime(cvode_mem, &t) == CV_SUCCESS) text += " at t = " + format_double(t);
    if (CVodeGetLastStep(cvode_mem, &h) == CV_SUCCESS) {
      text += ", last step size h = " + format_double(h);
    }
    sunrealtype hcur = 0.0;
    if (CVodeGetCurrentStep(cvode_mem, &hcur) == CV_SUCCESS) {
      text += ", next step size h = " + format_double(hcur);
    }
  }
  return text;
}

void check_flag(int flag, const char* call, void* cvode_mem) {
  if (flag < 0) {
    throw NumericalFailure(std::string("CVODE ") + call +
                           " failed: " + describe_flag(flag, cvode_mem));
  }
}

}  // namespace anomdiff::nlde::detail
