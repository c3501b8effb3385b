// The dense shift-invert band path of solve_modes (DenseSolver::lanczos): one Cholesky
// factorisation of K - sigma M below the spectrum (LAPACK dpotrf, n^3 / 3 flops), Spectra's
// shift-invert Lanczos on it (O(n^2) per step), and a Sturm count (LAPACK dsytrf's inertia)
// just above the band that proves no mode was missed. No tridiagonal reduction (dsytrd,
// 4/3 n^3 flops, the cost of the dsygvx steps). The Lanczos pieces are the sparse band-mode
// solver's (shift_invert_lanczos.hpp), with a dense M.
#include <Eigen/Eigenvalues>
#include <Spectra/MatOp/DenseSymMatProd.h>
#include <algorithm>
#include <cmath>
#include <vector>

#include "modal/dense_eigensolver.hpp"
#include "modal/dense_shifted_factor.hpp"
#include "modal/shift_invert_lanczos.hpp"

namespace modalcpp::detail {

namespace {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

// Spectra's settings: those of SparseModeOptions' defaults.
constexpr double lanczos_tolerance = 1e-12;
constexpr int lanczos_max_iterations = 1000;

bool is_diagonal(const MatrixXd& A) {
  for (Index j = 0; j < A.cols(); ++j)
    for (Index i = j + 1; i < A.rows(); ++i)
      if (A(i, j) != 0.0) return false;
  return true;
}

// M positive definite, with the message of the other dense paths: a lumped M by its
// diagonal, a consistent one by dpotrf (K - sigma M with K = M and sigma = 0 is M).
void check_mass(const MatrixXd& M) {
  if (is_diagonal(M)) {
    if (!(M.diagonal().minCoeff() > 0.0)) throw_mass_not_positive_definite();
    return;
  }
  if (!DenseShiftedFactor(M, M, 0.0, DenseShiftedFactor::Use::cholesky).positive_definite()) {
    throw_mass_not_positive_definite();
  }
}

// The Sturm count at lambda (moved up slightly while K - lambda M is singular), as
// sparse_modes.cpp's sturm(); -1 when it stays singular.
Index sturm(const MatrixXd& M, const MatrixXd& K, double& lambda, double scale) {
  for (int k = 0; k < 8; ++k) {
    DenseShiftedFactor f(M, K, lambda, DenseShiftedFactor::Use::inertia);
    if (!f.singular()) return f.negative_pivots();
    lambda += std::max(std::abs(lambda), scale) * 1e-9 * std::pow(10.0, k);
  }
  return -1;
}

}  // namespace

bool lanczos_pays(Index n, Index count) { return n >= 500 && 10 * count <= n; }

std::optional<DenseSpectrum> lanczos_band(const MatrixXd& M, const MatrixXd& K, Index count,
                                          double rigid_tolerance) {
  const Index n = M.rows();
  check_mass(M);
  double dmax = 0.0;  // max Rayleigh quotient of a unit vector: <= the largest eigenvalue
  for (Index i = 0; i < n; ++i) dmax = std::max(dmax, std::abs(K(i, i)) / M(i, i));
  if (!(dmax > 0.0)) return std::nullopt;
  const double rigid_limit = rigid_tolerance * dmax;

  // The shift of sparse_modes.cpp's count path: just below 0, where rigid modes sit.
  double sigma = -1e-8 * dmax;
  std::optional<DenseShiftedFactor> f0;
  for (int k = 0; k < 8; ++k) {
    f0.emplace(M, K, sigma, DenseShiftedFactor::Use::cholesky);
    if (f0->positive_definite() && !f0->singular()) break;
    if (!f0->positive_definite()) return std::nullopt;  // K not semi-definite: dsygvx says so
    sigma -= std::max(std::abs(sigma), rigid_limit) * 0.37;
  }
  if (!f0->positive_definite() || f0->singular()) return std::nullopt;

  using BOp = Spectra::DenseSymMatProd<double>;
  FoundSet<MatrixXd> found;
  const auto auto_ncv = [](Index nev) { return std::max(2 * nev + 1, nev + 20); };
  Index target = count, ncv_last = 0;
  double cutoff = 0.0;
  bool band_known = false, verified = false;
  for (int attempt = 1; attempt <= 3 && !verified; ++attempt) {
    // Attempt 1: the lowest `count`; a retry: what is missing (by the Sturm count once
    // known), with a doubled basis and a new start vector, deflated against the modes found
    // (repeated eigenvalues: one Krylov space holds one vector of each eigenspace).
    const Index missing = band_known ? target - found.below(cutoff) : count - found.size();
    const Index room = n - found.size();
    Index ncv = attempt == 1 ? auto_ncv(missing) : 2 * std::max(ncv_last, auto_ncv(missing));
    ncv = std::min(std::max(ncv, missing + 1), room);
    const Index nev = std::min(missing, ncv - 1);
    if (nev < 1) return std::nullopt;
    const LanczosResult r = run_lanczos<BOp>(*f0, M, found.X, nev, ncv,
                                             seeded_vector(n, static_cast<std::uint64_t>(attempt)),
                                             lanczos_max_iterations, lanczos_tolerance);
    found.add_block(M, r.vectors, r.lambda);
    ncv_last = ncv;
    if (!band_known && found.size() >= count) {
      // Verify the lowest `count`: the Sturm count just above the count-th eigenvalue. A
      // missed lower mode, or a repeated eigenvalue cut by `count`, makes it larger.
      std::vector<double> sorted = found.lambda;
      std::sort(sorted.begin(), sorted.end());
      const double top = sorted[static_cast<std::size_t>(count - 1)];
      cutoff = top <= rigid_limit ? 10.0 * rigid_limit : top + 1e-8 * std::abs(top);
      target = sturm(M, K, cutoff, dmax);
      if (target < count) return std::nullopt;  // singular throughout, or inconsistent
      band_known = true;
    }
    verified = band_known && found.below(cutoff) >= target;
  }
  if (!verified) return std::nullopt;

  // Rayleigh-Ritz in the span of the modes below the cut-off: exact M-orthonormality
  // within clusters, and the pencil's own K and M.
  std::vector<Index> keep;
  for (Index j = 0; j < found.size(); ++j)
    if (found.lambda[static_cast<std::size_t>(j)] <= cutoff) keep.push_back(j);
  MatrixXd Q(n, static_cast<Index>(keep.size()));
  for (std::size_t j = 0; j < keep.size(); ++j) Q.col(static_cast<Index>(j)) = found.X.col(keep[j]);
  MatrixXd Kr = Q.transpose() * (K * Q), Mr = Q.transpose() * (M * Q);
  Kr = 0.5 * (Kr + Kr.transpose()).eval();
  Mr = 0.5 * (Mr + Mr.transpose()).eval();
  Eigen::GeneralizedSelfAdjointEigenSolver<MatrixXd> es(Kr, Mr);
  if (es.info() != Eigen::Success) return std::nullopt;
  DenseSpectrum s;
  s.lambda = es.eigenvalues();
  s.vectors = Q * es.eigenvectors();
  for (Index k = 0; k < s.vectors.cols(); ++k) {
    auto p = s.vectors.col(k);
    p /= std::sqrt(p.dot(M * p));
  }
  s.lowest = s.lambda[0];
  // The rigid limit's scale, as the sparse solver's: max_i K_ii / M_ii, a lower bound of the
  // largest eigenvalue (not computed here).
  s.largest = std::max(dmax, s.lambda[s.lambda.size() - 1]);
  s.solver = "lapack dpotrf + lanczos";
  return s;
}

}  // namespace modalcpp::detail
