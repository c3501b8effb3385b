#include "modal/sparse_lanczos.hpp"

#include <algorithm>
#include <numeric>
#include <sstream>
#include <vector>

#include "modal/thick_restart_lanczos.hpp"

namespace modalcpp::detail {

namespace {

// OP X = (K - sigma M)^-1 (M X), B = M.
class SparseShiftInvert final : public LanczosOperator {
 public:
  SparseShiftInvert(const ShiftedFactor& factor, const SparseMatrix& M) : factor_(factor), M_(M) {}
  Eigen::Index rows() const override { return factor_.rows(); }
  void apply(const Eigen::MatrixXd& /*X*/, const Eigen::MatrixXd& BX,
             Eigen::MatrixXd& Y) const override {
    factor_.solve(BX, Y);
  }
  void inner(const Eigen::MatrixXd& X, Eigen::MatrixXd& BX) const override {
    BX.resize(X.rows(), X.cols());
    BX.noalias() = M_ * X;
  }

 private:
  const ShiftedFactor& factor_;
  const SparseMatrix& M_;
};

}  // namespace

LanczosResult run_lanczos(const ShiftedFactor& factor, const SparseMatrix& M,
                          const Eigen::MatrixXd& deflate, Eigen::Index nev, Eigen::Index ncv,
                          const Eigen::VectorXd& start, int max_restarts, double tolerance,
                          Eigen::Index block, std::uint64_t seed) {
  LanczosResult r;
  const SparseShiftInvert op(factor, M);
  ThickRestartSettings s;
  s.nev = nev;
  s.ncv = ncv;
  s.block = block;
  s.max_restarts = max_restarts;
  s.tolerance = tolerance;
  s.seed = seed;
  const Stopwatch watch;
  ThickRestartResult t;
  try {
    t = thick_restart_lanczos(op, deflate, start, s);
  } catch (const SolverError& e) {
    r.note = std::string("Lanczos failed: ") + e.what();
    return r;
  }
  // lambda = sigma + 1 / theta, ascending.
  const Eigen::Index k = t.theta.size();
  std::vector<Eigen::Index> idx(static_cast<std::size_t>(k));
  std::iota(idx.begin(), idx.end(), Eigen::Index(0));
  const Eigen::VectorXd lam = (factor.sigma() + t.theta.array().inverse()).matrix();
  std::stable_sort(idx.begin(), idx.end(), [&](Eigen::Index a, Eigen::Index b) { return lam[a] < lam[b]; });
  r.lambda.resize(k);
  r.vectors.resize(t.vectors.rows(), k);
  for (Eigen::Index j = 0; j < k; ++j) {
    r.lambda[j] = lam[idx[static_cast<std::size_t>(j)]];
    r.vectors.col(j) = t.vectors.col(idx[static_cast<std::size_t>(j)]);
  }
  r.converged = t.converged;
  std::ostringstream note;
  note << k << " of " << nev << " Ritz pairs converged in " << t.restarts
       << " restarts (block " << std::max<Eigen::Index>(1, block) << ", " << t.blocks << " blocks, "
       << t.second_passes << " with a second Gram-Schmidt pass"
       << (t.replaced > 0 ? ", " + std::to_string(t.replaced) + " vectors renewed" : "") << "), "
       << t.applications << " solves (cpu " << fmt(t.op_cpu) << " s), " << watch.elapsed();
  r.note = note.str();
  return r;
}

}  // namespace modalcpp::detail
