#include "cli/preflight.hpp"

#include <sys/stat.h>

#include <CLI/CLI.hpp>
#include <cerrno>
#include <ios>
#include <string>
#include <string_view>
#include <system_error>

#include "core/atomic_file.hpp"

namespace anomdiff::cli {

namespace {

constexpr const char* kOutputFiles[] = {"--json", "--csv", "--plot", "--prepare-pile"};
constexpr const char* kOutputFolders[] = {"--out", "--plots"};
constexpr const char* kInputFiles[] = {"FILE", "--profile"};

// The value of a single-valued option that was given, or "".
std::string given(const CLI::App& sub, const char* name) {
  const CLI::Option* opt = nullptr;
  try {
    opt = sub.get_option(name);
  } catch (const CLI::OptionNotFound&) {
    return {};
  }
  if (opt->count() == 0 || opt->results().empty()) return {};
  return opt->results().front();
}

void check_input(const char* option, const std::string& path) {
  if (path == "-") return;  // standard input (fit FILE): nothing to check before reading it
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    throw std::ios_base::failure(std::string(option) + ": cannot read '" + path + "'",
                                 std::error_code(errno, std::generic_category()));
  }
  if (S_ISDIR(st.st_mode)) {
    throw std::ios_base::failure(std::string(option) + ": cannot read '" + path + "'",
                                 std::error_code(EISDIR, std::generic_category()));
  }
}

// Prefixes the option's name to the failure (its what() has the reason already; the default
// code's ": iostream error" is dropped by parse_and_run's report).
template <class F>
void as_option(const char* option, F&& check) {
  try {
    check();
  } catch (const std::ios_base::failure& e) {
    std::string what = e.what();
    constexpr std::string_view kSuffix = ": iostream error";  // the default code's text
    if (what.size() > kSuffix.size() && what.ends_with(kSuffix)) {
      what.resize(what.size() - kSuffix.size());
    }
    throw std::ios_base::failure(std::string(option) + ": " + what);
  }
}

}  // namespace

void check_paths(const CLI::App& app) {
  for (const CLI::App* sub : app.get_subcommands()) {
    for (const char* name : kInputFiles) {
      const std::string p = given(*sub, name);
      if (!p.empty()) check_input(name, p);
    }
    for (const char* name : kOutputFiles) {
      const std::string p = given(*sub, name);
      if (!p.empty()) as_option(name, [&] { core::check_writable(p); });
    }
    for (const char* name : kOutputFolders) {
      const std::string p = given(*sub, name);
      if (!p.empty()) as_option(name, [&] { core::check_writable_directory(p); });
    }
  }
}

}  // namespace anomdiff::cli
