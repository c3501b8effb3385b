#pragma once
// What an integrator reports about its own work (integrators.hpp).
#include <string>

namespace modalcpp {

/// Statistics of one integration (counts; times in s).
struct SolverStats {
  std::string method;          // "rk4", "cvode-bdf", "cvode-adams"
  long steps = 0;              // accepted steps
  long rhs_evaluations = 0;    // right-hand-side evaluations (all, incl. Jacobian FD: none)
  long jacobian_evaluations = 0;
  long nonlinear_iterations = 0;
  long nonlinear_convergence_failures = 0;
  long error_test_failures = 0;
  long root_events = 0;        // contact losses + regains located by the root function
  long breakpoint_stops = 0;   // RK4: steps split at a split time; CVODE: stops at a
                               // stop time (solver restarted)
  long force_extrema = 0;      // CVODE: extrema of delta located by a second root
                               // function (used for peak_force only)
  int last_order = 0;          // last method order used (CVODE; RK4: 4)
  double last_step = 0.0;      // s
  double wall_time = 0.0;      // s, measured around the integration
  double cvode_rtol = 0.0;     // CVODE: the rtol it was given (default_cvode_rtol of the
                               // requested one when atol was left to the defaults); RK4: 0
};

}  // namespace modalcpp
