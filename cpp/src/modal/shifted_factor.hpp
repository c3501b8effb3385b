#pragma once
// Internal: the symmetric LDL^T factorisation of K - sigma M (Eigen's SimplicialLDLT with
// AMD ordering) used by the sparse band-mode solver for shift-invert solves and for Sturm
// counts (the inertia: number of negative pivots = eigenvalues of K phi = lambda M phi
// below sigma). sigma in rad^2/s^2.
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <memory>

#include "modalcpp/modal/sparse_modes.hpp"

namespace modalcpp::detail {

class ShiftedFactor {
 public:
  // Factors K - sigma M (full storage of both triangles; the lower one is read).
  ShiftedFactor(const SparseMatrix& mass, const SparseMatrix& stiffness, double sigma);

  double sigma() const { return sigma_; }
  Eigen::Index rows() const { return n_; }
  // True when a pivot vanished or is below 1e-13 max |A_ii|: sigma is (numerically) an
  // eigenvalue; move it.
  bool singular() const { return singular_; }
  Eigen::Index negative_pivots() const { return negative_; }
  // y = (K - sigma M)^-1 x; x and y of length rows(), may not alias.
  void solve(const double* x, double* y) const;

 private:
  using Ldlt = Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower, Eigen::AMDOrdering<int>>;
  std::unique_ptr<Ldlt> ldlt_;
  double sigma_;
  Eigen::Index n_;
  bool singular_ = false;
  Eigen::Index negative_ = 0;
};

}  // namespace modalcpp::detail
