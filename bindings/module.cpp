#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "modalcpp/version.hpp"

PYBIND11_MODULE(_core, m) {
  m.doc() = "Compiled core of modalcpp (C++17, Eigen, SUNDIALS CVODE). Use the modalcpp package.";
  m.attr("__version__") = modalcpp::version();
  modalcpp_bindings::register_errors(m);
  modalcpp_bindings::register_modes(m);
  modalcpp_bindings::register_response(m);
  modalcpp_bindings::register_excitation(m);
  modalcpp_bindings::register_components(m);
  modalcpp_bindings::register_impact(m);
  modalcpp_bindings::register_accuracy(m);
  modalcpp_bindings::register_sparse(m);
  modalcpp_bindings::register_modal_track(m);
  modalcpp_bindings::register_fe_wheel(m);
}
