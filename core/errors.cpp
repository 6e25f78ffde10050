#include "core/errors.hpp"

#include <cmath>
#include <cstdio>

namespace anomdiff {

std::string format_double(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

InvalidParameter::InvalidParameter(const std::string& where,
                                   const std::string& name,
                                   double value,
                                   const std::string& requirement)
    : std::invalid_argument(where + ": " + name + " = " + format_double(value) +
                            " is invalid: " + requirement),
      name_(name),
      value_(value) {}

void require_finite(const char* where, const char* name, double value) {
  if (!std::isfinite(value)) throw InvalidParameter(where, name, value, "must be finite");
}

}  // namespace anomdiff
