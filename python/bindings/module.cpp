// The extension module anomdiff._anomdiff: the C++ behind python/anomdiff/*.py. Errors keep the
// command line's messages: std::invalid_argument and std::domain_error (bad input: what the
// command reports with exit 2) arrive as ValueError through pybind11's own translation;
// NumericalFailure as RuntimeError (exit 3); I/O failures as OSError (exit 4).
#include <pybind11/pybind11.h>

#include <pybind11/stl.h>

#include <filesystem>
#include <ios>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "anomdiff_version.hpp"
#include "bindings/bindings.hpp"
#include "cli/field_flags.hpp"
#include "cli/provenance.hpp"

PYBIND11_MODULE(_anomdiff, m) {
  m.doc() =
      "anomdiff: verified numerics of anomalous diffusion (C++ core; see the anomdiff package)";
  pybind11::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const std::filesystem::filesystem_error& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    } catch (const std::ios_base::failure& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    } catch (const std::invalid_argument& e) {
      // The command's message: the modules name their options fields, the command its flags.
      PyErr_SetString(PyExc_ValueError, anomdiff::cli::with_flag_names(e.what()).c_str());
    } catch (const std::domain_error& e) {
      PyErr_SetString(PyExc_ValueError, anomdiff::cli::with_flag_names(e.what()).c_str());
    }
  });
  m.attr("__version__") = anomdiff::kVersionString;
  // The provenance of a result: the call's words stand for the command line.
  m.def("provenance", [](const std::string& kind, std::vector<std::string> words) {
    namespace cli = anomdiff::cli;
    cli::record_command_line(std::move(words));
    const std::string_view units = kind == "fit"    ? cli::kFitUnits
                                   : kind == "nlde" ? cli::kNldeUnits
                                                    : cli::kQGaussianUnits;
    return cli::provenance(units).dump();
  });
  anomdiff::python::add_fit(m);
  anomdiff::python::add_msd(m);
  anomdiff::python::add_nlde(m);
  anomdiff::python::add_qgaussian(m);
}
