#include "modal/cholmod_factor.hpp"

#include "core/cholmod.hpp"  // MODALCPP_HAVE_CHOLMOD for this source (CMake)

#if defined(MODALCPP_HAVE_CHOLMOD)

#include <algorithm>
#include <cstring>
#include <limits>
#include <string>

#include "modalcpp/core/errors.hpp"

namespace modalcpp::detail {

namespace {

// A cholmod_sparse view of A's lower triangle (no copy; A compressed with sorted indices).
cholmod_sparse view_lower(const SparseMatrix& A) {
  cholmod_sparse s{};
  s.nrow = static_cast<std::size_t>(A.rows());
  s.ncol = static_cast<std::size_t>(A.cols());
  s.nzmax = static_cast<std::size_t>(A.nonZeros());
  s.p = const_cast<int*>(A.outerIndexPtr());
  s.i = const_cast<int*>(A.innerIndexPtr());
  s.nz = nullptr;
  s.x = const_cast<double*>(A.valuePtr());
  s.z = nullptr;
  s.stype = -1;  // symmetric, the lower triangle is read and the upper one ignored
  s.itype = CHOLMOD_INT;
  s.xtype = CHOLMOD_REAL;
  s.dtype = CHOLMOD_DOUBLE;
  s.sorted = 1;
  s.packed = 1;
  return s;
}

[[noreturn]] void fail(const char* what, const cholmod_common& c) {
  throw SolverError(std::string("solve_band_modes: CHOLMOD ") + what + " failed (status " +
                        std::to_string(c.status) +
                        (c.status == CHOLMOD_OUT_OF_MEMORY ? ": out of memory" : "") +
                        "); pass factorization=\"simplicial\" to use Eigen's LDL^T instead",
                    "CHOLMOD");
}

}  // namespace

CholmodAnalysis::CholmodAnalysis(const SparseMatrix& pattern) {
  if (!pattern.isCompressed()) throw SolverError("internal: uncompressed matrix for CHOLMOD");
  cholmod_start(&common_);
  common_.print = 0;                         // errors come back as SolverError, not stdout
  common_.supernodal = CHOLMOD_SUPERNODAL;   // LL^T with dense (BLAS) supernode updates
  common_.quick_return_if_not_posdef = 1;    // an indefinite shift costs no full factor
  cholmod_sparse A = view_lower(pattern);
  symbolic_ = cholmod_analyze(&A, &common_);
  if (symbolic_ == nullptr || common_.status < CHOLMOD_OK) {
    const cholmod_common copy = common_;
    if (symbolic_ != nullptr) cholmod_free_factor(&symbolic_, &common_);
    cholmod_finish(&common_);
    fail("analysis", copy);
  }
}

CholmodAnalysis::~CholmodAnalysis() {
  cholmod_free_factor(&symbolic_, &common_);
  cholmod_finish(&common_);
}

CholmodFactor::CholmodFactor(CholmodAnalysis& analysis, const SparseMatrix& A)
    : analysis_(analysis) {
  cholmod_common* c = analysis_.common();
  factor_ = cholmod_copy_factor(const_cast<cholmod_factor*>(analysis_.symbolic()), c);
  if (factor_ == nullptr) fail("copy of the symbolic factor", *c);
  cholmod_sparse view = view_lower(A);
  const int ok = cholmod_factorize(&view, factor_, c);
  if (!ok || c->status < CHOLMOD_OK) {
    const cholmod_common copy = *c;
    cholmod_free_factor(&factor_, c);
    fail("factorisation", copy);
  }
  positive_definite_ = c->status != CHOLMOD_NOT_POSDEF && factor_->minor == factor_->n;
  c->status = CHOLMOD_OK;
}

CholmodFactor::~CholmodFactor() {
  cholmod_common* c = analysis_.common();
  cholmod_free_dense(&x_, c);
  cholmod_free_dense(&y_, c);
  cholmod_free_dense(&e_, c);
  cholmod_free_factor(&factor_, c);
}

double CholmodFactor::min_pivot() const {
  double least = std::numeric_limits<double>::infinity();
  if (!factor_->is_super) throw SolverError("internal: CHOLMOD factor is not supernodal");
  const double* x = static_cast<const double*>(factor_->x);
  const int* super = static_cast<const int*>(factor_->super);
  const int* pi = static_cast<const int*>(factor_->pi);
  const int* px = static_cast<const int*>(factor_->px);
  for (std::size_t s = 0; s < factor_->nsuper; ++s) {
    // Supernode s: columns super[s]..super[s+1]-1, a dense column-major block of
    // pi[s+1]-pi[s] rows at x + px[s], whose leading square holds the diagonal.
    const int cols = super[s + 1] - super[s];
    const int rows = pi[s + 1] - pi[s];
    for (int j = 0; j < cols; ++j) {
      const double l = x[px[s] + static_cast<std::size_t>(j) * rows + j];
      least = std::min(least, l * l);
    }
  }
  return least;
}

void CholmodFactor::solve(const double* x, double* y, int columns) const {
  cholmod_common* c = analysis_.common();
  cholmod_dense b{};
  b.nrow = factor_->n;
  b.ncol = static_cast<std::size_t>(columns);
  b.nzmax = factor_->n * static_cast<std::size_t>(columns);
  b.d = factor_->n;
  b.x = const_cast<double*>(x);
  b.z = nullptr;
  b.xtype = CHOLMOD_REAL;
  b.dtype = CHOLMOD_DOUBLE;
  if (!cholmod_solve2(CHOLMOD_A, factor_, &b, nullptr, &x_, nullptr, &y_, &e_, c)) {
    fail("solve", *c);
  }
  std::memcpy(y, x_->x, factor_->n * static_cast<std::size_t>(columns) * sizeof(double));
}

}  // namespace modalcpp::detail

#endif
