#include "cli/run_guarded.hpp"

#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "cli/exit_codes.hpp"
#include "nlde/errors.hpp"

namespace anomdiff::cli {

namespace {
int report(const char* kind, const std::exception& e, int code) {
  std::cerr << "anomdiff: " << kind << ": " << e.what() << '\n';
  return code;
}
}  // namespace

int parse_and_run(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
    return kSuccess;
  } catch (const CLI::ParseError& e) {
    // Prints help, the version, or the parse error in CLI11's own words.
    const int cli11_code = app.exit(e);
    return cli11_code == 0 ? kSuccess : kUsageError;
  } catch (const std::invalid_argument& e) {
    return report("error", e, kUsageError);
  } catch (const std::domain_error& e) {
    return report("error", e, kUsageError);
  } catch (const NumericalFailure& e) {
    return report("numerical failure", e, kNumericalFailure);
  } catch (const std::filesystem::filesystem_error& e) {
    return report("I/O error", e, kIoError);
  } catch (const std::ios_base::failure& e) {
    return report("I/O error", e, kIoError);
  } catch (const std::exception& e) {
    return report("internal error", e, kInternalError);
  }
}

}  // namespace anomdiff::cli
