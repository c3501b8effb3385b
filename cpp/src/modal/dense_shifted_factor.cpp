#include "modal/dense_shifted_factor.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/huge_pages.hpp"
#include "core/lapack.hpp"
#include "modalcpp/core/errors.hpp"

namespace modalcpp::detail {

#if defined(MODALCPP_HAVE_LAPACK)

DenseShiftedFactor::DenseShiftedFactor(const Eigen::MatrixXd& M, const Eigen::MatrixXd& K,
                                       double sigma, Use use)
    : factor_(fresh_matrix(M.rows(), M.cols())), sigma_(sigma) {
  const int n = static_cast<int>(M.rows());
  factor_.triangularView<Eigen::Lower>() = K - sigma * M;
  const double scale = factor_.diagonal().cwiseAbs().maxCoeff();
  const double tiny = 1e-13 * scale;
  int info = 0;
  if (use == Use::cholesky) {
    dpotrf_("L", &n, factor_.data(), &n, &info, 1);
    if (info < 0) throw SolverError("solve_modes: LAPACK dpotrf failed (info = " + std::to_string(info) + ")");
    positive_definite_ = info == 0;
    if (positive_definite_) {
      const double min_pivot = factor_.diagonal().cwiseAbs2().minCoeff();  // the pivots L_ii^2
      singular_ = !(min_pivot > tiny);
    }
    return;
  }
  std::vector<int> ipiv(static_cast<std::size_t>(n));
  int lwork = -1;
  double work_query = 0.0;
  dsytrf_("L", &n, factor_.data(), &n, ipiv.data(), &work_query, &lwork, &info, 1);
  lwork = std::max(1, static_cast<int>(work_query));
  std::vector<double> work(static_cast<std::size_t>(lwork));
  dsytrf_("L", &n, factor_.data(), &n, ipiv.data(), work.data(), &lwork, &info, 1);
  if (info < 0) throw SolverError("solve_modes: LAPACK dsytrf failed (info = " + std::to_string(info) + ")");
  // info > 0: D(info, info) is exactly zero (singular); the inertia of the rest still counts.
  if (info > 0) singular_ = true;
  for (int k = 0; k < n; ++k) {
    if (ipiv[static_cast<std::size_t>(k)] > 0 || k + 1 == n) {  // a 1x1 block
      const double d = factor_(k, k);
      if (!(std::abs(d) > tiny)) singular_ = true;
      if (d < 0.0) ++negative_;
      continue;
    }
    // A 2x2 block D(k:k+1, k:k+1) (ipiv[k] = ipiv[k+1] < 0, lower storage): its eigenvalues.
    const double a = factor_(k, k), b = factor_(k + 1, k), c = factor_(k + 1, k + 1);
    const double mean = 0.5 * (a + c), radius = std::hypot(0.5 * (a - c), b);
    for (const double e : {mean - radius, mean + radius}) {
      if (!(std::abs(e) > tiny)) singular_ = true;
      if (e < 0.0) ++negative_;
    }
    ++k;
  }
  positive_definite_ = negative_ == 0 && !singular_;
}

void DenseShiftedFactor::solve_lower(double* v) const {
  const int n = static_cast<int>(rows()), one = 1;
  dtrsv_("L", "N", "N", &n, factor_.data(), &n, v, &one, 1, 1, 1);
}

void DenseShiftedFactor::solve_lower_transposed(double* v) const {
  const int n = static_cast<int>(rows()), one = 1;
  dtrsv_("L", "T", "N", &n, factor_.data(), &n, v, &one, 1, 1, 1);
}

void symmetric_product(const Eigen::MatrixXd& A, const double* x, double* y) {
  const int n = static_cast<int>(A.rows()), one = 1;
  const double alpha = 1.0, beta = 0.0;
  dsymv_("L", &n, &alpha, A.data(), &n, x, &one, &beta, y, &one, 1);
}

#else  // no LAPACK: never constructed (lapack_available() is false)

DenseShiftedFactor::DenseShiftedFactor(const Eigen::MatrixXd&, const Eigen::MatrixXd&,
                                       double sigma, Use)
    : sigma_(sigma) {
  throw SolverError("internal: the dense shift-invert path needs LAPACK");
}

void DenseShiftedFactor::solve_lower(double*) const {
  throw SolverError("internal: the dense shift-invert path needs LAPACK");
}

void DenseShiftedFactor::solve_lower_transposed(double*) const { solve_lower(nullptr); }

void symmetric_product(const Eigen::MatrixXd& A, const double* x, double* y) {
  Eigen::Map<Eigen::VectorXd>(y, A.rows()) =
      A.selfadjointView<Eigen::Lower>() * Eigen::Map<const Eigen::VectorXd>(x, A.rows());
}

#endif

}  // namespace modalcpp::detail
