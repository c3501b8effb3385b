#pragma once
// Internal: the steps of solve_band_modes (sparse_modes.cpp checks the input and calls
// run()). One BandSolver per call; its parts, in order:
//  - check_mass(): M positive definite (a lumped M by its diagonal, else its factor);
//  - factor_first_shift(): K - sigma M factored below the band, K positive semi-definite;
//  - count_band(): the Sturm count below the cut-off (max_omega);
//  - solve_attempts(): Lanczos runs until the modes found below the cut-off match the
//    count (plain_attempt(), slicing_attempt(), dense_attempt(), verify_count());
//  - rayleigh_ritz() and finish(): the final Rayleigh-Ritz step in the span of the vectors
//    found, mass normalisation, signs, residuals and the report.
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "modal/shift_invert_lanczos.hpp"
#include "modal/shifted_factor.hpp"
#include "modalcpp/modal/sparse_modes.hpp"

namespace modalcpp::detail {

class BandSolver {
 public:
  BandSolver(const SparseMatrix& M, const SparseMatrix& K, const SparseModeOptions& o);
  SparseModes run();

 private:
  // The factorisations that served the shift-invert solves, in order of first use.
  struct MethodsUsed {
    std::vector<std::string> names;
    void add(const std::string& name);
    std::string joined() const;
  };

  void check_mass();
  void factor_first_shift();
  void count_band();
  void solve_attempts();
  void dense_attempt();
  void plain_attempt(Eigen::Index missing_total);
  void slicing_attempt();
  void verify_count();
  Eigen::MatrixXd kept_vectors();
  void refine(Eigen::MatrixXd& Q);
  SparseModes finish(Eigen::MatrixXd Q);
  Eigen::Index sturm(double& lambda);
  Eigen::Index block_size() const;

  const SparseMatrix& M_;
  const SparseMatrix& K_;
  const SparseModeOptions& o_;
  const Eigen::Index n_;
  std::chrono::steady_clock::time_point t_start_;
  SparseSolveReport rep_;
  std::ostringstream log_;
  ShiftedFactorizer fz_;
  MethodsUsed methods_;
  double dmax_ = 0.0;         // max_i K_ii / M_ii: the stiffness scale
  double rigid_limit_ = 0.0;  // |lambda| below it: a rigid mode
  bool band_mode_;            // max_omega given (else count)
  double cutoff_ = 0.0;       // omega^2 of the band's top (rad^2/s^2), once known
  double sigma_ = 0.0;        // the first shift
  std::unique_ptr<ShiftedFactor> f0_;
  Eigen::Index target_ = 0;   // eigenvalues below cutoff_ (Sturm count), once known
  bool band_known_;
  FoundSet<SparseMatrix> found_;
  Eigen::Index ncv_last_;
  int attempt_ = 0;
  std::vector<double> shifts_;
};

}  // namespace modalcpp::detail
