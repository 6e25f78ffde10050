// anomdiff._anomdiff.nlde_solve: `anomdiff nlde` from Python, with the command's settings
// (cli/nlde_report.hpp: the same validation, defaults and JSON summary) plus the profiles.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bindings/bindings.hpp"
#include "cli/nlde_report.hpp"
#include "core/errors.hpp"
#include "nlde/accuracy_verdict.hpp"
#include "nlde/nlde_solve.hpp"

namespace anomdiff::python {

namespace py = pybind11;

namespace {

py::array_t<double> to_numpy(const std::vector<double>& v) {
  return py::array_t<double>(static_cast<py::ssize_t>(v.size()), v.data());
}

// (the --json summary as text, [(x, p, p_exact) per output time])
py::tuple nlde_solve(const cli::NldeArgs& args) {
  const cli::NldeSetup setup = cli::nlde_setup(args);
  nlde::NldeResult result;
  {
    py::gil_scoped_release release;
    result = nlde::solve(setup.problem, setup.options);
  }
  // As the command: a finished solve is an answer only if its accuracy holds.
  if (const std::string why = nlde::accuracy_shortfall(result); !why.empty()) {
    throw NumericalFailure("nlde: " + why);
  }
  py::list profiles;
  for (const nlde::NldeOutput& out : result.outputs) {
    profiles.append(py::make_tuple(to_numpy(out.x), to_numpy(out.p), to_numpy(out.p_exact)));
  }
  return py::make_tuple(cli::nlde_json(result).dump(), profiles);
}

}  // namespace

void add_nlde(py::module_& m) {
  m.def(
      "nlde_solve",
      [](double nu, double D, double t0, double t, double mass, std::optional<int> cells,
         const std::string& mesh, const std::string& mode, std::optional<double> accuracy,
         std::optional<int> order, bool gamma, bool half_line, const std::string& initial,
         std::optional<double> rtol, std::optional<double> atol, const std::string& times,
         const std::string& profile) {
        cli::NldeArgs a;
        a.problem.nu = nu;
        a.problem.D = D;
        a.problem.t0 = t0;
        a.t = t;
        a.problem.mass = mass;
        if (cells) a.problem.cells = *cells;
        a.mesh = mesh;
        a.mode = mode;
        if (order) a.problem.order = *order;
        a.gamma = gamma;
        a.problem.half_line = half_line;
        a.initial = initial;
        if (rtol) a.rtol = *rtol;
        if (atol) a.atol = *atol;
        a.times = times;
        a.profile_path = profile;
        // The command's rule (cli/nlde_command.cpp): unset, the accuracy target is the default
        // unless the discretisation is fixed by cells, rtol, atol or order.
        const bool fixed = cells || rtol || atol || order;
        a.accuracy = accuracy ? *accuracy : (fixed ? 0.0 : cli::kDefaultAccuracy);
        return nlde_solve(a);
      },
      py::arg("nu"), py::arg("D"), py::arg("t0"), py::arg("t"), py::arg("mass"), py::arg("cells"),
      py::arg("mesh"), py::arg("mode"), py::arg("accuracy"), py::arg("order"), py::arg("gamma"),
      py::arg("half_line"), py::arg("initial"), py::arg("rtol"), py::arg("atol"), py::arg("times"),
      py::arg("profile"), "(JSON summary text, [(x, p, p_exact), ...]); see anomdiff.nlde.solve.");
}

}  // namespace anomdiff::python
