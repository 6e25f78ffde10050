// anomdiff._anomdiff.fit_table: the whole `anomdiff fit` analysis on columns from Python.
//
// The columns are written as the CSV the command reads (every number in its shortest form that
// reads back to the same double, std::to_chars) and read by the same reader, with the same
// settings and the same JSON report (cli/fit_report.hpp): so `anomdiff.fit(df)` gives the
// document `anomdiff fit file.csv --json` gives for the same rows, to the last digit, with the
// same splits at gaps and the same messages. The cost, one formatting and parsing pass, is small
// next to the bootstrap.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <charconv>
#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

#include "bindings/bindings.hpp"
#include "cli/fit_report.hpp"
#include "stats/fit_analysis.hpp"

namespace anomdiff::python {

namespace py = pybind11;

namespace {

using Column = py::array_t<double, py::array::c_style | py::array::forcecast>;

void put(std::string& out, double v) {
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
  if (ec != std::errc()) throw std::runtime_error("fit: cannot format a number");
  out.append(buffer, end);
}

// header "id,t,x,y" (our CSV) or "frame,particle,x,y" (trackpy's: t = frame * dt).
std::string as_csv(const std::string& header,
                   const Column& first,
                   const Column& second,
                   const Column& x,
                   const Column& y) {
  const py::ssize_t n = first.size();
  if (second.size() != n || x.size() != n || y.size() != n) {
    throw std::invalid_argument("fit: the columns " + header + " have different lengths");
  }
  const double* a = first.data();
  const double* b = second.data();
  const double* px = x.data();
  const double* py_ = y.data();
  std::string text = header + "\n";
  text.reserve(text.size() + static_cast<std::size_t>(n) * 48);
  for (py::ssize_t i = 0; i < n; ++i) {
    put(text, a[i]);
    text += ',';
    put(text, b[i]);
    text += ',';
    put(text, px[i]);
    text += ',';
    put(text, py_[i]);
    text += '\n';
  }
  return text;
}

std::string fit_table(const std::string& columns,
                      const Column& first,
                      const Column& second,
                      const Column& x,
                      const Column& y,
                      const std::string& source,
                      const cli::FitArgs& args) {
  std::string text;
  {
    py::gil_scoped_release release;
    text = as_csv(columns, first, second, x, y);
  }
  // Each check of the command's own (CLI11 validators) that the library does not repeat.
  if (args.t_ref && !std::isfinite(*args.t_ref)) {
    throw std::invalid_argument("--t-ref: the value is not a finite number");
  }
  if (args.lag < 0)
    throw std::invalid_argument("--lag: '" + std::to_string(args.lag) + "' is not an integer >= 1");
  if (!(args.local_flow >= 0.0) || !std::isfinite(args.local_flow)) {
    throw std::invalid_argument("--local-flow: the value is not a finite number > 0");
  }
  const stats::FitOptions settings = cli::fit_settings(args);
  std::string json;
  {
    py::gil_scoped_release release;
    std::istringstream in(std::move(text));
    stats::FitAnalysis analysis = stats::analyse_trajectories(in, source, settings);
    cli::name_flags(analysis);
    json = cli::fit_json(args, analysis).dump();
  }
  return json;
}

}  // namespace

void add_fit(py::module_& m) {
  m.def(
      "fit_table",
      [](const std::string& columns, const Column& first, const Column& second, const Column& x,
         const Column& y, const std::string& source, const std::string& format, double dt,
         std::optional<double> fps, double mpp, const std::string& msd, std::optional<double> t_ref,
         long lag, const std::string& lags, const std::string& window, int bootstrap,
         std::uint64_t seed, bool drift, double local_flow, double level, double max_jump,
         bool strict, int threads) {
        cli::FitArgs args;
        args.file = source;
        args.format = format;
        args.dt = dt;
        args.fps = fps;
        args.mpp = mpp;
        args.msd = msd;
        args.t_ref = t_ref;
        args.lag = lag;
        args.lags = lags;
        args.window = window;
        args.bootstrap = bootstrap;
        args.seed = seed;
        args.no_drift = !drift;
        args.local_flow = local_flow;
        args.level = level;
        args.max_jump = max_jump;
        args.strict = strict;
        args.threads = threads;
        return fit_table(columns, first, second, x, y, source, args);
      },
      py::arg("columns"), py::arg("first"), py::arg("second"), py::arg("x"), py::arg("y"),
      py::arg("source"), py::arg("format"), py::arg("dt"), py::arg("fps"), py::arg("mpp"),
      py::arg("msd"), py::arg("t_ref"), py::arg("lag"), py::arg("lags"), py::arg("window"),
      py::arg("bootstrap"), py::arg("seed"), py::arg("drift"), py::arg("local_flow"),
      py::arg("level"), py::arg("max_jump"), py::arg("strict"), py::arg("threads"),
      "The `anomdiff fit --json` document (as JSON text) for four columns; see anomdiff.fit.");
}

}  // namespace anomdiff::python
