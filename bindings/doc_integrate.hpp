// Docstrings of the integrate bindings (numpydoc; units in parentheses), kept apart
// from the .def calls so that help(), the API reference and _core.pyi show them.
#pragma once

namespace modalcpp_bindings::doc_integrate {

inline constexpr const char* SolverStats_method = R"doc('rk4' or 'cvode'.)doc";

inline constexpr const char* SolverStats_steps = R"doc(Integration steps taken.)doc";

inline constexpr const char* SolverStats_rhs_evaluations = R"doc(Right-hand-side evaluations.)doc";

inline constexpr const char* SolverStats_jacobian_evaluations = R"doc(Jacobian evaluations.)doc";

inline constexpr const char* SolverStats_nonlinear_iterations = R"doc(Newton iterations (CVODE).)doc";

inline constexpr const char* SolverStats_nonlinear_convergence_failures = R"doc(Newton convergence failures (CVODE).)doc";

inline constexpr const char* SolverStats_error_test_failures = R"doc(Local error test failures (CVODE).)doc";

inline constexpr const char* SolverStats_root_events = R"doc(Contact roots found (CVODE).)doc";

inline constexpr const char* SolverStats_breakpoint_stops = R"doc(Stops at excitation breakpoints.)doc";

inline constexpr const char* SolverStats_force_extrema = R"doc(Force extrema located.)doc";

inline constexpr const char* SolverStats_last_order = R"doc(The method order of the last step (CVODE).)doc";

inline constexpr const char* SolverStats_last_step = R"doc(The last step size (s).)doc";

inline constexpr const char* SolverStats_wall_time = R"doc(Wall-clock time of the integration (s).)doc";

inline constexpr const char* SolverStats_cvode_rtol = R"doc(The relative tolerance CVODE ran with (dimensionless).)doc";

inline constexpr const char* Rk4StabilityLimit_dt = R"doc(The largest stable RK4 step (s).)doc";

inline constexpr const char* Rk4StabilityLimit_eigenvalue = R"doc(The eigenvalue that sets it (1/s, complex).)doc";

inline constexpr const char* Rk4StabilityLimit_frequency_hz = R"doc(Its frequency (Hz).)doc";

inline constexpr const char* Rk4StabilityLimit_wheel_participation = R"doc(The wheel's share of that mode (dimensionless).)doc";

inline constexpr const char* Rk4StabilityLimit_description = R"doc(Which mode sets the limit.)doc";

inline constexpr const char* SolverStats_class = R"doc(Statistics of one integration (counts; times in s).)doc";

inline constexpr const char* Rk4StabilityLimit_class = R"doc(The RK4 stability limit of a linearised model: dt (s), the mode that sets it.)doc";

}  // namespace modalcpp_bindings::doc_integrate
