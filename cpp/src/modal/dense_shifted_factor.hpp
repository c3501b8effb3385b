#pragma once
// Internal: dense factorisations of K - sigma M (sigma in rad^2/s^2) for the dense
// shift-invert band path, the dense counterpart of shifted_factor.hpp. Only in builds with
// LAPACK (lapack_available()); M and K exactly symmetric, lower triangles read.
//  - cholesky: LAPACK dpotrf, K - sigma M = L L^T for a shift below the spectrum (positive
//    definite); triangular solves with L and L^T by dtrsv. positive_definite() is false
//    when dpotrf fails.
//  - inertia: LAPACK dsytrf (Bunch-Kaufman, K - sigma M = L D L^T with 1x1 and 2x2 blocks
//    in D) and the inertia of D: the number of negative eigenvalues of D is the number of
//    eigenvalues of K phi = lambda M phi below sigma (Sylvester; the Sturm count). Eigen's
//    dense LDLT pivots on the diagonal only and is not reliable for indefinite matrices.
#include <Eigen/Core>
#include <vector>

namespace modalcpp::detail {

class DenseShiftedFactor {
 public:
  enum class Use { cholesky, inertia };
  DenseShiftedFactor(const Eigen::MatrixXd& mass, const Eigen::MatrixXd& stiffness, double sigma,
                     Use use);

  double sigma() const { return sigma_; }
  Eigen::Index rows() const { return factor_.rows(); }
  // cholesky: dpotrf succeeded (no pivot <= 0). inertia: no eigenvalue of D is negative.
  bool positive_definite() const { return positive_definite_; }
  // True when a pivot (an eigenvalue of a block of D, or L_ii^2) is below 1e-13 max |A_ii|:
  // sigma is (numerically) an eigenvalue; move it.
  bool singular() const { return singular_; }
  // inertia: the negative eigenvalues of D (the Sturm count at sigma).
  Eigen::Index negative_pivots() const { return negative_; }
  // cholesky, positive definite only: v = L^-1 v and v = L^-T v (v of length rows()), and L
  // (the lower triangle of the returned matrix).
  void solve_lower(double* v) const;
  void solve_lower_transposed(double* v) const;
  const Eigen::MatrixXd& lower() const { return factor_; }

 private:
  Eigen::MatrixXd factor_;  // K - sigma M, overwritten by its factor
  double sigma_;
  bool positive_definite_ = false;
  bool singular_ = false;
  Eigen::Index negative_ = 0;
};

// y = A x for a symmetric A (its lower triangle read; BLAS dsymv).
void symmetric_product(const Eigen::MatrixXd& A, const double* x, double* y);

}  // namespace modalcpp::detail
