#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "modalcpp/build_info.hpp"
#include "modalcpp/version.hpp"

PYBIND11_MODULE(_core, m) {
  m.doc() = "Compiled core of modalcpp (C++17, Eigen, SUNDIALS CVODE). Use the modalcpp package.";
  m.attr("__version__") = modalcpp::version();
  m.def(
      "build_info",
      [] {
        const modalcpp::BuildInfo b = modalcpp::build_info();
        pybind11::dict d;
        d["version"] = b.version;
        d["sundials_version"] = b.sundials_version;
        d["sundials_mpi"] = b.sundials_mpi;
        d["eigen_version"] = b.eigen_version;
        d["spectra_version"] = b.spectra_version;
        d["compiler"] = b.compiler;
        return d;
      },
      "What this build was compiled with: a dict of library versions (modalcpp, SUNDIALS "
      "and whether it has MPI, Eigen, Spectra) and the compiler.");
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
