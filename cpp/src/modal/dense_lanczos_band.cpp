// The dense shift-invert band path of solve_modes (DenseSolver::lanczos): one Cholesky
// factorisation of K - sigma M below the spectrum (LAPACK dpotrf, n^3 / 3 flops), Spectra's
// Lanczos on the shift-invert operator (O(n^2) per step), and a Sturm count (LAPACK dsytrf's
// inertia) just above the band that proves no mode was missed. No tridiagonal reduction
// (dsytrd, 4/3 n^3 flops, the cost of the dsygvx steps). The strategy (shift, Sturm check,
// deflated retries with doubled bases and new seeded start vectors, final Rayleigh-Ritz) and
// the set of modes found are the sparse band-mode solver's (shift_invert_lanczos.hpp).
//
// Unlike the sparse solver, Lanczos runs in standard form: with K - sigma M = L L^T, the
// operator L^-1 M L^-T is symmetric with eigenvalues 1 / (lambda - sigma) and vectors
// z = L^T x. Spectra's generalised shift-invert mode takes M inner products in every
// Lanczos step, three to four dense M products per step on top of the solve (measured 11 ms
// a step at n = 2000, against 4-5 ms here).
#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <Spectra/SymEigsSolver.h>
#include <algorithm>
#include <cmath>
#include <vector>

#include "core/dense_product.hpp"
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

// z -> Q L^-1 M L^-T Q z, with Q = I - Z Z^T the projector away from the (orthonormal) modes
// already found, in z = L^T x (deflation; Q = I when Z is empty).
class StandardShiftInvert {
 public:
  using Scalar = double;
  StandardShiftInvert(const DenseShiftedFactor& factor, const MatrixXd& M, const MatrixXd& Z)
      : factor_(factor), M_(M), Z_(Z), work_(M.rows()) {}
  Index rows() const { return M_.rows(); }
  Index cols() const { return M_.rows(); }
  void perform_op(const double* x_in, double* y_out) const {
    work_ = Eigen::Map<const VectorXd>(x_in, rows());
    if (Z_.cols() > 0) work_ -= Z_ * (Z_.transpose() * work_);
    factor_.solve_lower_transposed(work_.data());
    symmetric_product(M_, work_.data(), y_out);
    factor_.solve_lower(y_out);
    Eigen::Map<VectorXd> y(y_out, rows());
    if (Z_.cols() > 0) y -= Z_ * (Z_.transpose() * y);
  }

 private:
  const DenseShiftedFactor& factor_;
  const MatrixXd& M_;
  const MatrixXd& Z_;
  mutable VectorXd work_;
};

// One Spectra run for the nev largest 1 / (lambda - sigma), deflated against the found modes
// X (M-orthonormal); the Ritz pairs (lambda, x) back in the pencil's terms.
LanczosResult run_standard_lanczos(const DenseShiftedFactor& factor, const MatrixXd& M,
                                   const MatrixXd& X, Index nev, Index ncv, VectorXd start) {
  MatrixXd Z;  // an orthonormal basis of L^T X
  if (X.cols() > 0) {
    const MatrixXd LtX = factor.lower().triangularView<Eigen::Lower>().transpose() * X;
    Z = Eigen::HouseholderQR<MatrixXd>(LtX).householderQ() * MatrixXd::Identity(X.rows(), X.cols());
    start -= Z * (Z.transpose() * start);
  }
  StandardShiftInvert op(factor, M, Z);
  LanczosResult r;
  try {
    Spectra::SymEigsSolver<StandardShiftInvert> eigs(op, nev, ncv);
    eigs.init(start.data());
    eigs.compute(Spectra::SortRule::LargestAlge, lanczos_max_iterations, lanczos_tolerance,
                 Spectra::SortRule::LargestAlge);
    r.converged = eigs.info() == Spectra::CompInfo::Successful;
    const VectorXd theta = eigs.eigenvalues();
    r.vectors = factor.lower().triangularView<Eigen::Lower>().transpose().solve(eigs.eigenvectors());
    r.lambda = (factor.sigma() + theta.array().inverse()).matrix();
  } catch (const std::exception&) {
    r.converged = false;  // no pairs: the Sturm check then finds the band incomplete
  }
  return r;
}

}  // namespace

// Measured single-threaded (docs/performance.md): lanczos / dsygvx steps 0.72-0.77 for
// count = n / 25 .. n / 30 at n = 300-500, 0.55-0.6 for 20 of 2000, 0.9 for 50 of 1000, 1.0
// for 100 of 2000, 1.2-1.3 for count = n / 10, 1.7-2.4 for n / 5.
bool lanczos_pays(Index n, Index count) { return n >= 300 && 20 * count <= n; }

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
    const LanczosResult r = run_standard_lanczos(
        *f0, M, found.X, nev, ncv, seeded_vector(n, static_cast<std::uint64_t>(attempt)));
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
  MatrixXd Kr = Q.transpose() * product(K, Q), Mr = Q.transpose() * product(M, Q);
  Kr = 0.5 * (Kr + Kr.transpose()).eval();
  Mr = 0.5 * (Mr + Mr.transpose()).eval();
  Eigen::GeneralizedSelfAdjointEigenSolver<MatrixXd> es(Kr, Mr);
  if (es.info() != Eigen::Success) return std::nullopt;
  DenseSpectrum s;
  s.lambda = es.eigenvalues();
  s.vectors = Q * es.eigenvectors();  // M-normalised: V^T (Q^T M Q) V = I
  s.lowest = s.lambda[0];
  // The rigid limit's scale, as the sparse solver's: max_i K_ii / M_ii, a lower bound of the
  // largest eigenvalue (not computed here).
  s.largest = std::max(dmax, s.lambda[s.lambda.size() - 1]);
  s.solver = "lapack dpotrf + lanczos";
  return s;
}

}  // namespace modalcpp::detail
