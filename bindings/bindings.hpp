#pragma once
// Thin pybind11 bindings of the modalcpp C++ library: one register_* function per area.
// No numerics here: argument conversion, GIL release and exception translation only.
#include <pybind11/pybind11.h>

namespace modalcpp_bindings {

void register_errors(pybind11::module_& m);
void register_modes(pybind11::module_& m);
void register_response(pybind11::module_& m);
void register_excitation(pybind11::module_& m);
void register_components(pybind11::module_& m);
void register_impact(pybind11::module_& m);
void register_accuracy(pybind11::module_& m);
void register_sparse(pybind11::module_& m);
void register_modal_track(pybind11::module_& m);
void register_fe_wheel(pybind11::module_& m);

}  // namespace modalcpp_bindings
