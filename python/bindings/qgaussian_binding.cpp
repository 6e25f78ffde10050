// anomdiff._anomdiff.qgaussian_*: the q-Gaussian family of nlde/qgaussian.hpp, element-wise on
// numpy arrays (pybind11::vectorize), and exact sampling (nlde/qgaussian_sampling.hpp).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstdint>
#include <random>
#include <vector>

#include "bindings/bindings.hpp"
#include "core/errors.hpp"
#include "nlde/qgaussian.hpp"
#include "nlde/qgaussian_sampling.hpp"

namespace anomdiff::python {

namespace py = pybind11;

void add_qgaussian(py::module_& m) {
  using nlde::QGaussian;
  // The distribution is built (and its parameters checked, ValueError) once per call.
  m.def("qgaussian_pdf", [](const py::array_t<double>& x, double q, double scale, double location) {
    const QGaussian g(q, location, scale);
    return py::vectorize([&g](double v) { return nlde::pdf(g, v); })(x);
  });
  m.def("qgaussian_cdf", [](const py::array_t<double>& x, double q, double scale, double location) {
    const QGaussian g(q, location, scale);
    return py::vectorize([&g](double v) { return nlde::cdf(g, v); })(x);
  });
  m.def("qgaussian_quantile",
        [](const py::array_t<double>& p, double q, double scale, double location) {
          const QGaussian g(q, location, scale);
          return py::vectorize([&g](double v) { return nlde::quantile(g, v); })(p);
        });
  m.def("qgaussian_variance", [](double q, double scale) {
    return nlde::variance(QGaussian(q, 0.0, scale)).value();  // inf for 5/3 <= q < 3
  });
  m.def("qgaussian_sample",
        [](long n, double q, double scale, double location, std::uint64_t seed) {
          if (n < 0)
            throw InvalidParameter("qgaussian.sample", "n", static_cast<double>(n), "must be >= 0");
          const QGaussian g(q, location, scale);
          std::mt19937_64 rng(seed);
          std::vector<double> draws;
          {
            py::gil_scoped_release release;
            draws = nlde::sample(g, rng, static_cast<std::size_t>(n));
          }
          return py::array_t<double>(static_cast<py::ssize_t>(draws.size()), draws.data());
        });
}

}  // namespace anomdiff::python
