// Bindings of the modal module: dense and sparse (band) modes, the initial-condition
// transforms and distances, closed-form responses. Conversion and GIL release only.
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "modalcpp/core/errors.hpp"
#include "modalcpp/core/examples.hpp"
#include "modalcpp/io/matrix_market.hpp"
#include "modalcpp/modal/initial_conditions.hpp"
#include "modalcpp/modal/modes.hpp"
#include "modalcpp/modal/response.hpp"
#include "modalcpp/modal/sparse_modes.hpp"

namespace py = pybind11;
using namespace pybind11::literals;
using Eigen::MatrixXd;
using Eigen::VectorXd;
using RefV = Eigen::Ref<const VectorXd>;
using RefM = Eigen::Ref<const MatrixXd>;

namespace modalcpp_bindings {

namespace {
py::tuple as_tuple(modalcpp::History&& h) {
  return py::make_tuple(std::move(h.displacement), std::move(h.velocity));
}

modalcpp::Output output_from_string(const std::string& quantity) {
  if (quantity == "displacement") return modalcpp::Output::displacement;
  if (quantity == "velocity") return modalcpp::Output::velocity;
  if (quantity == "both") return modalcpp::Output::both;
  throw modalcpp::InvalidArgument("quantity: must be 'displacement', 'velocity' or 'both', got '" +
                                  quantity + "'");
}
}  // namespace

void register_modal(py::module_& m) {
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
      .def_property_readonly("solver", &Modes::solver)
      .def("to_physical", &Modes::to_physical, "y"_a, py::call_guard<py::gil_scoped_release>());

  m.def(
      "solve_modes",
      [](const Eigen::Ref<const MatrixXd>& M, const Eigen::Ref<const MatrixXd>& K,
         std::optional<Eigen::Index> count, std::optional<double> max_omega,
         double rigid_tolerance, const std::string& solver) {
        return modalcpp::solve_modes(M, K, {count, max_omega, rigid_tolerance,
                                            modalcpp::dense_solver_from_string(solver)});
      },
      "M"_a, "K"_a, "count"_a = py::none(), "max_omega"_a = py::none(),
      "rigid_tolerance"_a = 1e-10, "solver"_a = "auto", py::call_guard<py::gil_scoped_release>());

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

  using modalcpp::transform_method_from_string;
  m.def(
      "modal_free_response",
      [](RefV omega, RefV zeta, RefV y0, RefV v0, RefV t) {
        modalcpp::History h;
        {
          py::gil_scoped_release release;
          h = modalcpp::modal_free_response(omega, zeta, y0, v0, t);
        }
        return as_tuple(std::move(h));
      },
      "omega"_a, "damping"_a, "y0"_a, "v0"_a, "t"_a);
  m.def(
      "modal_forced_response",
      [](RefV omega, RefV zeta, RefV y0, RefV v0, RefV t, RefM f) {
        modalcpp::History h;
        {
          py::gil_scoped_release release;
          h = modalcpp::modal_forced_response(omega, zeta, y0, v0, t, f);
        }
        return as_tuple(std::move(h));
      },
      "omega"_a, "damping"_a, "y0"_a, "v0"_a, "t"_a, "modal_force"_a);
  m.def(
      "free_response",
      [](const modalcpp::Modes& modes, RefV t, RefV x0, RefV v0, RefV zeta,
         const std::string& method, const std::string& quantity) {
        const auto output = output_from_string(quantity);
        modalcpp::History h;
        {
          py::gil_scoped_release release;
          h = modalcpp::free_response(modes, t, x0, v0, zeta, transform_method_from_string(method),
                                      output);
        }
        return as_tuple(std::move(h));
      },
      "modes"_a, "t"_a, "x0"_a, "v0"_a, "damping"_a, "method"_a = "mass",
      "quantity"_a = "both");
  m.def(
      "forced_response",
      [](const modalcpp::Modes& modes, RefV t, RefM force, RefV x0, RefV v0, RefV zeta,
         const std::string& method, const std::string& quantity) {
        const auto output = output_from_string(quantity);
        modalcpp::History h;
        {
          py::gil_scoped_release release;
          h = modalcpp::forced_response(modes, t, force, x0, v0, zeta,
                                        transform_method_from_string(method), output);
        }
        return as_tuple(std::move(h));
      },
      "modes"_a, "t"_a, "force"_a, "x0"_a, "v0"_a, "damping"_a, "method"_a = "mass",
      "quantity"_a = "both");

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
      .def_readonly("factorization", &SparseSolveReport::factorization)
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
      .def("to_physical", &SparseModes::to_physical, "y"_a,
           py::call_guard<py::gil_scoped_release>())
      .def_property_readonly("count", &SparseModes::count)
      .def_property_readonly("dof", &SparseModes::dof);

  m.def(
      "solve_band_modes",
      [](const SparseMatrix& M, const SparseMatrix& K, std::optional<Eigen::Index> count,
         std::optional<double> max_omega, Eigen::Index ncv, double tolerance,
         int max_iterations, int max_attempts, std::optional<double> shift,
         double rigid_tolerance, std::optional<Eigen::VectorXd> start_vector, int slices,
         const std::string& factorization, const std::string& sturm_factorization,
         Eigen::Index block_size) {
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
        o.factorization = modalcpp::sparse_factorization_from_string(factorization);
        o.sturm_factorization = modalcpp::sturm_factorization_from_string(sturm_factorization);
        o.block_size = block_size;
        return modalcpp::solve_band_modes(M, K, o);
      },
      "M"_a, "K"_a, "count"_a = py::none(), "max_omega"_a = py::none(), "ncv"_a = 0,
      "tolerance"_a = 1e-12, "max_iterations"_a = 1000, "max_attempts"_a = 4,
      "shift"_a = py::none(), "rigid_tolerance"_a = 1e-10, "start_vector"_a = py::none(),
      "slices"_a = 0, "factorization"_a = "auto", "sturm_factorization"_a = "auto",
      "block_size"_a = 0, py::call_guard<py::gil_scoped_release>());
  m.def(
      "count_eigenvalues_below",
      [](const SparseMatrix& M, const SparseMatrix& K, double lam, const std::string& how) {
        return modalcpp::count_eigenvalues_below(
            M, K, lam, modalcpp::sturm_factorization_from_string(how));
      },
      "M"_a, "K"_a, "lam"_a, "sturm_factorization"_a = "auto",
      py::call_guard<py::gil_scoped_release>());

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
}

}  // namespace modalcpp_bindings
