// Error types shared by the numerical modules. The CLI maps them to exit codes
// (docs/cli.md): InvalidParameter -> 2, NumericalFailure -> 3.
#pragma once

#include <stdexcept>
#include <string>

namespace anomdiff {

// A parameter outside its domain: the message names the parameter and its value, e.g.
// "QGaussian: q = 3 is invalid: must be < 3".
class InvalidParameter : public std::invalid_argument {
 public:
  InvalidParameter(const std::string& where,
                   const std::string& name,
                   double value,
                   const std::string& requirement);

  [[nodiscard]] const std::string& name() const noexcept { return name_; }
  [[nodiscard]] double value() const noexcept { return value_; }

 private:
  std::string name_;
  double value_;
};

// A computation that was set up correctly but could not deliver a trustworthy result
// (a solver stopped early, a fit did not converge and the caller asked us to throw).
class NumericalFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws InvalidParameter unless `value` is finite.
void require_finite(const char* where, const char* name, double value);

// Formats a double with enough digits to round-trip ("%.17g"), for messages.
[[nodiscard]] std::string format_double(double value);

}  // namespace anomdiff
