#pragma once
// Internal: the pieces of shift-invert Lanczos for band modes. Shared by the sparse band-mode
// solver (sparse_modes.cpp, its Lanczos runs in sparse_lanczos.hpp) and the dense band path
// (dense_lanczos_band.cpp): the M-orthonormal set of modes found (FoundSet), the Ritz pairs
// of one run (LanczosResult), seeded start vectors, the sign convention (also solve_modes'),
// the log's clocks.
//
// `Mass` is SparseMatrix or Eigen::MatrixXd (anything with M * v).
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "modalcpp/core/errors.hpp"

namespace modalcpp::detail {

// Deterministic pseudo-random vector in [-0.5, 0.5) from a seed (no global RNG state).
Eigen::VectorXd seeded_vector(Eigen::Index n, std::uint64_t seed);

// Largest-magnitude component positive; the first such component on (near) ties.
void fix_sign(Eigen::Ref<Eigen::VectorXd> v);

// x with 6 significant digits (for logs and messages).
std::string fmt(double x);

double seconds_since(std::chrono::steady_clock::time_point start);

// CPU time of the calling thread (s; 0 where the clock is missing): on a shared machine the
// steadier measure of the work done, logged beside the wall time.
double thread_cpu_seconds();

// Wall and thread CPU time since construction, as "W s (cpu C s)" for the log.
struct Stopwatch {
  std::chrono::steady_clock::time_point wall0 = std::chrono::steady_clock::now();
  double cpu0 = thread_cpu_seconds();
  std::string elapsed() const {
    return fmt(seconds_since(wall0)) + " s (cpu " + fmt(thread_cpu_seconds() - cpu0) + " s)";
  }
};

// An M-orthonormal set of vectors with their Ritz values (rad^2/s^2).
template <class Mass>
struct FoundSet {
  Eigen::MatrixXd X;
  std::vector<double> lambda;

  Eigen::Index size() const { return X.cols(); }
  Eigen::Index below(double limit) const {
    return std::count_if(lambda.begin(), lambda.end(), [&](double l) { return l <= limit; });
  }
  // Adds v (M-orthogonalised against the set twice; dropped when nearly dependent).
  bool add(const Mass& M, Eigen::VectorXd v, double lam) {
    const double norm0 = std::sqrt(std::max(v.dot(M * v), 0.0));
    if (!(norm0 > 0.0)) return false;
    for (int pass = 0; pass < 2 && X.cols() > 0; ++pass) {
      const Eigen::VectorXd Mv = M * v;
      v -= X * (X.transpose() * Mv);
    }
    const double norm = std::sqrt(std::max(v.dot(M * v), 0.0));
    if (!(norm > 1e-6 * norm0)) return false;
    X.conservativeResize(v.size(), X.cols() + 1);
    X.col(X.cols() - 1) = v / norm;
    lambda.push_back(lam);
    return true;
  }
  // Adds the columns of V (blocked: two passes of block M-orthogonalisation against the
  // set, then Cholesky-QR twice within the block, so column j stays a combination of
  // columns <= j and keeps its Ritz value). Falls back to add() one by one when the block
  // is (nearly) dependent. Returns the number added. `orthonormal`: the columns are
  // M-orthonormal already (a Lanczos run's Ritz vectors, from its M-orthonormal basis), so
  // into an empty set they go as they are (the final Rayleigh-Ritz step makes the modes
  // exactly M-orthonormal in any case).
  Eigen::Index add_block(const Mass& M, Eigen::MatrixXd V, const Eigen::VectorXd& lam,
                         bool orthonormal = false) {
    if (V.cols() == 0) return 0;
    if (orthonormal && X.cols() == 0) {
      X = std::move(V);
      lambda.assign(lam.data(), lam.data() + lam.size());
      return X.cols();
    }
    for (int pass = 0; pass < 2 && X.cols() > 0; ++pass) {
      const Eigen::MatrixXd MV = M * V;
      V -= X * (X.transpose() * MV);
    }
    bool ok = true;
    for (int pass = 0; pass < 2 && ok; ++pass) {
      Eigen::MatrixXd G = V.transpose() * (M * V);
      G = 0.5 * (G + G.transpose()).eval();
      Eigen::LLT<Eigen::MatrixXd> llt(G);
      ok = llt.info() == Eigen::Success;
      if (ok) {
        const Eigen::MatrixXd R = llt.matrixU();
        const double rmax = R.diagonal().cwiseAbs().maxCoeff();
        ok = R.diagonal().cwiseAbs().minCoeff() > 1e-6 * rmax;
        if (ok) V = llt.matrixU().solve<Eigen::OnTheRight>(V);
      }
    }
    if (!ok) {
      Eigen::Index added = 0;
      for (Eigen::Index j = 0; j < V.cols(); ++j) added += add(M, V.col(j), lam[j]) ? 1 : 0;
      return added;
    }
    const Eigen::Index d = X.cols();
    X.conservativeResize(V.rows(), d + V.cols());
    X.rightCols(V.cols()) = V;
    for (Eigen::Index j = 0; j < lam.size(); ++j) lambda.push_back(lam[j]);
    return V.cols();
  }
};

struct LanczosResult {
  Eigen::VectorXd lambda;
  Eigen::MatrixXd vectors;
  bool converged = false;
  std::string note;
};

}  // namespace modalcpp::detail
