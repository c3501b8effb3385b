#pragma once
// Internal: the symmetric-definite eigenproblem K x = lambda M x behind solve_modes, by
// LAPACK (when built with MODALCPP_USE_LAPACK) or by Eigen. The callers pass exactly
// symmetric M and K; only their lower triangles are read. Vectors are M-normalised
// (X^T M X = I), eigenvalues ascending; signs and selection are the caller's.
#include <Eigen/Core>
#include <optional>
#include <string>

namespace modalcpp::detail {

struct DenseSpectrum {
  Eigen::VectorXd lambda;   // the computed eigenvalues, ascending
  Eigen::MatrixXd vectors;  // (n, lambda.size()), M-normalised
  double lowest = 0.0;      // the lowest and largest eigenvalue of the whole pencil,
  double largest = 0.0;     // also when only a band was computed
  std::string solver;       // what ran (Modes::solver())
};

// The lowest eigenvalues wanted from a band solve: the `count` lowest, or those
// lambda <= upper(lowest, largest) (a bound the caller derives from max_omega and the
// rigid tolerance once the extremes of the spectrum are known).
struct Band {
  std::optional<Eigen::Index> count;
  double max_omega = 0.0;        // used when count is empty
  double rigid_tolerance = 0.0;  // ... together with this
};

// Eigen's GeneralizedSelfAdjointEigenSolver, full spectrum. Throws InvalidArgument("M: ...")
// when M is not positive definite (an LLT check: Eigen's solver does not report it).
DenseSpectrum eigen_full_spectrum(const Eigen::MatrixXd& M, const Eigen::MatrixXd& K);

// True when this build has LAPACK and the problem's workspace fits its 32-bit integers.
bool lapack_available(Eigen::Index n);
// Why not (for the message of solver = lapack): "LAPACK is not in this build ..." or the size.
std::string lapack_unavailable_reason(Eigen::Index n);

// LAPACK dsygvd (divide and conquer), full spectrum.
DenseSpectrum lapack_full_spectrum(const Eigen::MatrixXd& M, const Eigen::MatrixXd& K);

// LAPACK, a band: the steps of dsygvx, with the extremes of the spectrum found by the same
// bisection: M = L L^T (dpotrf), C = L^-1 K L^-T (dsygst), C = Q T Q^T (dsytrd), the
// band's eigenvalues of T by bisection on Sturm counts (dstebz, none missed), their vectors
// by inverse iteration (dstein, reorthogonalised within clusters), X = L^-T Q Z (dormtr,
// dtrsm).
DenseSpectrum lapack_band(const Eigen::MatrixXd& M, const Eigen::MatrixXd& K, const Band& band);

// LAPACK dpotrf + shift-invert Lanczos (dense_lanczos_band.cpp): the lowest `count` modes
// from one Cholesky factorisation of K - sigma M below the spectrum, Spectra's Lanczos on it,
// and a Sturm count (dsytrf's inertia) just above the count-th eigenvalue that must equal
// the modes found (else a deflated retry finds the rest: repeated eigenvalues). A final
// Rayleigh-Ritz step in their span; M-normalised. lowest is the lowest eigenvalue; largest
// is max(max_i K_ii / M_ii, the highest found), the scale of the rigid limit
// rigid_tolerance * largest (as the sparse solver's). nullopt when the path cannot prove
// the band (K - sigma M not positive definite, the Sturm count never met): the caller then
// runs lapack_band. Throws InvalidArgument("M: ...") when M is not positive definite.
std::optional<DenseSpectrum> lanczos_band(const Eigen::MatrixXd& M, const Eigen::MatrixXd& K,
                                          Eigen::Index count, double rigid_tolerance);

// Whether DenseSolver::automatic takes lanczos_band for the lowest `count` of n modes
// (measured: benchmarks/bench_modes.py, docs/performance.md).
bool lanczos_pays(Eigen::Index n, Eigen::Index count);

// The message solve_modes gives for an M that is not positive definite (both paths).
[[noreturn]] void throw_mass_not_positive_definite();

}  // namespace modalcpp::detail
