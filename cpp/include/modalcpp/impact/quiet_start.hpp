#pragma once
// How the start of an impact run depends on the transform of the FE wheel's static state:
// the wheel (an FeWheel loaded at the hub) on a level rail, started from its static state
// transformed into modal coordinates by each FeInitialMethod, and the contact-force
// disturbance that each start causes. An exact equilibrium keeps f_c = W; anything else
// rings (the paper's Fig. 7 would carry that error on top of the impact).
#include <Eigen/Core>
#include <vector>

#include "modalcpp/contact/hertz_contact.hpp"
#include "modalcpp/track/state_space.hpp"
#include "modalcpp/wheel/fe_wheel.hpp"

namespace modalcpp {

/// Options of quiet_start_comparison: load (N), t_end (s), dt (s), speed (m/s), the transforms.
struct QuietStartOptions {
  double load = 1e5;    // W (N), > 0
  double t_end = 0.03;  // s, > 0
  double dt = 2e-6;     // RK4 step (s), every step recorded
  double speed = 30.0;  // m/s (a level rail: only a moving modal track would notice)
  std::vector<FeInitialMethod> methods = {FeInitialMethod::modal_equilibrium,
                                          FeInitialMethod::mass, FeInitialMethod::least_squares,
                                          FeInitialMethod::rigid_only};
};

/// One transform's quiet-start errors: initial compression (m) and force deviation from the load (N).
struct QuietStartRow {
  FeInitialMethod method = FeInitialMethod::modal_equilibrium;
  double initial_compression_error = 0.0;  // m: phi . y0 - x_w0 of the quiet start
  double max_force_error = 0.0;            // N: max |f_c - W| over the run
  double rms_force_error = 0.0;            // N
  Eigen::VectorXd time;                    // s
  Eigen::VectorXd force_error;             // N: f_c(t) - W
};

/// For each of options.methods: the ImpactModel of wheel.modal_wheel() on `track` with
/// `contact` on a level rail, started at the quiet-start track state and contact point
/// x_w0, wheel modal displacements wheel.initial_modal(method, x_w0, W) and zero modal
/// velocities, integrated with RK4 at options.dt to options.t_end.
std::vector<QuietStartRow> quiet_start_comparison(const FeWheel& wheel, const Track& track,
                                                  const HertzContact& contact,
                                                  const QuietStartOptions& options = {});

}  // namespace modalcpp
