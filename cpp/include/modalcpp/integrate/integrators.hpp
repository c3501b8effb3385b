#pragma once
// The two integrators of every ContactSystem (contact_system.hpp).
//
// integrate_rk4: classical fixed-step RK4 (the paper's integrator). Step n ends at
// (n + 1) dt, the last one lands on t_end; a step straddling one of the system's split
// times is done as two sub-steps meeting there (Rk4Settings::split_at_breakpoints);
// regular steps use the system's fixed-step form when it has one (factored_step). The
// step loop does not allocate. Stability (check_stability), divergence guard, output
// bound and interrupt as in settings.hpp.
//
// integrate_cvode: SUNDIALS CVODE (>= 6.4; BDF or Adams, Newton iteration with the
// analytic Jacobian). Discontinuities are never stepped across: CVODE stops at every
// stop time of the system (CVodeSetStopTime, CVodeReInit there) and at every root of a
// contact's compression (loss or regain of contact: the contact law is only C1 there;
// restarted when the contact state changes). With compression rates, a second root
// function per contact locates the extrema of the compression (force extrema while in
// contact) for exact peaks, without a restart. The integrated vector is the deviation
// from the initial state x0, so that rtol and atol act on the dynamics rather than on
// large static offsets. Linear solvers, vector kernels and tolerances as in
// settings.hpp. Every loop is bounded: CVODE by max_num_steps per output interval (or per
// stop when recording every step), the driver by max_num_steps CVODE calls that return a
// root without an output, step or stop in between, and a non-finite compression or rate
// (on which CVODE's root search would not end) stops the run with SolverError (flag
// "NON_FINITE") naming the time; the interrupt is polled in all of them.
//
// Both return a Trajectory of every contact; x0 (size state_size(), finite) is the
// state at t = 0. Bad settings raise InvalidArgument naming them (dt, output_dt, rtol,
// atol, max_num_steps, max_order, t_end); solver failures SolverError with the flag
// (CVODE's, "RK4_DIVERGED", "OUTPUT_TOO_LARGE") and the time reached; an interrupt
// Interrupted. Everything a run needs lives on the stack of the call: runs of one system
// in several threads are independent.
#include <Eigen/Core>

#include "modalcpp/integrate/contact_system.hpp"
#include "modalcpp/integrate/settings.hpp"
#include "modalcpp/integrate/trajectory.hpp"

namespace modalcpp {

/// RK4 from x0 at t = 0 to t_end (s) (see the file comment).
Trajectory integrate_rk4(const ContactSystem& system, double t_end, const Eigen::VectorXd& x0,
                         const Rk4Settings& settings);

/// CVODE from x0 at t = 0 to t_end (s) (see the file comment).
Trajectory integrate_cvode(const ContactSystem& system, double t_end,
                           const Eigen::VectorXd& x0, const CvodeSettings& settings);

}  // namespace modalcpp
