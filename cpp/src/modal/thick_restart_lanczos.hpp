#pragma once
// Internal: a block thick-restart Lanczos for the eigenvalues of largest magnitude of an
// operator OP that is self-adjoint in the inner product <x, y> = x^T B y (B symmetric
// positive definite, or the identity): the shift-invert operator (K - sigma M)^-1 M with
// B = M of the sparse band modes, whose eigenvalues theta = 1 / (lambda - sigma) give the
// lambda nearest to sigma.
//
// The method (one basis V of m columns, B-orthonormal, with V^T B OP V = H):
//  - block Lanczos (block size b): OP is applied to b basis vectors at once (one multi-RHS
//    solve); Grimes, Lewis and Simon, "A shifted block Lanczos algorithm for solving sparse
//    symmetric generalized eigenproblems", SIAM J. Matrix Anal. Appl. 15 (1994) 228-272;
//  - full re-orthogonalisation by block classical Gram-Schmidt against the locked vectors
//    and the whole basis, repeated once when a column lost more than half of its squared
//    norm (the DGKS criterion, at most two passes as in ARPACK's dsaitr: Daniel, Gragg,
//    Kaufman and Stewart, Math. Comp. 30 (1976) 772-795); the inner products V^T (B W) and
//    the updates W -= V C are matrix products (BLAS 3, BLAS 2 for b = 1) over the basis;
//  - H is formed from the Gram-Schmidt coefficients (the Krylov-Schur form), so that a
//    thick restart is exact: keep the k Ritz vectors of largest |theta|, V_k = V Y_k
//    (one matrix product), H_k = diag(theta_k) with the residual block's coupling row;
//    Wu and Simon, "Thick-restart Lanczos method for large symmetric eigenvalue problems",
//    SIAM J. Matrix Anal. Appl. 22 (2000) 602-616; Stewart, "A Krylov-Schur algorithm for
//    large eigenproblems", SIAM J. Matrix Anal. Appl. 23 (2001) 601-614;
//  - a Ritz pair (theta, V y) has the residual norm ||OP x - theta x||_B = ||H_res y||,
//    H_res the coupling of the residual block; converged when that is <= tolerance *
//    max(eps^(2/3), |theta|) (ARPACK's and Spectra's test).
// A block that the basis already spans (an invariant subspace) gets new seeded vectors
// B-orthogonal to everything, coupled by zero. Deterministic: no global state, no threads.
#include <Eigen/Core>
#include <cstdint>

namespace modalcpp::detail {

// OP and B for thick_restart_lanczos (B = M, or the identity).
class LanczosOperator {
 public:
  virtual ~LanczosOperator() = default;
  virtual Eigen::Index rows() const = 0;
  // Y = OP X for a block X (n x b), with BX = B X given (the shift-invert operator reads
  // M X only).
  virtual void apply(const Eigen::MatrixXd& X, const Eigen::MatrixXd& BX,
                     Eigen::MatrixXd& Y) const = 0;
  // BX = B X.
  virtual void inner(const Eigen::MatrixXd& X, Eigen::MatrixXd& BX) const = 0;
};

struct ThickRestartSettings {
  Eigen::Index nev = 1;         // wanted: the nev eigenvalues of largest magnitude
  Eigen::Index ncv = 0;         // basis size m (>= nev + block; reduced to fit n)
  Eigen::Index block = 1;       // block size b
  int max_restarts = 1000;
  double tolerance = 1e-12;     // relative, on theta
  std::uint64_t seed = 1;       // for the start block's extra columns and replacements
};

struct ThickRestartResult {
  Eigen::VectorXd theta;        // the converged ones among the nev wanted, largest |theta| first
  Eigen::MatrixXd vectors;      // their Ritz vectors, B-orthonormal (n x theta.size())
  bool converged = false;       // all nev converged
  int restarts = 0;
  Eigen::Index applications = 0;   // columns OP was applied to
  Eigen::Index blocks = 0;         // blocks orthogonalised
  Eigen::Index second_passes = 0;  // of them, with a second Gram-Schmidt pass
  Eigen::Index replaced = 0;       // columns replaced (invariant subspace found)
  double op_cpu = 0.0;             // thread CPU seconds in OP (the solves)
};

// The nev eigenpairs of largest |theta| of OP, in the B-orthogonal complement of the
// B-orthonormal columns of `locked` (deflation), from the block Krylov space of a start
// block whose first column is `start` and whose others are `start` times seeded vectors,
// entry by entry (zero where `start` is zero).
ThickRestartResult thick_restart_lanczos(const LanczosOperator& op, const Eigen::MatrixXd& locked,
                                         const Eigen::VectorXd& start,
                                         const ThickRestartSettings& settings);

}  // namespace modalcpp::detail
