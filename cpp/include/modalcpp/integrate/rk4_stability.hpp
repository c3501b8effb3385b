#pragma once
// The stability limit of the classical RK4 step for a linear system x' = J x.
//
// RK4 applied to x' = lambda x multiplies x by R(lambda h) per step, with the stability
// polynomial R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24. The step h is stable for lambda when
// |R(lambda h')| <= 1 for every 0 < h' <= h; the limit of J is the smallest such bound
// over its eigenvalues. ImpactModel::rk4_stability_limit applies this to the model
// linearised about its static state; the RK4 integrator (integrators.hpp) refuses a step
// beyond a system's limit.
#include <Eigen/Core>
#include <complex>
#include <string>

namespace modalcpp {

/// R(z) of the classical RK4 step.
std::complex<double> rk4_stability_polynomial(std::complex<double> z);

/// The largest h with |R(lambda h')| <= 1 + 1e-12 for all 0 < h' <= h (s when lambda is
/// in 1/s). An eigenvalue with Re(lambda) >= 0 (an undamped mode, or one the system
/// itself grows) is taken on the imaginary axis: 2 sqrt(2) / |Im lambda|, the exact bound
/// there. +infinity for a real lambda >= 0 (including lambda = 0, a rigid mode).
double rk4_stable_step(std::complex<double> lambda);

/// The RK4 stability limit of a linearised model: dt (s) and the mode that sets it (1/s, Hz).
struct Rk4StabilityLimit {
  double dt = 0.0;                    // s, the largest stable step (+inf: none)
  std::complex<double> eigenvalue;    // 1/s, the eigenvalue that sets it
  double frequency_hz = 0.0;          // Hz, |Im eigenvalue| / (2 pi)
  // Share of the first `wheel_states` states in that eigenvalue's mode, in [0, 1]: the sum
  // of its participation factors |u_i v_i| over them (v the right, u the left
  // eigenvector), over the sum over all states. Scale-free (does not depend on the units
  // of the states). The rest is the track's.
  double wheel_participation = 0.0;
  // "the 4950 Hz wheel mode (wheel participation 98 %)"; "the non-oscillating track mode
  // (eigenvalue -3.2e+04 1/s, wheel participation 1 %)".
  std::string description;
};

/// The limit for the dense square system matrix J whose first wheel_states states
/// belong to the wheel (the rest to the track); J must be finite (InvalidArgument naming
/// J otherwise). Eigenvalues from Eigen's EigenSolver, the eigenvectors of the limiting
/// one by inverse iteration.
Rk4StabilityLimit rk4_stability_limit(const Eigen::Ref<const Eigen::MatrixXd>& J,
                                      Eigen::Index wheel_states);

}  // namespace modalcpp
