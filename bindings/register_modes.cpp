#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "modalcpp/examples.hpp"
#include "modalcpp/initial_conditions.hpp"
#include "modalcpp/modes.hpp"

namespace py = pybind11;
using namespace pybind11::literals;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace modalcpp_bindings {

void register_modes(py::module_& m) {
  using modalcpp::Modes;
  py::class_<Modes>(m, "Modes", "Mass-normalised modes of K phi = omega^2 M phi (C++ object).")
      .def_property_readonly("omega", &Modes::omega, py::return_value_policy::reference_internal)
      .def_property_readonly("shapes", &Modes::shapes, py::return_value_policy::reference_internal)
      .def_property_readonly("is_rigid", &Modes::is_rigid, py::return_value_policy::reference_internal)
      .def_property_readonly("mass", &Modes::mass, py::return_value_policy::reference_internal)
      .def_property_readonly("stiffness", &Modes::stiffness, py::return_value_policy::reference_internal)
      .def_property_readonly("frequency_hz", &Modes::frequency_hz)
      .def_property_readonly("count", &Modes::count)
      .def_property_readonly("dof", &Modes::dof)
      .def("to_physical", &Modes::to_physical, "y"_a, py::call_guard<py::gil_scoped_release>());

  m.def(
      "solve_modes",
      [](const Eigen::Ref<const MatrixXd>& M, const Eigen::Ref<const MatrixXd>& K,
         std::optional<Eigen::Index> count, std::optional<double> max_omega,
         double rigid_tolerance) {
        return modalcpp::solve_modes(M, K, {count, max_omega, rigid_tolerance});
      },
      "M"_a, "K"_a, "count"_a = py::none(), "max_omega"_a = py::none(),
      "rigid_tolerance"_a = 1e-10, py::call_guard<py::gil_scoped_release>());

  m.def(
      "to_modal",
      [](const Modes& modes, const Eigen::Ref<const MatrixXd>& x, const std::string& method) {
        return modalcpp::to_modal(modes, x, modalcpp::transform_method_from_string(method));
      },
      "modes"_a, "x"_a, "method"_a = "mass", py::call_guard<py::gil_scoped_release>());
  m.def("weighted_distance", &modalcpp::weighted_distance, "W"_a, "a"_a, "b"_a,
        py::call_guard<py::gil_scoped_release>());
  using Distance = double (*)(const Modes&, const Eigen::Ref<const Eigen::VectorXd>&,
                              const Eigen::Ref<const Eigen::VectorXd>&);
  m.def("mass_distance", static_cast<Distance>(&modalcpp::mass_distance), "modes"_a, "x"_a,
        "y"_a);
  m.def("stiffness_distance", static_cast<Distance>(&modalcpp::stiffness_distance), "modes"_a,
        "x"_a, "y"_a);

  py::module_ ex = m.def_submodule("examples", "Small systems from the paper and for tests.");
  ex.def("spring_chain", &modalcpp::examples::spring_chain, "masses"_a, "springs"_a);
  ex.def("three_dof", &modalcpp::examples::three_dof);
  ex.def("free_free_pair", &modalcpp::examples::free_free_pair, "m1"_a = 1.0, "m2"_a = 2.0,
         "k"_a = 3.0);
}

}  // namespace modalcpp_bindings
