#pragma once
// Thin pybind11 bindings of the modalcpp C++ library: one register_<module>.cpp per module
// folder of cpp/include/modalcpp/. No numerics here: argument conversion, GIL release and
// exception translation only.
#include <pybind11/pybind11.h>

namespace modalcpp_bindings {

void register_core(pybind11::module_& m);
void register_modal(pybind11::module_& m);
void register_contact(pybind11::module_& m);
void register_wheel(pybind11::module_& m);
void register_track(pybind11::module_& m);
void register_excitation(pybind11::module_& m);
void register_impact(pybind11::module_& m);
void register_accuracy(pybind11::module_& m);
void register_io(pybind11::module_& m);

}  // namespace modalcpp_bindings
