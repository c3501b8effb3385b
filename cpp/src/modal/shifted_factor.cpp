#include "modal/shifted_factor.hpp"

#include <algorithm>
#include <cmath>

#include "core/cholmod.hpp"
#include "modal/cholmod_factor.hpp"
#include "modal/mumps_inertia.hpp"
#include "modalcpp/core/errors.hpp"

namespace modalcpp::detail {

bool cholmod_available() {
#if defined(MODALCPP_HAVE_CHOLMOD)
  return true;
#else
  return false;
#endif
}

ShiftedFactorizer::ShiftedFactorizer(const SparseMatrix& mass, const SparseMatrix& stiffness,
                                     bool use_cholmod, bool use_mumps)
    : mass_(mass),
      stiffness_(stiffness),
      use_cholmod_(use_cholmod && cholmod_available()),
      use_mumps_(use_mumps && mumps_available()) {}

ShiftedFactorizer::~ShiftedFactorizer() = default;

SparseMatrix ShiftedFactorizer::pattern() const {
  // The pattern of K - sigma M for every sigma (Eigen keeps the union of both patterns,
  // explicit zeros included).
  SparseMatrix p = stiffness_ + mass_;
  p.makeCompressed();
  return p;
}

MumpsInertia& ShiftedFactorizer::mumps_analysis() {
  if (!mumps_) mumps_ = std::make_unique<MumpsInertia>(pattern());
  return *mumps_;
}

CholmodAnalysis& ShiftedFactorizer::cholmod_analysis() {
#if defined(MODALCPP_HAVE_CHOLMOD)
  if (!analysis_) analysis_ = std::make_unique<CholmodAnalysis>(pattern());
  return *analysis_;
#else
  throw SolverError("internal: CHOLMOD requested in a build without it");
#endif
}

namespace {
double max_abs_diagonal(const SparseMatrix& A) {
  double scale = 0.0;
  for (Eigen::Index i = 0; i < A.rows(); ++i) scale = std::max(scale, std::abs(A.coeff(i, i)));
  return scale;
}
}  // namespace

ShiftedFactor::ShiftedFactor(ShiftedFactorizer& from, double sigma, Use use, double alpha)
    : sigma_(sigma), n_(from.stiffness().rows()) {
  SparseMatrix A = alpha * from.stiffness() - sigma * from.mass();
  A.makeCompressed();
  const double scale = max_abs_diagonal(A);
  if (use == Use::inertia && from.uses_mumps()) {
    const MumpsInertia::Count c = from.mumps_analysis().count(A, singular_pivot_tolerance);
    negative_ = c.negative;
    singular_ = c.singular;
    counted_by_mumps_ = true;
    return;
  }
#if defined(MODALCPP_HAVE_CHOLMOD)
  if (use == Use::solves && from.uses_cholmod()) {
    auto llt = std::make_unique<CholmodFactor>(from.cholmod_analysis(), A);
    if (llt->positive_definite()) {
      // No negative pivot; singular as the LDL^T criterion on the pivots L_ii^2.
      singular_ = !(llt->min_pivot() > 1e-13 * scale);
      cholmod_ = std::move(llt);
      return;
    }
    // Not positive definite: a shift inside the spectrum (or K indefinite); Eigen's LDL^T
    // factors it and counts its negative pivots.
    factorizations_ = 2;
  }
#else
  (void)use;
#endif
  factor_ldlt(A, scale);
}

ShiftedFactor::ShiftedFactor(const SparseMatrix& mass, const SparseMatrix& stiffness,
                             double sigma)
    : sigma_(sigma), n_(stiffness.rows()) {
  const SparseMatrix A = stiffness - sigma * mass;
  factor_ldlt(A, max_abs_diagonal(A));
}

ShiftedFactor::~ShiftedFactor() = default;

void ShiftedFactor::factor_ldlt(const SparseMatrix& A, double scale) {
  ldlt_ = std::make_unique<Ldlt>();
  ldlt_->compute(A);
  if (ldlt_->info() != Eigen::Success) {
    singular_ = true;
    return;
  }
  const Eigen::VectorXd& d = ldlt_->vectorD();
  for (Eigen::Index i = 0; i < d.size(); ++i) {
    if (!(std::abs(d[i]) > singular_pivot_tolerance * scale)) singular_ = true;
    if (d[i] < 0.0) ++negative_;
  }
}

const char* ShiftedFactor::method() const {
  if (counted_by_mumps_) return "mumps multifrontal LDL^T";
  return cholmod_ ? "cholmod supernodal LL^T" : "eigen simplicial LDL^T";
}

void ShiftedFactor::solve(const double* x, double* y) const {
  if (counted_by_mumps_) throw SolverError("internal: a MUMPS inertia count has no solves");
#if defined(MODALCPP_HAVE_CHOLMOD)
  if (cholmod_) {
    cholmod_->solve(x, y);
    return;
  }
#endif
  Eigen::Map<const Eigen::VectorXd> in(x, n_);
  Eigen::Map<Eigen::VectorXd> out(y, n_);
  out = ldlt_->solve(in);
}

void ShiftedFactor::solve(const Eigen::MatrixXd& X, Eigen::MatrixXd& Y) const {
  if (counted_by_mumps_) throw SolverError("internal: a MUMPS inertia count has no solves");
  Y.resize(n_, X.cols());
#if defined(MODALCPP_HAVE_CHOLMOD)
  if (cholmod_) {
    cholmod_->solve(X.data(), Y.data(), static_cast<int>(X.cols()));
    return;
  }
#endif
  Y = ldlt_->solve(X);
}

}  // namespace modalcpp::detail
