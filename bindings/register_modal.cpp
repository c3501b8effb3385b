// Bindings of the modal module: dense and sparse (band) modes, the initial-condition
// transforms and distances, closed-form responses. Conversion and GIL release only.
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "doc_modal.hpp"
#include "modalcpp/core/errors.hpp"
#include "modalcpp/core/examples.hpp"
#include "modalcpp/io/matrix_market.hpp"
#include "modalcpp/modal/band_limit.hpp"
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
using Rigid = Eigen::Array<bool, Eigen::Dynamic, 1>;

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
      .def_property_readonly("omega", &Modes::omega, py::return_value_policy::reference_internal, doc_modal::Modes_omega)
      .def_property_readonly("shapes", &Modes::shapes, py::return_value_policy::reference_internal, doc_modal::Modes_shapes)
      .def_property_readonly("is_rigid", &Modes::is_rigid, py::return_value_policy::reference_internal, doc_modal::Modes_is_rigid)
      .def_property_readonly("mass", &Modes::mass, py::return_value_policy::reference_internal, doc_modal::Modes_mass)
      .def_property_readonly("stiffness", &Modes::stiffness, py::return_value_policy::reference_internal, doc_modal::Modes_stiffness)
      .def_property_readonly("frequency_hz", &Modes::frequency_hz, doc_modal::Modes_frequency_hz)
      .def_property_readonly("count", &Modes::count, doc_modal::Modes_count)
      .def_property_readonly("dof", &Modes::dof, doc_modal::Modes_dof)
      .def_property_readonly("solver", &Modes::solver, doc_modal::Modes_solver)
      .def("to_physical", &Modes::to_physical, "y"_a, py::call_guard<py::gil_scoped_release>(), doc_modal::Modes_to_physical)
      .def(py::pickle(
          [](const Modes& md) {
            return py::make_tuple(md.omega(), md.shapes(), md.is_rigid(), md.mass(),
                                  md.stiffness(), md.solver());
          },
          [](const py::tuple& t) {
            if (t.size() != 6) throw std::runtime_error("Modes: invalid pickle state");
            return Modes(t[0].cast<VectorXd>(), t[1].cast<MatrixXd>(), t[2].cast<Rigid>(),
                         t[3].cast<MatrixXd>(), t[4].cast<MatrixXd>(),
                         t[5].cast<std::string>());
          }));

  m.def(
      "solve_modes",
      [](const Eigen::Ref<const MatrixXd>& M, const Eigen::Ref<const MatrixXd>& K,
         std::optional<Eigen::Index> count, std::optional<double> max_omega,
         double rigid_tolerance, const std::string& solver,
         std::optional<double> max_frequency_hz) {
        modalcpp::ModeSelection selection;
        selection.count = count;
        selection.max_omega = max_omega;
        selection.max_frequency_hz = max_frequency_hz;
        selection.rigid_tolerance = rigid_tolerance;
        selection.solver = modalcpp::dense_solver_from_string(solver);
        return modalcpp::solve_modes(M, K, selection);
      },
      "M"_a, "K"_a, "count"_a = py::none(), "max_omega"_a = py::none(),
      "rigid_tolerance"_a = 1e-10, "solver"_a = "auto", "max_frequency_hz"_a = py::none(),
      py::call_guard<py::gil_scoped_release>(), doc_modal::solve_modes);

  m.def(
      "to_modal",
      [](const Modes& modes, const Eigen::Ref<const MatrixXd>& x, const std::string& method) {
        return modalcpp::to_modal(modes, x, modalcpp::transform_method_from_string(method));
      },
      "modes"_a, "x"_a, "method"_a = "mass", py::call_guard<py::gil_scoped_release>(), doc_modal::to_modal);
  m.def("weighted_distance", &modalcpp::weighted_distance, "W"_a, "a"_a, "b"_a,
        py::call_guard<py::gil_scoped_release>(), doc_modal::weighted_distance);
  using Distance = double (*)(const Modes&, const Eigen::Ref<const Eigen::VectorXd>&,
                              const Eigen::Ref<const Eigen::VectorXd>&);
  m.def("mass_distance", static_cast<Distance>(&modalcpp::mass_distance), "modes"_a, "x"_a,
        "y"_a, doc_modal::mass_distance);
  m.def("stiffness_distance", static_cast<Distance>(&modalcpp::stiffness_distance), "modes"_a,
        "x"_a, "y"_a, doc_modal::stiffness_distance);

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
      "omega"_a, "damping"_a, "y0"_a, "v0"_a, "t"_a, doc_modal::modal_free_response);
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
      "omega"_a, "damping"_a, "y0"_a, "v0"_a, "t"_a, "modal_force"_a, doc_modal::modal_forced_response);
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
      "quantity"_a = "both", doc_modal::free_response);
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
      "quantity"_a = "both", doc_modal::forced_response);

  using modalcpp::SparseModes;
  using modalcpp::SparseSolveReport;
  using modalcpp::SparseMatrix;

  py::class_<SparseSolveReport>(m, "SparseSolveReport",
                                "What the sparse band-mode solver did (C++ object).")
      .def_readonly("sturm_count", &SparseSolveReport::sturm_count, doc_modal::SparseSolveReport_sturm_count)
      .def_readonly("found", &SparseSolveReport::found, doc_modal::SparseSolveReport_found)
      .def_readonly("attempts", &SparseSolveReport::attempts, doc_modal::SparseSolveReport_attempts)
      .def_readonly("ncv", &SparseSolveReport::ncv, doc_modal::SparseSolveReport_ncv)
      .def_readonly("shifts", &SparseSolveReport::shifts, doc_modal::SparseSolveReport_shifts)
      .def_readonly("factorizations", &SparseSolveReport::factorizations, doc_modal::SparseSolveReport_factorizations)
      .def_readonly("factorization", &SparseSolveReport::factorization, doc_modal::SparseSolveReport_factorization)
      .def_readonly("max_residual", &SparseSolveReport::max_residual, doc_modal::SparseSolveReport_max_residual)
      .def_readonly("max_orthogonality_error", &SparseSolveReport::max_orthogonality_error, doc_modal::SparseSolveReport_max_orthogonality_error)
      .def_readonly("log", &SparseSolveReport::log, doc_modal::SparseSolveReport_log)
      .def(py::pickle(
          [](const SparseSolveReport& r) {
            return py::make_tuple(r.sturm_count, r.found, r.attempts, r.ncv, r.shifts,
                                  r.factorizations, r.factorization, r.max_residual,
                                  r.max_orthogonality_error, r.log);
          },
          [](const py::tuple& t) {
            if (t.size() != 10) throw std::runtime_error("SparseSolveReport: invalid pickle state");
            SparseSolveReport r;
            r.sturm_count = t[0].cast<Eigen::Index>();
            r.found = t[1].cast<Eigen::Index>();
            r.attempts = t[2].cast<int>();
            r.ncv = t[3].cast<Eigen::Index>();
            r.shifts = t[4].cast<std::vector<double>>();
            r.factorizations = t[5].cast<int>();
            r.factorization = t[6].cast<std::string>();
            r.max_residual = t[7].cast<double>();
            r.max_orthogonality_error = t[8].cast<double>();
            r.log = t[9].cast<std::string>();
            return r;
          }));

  py::class_<SparseModes>(m, "SparseModes",
                          "A band of mass-normalised modes of a sparse model (C++ object).")
      .def_property_readonly("omega", &SparseModes::omega,
                             py::return_value_policy::reference_internal, doc_modal::SparseModes_omega)
      .def_property_readonly("shapes", &SparseModes::shapes,
                             py::return_value_policy::reference_internal, doc_modal::SparseModes_shapes)
      .def_property_readonly("is_rigid", &SparseModes::is_rigid,
                             py::return_value_policy::reference_internal, doc_modal::SparseModes_is_rigid)
      .def_property_readonly("residuals", &SparseModes::residuals,
                             py::return_value_policy::reference_internal, doc_modal::SparseModes_residuals)
      .def_property_readonly("report", &SparseModes::report,
                             py::return_value_policy::reference_internal, doc_modal::SparseModes_report)
      .def_property_readonly("mass", &SparseModes::mass, doc_modal::SparseModes_mass)
      .def_property_readonly("stiffness", &SparseModes::stiffness, doc_modal::SparseModes_stiffness)
      .def_property_readonly("frequency_hz", &SparseModes::frequency_hz, doc_modal::SparseModes_frequency_hz)
      .def("receptance", &SparseModes::receptance, "f_hz"_a, "dof_out"_a, "dof_in"_a, "damping"_a,
           py::call_guard<py::gil_scoped_release>(), doc_modal::SparseModes_receptance)
      .def("to_physical", &SparseModes::to_physical, "y"_a,
           py::call_guard<py::gil_scoped_release>(), doc_modal::SparseModes_to_physical)
      .def_property_readonly("count", &SparseModes::count, doc_modal::SparseModes_count)
      .def_property_readonly("dof", &SparseModes::dof, doc_modal::SparseModes_dof)
      .def(py::pickle(
          [](const SparseModes& md) {
            return py::make_tuple(md.omega(), md.shapes(), md.is_rigid(), md.residuals(),
                                  md.report(), md.mass(), md.stiffness());
          },
          [](const py::tuple& t) {
            if (t.size() != 7) throw std::runtime_error("SparseModes: invalid pickle state");
            return SparseModes(t[0].cast<VectorXd>(), t[1].cast<MatrixXd>(),
                               t[2].cast<Rigid>(), t[3].cast<VectorXd>(),
                               t[4].cast<SparseSolveReport>(), t[5].cast<SparseMatrix>(),
                               t[6].cast<SparseMatrix>());
          }));

  m.def(
      "solve_band_modes",
      [](const SparseMatrix& M, const SparseMatrix& K, std::optional<Eigen::Index> count,
         std::optional<double> max_omega, Eigen::Index ncv, double tolerance,
         int max_iterations, int max_attempts, std::optional<double> shift,
         double rigid_tolerance, std::optional<Eigen::VectorXd> start_vector, int slices,
         const std::string& factorization, std::optional<double> max_frequency_hz,
         const std::string& sturm_factorization, Eigen::Index block_size) {
        modalcpp::SparseModeOptions o;
        o.count = count;
        o.max_omega = max_omega;
        o.max_frequency_hz = max_frequency_hz;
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
      "slices"_a = 0, "factorization"_a = "auto", "max_frequency_hz"_a = py::none(),
      "sturm_factorization"_a = "auto", "block_size"_a = 0, py::call_guard<py::gil_scoped_release>(), doc_modal::solve_band_modes);
  m.def(
      "count_eigenvalues_below",
      [](const SparseMatrix& M, const SparseMatrix& K, double lam, const std::string& how) {
        return modalcpp::count_eigenvalues_below(
            M, K, lam, modalcpp::sturm_factorization_from_string(how));
      },
      "M"_a, "K"_a, "lam"_a, "sturm_factorization"_a = "auto",
      py::call_guard<py::gil_scoped_release>(), doc_modal::count_eigenvalues_below);

  m.def(
      "sparse_to_modal",
      [](const SparseModes& modes, const Eigen::Ref<const Eigen::MatrixXd>& x,
         const std::string& method) {
        return modalcpp::to_modal(modes, x, modalcpp::transform_method_from_string(method));
      },
      "modes"_a, "x"_a, "method"_a = "mass", py::call_guard<py::gil_scoped_release>(), doc_modal::sparse_to_modal);
  m.def(
      "sparse_mass_distance",
      py::overload_cast<const SparseModes&, const Eigen::Ref<const Eigen::VectorXd>&,
                        const Eigen::Ref<const Eigen::VectorXd>&>(&modalcpp::mass_distance),
      "modes"_a, "x"_a, "y"_a, py::call_guard<py::gil_scoped_release>(), doc_modal::sparse_mass_distance);
  m.def(
      "sparse_stiffness_distance",
      py::overload_cast<const SparseModes&, const Eigen::Ref<const Eigen::VectorXd>&,
                        const Eigen::Ref<const Eigen::VectorXd>&>(&modalcpp::stiffness_distance),
      "modes"_a, "x"_a, "y"_a, py::call_guard<py::gil_scoped_release>(), doc_modal::sparse_stiffness_distance);

  using modalcpp::BandLimit;
  py::class_<BandLimit>(m, "BandLimit",
                        "The top of a band of modes, in rad/s or Hz (C++ object).")
      .def_static("max_omega", &BandLimit::max_omega, "omega"_a, doc_modal::BandLimit_max_omega)
      .def_static("max_frequency_hz", &BandLimit::max_frequency_hz, "f_hz"_a, doc_modal::BandLimit_max_frequency_hz)
      .def_property_readonly("omega", &BandLimit::omega, doc_modal::BandLimit_omega)
      .def_property_readonly("frequency_hz", &BandLimit::frequency_hz, doc_modal::BandLimit_frequency_hz)
      .def_property_readonly("name", &BandLimit::name, doc_modal::BandLimit_name)
      .def_property_readonly("value", &BandLimit::value, doc_modal::BandLimit_value)
      .def(py::pickle(
          [](const BandLimit& b) { return py::make_tuple(std::string(b.name()), b.value()); },
          [](const py::tuple& t) {
            if (t.size() != 2) throw std::runtime_error("BandLimit: invalid pickle state");
            return t[0].cast<std::string>() == "max_omega"
                       ? BandLimit::max_omega(t[1].cast<double>())
                       : BandLimit::max_frequency_hz(t[1].cast<double>());
          }))
      .def("__repr__", [](const BandLimit& b) {
        return std::string("BandLimit.") + b.name() + "(" + std::to_string(b.value()) + ")";
      });
}

}  // namespace modalcpp_bindings
