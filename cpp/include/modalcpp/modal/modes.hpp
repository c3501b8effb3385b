#pragma once
// Normal modes of an undamped structure: K phi = omega^2 M phi (dense, symmetric).
#include <Eigen/Core>
#include <optional>
#include <string>

#include "modalcpp/core/errors.hpp"

namespace modalcpp {

// Which dense eigensolver solve_modes uses. automatic: LAPACK when this build has it
// (build_info().lapack), else Eigen; for the lowest `count` of n >= 300 modes with
// 20 count <= n, lanczos (where it measured faster). lapack: LAPACK's dsygvd or the dsygvx steps (below), or
// InvalidArgument("solver: ...") when the build has none. lanczos (LAPACK builds, `count`
// only): shift-invert Lanczos on a dense Cholesky factor of K - sigma M below the
// spectrum, with a Sturm count (the inertia of dsytrf's Bunch-Kaufman factor) just above
// the band proving that none of the lowest `count` is missed; where it cannot prove the band
// (or count > n / 4) the lapack path runs instead (Modes::solver() says which ran).
// eigen: Eigen's GeneralizedSelfAdjointEigenSolver (full spectrum).
enum class DenseSolver { automatic, lapack, eigen, lanczos };

/// "auto", "lapack", "eigen" or "lanczos" (Python's solve_modes(solver=...)); anything else
/// is InvalidArgument("solver: ...").
DenseSolver dense_solver_from_string(const std::string& name);

/// Which modes to keep. At most one of `count`, `max_omega` and `max_frequency_hz` may be
/// set (InvalidArgument naming them otherwise); with none, all modes are kept.
struct ModeSelection {
  std::optional<Eigen::Index> count;  // the lowest `count` modes, 1 <= count <= n
  std::optional<double> max_omega;    // modes with omega <= max_omega (rad/s, >= 0)
  // A mode is rigid when |omega^2| <= rigid_tolerance * max |omega^2| of the system.
  double rigid_tolerance = 1e-10;
  DenseSolver solver = DenseSolver::automatic;
  // Modes with omega <= 2 pi max_frequency_hz (Hz, >= 0): the band of max_omega in Hz
  // (last, so that brace initialisers written before it existed keep their meaning).
  std::optional<double> max_frequency_hz;
};

/// Mass-normalised modes of K phi = omega^2 M phi of a dense model (rad/s; shapes in 1/sqrt(kg)).
class Modes {
 public:
  /// omega: (m) rad/s ascending; shapes: (n, m) mass-normalised; M, K: (n, n).
  Modes(Eigen::VectorXd omega, Eigen::MatrixXd shapes,
        Eigen::Array<bool, Eigen::Dynamic, 1> is_rigid, Eigen::MatrixXd mass,
        Eigen::MatrixXd stiffness, std::string solver = "given");

  Eigen::Index count() const { return omega_.size(); }     ///< m, modes kept
  Eigen::Index dof() const { return shapes_.rows(); }      ///< n, physical DOFs
  const Eigen::VectorXd& omega() const { return omega_; }  ///< rad/s, ascending
  /// omega^2 (rad^2/s^2).
  Eigen::VectorXd omega_squared() const { return omega_.array().square(); }
  /// Natural frequencies (Hz).
  Eigen::VectorXd frequency_hz() const;
  const Eigen::MatrixXd& shapes() const { return shapes_; }  ///< P, P^T M P = I
  /// Whether each mode is rigid (omega == 0).
  const Eigen::Array<bool, Eigen::Dynamic, 1>& is_rigid() const { return rigid_; }
  /// The mass matrix M (kg).
  const Eigen::MatrixXd& mass() const { return mass_; }
  /// The stiffness matrix K (N/m).
  const Eigen::MatrixXd& stiffness() const { return stiffness_; }
  /// What computed the modes: "lapack dsygvd" (full spectrum), "lapack dstebz+dstein" (a
  /// band: bisection and inverse iteration after the tridiagonal reduction), "lapack dpotrf
  /// + lanczos" (a band by shift-invert Lanczos, DenseSolver::lanczos), "eigen", or
  /// the constructor's argument ("given" by default).
  const std::string& solver() const { return solver_; }

  /// Physical from modal coordinates: x = P y (y: (m) or (m, k)).
  Eigen::MatrixXd to_physical(const Eigen::Ref<const Eigen::MatrixXd>& y) const;

 private:
  Eigen::VectorXd omega_;
  Eigen::MatrixXd shapes_;
  Eigen::Array<bool, Eigen::Dynamic, 1> rigid_;
  Eigen::MatrixXd mass_, stiffness_;
  std::string solver_;
};

/// Solves K phi = omega^2 M phi. With LAPACK (the default when the build has it): dsygvd
/// for all modes; for a band (count <= n / 2, or max_omega), the steps of dsygvx: Cholesky
/// reduction, tridiagonalisation, the band's eigenvalues by bisection on Sturm counts (no
/// eigenvalue in the band is missed) and their vectors by inverse iteration. Without
/// LAPACK, or with selection.solver = eigen: Eigen's GeneralizedSelfAdjointEigenSolver, all
/// modes, then the selection. Both agree to round-off (cpp/tests/modal/test_modes.cpp).
/// M must be symmetric positive definite and K symmetric positive semi-definite (both to
/// a relative tolerance of 1e-10). Rigid-body modes (omega^2 ~ 0, possibly slightly
/// negative from round-off) are returned with omega = 0 and flagged. Each shape is
/// signed so that its largest-magnitude component is positive (first one on ties). The
/// lanczos path (DenseSolver) flags rigid modes against rigid_tolerance * max(max_i K_ii /
/// M_ii, highest omega^2 found), a lower bound of the largest eigenvalue that the dsygvx
/// steps use (the sparse solver's scale); eigenvalues agree with the other paths to ~1e-12.
/// Throws InvalidArgument for bad input (naming M, K, count, max_omega or max_frequency_hz).
Modes solve_modes(const Eigen::Ref<const Eigen::MatrixXd>& mass,
                  const Eigen::Ref<const Eigen::MatrixXd>& stiffness,
                  const ModeSelection& selection = {});

}  // namespace modalcpp
