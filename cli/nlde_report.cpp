#include "cli/nlde_report.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "core/errors.hpp"
#include "core/number_parsing.hpp"

namespace anomdiff::cli {

namespace {

constexpr const char* kWhere = "nlde";

// Parses one number, all of the token, or throws naming where it came from. Leading white
// space is skipped (strtod, which this parser replaced, skipped it). A value beyond a double's
// range is refused, also an underflow (strtod silently read 1e-999 as 0).
double parse_number(const std::string& token, const std::string& where) {
  std::string_view text = token;
  text.remove_prefix(std::min(text.find_first_not_of(" \t\n\v\f\r"), text.size()));
  const core::ParsedDouble parsed = core::parse_double(text);
  if (parsed.error == core::NumberError::kNotFinite) {
    throw std::invalid_argument(where + ": '" + token + "' is not finite");
  }
  if (parsed.error == core::NumberError::kOutOfRange) {
    throw std::invalid_argument(where + ": '" + token + "' is out of the range of a double");
  }
  // The message spells a NUL byte \x00 (what() is a C string; it would cut there).
  if (parsed.error != core::NumberError::kNone) {
    std::string shown;
    for (const char c : token) shown += c == '\0' ? std::string("\\x00") : std::string(1, c);
    throw std::invalid_argument(where + ": '" + shown + "' is not a number");
  }
  return parsed.value;
}

std::vector<double> parse_times(const std::string& list) {
  std::vector<double> out;
  std::stringstream ss(list);
  std::string token;
  int index = 0;
  while (std::getline(ss, token, ',')) {
    ++index;
    out.push_back(parse_number(token, "nlde: --times entry " + std::to_string(index)));
  }
  if (out.empty()) throw std::invalid_argument("nlde: --times is empty");
  return out;
}

// The bound on a --profile line, as the trajectory readers' (stats/line_reader.hpp): a file
// without line ends (/dev/zero) is refused at 1 MiB instead of growing memory without end.
constexpr std::size_t kMaxProfileLine = std::size_t{1} << 20;

// std::getline with that bound: false at the end of the input; throws naming FILE:LINE.
bool next_profile_line(std::istream& in, std::string& line, const std::string& where) {
  line.clear();
  std::streambuf* buffer = in.rdbuf();
  for (int c = buffer->sbumpc(); c != std::char_traits<char>::eof(); c = buffer->sbumpc()) {
    if (c == '\n') return true;
    if (line.size() == kMaxProfileLine) {
      throw std::invalid_argument(where + ": line longer than " + std::to_string(kMaxProfileLine) +
                                  " bytes");
    }
    line += static_cast<char>(c);
  }
  return !line.empty();
}

// A two-column profile "x p" (whitespace or comma separated; '#' starts a comment).
void read_profile(const std::string& path, std::vector<double>& xs, std::vector<double>& ps) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("nlde: cannot open profile file " + path);
  std::string line;
  int number = 0;
  while (next_profile_line(in, line, path + ":" + std::to_string(number + 1))) {
    ++number;
    const std::string where = path + ":" + std::to_string(number);
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    for (char& c : line) {
      if (c == ',' || c == ';' || c == '\t' || c == '\r') c = ' ';
    }
    std::stringstream ss(line);
    std::vector<std::string> tokens;
    for (std::string tok; ss >> tok;) tokens.push_back(tok);
    if (tokens.empty()) continue;
    if (tokens.size() != 2) {
      throw std::invalid_argument(where + ": expected 2 columns (x p), found " +
                                  std::to_string(tokens.size()));
    }
    const double x = parse_number(tokens[0], where + " x");
    const double p = parse_number(tokens[1], where + " p");
    if (p < 0.0) throw std::invalid_argument(where + ": p = " + tokens[1] + " is negative");
    if (!xs.empty() && !(x > xs.back())) {
      throw std::invalid_argument(where + ": x = " + tokens[0] + " is not increasing");
    }
    xs.push_back(x);
    ps.push_back(p);
  }
  if (xs.size() < 2) throw std::invalid_argument(path + ": a profile needs at least 2 points");
}

nlde::NldeProblem make_problem(const NldeArgs& a) {
  nlde::NldeProblem p = a.problem;
  require_finite(kWhere, "--t", a.t);
  if (!a.times.empty()) {
    p.times = parse_times(a.times);
    for (std::size_t i = 0; i < p.times.size(); ++i) {
      if (!(p.times[i] <= a.t)) {
        throw InvalidParameter(kWhere, "--times entry " + std::to_string(i + 1), p.times[i],
                               "must be <= --t = " + format_double(a.t));
      }
    }
    if (p.times.back() < a.t) p.times.push_back(a.t);
  } else {
    p.times = {a.t};
  }
  if (a.mesh == "uniform") {
    p.mesh = nlde::MeshKind::kUniform;
  } else if (a.mesh == "sinh") {
    p.mesh = nlde::MeshKind::kSinh;
  }
  if (a.self_similar || a.mode == "self-similar") {
    p.mode = nlde::SolveMode::kSelfSimilar;
  } else if (a.mode == "physical") {
    p.mode = nlde::SolveMode::kPhysical;
  }
  // The gamma accuracy (1e-3) needs the x^2-weighted tail inside the domain: the
  // moment-bias rule with 1e-6 (docs/nlde.md "Truncated domain").
  if (a.gamma) p.moment_bias = 1e-6;
  if (a.initial == "gaussian") p.initial = nlde::InitialKind::kGaussian;
  if (!a.profile_path.empty()) {
    p.initial = nlde::InitialKind::kProfile;
    read_profile(a.profile_path, p.profile_x, p.profile_p);
  }
  nlde::validate(p);  // names nu, D, t0, t, cells, ...
  return p;
}

}  // namespace

NldeSetup nlde_setup(const NldeArgs& args) {
  if (args.mesh != "" && args.mesh != "uniform" && args.mesh != "sinh") {
    throw std::invalid_argument("nlde: --mesh '" + args.mesh + "' must be uniform or sinh");
  }
  if (args.mode != "auto" && args.mode != "physical" && args.mode != "self-similar") {
    throw std::invalid_argument("nlde: --mode '" + args.mode +
                                "' must be auto, physical or self-similar");
  }
  if (args.initial != "exact" && args.initial != "gaussian") {
    throw std::invalid_argument("nlde: --initial '" + args.initial + "' must be exact or gaussian");
  }
  NldeSetup s{make_problem(args), {}};
  s.options.rtol = args.rtol;
  s.options.atol = args.atol;
  s.options.accuracy = args.accuracy;
  if (s.options.accuracy < 0.0) {
    throw std::invalid_argument("nlde: --accuracy must be >= 0 (0: off)");
  }
  nlde::validate(s.options, s.problem.cells);
  return s;
}

nlohmann::json nlde_json(const nlde::NldeResult& r) {
  const nlde::NldeOutput& last = r.outputs.back();
  nlohmann::json j;
  j["nu"] = r.problem.nu;
  j["q"] = r.q;
  j["D"] = r.problem.D;
  j["t0"] = r.problem.t0;
  j["t"] = last.t;
  j["cells"] = r.mesh.cells;
  j["mesh"] = nlde::to_string(r.mesh.kind);
  j["half_width"] = r.mesh.half_width;
  j["half_line"] = r.mesh.half_line;
  j["self_similar"] = r.self_similar;
  j["mode"] = r.self_similar ? "self_similar" : "physical";
  j["order"] = r.order;
  j["mesh_cells"] = r.mesh_cells;
  j["rtol"] = r.rtol;
  j["atol"] = r.atol;
  if (r.accuracy > 0.0) {
    j["accuracy"] = r.accuracy;
  } else {
    j["accuracy"] = nullptr;
  }
  // NaN is not JSON: a missing estimate (one mesh) is null.
  if (std::isfinite(r.error_estimate)) {
    j["error_estimate"] = r.error_estimate;
  } else {
    j["error_estimate"] = nullptr;
  }
  j["error_estimate_basis"] = r.error_estimate_basis;
  j["exact_known"] = r.exact_known;
  if (r.exact_known) {
    j["error_achieved"] = last.error_l1;
  } else {
    j["error_achieved"] = nullptr;
  }
  j["mass_initial"] = r.mass_initial;
  j["mass_final"] = last.mass;
  j["error_l1"] = last.error_l1;
  j["error_linf"] = last.error_linf;
  j["gamma_measured"] = r.gamma_measured;
  j["gamma_exact"] = r.gamma_exact;
  j["steps"] = r.stats.steps;
  j["rhs_evals"] = r.stats.rhs_evals;
  j["jacobian_evals"] = r.stats.jacobian_evals;
  j["error_test_fails"] = r.stats.error_test_fails;
  j["nonlinear_conv_fails"] = r.stats.nonlinear_conv_fails;
  j["wall_seconds"] = r.wall_seconds;
  j["status"] = nlde::to_string(r.status);
  j["message"] = r.message;
  nlohmann::json outs = nlohmann::json::array();
  for (const auto& o : r.outputs) {
    outs.push_back({{"t", o.t},
                    {"mass", o.mass},
                    {"second_moment", o.second_moment},
                    {"error_l1", o.error_l1},
                    {"error_linf", o.error_linf},
                    {"min_p_raw", o.min_p_raw},
                    {"undershoot_mass", o.undershoot_mass}});
  }
  j["outputs"] = outs;
  return j;
}

}  // namespace anomdiff::cli
