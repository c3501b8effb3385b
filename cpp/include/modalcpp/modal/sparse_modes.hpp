#pragma once
// A band of modes of a large sparse model, K phi = omega^2 M phi, by shift-invert Lanczos
// (modalcpp's thick-restart block Lanczos) on a factorisation of K - sigma M, with an
// independent count of the eigenvalues below the cut-off (Sturm sequence: the inertia of
// K - lambda_c M) so that no mode of the band is missed.
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <complex>
#include <optional>
#include <string>
#include <vector>

#include "modalcpp/core/sparse_matrix.hpp"

namespace modalcpp {

// What factors K - sigma M for the shift-invert solves. automatic: CHOLMOD's supernodal
// LL^T when this build has it (build_info().cholmod) and the shift lies below the spectrum
// (K - sigma M positive definite, the default shifts), else Eigen's SimplicialLDLT.
// cholmod: the same, or InvalidArgument("factorization: ...") in a build without CHOLMOD.
// simplicial: Eigen's SimplicialLDLT for everything (the reference path; the Sturm counts
// too unless sturm_factorization says otherwise). CHOLMOD's supernodal factor is LL^T
// only (its simplicial LDL^T is slower than Eigen's), so it never counts: see
// SturmFactorization.
enum class SparseFactorization { automatic, cholmod, simplicial };

/// "auto", "cholmod" or "simplicial"; InvalidArgument("factorization: ...") otherwise.
SparseFactorization sparse_factorization_from_string(const std::string& name);

// What counts the eigenvalues below lambda (the inertia of the indefinite K - lambda M, its
// negative pivots) for the Sturm checks. automatic: MUMPS's multifrontal LDL^T when this
// build has it (build_info().mumps) and the solves are not factorization = simplicial, else
// Eigen's SimplicialLDLT. mumps: MUMPS, or InvalidArgument("sturm_factorization: ...") in a
// build without it. simplicial: Eigen's SimplicialLDLT.
enum class SturmFactorization { automatic, mumps, simplicial };

/// "auto", "mumps" or "simplicial"; InvalidArgument("sturm_factorization: ...") otherwise.
SturmFactorization sturm_factorization_from_string(const std::string& name);

/// Options of solve_sparse_modes: the band (max_omega in rad/s or max_frequency_hz in Hz), the Lanczos and factorisation settings.
struct SparseModeOptions {
  // Exactly one of count, max_omega and max_frequency_hz must be set.
  std::optional<Eigen::Index> count;  // the lowest `count` modes, 1 <= count < n
  std::optional<double> max_omega;    // all modes with omega <= max_omega (rad/s), > 0
  // Lanczos basis size of the first attempt; 0: automatic, max(2 nev + 1, nev + 20),
  // capped at n. A retry doubles it (see max_attempts).
  Eigen::Index ncv = 0;
  double tolerance = 1e-12;   // relative tolerance on the Ritz values of the Lanczos runs
  int max_iterations = 1000;  // Lanczos restarts per attempt
  // Vectors per Lanczos step (block Lanczos: one multi-RHS solve per step), 0..64; 0:
  // automatic, 8 for max_omega with a shift at least 5e-4 max_omega^2 below 0 (the
  // default), else 1 (a shift much closer to 0 than the band makes block runs stagnate).
  Eigen::Index block_size = 0;
  // Solves allowed before SolverError: the first, then retries with a larger basis and
  // then with more shifts (spectrum slicing) while the Sturm count disagrees.
  int max_attempts = 4;
  // Shift of the first attempt (rad^2/s^2); default: a small negative value below the
  // band so that free-free models (singular K) factor: -1e-3 max_omega^2, or for `count`
  // -1e-8 max_i(K_ii / M_ii) followed by one subspace-iteration step at -1e-3 times the
  // count-th eigenvalue (the tiny shift pollutes the vectors through the near-singular
  // rigid-body directions).
  std::optional<double> shift;
  // max_omega only: > 1 splits [shift, max_omega^2] into this many intervals (by
  // eigenvalue) from the first attempt on, one shift at the middle of each (spectrum
  // slicing; useful for very wide bands). 0 or 1: a single shift.
  int slices = 0;
  // A mode is rigid when |omega^2| <= rigid_tolerance * max_i (K_ii / M_ii).
  double rigid_tolerance = 1e-10;
  // Start vector of the first attempt (length n); default: a fixed-seed pseudo-random
  // vector, so results are reproducible. Retries always use their own seeded vectors.
  std::optional<Eigen::VectorXd> start_vector;
  SparseFactorization factorization = SparseFactorization::automatic;
  // All modes with omega <= 2 pi max_frequency_hz (Hz, > 0): the band of max_omega in Hz
  // (after the older fields, so that brace initialisers written before it keep their
  // meaning).
  std::optional<double> max_frequency_hz;
  // What counts the eigenvalues below the cut-off (the inertia of K - lambda M).
  SturmFactorization sturm_factorization = SturmFactorization::automatic;
};

/// What the solver did, for the user to read (and for tests to check).
struct SparseSolveReport {
  Eigen::Index sturm_count = 0;   // eigenvalues below the cut-off by the inertia count
  Eigen::Index found = 0;         // modes returned
  int attempts = 0;               // solves performed
  Eigen::Index ncv = 0;           // basis size of the last attempt
  std::vector<double> shifts;     // shifts of the last attempt (rad^2/s^2)
  int factorizations = 0;         // numerical factorisations (solves and counts)
  // What factored the shift-invert solves: "cholmod supernodal LL^T", "eigen simplicial
  // LDL^T", or both joined by " + " (a shift where K - sigma M was not positive definite);
  // "dense" when the band came from a dense solve; empty when no solve was needed. Sturm
  // counts: see sturm_factorization.
  std::string factorization;
  // What counted the eigenvalues below the cut-off: "mumps multifrontal LDL^T" or "eigen
  // simplicial LDL^T" (empty when no count was made).
  std::string sturm_factorization;
  double max_residual = 0.0;      // max_k ||K p - w^2 M p|| / (||K p|| + w^2 ||M p||)
  double max_orthogonality_error = 0.0;  // max |P^T M P - I|
  std::string log;                // one line per attempt: what was done and why
};

/// A mass-normalised band of modes of a sparse model, with the solve report.
class SparseModes {
 public:
  /// The modes omega (rad/s) and shapes of M (kg) and K (N/m), with their residuals and report.
  SparseModes(Eigen::VectorXd omega, Eigen::MatrixXd shapes,
              Eigen::Array<bool, Eigen::Dynamic, 1> is_rigid, Eigen::VectorXd residuals,
              SparseSolveReport report, SparseMatrix mass, SparseMatrix stiffness);

  Eigen::Index count() const { return omega_.size(); }     ///< m, modes found
  Eigen::Index dof() const { return shapes_.rows(); }      ///< n, physical DOFs
  const Eigen::VectorXd& omega() const { return omega_; }  ///< rad/s, ascending, rigid = 0
  /// Natural frequencies (Hz).
  Eigen::VectorXd frequency_hz() const;
  /// Transfer receptance x[dof_out] / F[dof_in] (m/N, complex, convention e^{+i w t}) at
  /// f_hz (Hz, > 0) from the modes of the band with modal damping ratios `damping` (zeta:
  /// one value, or one per mode, >= 0): sum_k p_ok p_ik / (w_k^2 - w^2 + 2 i zeta_k w_k w);
  /// rigid modes give -p_ok p_ik / w^2. The modes above the band are missing: valid well
  /// below it. Argument order: frequency first, response before force (docs/conventions.md).
  Eigen::VectorXcd receptance(const Eigen::VectorXd& f_hz, Eigen::Index dof_out,
                              Eigen::Index dof_in, const Eigen::VectorXd& damping) const;
  const Eigen::MatrixXd& shapes() const { return shapes_; }  ///< (n, m), P^T M P = I
  /// Physical P y (n x k) of modal coordinates y (m x k); InvalidArgument unless m rows.
  Eigen::MatrixXd to_physical(const Eigen::Ref<const Eigen::MatrixXd>& y) const;
  /// Whether each mode is rigid (omega == 0).
  const Eigen::Array<bool, Eigen::Dynamic, 1>& is_rigid() const { return rigid_; }
  /// Per mode ||K p - w^2 M p|| / (||K p|| + w^2 ||M p||); for rigid modes (where ||K p|| is
  /// round-off) the denominator is max_i(K_ii / M_ii) ||M p||.
  const Eigen::VectorXd& residuals() const { return residuals_; }
  /// What the sparse solver did.
  const SparseSolveReport& report() const { return report_; }
  /// The mass matrix (kg).
  const SparseMatrix& mass() const { return mass_; }
  /// The stiffness matrix (N/m).
  const SparseMatrix& stiffness() const { return stiffness_; }

 private:
  Eigen::VectorXd omega_;
  Eigen::MatrixXd shapes_;
  Eigen::Array<bool, Eigen::Dynamic, 1> rigid_;
  Eigen::VectorXd residuals_;  // see residuals()
  SparseSolveReport report_;
  SparseMatrix mass_, stiffness_;
};

/// M symmetric positive definite, K symmetric positive semi-definite (both n x n, n >= 2,
/// symmetric to 1e-10 relative; full storage of both triangles). Modes are mass-normalised,
/// each shape signed so that its largest-magnitude component is positive, rigid modes have
/// omega exactly 0. InvalidArgument for bad input (naming M, K, count, ...);
/// SolverError when the count still disagrees after max_attempts (the message says what
/// was tried, flag "STURM_MISMATCH"). When the band holds half the spectrum or more, the
/// modes come from a dense solve (said in the log). Deterministic: no global RNG state.
SparseModes solve_band_modes(const SparseMatrix& mass, const SparseMatrix& stiffness,
                             const SparseModeOptions& options);

/// Number of eigenvalues of K phi = lambda M phi strictly below lambda (Sturm sequence
/// property: the number of negative pivots of the LDL^T factorisation of K - lambda M, by
/// MUMPS or Eigen as `how` says; automatic: MUMPS when built with it).
/// SolverError if K - lambda M is numerically singular (lambda is an eigenvalue: move it).
Eigen::Index count_eigenvalues_below(const SparseMatrix& mass, const SparseMatrix& stiffness,
                                     double lambda,
                                     SturmFactorization how = SturmFactorization::automatic);

}  // namespace modalcpp
