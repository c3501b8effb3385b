#include "modal/shifted_factor.hpp"

#include <algorithm>
#include <cmath>

namespace modalcpp::detail {

ShiftedFactor::ShiftedFactor(const SparseMatrix& mass, const SparseMatrix& stiffness,
                             double sigma)
    : ldlt_(std::make_unique<Ldlt>()), sigma_(sigma), n_(stiffness.rows()) {
  const SparseMatrix A = stiffness - sigma * mass;
  ldlt_->compute(A);
  if (ldlt_->info() != Eigen::Success) {
    singular_ = true;
    return;
  }
  double scale = 0.0;
  for (Eigen::Index i = 0; i < n_; ++i) scale = std::max(scale, std::abs(A.coeff(i, i)));
  const Eigen::VectorXd& d = ldlt_->vectorD();
  for (Eigen::Index i = 0; i < d.size(); ++i) {
    if (!(std::abs(d[i]) > 1e-13 * scale)) singular_ = true;
    if (d[i] < 0.0) ++negative_;
  }
}

void ShiftedFactor::solve(const double* x, double* y) const {
  Eigen::Map<const Eigen::VectorXd> in(x, n_);
  Eigen::Map<Eigen::VectorXd> out(y, n_);
  out = ldlt_->solve(in);
}

}  // namespace modalcpp::detail
