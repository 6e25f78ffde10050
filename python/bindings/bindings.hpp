// One function per part of the extension module (python/bindings/*.cpp).
#pragma once

#include <pybind11/pybind11.h>

namespace anomdiff::python {

void add_fit(pybind11::module_& m);        // fit_binding.cpp
void add_msd(pybind11::module_& m);        // msd_binding.cpp
void add_nlde(pybind11::module_& m);       // nlde_binding.cpp
void add_qgaussian(pybind11::module_& m);  // qgaussian_binding.cpp

}  // namespace anomdiff::python
