// Bindings of the integrate module: the solver statistics and the RK4 stability limit
// (the integrators themselves run behind the models' simulate_* bindings).
#include <pybind11/complex.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <stdexcept>
#include <string>

#include "bindings.hpp"
#include "doc_integrate.hpp"
#include "modalcpp/integrate/rk4_stability.hpp"
#include "modalcpp/integrate/solver_stats.hpp"

namespace py = pybind11;

namespace modalcpp_bindings {

namespace {

py::tuple stats_state(const modalcpp::SolverStats& s) {
  return py::make_tuple(s.method, s.steps, s.rhs_evaluations, s.jacobian_evaluations,
                        s.nonlinear_iterations, s.nonlinear_convergence_failures,
                        s.error_test_failures, s.root_events, s.breakpoint_stops,
                        s.force_extrema, s.last_order, s.last_step, s.wall_time, s.cvode_rtol);
}

modalcpp::SolverStats stats_from_state(const py::tuple& t) {
  if (t.size() != 14) throw std::runtime_error("SolverStats: invalid pickle state");
  modalcpp::SolverStats s;
  s.method = t[0].cast<std::string>();
  s.steps = t[1].cast<long>();
  s.rhs_evaluations = t[2].cast<long>();
  s.jacobian_evaluations = t[3].cast<long>();
  s.nonlinear_iterations = t[4].cast<long>();
  s.nonlinear_convergence_failures = t[5].cast<long>();
  s.error_test_failures = t[6].cast<long>();
  s.root_events = t[7].cast<long>();
  s.breakpoint_stops = t[8].cast<long>();
  s.force_extrema = t[9].cast<long>();
  s.last_order = t[10].cast<int>();
  s.last_step = t[11].cast<double>();
  s.wall_time = t[12].cast<double>();
  s.cvode_rtol = t[13].cast<double>();
  return s;
}

}  // namespace

void register_integrate(py::module_& m) {
  using modalcpp::SolverStats;
  py::class_<SolverStats>(m, "SolverStats", doc_integrate::SolverStats_class)
      .def_readonly("method", &SolverStats::method, doc_integrate::SolverStats_method)
      .def_readonly("steps", &SolverStats::steps, doc_integrate::SolverStats_steps)
      .def_readonly("rhs_evaluations", &SolverStats::rhs_evaluations, doc_integrate::SolverStats_rhs_evaluations)
      .def_readonly("jacobian_evaluations", &SolverStats::jacobian_evaluations, doc_integrate::SolverStats_jacobian_evaluations)
      .def_readonly("nonlinear_iterations", &SolverStats::nonlinear_iterations, doc_integrate::SolverStats_nonlinear_iterations)
      .def_readonly("nonlinear_convergence_failures", &SolverStats::nonlinear_convergence_failures, doc_integrate::SolverStats_nonlinear_convergence_failures)
      .def_readonly("error_test_failures", &SolverStats::error_test_failures, doc_integrate::SolverStats_error_test_failures)
      .def_readonly("root_events", &SolverStats::root_events, doc_integrate::SolverStats_root_events)
      .def_readonly("breakpoint_stops", &SolverStats::breakpoint_stops, doc_integrate::SolverStats_breakpoint_stops)
      .def_readonly("force_extrema", &SolverStats::force_extrema, doc_integrate::SolverStats_force_extrema)
      .def_readonly("last_order", &SolverStats::last_order, doc_integrate::SolverStats_last_order)
      .def_readonly("last_step", &SolverStats::last_step, doc_integrate::SolverStats_last_step)
      .def_readonly("wall_time", &SolverStats::wall_time, doc_integrate::SolverStats_wall_time)
      .def_readonly("cvode_rtol", &SolverStats::cvode_rtol, doc_integrate::SolverStats_cvode_rtol)
      .def(py::pickle(&stats_state, &stats_from_state));

  using modalcpp::Rk4StabilityLimit;
  py::class_<Rk4StabilityLimit>(m, "Rk4StabilityLimit", doc_integrate::Rk4StabilityLimit_class)
      .def_readonly("dt", &Rk4StabilityLimit::dt, doc_integrate::Rk4StabilityLimit_dt)
      .def_readonly("eigenvalue", &Rk4StabilityLimit::eigenvalue, doc_integrate::Rk4StabilityLimit_eigenvalue)
      .def_readonly("frequency_hz", &Rk4StabilityLimit::frequency_hz, doc_integrate::Rk4StabilityLimit_frequency_hz)
      .def_readonly("wheel_participation", &Rk4StabilityLimit::wheel_participation, doc_integrate::Rk4StabilityLimit_wheel_participation)
      .def_readonly("description", &Rk4StabilityLimit::description, doc_integrate::Rk4StabilityLimit_description)
      .def("__repr__",
           [](const Rk4StabilityLimit& l) {
             return "Rk4StabilityLimit(dt=" + py::repr(py::float_(l.dt)).cast<std::string>() +
                    " s, set by " + l.description + ")";
           })
      .def(pickle_members<Rk4StabilityLimit>(
          "Rk4StabilityLimit", &Rk4StabilityLimit::dt, &Rk4StabilityLimit::eigenvalue,
          &Rk4StabilityLimit::frequency_hz, &Rk4StabilityLimit::wheel_participation,
          &Rk4StabilityLimit::description));
}

}  // namespace modalcpp_bindings
