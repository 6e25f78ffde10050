#include "cli/run_guarded.hpp"

#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "cli/exit_codes.hpp"
#include "cli/field_flags.hpp"
#include "cli/preflight.hpp"
#include "core/errors.hpp"

namespace anomdiff::cli {

namespace {

constexpr std::size_t kMaxToken = 200;     // [bytes] a longer token is cut ...
constexpr std::size_t kTokenHead = 64;     // ... to this many bytes
constexpr std::size_t kMaxMessage = 2000;  // [bytes] of one stderr line
constexpr std::string_view kStreamSuffix = ": iostream error";

int report(const char* kind, std::string_view message, int code) {
  std::cerr << "anomdiff: " << kind << ": " << printable_message(with_flag_names(message)) << '\n';
  return code;
}

int report(const char* kind, const std::exception& e, int code) {
  return report(kind, e.what(), code);
}

// Help, --version and CLI11's own exit requests: printed by CLI11 as it would.
bool is_request(const CLI::ParseError& e) {
  return dynamic_cast<const CLI::CallForHelp*>(&e) != nullptr ||
         dynamic_cast<const CLI::CallForAllHelp*>(&e) != nullptr ||
         dynamic_cast<const CLI::CallForVersion*>(&e) != nullptr ||
         dynamic_cast<const CLI::Success*>(&e) != nullptr;
}

int run(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
    return kSuccess;
  } catch (const CLI::ParseError& e) {
    if (is_request(e)) return app.exit(e) == 0 ? kSuccess : kUsageError;
    if (app.get_subcommands().empty() && argc > 1 && argv[1][0] != '-') {
      // CLI11 reports a mistyped subcommand as "A subcommand is required".
      std::string known;
      for (const CLI::App* sub : app.get_subcommands({})) known += " " + sub->get_name();
      return report("usage error",
                    std::string("unknown subcommand '") + argv[1] + "' (one of:" + known + ")",
                    kUsageError);
    }
    std::string where;
    for (const CLI::App* sub : app.get_subcommands()) where = " " + sub->get_name();
    return report("usage error", std::string(e.what()) + " (see anomdiff" + where + " --help)",
                  kUsageError);
  } catch (const Interrupted& e) {
    if (*e.what() != '\0') std::cerr << "anomdiff: " << e.what() << '\n';
    return kInterrupted;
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

}  // namespace

std::string printable_message(std::string_view message) {
  if (message.size() >= kStreamSuffix.size() &&
      message.substr(message.size() - kStreamSuffix.size()) == kStreamSuffix) {
    message.remove_suffix(kStreamSuffix.size());
  }
  std::string out;
  std::size_t k = 0;
  while (k < message.size() && out.size() < kMaxMessage) {
    if (message[k] != ' ') {
      const std::size_t end = std::min(message.find(' ', k), message.size());
      const std::size_t length = end - k;
      const std::size_t keep = length > kMaxToken ? kTokenHead : length;
      for (std::size_t i = k; i < k + keep; ++i) {
        const auto c = static_cast<unsigned char>(message[i]);
        if (c < 0x20 || c == 0x7f) {
          char escaped[8];
          std::snprintf(escaped, sizeof escaped, "\\x%02x", c);
          out += escaped;
        } else {
          out += static_cast<char>(c);
        }
      }
      if (keep < length) out += "...(" + std::to_string(length) + " bytes)";
      k = end;
    } else {
      out += ' ';
      ++k;
    }
  }
  if (k < message.size()) out += "...(message cut at " + std::to_string(kMaxMessage) + " bytes)";
  return out;
}

int parse_and_run(CLI::App& app, int argc, char** argv) {
  // Runs after parsing, before the subcommand's callback does any work.
  app.parse_complete_callback([&app] { check_paths(app); });
  int code = run(app, argc, argv);
  // The results printed on stdout are the output of most commands: losing them is an I/O
  // error (`anomdiff qgaussian > /dev/full`), not a success.
  errno = 0;
  const bool flushed = std::fflush(stdout) == 0;  // first: cout.flush() would flush stdout too
  const int error = errno;
  std::cout.flush();
  if ((!flushed || std::ferror(stdout) || !std::cout) && code == kSuccess) {
    code = report("I/O error",
                  std::string("cannot write to standard output") +
                      (!flushed && error != 0 ? std::string(": ") + std::strerror(error) : ""),
                  kIoError);
  }
  return code;
}

}  // namespace anomdiff::cli
