// `anomdiff qgaussian`: tabulate a member of the q-Gaussian family (pdf, cdf) and its
// normalisation, variance and the related parameters nu, Student-t dof and gamma.
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "cli/atomic_output.hpp"
#include "cli/commands.hpp"
#include "cli/provenance.hpp"
#include "core/errors.hpp"
#include "nlde/q_maps.hpp"
#include "nlde/qgaussian.hpp"

namespace anomdiff::cli {

namespace {

// A longer table is a typing error (1e7 rows took over a minute): refused, exit 2.
constexpr int kMaxPoints = 10'000'000;

struct QGaussianArgs {
  double q = 1.5;
  double location = 0.0;
  double scale = 1.0;
  bool unit_variance = false;
  double x_min = -5.0;
  double x_max = 5.0;
  int points = 11;
  std::string json_path;
};

nlohmann::json number_or_null(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

void run_qgaussian(const QGaussianArgs& args) {
  if (args.points < 2) {
    throw InvalidParameter("qgaussian", "--points", args.points, "must be >= 2");
  }
  if (args.points > kMaxPoints) {
    throw InvalidParameter("qgaussian", "--points", args.points, "must be <= 10000000");
  }
  require_finite("qgaussian", "--x-min", args.x_min);
  require_finite("qgaussian", "--x-max", args.x_max);
  if (!(args.x_max > args.x_min)) {
    throw InvalidParameter("qgaussian", "--x-max", args.x_max, "must be > --x-min");
  }
  // The grid spacing is (x_max - x_min)/(points - 1): a range wider than a double holds
  // (-1e308 ... 1e308) gave NaN grid points after the header was printed.
  if (!std::isfinite(args.x_max - args.x_min)) {
    throw InvalidParameter("qgaussian", "--x-max", args.x_max,
                           "minus --x-min = " + format_double(args.x_min) +
                               " overflows a double: the grid's width must be finite");
  }
  const nlde::QGaussian g = args.unit_variance ? nlde::unit_variance_qgaussian(args.q)
                                               : nlde::QGaussian(args.q, args.location, args.scale);
  const nlde::Variance var = nlde::variance(g);

  nlohmann::json out;
  out["q"] = g.q();
  out["location"] = g.location();
  out["scale"] = g.scale();
  out["normalisation"] = nlde::normalisation(g.q());
  out["variance"] = var.is_finite() ? nlohmann::json(var.value()) : nlohmann::json("infinite");
  out["nu"] = nlde::nu_from_q(g.q());
  out["msd_exponent"] = nlde::msd_exponent_from_q(g.q());
  out["student_t_dof"] =
      g.q() > 1.0 ? nlohmann::json(nlde::student_t_dof_from_q(g.q())) : nlohmann::json(nullptr);

  std::printf("q-Gaussian q = %.17g, location = %.17g, scale = %.17g\n", g.q(), g.location(),
              g.scale());
  std::printf("  normalisation C_q = %.17g\n", nlde::normalisation(g.q()));
  if (var.is_finite()) {
    std::printf("  variance          = %.17g\n", var.value());
  } else {
    std::printf("  variance          = infinite (q >= 5/3)\n");
  }
  std::printf("  nu = 2 - q        = %.17g\n", nlde::nu_from_q(g.q()));
  std::printf("  gamma = 2/(3 - q) = %.17g\n", nlde::msd_exponent_from_q(g.q()));
  std::printf("%24s %24s %24s\n", "x", "pdf", "cdf");
  // The table is streamed into the JSON as it is printed: memory does not grow with --points.
  std::optional<AtomicOutput> file;
  if (!args.json_path.empty()) {
    file.emplace(args.json_path);
    out["provenance"] = provenance(kQGaussianUnits);
    std::string head = out.dump(2);  // "{\n  ...\n}": reopened to append "table"
    head.resize(head.size() - 2);
    file->stream() << head << ",\n  \"table\": [";
  }
  for (int i = 0; i < args.points; ++i) {
    const double x = args.x_min + (args.x_max - args.x_min) * i / (args.points - 1);
    const double p = nlde::pdf(g, x);
    const double c = nlde::cdf(g, x);
    std::printf("%24.17g %24.17g %24.17g\n", x, p, c);
    if (file) {
      file->stream() << (i ? ",\n" : "\n") << "    {\"cdf\": " << number_or_null(c).dump()
                     << ", \"pdf\": " << number_or_null(p).dump()
                     << ", \"x\": " << nlohmann::json(x).dump() << '}';
    }
  }
  if (file) {
    file->stream() << "\n  ]\n}\n";
    file->commit();
  }
}

}  // namespace

void add_qgaussian_command(CLI::App& app) {
  auto args = std::make_shared<QGaussianArgs>();
  CLI::App* cmd = app.add_subcommand(
      "qgaussian", "Tabulate a q-Gaussian: pdf and cdf on a grid, normalisation, variance");
  cmd->add_option("--q", args->q, "entropic index q < 3")->capture_default_str();
  cmd->add_option("--location", args->location, "location mu")->capture_default_str();
  cmd->add_option("--scale", args->scale, "scale s > 0 (beta = 1/s^2)")->capture_default_str();
  cmd->add_flag("--unit-variance", args->unit_variance,
                "use the zero-mean, unit-variance member (q < 5/3); overrides --location/--scale");
  cmd->add_option("--x-min", args->x_min, "first grid point")->capture_default_str();
  cmd->add_option("--x-max", args->x_max, "last grid point")->capture_default_str();
  cmd->add_option("--points", args->points, "grid points (>= 2)")->capture_default_str();
  cmd->add_option("--json", args->json_path, "also write the results as JSON to this file");
  cmd->callback([args] { run_qgaussian(*args); });
}

}  // namespace anomdiff::cli
