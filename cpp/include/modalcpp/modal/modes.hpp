#pragma once
// Normal modes of an undamped structure: K phi = omega^2 M phi (dense, symmetric).
#include <Eigen/Core>
#include <optional>

#include "modalcpp/core/errors.hpp"

namespace modalcpp {

// Which modes to keep. At most one of `count` and `max_omega` may be set; with neither,
// all modes are kept.
struct ModeSelection {
  std::optional<Eigen::Index> count;  // the lowest `count` modes, 1 <= count <= n
  std::optional<double> max_omega;    // modes with omega <= max_omega (rad/s)
  // A mode is rigid when |omega^2| <= rigid_tolerance * max |omega^2| of the system.
  double rigid_tolerance = 1e-10;
};

class Modes {
 public:
  // omega: (m) rad/s ascending; shapes: (n, m) mass-normalised; M, K: (n, n).
  Modes(Eigen::VectorXd omega, Eigen::MatrixXd shapes,
        Eigen::Array<bool, Eigen::Dynamic, 1> is_rigid, Eigen::MatrixXd mass,
        Eigen::MatrixXd stiffness);

  Eigen::Index count() const { return omega_.size(); }     // m, modes kept
  Eigen::Index dof() const { return shapes_.rows(); }      // n, physical DOFs
  const Eigen::VectorXd& omega() const { return omega_; }  // rad/s, ascending
  Eigen::VectorXd omega_squared() const { return omega_.array().square(); }
  Eigen::VectorXd frequency_hz() const;
  const Eigen::MatrixXd& shapes() const { return shapes_; }  // P, P^T M P = I
  const Eigen::Array<bool, Eigen::Dynamic, 1>& is_rigid() const { return rigid_; }
  const Eigen::MatrixXd& mass() const { return mass_; }
  const Eigen::MatrixXd& stiffness() const { return stiffness_; }

  // Physical from modal coordinates: x = P y (y: (m) or (m, k)).
  Eigen::MatrixXd to_physical(const Eigen::Ref<const Eigen::MatrixXd>& y) const;

 private:
  Eigen::VectorXd omega_;
  Eigen::MatrixXd shapes_;
  Eigen::Array<bool, Eigen::Dynamic, 1> rigid_;
  Eigen::MatrixXd mass_, stiffness_;
};

// Solves K phi = omega^2 M phi with Eigen's GeneralizedSelfAdjointEigenSolver.
// M must be symmetric positive definite and K symmetric positive semi-definite (both to
// a relative tolerance of 1e-10). Rigid-body modes (omega^2 ~ 0, possibly slightly
// negative from round-off) are returned with omega = 0 and flagged. Each shape is
// signed so that its largest-magnitude component is positive (first one on ties).
// Throws InvalidArgument for bad input (naming M, K, count or max_omega).
Modes solve_modes(const Eigen::Ref<const Eigen::MatrixXd>& mass,
                  const Eigen::Ref<const Eigen::MatrixXd>& stiffness,
                  const ModeSelection& selection = {});

}  // namespace modalcpp
