// anomdiff._anomdiff.msd_file: `anomdiff msd FILE --json` from Python (cli/msd_report.hpp does
// the work): the aging MSD streamed from the file, or the time-averaged MSD of its tracks.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>
#include <stdexcept>
#include <string>

#include "bindings/bindings.hpp"
#include "cli/msd_report.hpp"

namespace anomdiff::python {

namespace py = pybind11;

void add_msd(py::module_& m) {
  m.def(
      "msd_file",
      [](const std::string& path, const std::string& kind, const std::string& format, double dt,
         std::optional<double> fps, double mpp, const std::string& window,
         std::optional<double> t_ref, long max_lag, double max_jump, bool strict, bool drift,
         int threads) {
        cli::MsdArgs args;
        args.read.file = path;
        args.read.msd = kind;
        args.read.format = format;
        args.read.dt = dt;
        args.read.fps = fps;
        args.read.mpp = mpp;
        args.read.window = window;
        args.read.t_ref = t_ref;
        args.read.max_jump = max_jump;
        args.read.strict = strict;
        args.read.no_drift = !drift;
        args.read.threads = threads;
        args.max_lag = max_lag;
        if (max_lag < 0) throw std::invalid_argument("--max-lag must be >= 0 (0: every lag)");
        std::string json;
        {
          py::gil_scoped_release release;
          json = cli::msd_json(args, cli::compute_msd_table(args)).dump();
        }
        return json;
      },
      py::arg("path"), py::arg("kind"), py::arg("format"), py::arg("dt"), py::arg("fps"),
      py::arg("mpp"), py::arg("window"), py::arg("t_ref"), py::arg("max_lag"), py::arg("max_jump"),
      py::arg("strict"), py::arg("drift"), py::arg("threads"),
      "The `anomdiff msd --json` document (as JSON text) of a file; see anomdiff.msd.");
}

}  // namespace anomdiff::python
