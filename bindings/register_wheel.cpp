// Bindings of the wheel module: the modal wheel and the FE wheel. Conversion only: the
// band solve and the static solve run with the GIL released.
#include <pybind11/complex.h>
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "doc_wheel.hpp"
#include "modalcpp/wheel/fe_wheel.hpp"
#include "modalcpp/wheel/modal_wheel.hpp"

namespace py = pybind11;
using namespace pybind11::literals;
using Eigen::Index;
using Eigen::VectorXd;

namespace modalcpp_bindings {

void register_wheel(py::module_& m) {
  using modalcpp::ModalWheel;
  py::class_<ModalWheel>(m, "ModalWheel", doc_wheel::ModalWheel_class)
      .def(py::init<double, const VectorXd&, const VectorXd&, const VectorXd&>(), "mass"_a,
           "frequencies_hz"_a, "modal_masses"_a, "damping"_a, doc_wheel::ModalWheel_init)
      .def(py::init<const ModalWheel&>(), "other"_a, doc_wheel::ModalWheel_init)
      .def_static("from_modes",
                  py::overload_cast<const VectorXd&, const VectorXd&, const VectorXd&>(
                      &ModalWheel::from_modes),
                  "omega"_a, "contact_shapes"_a, "damping"_a, doc_wheel::ModalWheel_from_modes)
      .def_static("from_modes",
                  py::overload_cast<const VectorXd&, const VectorXd&, const VectorXd&,
                                    const VectorXd&>(&ModalWheel::from_modes),
                  "omega"_a, "contact_shapes"_a, "damping"_a, "load_shapes"_a, doc_wheel::ModalWheel_from_modes)
      .def_static("from_modal_masses", &ModalWheel::from_modal_masses, "mass"_a, "omega"_a,
                  "modal_masses"_a, "damping"_a, doc_wheel::ModalWheel_from_modal_masses)
      .def_static("representative", &ModalWheel::representative, doc_wheel::ModalWheel_representative)
      .def_static("representative_table",
                  [] {
                    const ModalWheel::ModalMassTable t = ModalWheel::representative_table();
                    return py::dict("mass"_a = t.mass, "frequencies_hz"_a = t.frequencies_hz,
                                    "modal_masses"_a = t.modal_masses, "damping"_a = t.damping);
                  }, doc_wheel::ModalWheel_representative_table)
      .def_property_readonly("mode_count", &ModalWheel::mode_count, doc_wheel::ModalWheel_mode_count)
      .def_property_readonly("omega", &ModalWheel::omega, doc_wheel::ModalWheel_omega)
      .def_property_readonly("contact_shapes", &ModalWheel::contact_shapes, doc_wheel::ModalWheel_contact_shapes)
      .def_property_readonly("damping", &ModalWheel::damping, doc_wheel::ModalWheel_damping)
      .def_property_readonly("load_shapes", &ModalWheel::load_shapes, doc_wheel::ModalWheel_load_shapes)
      .def_property_readonly("load_at_contact", &ModalWheel::load_at_contact, doc_wheel::ModalWheel_load_at_contact)
      .def("static_deformation_modal", &ModalWheel::static_deformation_modal, "load"_a, doc_wheel::ModalWheel_static_deformation_modal)
      .def("quiet_start_modal", &ModalWheel::quiet_start_modal, "x_w0"_a, "load"_a, doc_wheel::ModalWheel_quiet_start_modal)
      .def_property_readonly("is_rigid", &ModalWheel::is_rigid, doc_wheel::ModalWheel_is_rigid)
      .def("receptance_array", &ModalWheel::receptance, "f_hz"_a, doc_wheel::ModalWheel_receptance_array)
      .def("rigid_displacement_modal", &ModalWheel::rigid_displacement_modal, "x_w0"_a, doc_wheel::ModalWheel_rigid_displacement_modal)
      .def("with_residual_flexibility", &ModalWheel::with_residual_flexibility, "contact"_a,
           "load"_a, doc_wheel::ModalWheel_with_residual_flexibility)
      .def_property_readonly("residual_flexibility", &ModalWheel::residual_flexibility, doc_wheel::ModalWheel_residual_flexibility)
      .def_property_readonly("load_residual_flexibility",
                             &ModalWheel::load_residual_flexibility, doc_wheel::ModalWheel_load_residual_flexibility)
      .def_property_readonly("has_residual_flexibility",
                             &ModalWheel::has_residual_flexibility, doc_wheel::ModalWheel_has_residual_flexibility)
      .def("residual_displacement", &ModalWheel::residual_displacement, "load"_a, "force"_a, doc_wheel::ModalWheel_residual_displacement);

  using modalcpp::FeStaticSolution;
  using modalcpp::FeWheel;
  using modalcpp::SparseMatrix;

  py::class_<FeStaticSolution>(m, "FeStaticSolution", doc_wheel::FeStaticSolution_class)
      .def_readonly("displacement", &FeStaticSolution::displacement, doc_wheel::FeStaticSolution_displacement)
      .def_readonly("residual", &FeStaticSolution::residual, doc_wheel::FeStaticSolution_residual)
      .def_readonly("balance", &FeStaticSolution::balance, doc_wheel::FeStaticSolution_balance)
      .def_readonly("refinements", &FeStaticSolution::refinements, doc_wheel::FeStaticSolution_refinements)
      .def(pickle_members<FeStaticSolution>(
          "FeStaticSolution", &FeStaticSolution::displacement, &FeStaticSolution::residual,
          &FeStaticSolution::balance, &FeStaticSolution::refinements));

  const auto ref = py::return_value_policy::reference_internal;
  py::class_<FeWheel>(m, "FeWheel", doc_wheel::FeWheel_class)
      .def(py::init<const SparseMatrix&, const SparseMatrix&, Index, std::vector<Index>,
                    VectorXd, modalcpp::BandLimit, const VectorXd&, bool>(),
           "mass"_a, "stiffness"_a, "contact_dof"_a, "load_dofs"_a, "load_weights"_a, "band"_a,
           "damping"_a, "include_residual"_a = true, py::call_guard<py::gil_scoped_release>(), doc_wheel::FeWheel_init)
      .def_property_readonly("include_residual", &FeWheel::include_residual, doc_wheel::FeWheel_include_residual)
      .def_property_readonly("residual_flexibility", &FeWheel::residual_flexibility, doc_wheel::FeWheel_residual_flexibility)
      .def_property_readonly("load_residual_flexibility", &FeWheel::load_residual_flexibility, doc_wheel::FeWheel_load_residual_flexibility)
      .def_property_readonly("static_flexibility", &FeWheel::static_flexibility, doc_wheel::FeWheel_static_flexibility)
      .def_property_readonly("dof", &FeWheel::dof, doc_wheel::FeWheel_dof)
      .def_property_readonly("contact_dof", &FeWheel::contact_dof, doc_wheel::FeWheel_contact_dof)
      .def_property_readonly("load_dofs", &FeWheel::load_dofs, doc_wheel::FeWheel_load_dofs)
      .def_property_readonly("load_weights", &FeWheel::load_weights, ref, doc_wheel::FeWheel_load_weights)
      .def_property_readonly("modal_wheel", &FeWheel::modal_wheel, doc_wheel::FeWheel_modal_wheel)
      // Views of the band's arrays (read-only, kept alive by the wheel; no copy).
      .def_property_readonly(
          "omega", [](const FeWheel& w) -> const VectorXd& { return w.modes().omega(); }, ref, doc_wheel::FeWheel_omega)
      .def_property_readonly("frequency_hz",
                             [](const FeWheel& w) { return w.modes().frequency_hz(); }, doc_wheel::FeWheel_frequency_hz)
      .def_property_readonly(
          "shapes", [](const FeWheel& w) -> const Eigen::MatrixXd& { return w.modes().shapes(); },
          ref, doc_wheel::FeWheel_shapes)
      .def_property_readonly(
          "is_rigid",
          [](const FeWheel& w) -> const Eigen::Array<bool, Eigen::Dynamic, 1>& {
            return w.modes().is_rigid();
          },
          ref, doc_wheel::FeWheel_is_rigid)
      .def_property_readonly(
          "residuals", [](const FeWheel& w) -> const VectorXd& { return w.modes().residuals(); },
          ref, doc_wheel::FeWheel_residuals)
      .def_property_readonly("sturm_count",
                             [](const FeWheel& w) { return w.modes().report().sturm_count; }, doc_wheel::FeWheel_sturm_count)
      .def_property_readonly("solve_log", [](const FeWheel& w) { return w.modes().report().log; }, doc_wheel::FeWheel_solve_log)
      .def("load_vector", &FeWheel::load_vector, "load"_a, doc_wheel::FeWheel_load_vector)
      .def("solve_static", &FeWheel::solve_static, "load"_a,
           py::call_guard<py::gil_scoped_release>(), doc_wheel::FeWheel_solve_static)
      .def("static_state", &FeWheel::static_state, "x_w0"_a, "load"_a,
           py::call_guard<py::gil_scoped_release>(), doc_wheel::FeWheel_static_state)
      .def(
          "initial_modal",
          [](const FeWheel& w, const std::string& method, double x_w0, double load) {
            return w.initial_modal(modalcpp::fe_initial_method_from_string(method), x_w0, load);
          },
          "method"_a, "x_w0"_a, "load"_a, py::call_guard<py::gil_scoped_release>(), doc_wheel::FeWheel_initial_modal);
}

}  // namespace modalcpp_bindings
