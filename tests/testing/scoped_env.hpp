// Test helpers that change the process's environment for one test and restore it after:
// gnuplot is replaced by $ANOMDIFF_GNUPLOT, an empty PATH or a stand-in script, so that the
// runner's failures are tested on any machine.
#pragma once

#include <cstdlib>
#include <optional>
#include <string>

namespace anomdiff::testing {

// Sets (or with nullopt unsets) an environment variable for the object's lifetime.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, std::optional<std::string> value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    set(value);
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;
  ~ScopedEnv() { set(old_); }

 private:
  void set(const std::optional<std::string>& value) const {
    if (value) {
      ::setenv(name_, value->c_str(), 1);
    } else {
      ::unsetenv(name_);
    }
  }
  const char* name_;
  std::optional<std::string> old_;
};

}  // namespace anomdiff::testing
