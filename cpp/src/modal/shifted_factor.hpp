#pragma once
// Internal: the factorisations of K - sigma M used by the sparse band-mode solver for
// shift-invert solves and for Sturm counts (the inertia: number of negative pivots =
// eigenvalues of K phi = lambda M phi below sigma). sigma in rad^2/s^2.
//
// Two kinds:
//  - Eigen's SimplicialLDLT (AMD ordering): any symmetric non-singular K - sigma M, and its
//    inertia. The reference path, and the only one without CHOLMOD.
//  - CHOLMOD's supernodal LL^T (builds with CHOLMOD): only for a positive definite
//    K - sigma M (a shift below the spectrum), but several times faster to factor and to
//    solve with on large models.
//  - MUMPS's multifrontal LDL^T (builds with MUMPS, mumps_inertia.hpp): the inertia of an
//    indefinite K - lambda M for the Sturm counts, with dense BLAS 3 fronts (CHOLMOD's
//    supernodal factor is LL^T only, its LDL^T simplicial and slower than Eigen's). Its
//    factors are not kept: such a ShiftedFactor counts, it does not solve.
#include <Eigen/SparseCholesky>
#include <memory>
#include <string>

#include "modalcpp/modal/sparse_modes.hpp"

namespace modalcpp::detail {

class CholmodAnalysis;  // modal/cholmod_factor.hpp
class CholmodFactor;
class MumpsInertia;     // modal/mumps_inertia.hpp

// One per solve: M and K, whether CHOLMOD factors the solves, and (with CHOLMOD, made on the
// first use) the symbolic analysis of the pattern of K - sigma M that all its factors share.
class ShiftedFactorizer {
 public:
  // use_cholmod: true only in builds with CHOLMOD (cholmod_available()); use_mumps: MUMPS
  // counts the inertia, true only in builds with MUMPS (mumps_available()).
  ShiftedFactorizer(const SparseMatrix& mass, const SparseMatrix& stiffness, bool use_cholmod,
                    bool use_mumps = false);
  ~ShiftedFactorizer();
  ShiftedFactorizer(const ShiftedFactorizer&) = delete;
  ShiftedFactorizer& operator=(const ShiftedFactorizer&) = delete;

  const SparseMatrix& mass() const { return mass_; }
  const SparseMatrix& stiffness() const { return stiffness_; }
  bool uses_cholmod() const { return use_cholmod_; }
  bool uses_mumps() const { return use_mumps_; }
  CholmodAnalysis& cholmod_analysis();  // only when uses_cholmod()
  MumpsInertia& mumps_analysis();       // only when uses_mumps()

 private:
  SparseMatrix pattern() const;
  const SparseMatrix& mass_;
  const SparseMatrix& stiffness_;
  bool use_cholmod_;
  bool use_mumps_;
  std::unique_ptr<CholmodAnalysis> analysis_;
  std::unique_ptr<MumpsInertia> mumps_;
};

class ShiftedFactor {
 public:
  enum class Use {
    solves,   // CHOLMOD's supernodal LL^T when the factorizer uses it and K - sigma M is
              // positive definite (then no negative pivot), else Eigen's LDL^T
    inertia,  // the Sturm count: MUMPS's LDL^T when the factorizer uses it (no solves
              // then), else Eigen's LDL^T
  };
  // Factors K - sigma M (alpha = 1) or, alpha = 0, M alone (the positive-definiteness check
  // of a consistent mass; sigma is then -1, so that M = K - sigma M with K read as 0).
  ShiftedFactor(ShiftedFactorizer& from, double sigma, Use use, double alpha = 1.0);
  // Eigen's LDL^T of K - sigma M without a factorizer (count_eigenvalues_below).
  ShiftedFactor(const SparseMatrix& mass, const SparseMatrix& stiffness, double sigma);
  ~ShiftedFactor();

  double sigma() const { return sigma_; }
  Eigen::Index rows() const { return n_; }
  // True when a pivot vanished or is below 1e-13 max |A_ii|: sigma is (numerically) an
  // eigenvalue; move it.
  bool singular() const { return singular_; }
  Eigen::Index negative_pivots() const { return negative_; }
  // Which factorisation this is: "cholmod supernodal LL^T", "eigen simplicial LDL^T" or
  // "mumps multifrontal LDL^T" (a count only).
  const char* method() const;
  // Numerical factorisations done: 1, or 2 when a supernodal LL^T found K - sigma M not
  // positive definite and Eigen's LDL^T factored it again.
  int factorizations() const { return factorizations_; }
  // y = (K - sigma M)^-1 x; x and y of length rows(), may not alias.
  void solve(const double* x, double* y) const;
  // Y = (K - sigma M)^-1 X for a block of right-hand sides (rows() x b).
  void solve(const Eigen::MatrixXd& X, Eigen::MatrixXd& Y) const;

 private:
  void factor_ldlt(const SparseMatrix& A, double scale);

  using Ldlt = Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower, Eigen::AMDOrdering<int>>;
  std::unique_ptr<Ldlt> ldlt_;
  std::unique_ptr<CholmodFactor> cholmod_;
  bool counted_by_mumps_ = false;
  double sigma_;
  Eigen::Index n_;
  bool singular_ = false;
  Eigen::Index negative_ = 0;
  int factorizations_ = 1;
};

// True when this build has CHOLMOD (MODALCPP_HAVE_CHOLMOD).
bool cholmod_available();

// The relative null-pivot threshold of the Sturm counts: a pivot below 1e-13 of the
// matrix's scale makes K - lambda M numerically singular (lambda is then moved).
constexpr double singular_pivot_tolerance = 1e-13;

}  // namespace modalcpp::detail
