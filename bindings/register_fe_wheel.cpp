// Bindings of modalcpp::FeWheel (a wheel from a free-free FE model). Conversion only: the
// band solve and the static solve run with the GIL released.
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "modalcpp/fe_wheel.hpp"

namespace py = pybind11;
using namespace pybind11::literals;
using Eigen::Index;
using Eigen::VectorXd;

namespace modalcpp_bindings {

void register_fe_wheel(py::module_& m) {
  using modalcpp::FeStaticSolution;
  using modalcpp::FeWheel;
  using modalcpp::SparseMatrix;

  py::class_<FeStaticSolution>(m, "FeStaticSolution")
      .def_readonly("displacement", &FeStaticSolution::displacement)
      .def_readonly("residual", &FeStaticSolution::residual)
      .def_readonly("balance", &FeStaticSolution::balance)
      .def_readonly("refinements", &FeStaticSolution::refinements);

  py::class_<FeWheel>(m, "FeWheel")
      .def(py::init<const SparseMatrix&, const SparseMatrix&, Index, std::vector<Index>,
                    VectorXd, double, const VectorXd&>(),
           "mass"_a, "stiffness"_a, "contact_dof"_a, "load_dofs"_a, "load_weights"_a,
           "max_frequency_hz"_a, "damping"_a, py::call_guard<py::gil_scoped_release>())
      .def_property_readonly("dof", &FeWheel::dof)
      .def_property_readonly("contact_dof", &FeWheel::contact_dof)
      .def_property_readonly("load_dofs", &FeWheel::load_dofs)
      .def_property_readonly("load_weights", &FeWheel::load_weights)
      .def_property_readonly("modal_wheel", &FeWheel::modal_wheel)
      .def_property_readonly("omega", [](const FeWheel& w) { return w.modes().omega(); })
      .def_property_readonly("frequency_hz",
                             [](const FeWheel& w) { return w.modes().frequency_hz(); })
      .def_property_readonly("shapes", [](const FeWheel& w) { return w.modes().shapes(); })
      .def_property_readonly("is_rigid", [](const FeWheel& w) { return w.modes().is_rigid(); })
      .def_property_readonly("residuals",
                             [](const FeWheel& w) { return w.modes().residuals(); })
      .def_property_readonly("sturm_count",
                             [](const FeWheel& w) { return w.modes().report().sturm_count; })
      .def_property_readonly("solve_log", [](const FeWheel& w) { return w.modes().report().log; })
      .def("load_vector", &FeWheel::load_vector, "load"_a)
      .def("solve_static", &FeWheel::solve_static, "load"_a,
           py::call_guard<py::gil_scoped_release>())
      .def("static_state", &FeWheel::static_state, "x_w0"_a, "load"_a,
           py::call_guard<py::gil_scoped_release>())
      .def(
          "initial_modal",
          [](const FeWheel& w, const std::string& method, double x_w0, double load) {
            return w.initial_modal(modalcpp::fe_initial_method_from_string(method), x_w0, load);
          },
          "method"_a, "x_w0"_a, "load"_a, py::call_guard<py::gil_scoped_release>());
}

}  // namespace modalcpp_bindings
