#pragma once
// Internal to modalcpp: the uniform-time-grid check shared by the analyses of an
// ImpactResult (spectrum, low-pass filter). Not installed, not part of the API.
#include <Eigen/Core>

namespace modalcpp::detail {

// The step dt (s) of a uniform, increasing, finite time grid of at least 2 samples
// (steps equal to 1e-6 relative). InvalidArgument naming time otherwise; `purpose` (e.g.
// "the spectrum") completes the message "... needs uniform samples: simulate with
// output_dt".
double uniform_step(const Eigen::VectorXd& time, const char* purpose);

}  // namespace modalcpp::detail
