#pragma once
// Internal: CHOLMOD's supernodal LL^T of K - sigma M for the sparse band-mode solver (only
// in builds with MODALCPP_HAVE_CHOLMOD; see core/cholmod.hpp). One CholmodAnalysis per
// solve holds CHOLMOD's workspace and the symbolic analysis (fill-reducing ordering,
// supernodes) of the fixed pattern of K - sigma M; every CholmodFactor of that solve (one per
// shift) reuses it. Not thread-safe: one analysis and its factors belong to one call.
#include "core/cholmod.hpp"
#include "modalcpp/core/sparse_matrix.hpp"

namespace modalcpp::detail {

#if defined(MODALCPP_HAVE_CHOLMOD)

class CholmodAnalysis {
 public:
  // Analyses the pattern of `pattern` (symmetric, both triangles stored; the lower one read).
  explicit CholmodAnalysis(const SparseMatrix& pattern);
  ~CholmodAnalysis();
  CholmodAnalysis(const CholmodAnalysis&) = delete;
  CholmodAnalysis& operator=(const CholmodAnalysis&) = delete;

  cholmod_common* common() { return &common_; }
  const cholmod_factor* symbolic() const { return symbolic_; }

 private:
  cholmod_common common_;
  cholmod_factor* symbolic_ = nullptr;
};

class CholmodFactor {
 public:
  // Supernodal LL^T of A (same pattern as the analysis, or a subset). When A is not
  // positive definite CHOLMOD stops at the first non-positive pivot: positive_definite()
  // is then false and the factor must not be used.
  CholmodFactor(CholmodAnalysis& analysis, const SparseMatrix& A);
  ~CholmodFactor();
  CholmodFactor(const CholmodFactor&) = delete;
  CholmodFactor& operator=(const CholmodFactor&) = delete;

  bool positive_definite() const { return positive_definite_; }
  // min_i L_ii^2: the smallest pivot (the D of the equivalent LDL^T).
  double min_pivot() const;
  // y = A^-1 x for `columns` right-hand sides (n x columns each, column-major, may not
  // alias); several at once use CHOLMOD's supernodal block solves (BLAS 3).
  void solve(const double* x, double* y, int columns = 1) const;

 private:
  CholmodAnalysis& analysis_;
  cholmod_factor* factor_ = nullptr;
  bool positive_definite_ = false;
  // cholmod_solve2's result and workspace, reused from one solve to the next.
  mutable cholmod_dense* x_ = nullptr;
  mutable cholmod_dense* y_ = nullptr;
  mutable cholmod_dense* e_ = nullptr;
};

#else

class CholmodAnalysis {};  // never constructed without CHOLMOD
class CholmodFactor {};

#endif

}  // namespace modalcpp::detail
