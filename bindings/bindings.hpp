#pragma once
// Thin pybind11 bindings of the modalcpp C++ library: one register_<module>.cpp per module
// folder of cpp/include/modalcpp/. No numerics here: argument conversion, GIL release and
// exception translation only.
#include <pybind11/pybind11.h>

#include <string>
#include <utility>

#include "modalcpp/core/errors.hpp"
#include "modalcpp/impact/impact_model.hpp"

namespace modalcpp_bindings {

// The interrupt callback of long runs: takes the GIL briefly and runs Python's signal
// handlers; true when one raised (Ctrl-C: KeyboardInterrupt, left set for interruptible).
inline bool python_signal_raised() {
  pybind11::gil_scoped_acquire gil;
  return PyErr_CheckSignals() != 0;
}
// Runs `run` without the GIL; an interrupt raised by a signal handler reaches Python as
// that handler's exception (KeyboardInterrupt), otherwise as modalcpp.SolverError.
template <class F>
auto interruptible(F&& run) -> decltype(run()) {
  try {
    pybind11::gil_scoped_release release;
    return run();
  } catch (const modalcpp::Interrupted&) {
    if (PyErr_Occurred()) throw pybind11::error_already_set();
    throw;
  }
}

// "bdf" / "adams", "paper_transform" / "zero_modal" / "rigid_only" (InvalidArgument
// naming variant / initial_condition otherwise); defined in register_impact.cpp.
modalcpp::CvodeVariant variant_from_string(const std::string& s);
modalcpp::InitialCondition initial_from_string(const std::string& s);

void register_core(pybind11::module_& m);
void register_modal(pybind11::module_& m);
void register_contact(pybind11::module_& m);
void register_wheel(pybind11::module_& m);
void register_track(pybind11::module_& m);
void register_excitation(pybind11::module_& m);
void register_integrate(pybind11::module_& m);
void register_impact(pybind11::module_& m);
void register_accuracy(pybind11::module_& m);
void register_io(pybind11::module_& m);

}  // namespace modalcpp_bindings
