// Sparse band modes, Matrix Market files and named-DOF maps. Eigen::SparseMatrix<double>
// converts to/from scipy.sparse.csc_matrix (pybind11/eigen.h; scipy is imported by the
// conversion only, i.e. only when a sparse matrix crosses the boundary).
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "modalcpp/initial_conditions.hpp"
#include "modalcpp/matrix_market.hpp"
#include "modalcpp/sparse_modes.hpp"

namespace py = pybind11;
using namespace pybind11::literals;

namespace modalcpp_bindings {

void register_sparse(py::module_& m) {
  using modalcpp::SparseModes;
  using modalcpp::SparseSolveReport;
  using modalcpp::SparseMatrix;

  py::class_<SparseSolveReport>(m, "SparseSolveReport",
                                "What the sparse band-mode solver did (C++ object).")
      .def_readonly("sturm_count", &SparseSolveReport::sturm_count)
      .def_readonly("found", &SparseSolveReport::found)
      .def_readonly("attempts", &SparseSolveReport::attempts)
      .def_readonly("ncv", &SparseSolveReport::ncv)
      .def_readonly("shifts", &SparseSolveReport::shifts)
      .def_readonly("factorizations", &SparseSolveReport::factorizations)
      .def_readonly("max_residual", &SparseSolveReport::max_residual)
      .def_readonly("max_orthogonality_error", &SparseSolveReport::max_orthogonality_error)
      .def_readonly("log", &SparseSolveReport::log);

  py::class_<SparseModes>(m, "SparseModes",
                          "A band of mass-normalised modes of a sparse model (C++ object).")
      .def_property_readonly("omega", &SparseModes::omega,
                             py::return_value_policy::reference_internal)
      .def_property_readonly("shapes", &SparseModes::shapes,
                             py::return_value_policy::reference_internal)
      .def_property_readonly("is_rigid", &SparseModes::is_rigid,
                             py::return_value_policy::reference_internal)
      .def_property_readonly("residuals", &SparseModes::residuals,
                             py::return_value_policy::reference_internal)
      .def_property_readonly("report", &SparseModes::report,
                             py::return_value_policy::reference_internal)
      .def_property_readonly("mass", &SparseModes::mass)
      .def_property_readonly("stiffness", &SparseModes::stiffness)
      .def_property_readonly("frequency_hz", &SparseModes::frequency_hz)
      .def("receptance", &SparseModes::receptance, "dof_out"_a, "dof_in"_a, "f_hz"_a, "zeta"_a,
           py::call_guard<py::gil_scoped_release>())
      .def_property_readonly("count", &SparseModes::count)
      .def_property_readonly("dof", &SparseModes::dof);

  m.def(
      "solve_band_modes",
      [](const SparseMatrix& M, const SparseMatrix& K, std::optional<Eigen::Index> count,
         std::optional<double> max_omega, Eigen::Index ncv, double tolerance,
         int max_iterations, int max_attempts, std::optional<double> shift,
         double rigid_tolerance, std::optional<Eigen::VectorXd> start_vector, int slices) {
        modalcpp::SparseModeOptions o;
        o.count = count;
        o.max_omega = max_omega;
        o.ncv = ncv;
        o.tolerance = tolerance;
        o.max_iterations = max_iterations;
        o.max_attempts = max_attempts;
        o.shift = shift;
        o.rigid_tolerance = rigid_tolerance;
        o.start_vector = std::move(start_vector);
        o.slices = slices;
        return modalcpp::solve_band_modes(M, K, o);
      },
      "M"_a, "K"_a, "count"_a = py::none(), "max_omega"_a = py::none(), "ncv"_a = 0,
      "tolerance"_a = 1e-12, "max_iterations"_a = 1000, "max_attempts"_a = 4,
      "shift"_a = py::none(), "rigid_tolerance"_a = 1e-10, "start_vector"_a = py::none(),
      "slices"_a = 0, py::call_guard<py::gil_scoped_release>());
  m.def("count_eigenvalues_below", &modalcpp::count_eigenvalues_below, "M"_a, "K"_a,
        "lam"_a, py::call_guard<py::gil_scoped_release>());

  m.def(
      "sparse_to_modal",
      [](const SparseModes& modes, const Eigen::Ref<const Eigen::MatrixXd>& x,
         const std::string& method) {
        return modalcpp::to_modal(modes, x, modalcpp::transform_method_from_string(method));
      },
      "modes"_a, "x"_a, "method"_a = "mass", py::call_guard<py::gil_scoped_release>());
  m.def(
      "sparse_mass_distance",
      py::overload_cast<const SparseModes&, const Eigen::Ref<const Eigen::VectorXd>&,
                        const Eigen::Ref<const Eigen::VectorXd>&>(&modalcpp::mass_distance),
      "modes"_a, "x"_a, "y"_a, py::call_guard<py::gil_scoped_release>());
  m.def(
      "sparse_stiffness_distance",
      py::overload_cast<const SparseModes&, const Eigen::Ref<const Eigen::VectorXd>&,
                        const Eigen::Ref<const Eigen::VectorXd>&>(&modalcpp::stiffness_distance),
      "modes"_a, "x"_a, "y"_a, py::call_guard<py::gil_scoped_release>());

  m.def("read_matrix_market", &modalcpp::read_matrix_market, "path"_a,
        py::call_guard<py::gil_scoped_release>());
  m.def("write_matrix_market", &modalcpp::write_matrix_market, "path"_a, "matrix"_a,
        "symmetric"_a = true, py::call_guard<py::gil_scoped_release>());
  m.def("read_dof_map_csv", &modalcpp::read_dof_map_csv, "path"_a,
        py::call_guard<py::gil_scoped_release>());
  m.def("write_dof_map_csv", &modalcpp::write_dof_map_csv, "path"_a, "dofs"_a,
        py::call_guard<py::gil_scoped_release>());
}

}  // namespace modalcpp_bindings
