#pragma once
// Closed-form responses of decoupled modes  y'' + 2 zeta omega y' + omega^2 y = f(t),
// for undamped, under-, critically and over-damped modes and rigid modes (omega = 0),
// and their superposition x = P y.
#include <Eigen/Core>

#include "modalcpp/modal/initial_conditions.hpp"
#include "modalcpp/modal/modes.hpp"

namespace modalcpp {

/// Time histories, one row per coordinate and one column per time. A quantity that was
/// not requested (see Output) is left empty (0 x 0).
struct History {
  Eigen::MatrixXd displacement;
  Eigen::MatrixXd velocity;
};

// Which physical quantities to superpose (each costs an n x m x nt product).
enum class Output { displacement, velocity, both };

// On a uniform time grid the free response advances each mode by its exact one-step
// transition and takes the closed form every kFreeResponseAnchor-th sample (and at the
// first): the recurrence's round-off, a few ulps of the mode's amplitude per step, is
// reset there (relative error below 1e-13 in the tests, 1e5-sample grids).
constexpr Eigen::Index kFreeResponseAnchor = 64;

/// Free response of each mode from y0, v0 at t = 0, at any finite times t (s).
/// omega (rad/s, >= 0), zeta (>= 0), y0, v0: one entry per mode. Returns (m, len(t)).
/// Closed form at every time, or on a uniform grid (t_k = t_0 + k h to 8 ulps of max |t|,
/// as numpy's linspace and arange give) the recurrence above.
History modal_free_response(const Eigen::Ref<const Eigen::VectorXd>& omega,
                            const Eigen::Ref<const Eigen::VectorXd>& zeta,
                            const Eigen::Ref<const Eigen::VectorXd>& y0,
                            const Eigen::Ref<const Eigen::VectorXd>& v0,
                            const Eigen::Ref<const Eigen::VectorXd>& t);

/// Response to a modal force history f (m, len(t)) sampled at strictly increasing times t
/// (t[0] is the initial time), taken as piecewise linear between samples. Integrated
/// exactly per mode by the state-transition recurrence of each interval (matrix
/// exponential of the mode augmented with the linear force), not by an ODE solver.
History modal_forced_response(const Eigen::Ref<const Eigen::VectorXd>& omega,
                              const Eigen::Ref<const Eigen::VectorXd>& zeta,
                              const Eigen::Ref<const Eigen::VectorXd>& y0,
                              const Eigen::Ref<const Eigen::VectorXd>& v0,
                              const Eigen::Ref<const Eigen::VectorXd>& t,
                              const Eigen::Ref<const Eigen::MatrixXd>& modal_force);

/// Physical free response x = P y of a structure from physical x0, v0 (n), transformed to
/// modal coordinates with `method`; zeta: one ratio per kept mode. Returns (n, len(t)).
History free_response(const Modes& modes, const Eigen::Ref<const Eigen::VectorXd>& t,
                      const Eigen::Ref<const Eigen::VectorXd>& x0,
                      const Eigen::Ref<const Eigen::VectorXd>& v0,
                      const Eigen::Ref<const Eigen::VectorXd>& zeta,
                      TransformMethod method = TransformMethod::mass,
                      Output output = Output::both);

/// Physical forced response to a physical force history F (n, len(t)) (modal force P^T F).
History forced_response(const Modes& modes, const Eigen::Ref<const Eigen::VectorXd>& t,
                        const Eigen::Ref<const Eigen::MatrixXd>& force,
                        const Eigen::Ref<const Eigen::VectorXd>& x0,
                        const Eigen::Ref<const Eigen::VectorXd>& v0,
                        const Eigen::Ref<const Eigen::VectorXd>& zeta,
                        TransformMethod method = TransformMethod::mass,
                        Output output = Output::both);

}  // namespace modalcpp
