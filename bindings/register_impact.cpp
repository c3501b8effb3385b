#include <pybind11/pybind11.h>

#include "bindings.hpp"

namespace modalcpp_bindings {

// Filled in with the impact engine (wheel, tracks, contact, excitation, model).
void register_impact(pybind11::module_&) {}

}  // namespace modalcpp_bindings
