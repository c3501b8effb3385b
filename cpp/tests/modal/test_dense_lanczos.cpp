// DenseSolver::lanczos (dense shift-invert Lanczos with a Sturm count) against the full
// LAPACK solve (dsygvd) and closed forms.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <cmath>
#include <string>
#include <vector>

#include "modalcpp/core/build_info.hpp"
#include "modalcpp/modal/modes.hpp"
#include "test_helpers.hpp"

using namespace modalcpp;
using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

constexpr const char* lanczos_name = "lapack dpotrf + lanczos";

ModeSelection lowest(Index count, DenseSolver solver) {
  ModeSelection s;
  s.count = count;
  s.solver = solver;
  return s;
}

// A consistent (full) SPD M and K = M V diag(lambda) V^T M with V M-orthonormal: the pencil's
// eigenvalues are exactly `lambda` (any multiplicities), its eigenvectors V.
std::pair<MatrixXd, MatrixXd> pencil_with_spectrum(const VectorXd& lambda, unsigned seed) {
  const Index n = lambda.size();
  std::srand(seed);
  const MatrixXd a = MatrixXd::Random(n, n);
  const MatrixXd M = a * a.transpose() / double(n) + MatrixXd::Identity(n, n);
  const MatrixXd U = Eigen::HouseholderQR<MatrixXd>(MatrixXd::Random(n, n)).householderQ();
  const MatrixXd L = Eigen::LLT<MatrixXd>(M).matrixL();
  const MatrixXd LU = L * U;  // K = L U diag(lambda) U^T L^T, V = L^-T U
  MatrixXd K = LU * lambda.asDiagonal() * LU.transpose();
  K = 0.5 * (K + K.transpose()).eval();
  return {M, K};
}

// Eigenvalues to 1e-10 relative, P^T M P = I to 1e-12, and each eigenspace (a cluster of
// eigenvalues equal to 1e-8 relative, cut at the band's top) the same as the reference's:
// the M-orthogonal projectors P_c P_c^T M agree to 1e-7 (for a single mode: the shape up to
// sign, both signed by the same convention).
void expect_band_matches(const Modes& band, const Modes& all, const MatrixXd& M) {
  const Index m = band.count();
  ASSERT_LE(m, all.count());
  const double scale = std::max(all.omega_squared().head(m).cwiseAbs().maxCoeff(), 1.0);
  for (Index j = 0; j < m; ++j) {
    EXPECT_NEAR(band.omega_squared()[j], all.omega_squared()[j], 1e-10 * scale) << "mode " << j;
    EXPECT_EQ(band.is_rigid()[j], all.is_rigid()[j]) << "mode " << j;
  }
  const MatrixXd& P = band.shapes();
  EXPECT_LT((P.transpose() * M * P - MatrixXd::Identity(m, m)).cwiseAbs().maxCoeff(), 1e-12);
  Index j0 = 0;
  while (j0 < m) {
    Index j1 = j0 + 1;
    const double w = all.omega_squared()[j0];
    while (j1 < all.count() && std::abs(all.omega_squared()[j1] - w) <= 1e-8 * std::max(std::abs(w), 1e-8 * scale)) ++j1;
    if (j1 <= m) {  // a whole cluster inside the band
      const MatrixXd Pb = P.middleCols(j0, j1 - j0), Pa = all.shapes().middleCols(j0, j1 - j0);
      if (j1 - j0 == 1) {
        EXPECT_LT((Pb - Pa).cwiseAbs().maxCoeff(), 1e-7 * Pa.cwiseAbs().maxCoeff()) << "mode " << j0;
      } else {
        const MatrixXd d = Pb * (Pb.transpose() * M) - Pa * (Pa.transpose() * M);
        EXPECT_LT(d.cwiseAbs().maxCoeff(), 1e-7) << "eigenspace of modes " << j0 << ".." << j1 - 1;
      }
    }
    j0 = j1;
  }
}

// A free-free chain of n unit masses and unit springs, `pieces` of them unconnected: as
// many rigid modes as pieces, and the elastic eigenvalues of each piece repeated.
std::pair<MatrixXd, MatrixXd> free_chains(Index n, Index pieces) {
  MatrixXd M = MatrixXd::Identity(n, n), K = MatrixXd::Zero(n, n);
  const Index len = n / pieces;
  for (Index i = 0; i + 1 < n; ++i) {
    if ((i + 1) % len == 0) continue;  // the cut between two pieces
    K(i, i) += 1.0;
    K(i + 1, i + 1) += 1.0;
    K(i, i + 1) -= 1.0;
    K(i + 1, i) -= 1.0;
  }
  for (Index i = 0; i < n; ++i) M(i, i) = 1.0 + 0.5 * double(i % 3);  // lumped, uneven
  return {M, K};
}

}  // namespace

TEST(DenseLanczos, MatchesTheFullSolveOnARandomPencil) {
  if (!build_info().lapack) GTEST_SKIP() << "no LAPACK in this build";
  VectorXd lambda(300);
  std::srand(3);
  for (Index i = 0; i < lambda.size(); ++i) lambda[i] = 1.0 + 1e4 * std::pow(double(i) / 300.0, 2) + 0.1 * (std::rand() % 100) / 100.0;
  std::sort(lambda.data(), lambda.data() + lambda.size());
  auto [M, K] = pencil_with_spectrum(lambda, 11);
  const Modes all = solve_modes(M, K, lowest(300, DenseSolver::lapack));
  EXPECT_EQ(all.solver(), "lapack dsygvd");
  for (Index count : {1, 15, 40}) {
    const Modes band = solve_modes(M, K, lowest(count, DenseSolver::lanczos));
    EXPECT_EQ(band.solver(), lanczos_name);
    ASSERT_EQ(band.count(), count);
    expect_band_matches(band, all, M);
  }
}

TEST(DenseLanczos, RepeatedEigenvaluesComeOutComplete) {
  if (!build_info().lapack) GTEST_SKIP() << "no LAPACK in this build";
  // Pairs (diametral modes of a wheel), a triple, and a pair cut by count = 11.
  std::vector<double> l{1, 2, 2, 3, 3, 4, 5, 5, 5, 6, 7, 7};
  VectorXd lambda(240);
  for (Index i = 0; i < lambda.size(); ++i) lambda[i] = i < Index(l.size()) ? l[std::size_t(i)] : 8.0 + double(i);
  auto [M, K] = pencil_with_spectrum(lambda, 5);
  const Modes all = solve_modes(M, K, lowest(240, DenseSolver::lapack));
  for (Index count : {9, 11, 12}) {
    const Modes band = solve_modes(M, K, lowest(count, DenseSolver::lanczos));
    EXPECT_EQ(band.solver(), lanczos_name) << "count " << count;
    ASSERT_EQ(band.count(), count);
    for (Index j = 0; j < count; ++j) EXPECT_NEAR(band.omega_squared()[j], l[std::size_t(j)], 1e-10 * 7.0);
    expect_band_matches(band, all, M);
  }
}

TEST(DenseLanczos, FreeFreeProblemsGiveFlaggedRigidModes) {
  if (!build_info().lapack) GTEST_SKIP() << "no LAPACK in this build";
  for (Index pieces : {1, 2}) {
    auto [M, K] = free_chains(200, pieces);
    const Modes all = solve_modes(M, K, lowest(200, DenseSolver::lapack));
    const Modes band = solve_modes(M, K, lowest(12, DenseSolver::lanczos));
    EXPECT_EQ(band.solver(), lanczos_name);
    ASSERT_EQ(band.count(), 12);
    for (Index j = 0; j < 12; ++j) {
      EXPECT_EQ(band.is_rigid()[j], j < pieces) << "mode " << j;
      if (j < pieces) EXPECT_EQ(band.omega()[j], 0.0);
    }
    expect_band_matches(band, all, M);
  }
}

TEST(DenseLanczos, AutomaticPicksItForASmallBandOfALargeProblem) {
  if (!build_info().lapack) GTEST_SKIP() << "no LAPACK in this build";
  VectorXd lambda = VectorXd::LinSpaced(600, 1.0, 600.0);
  auto [M, K] = pencil_with_spectrum(lambda, 2);
  EXPECT_EQ(solve_modes(M, K, lowest(20, DenseSolver::automatic)).solver(), lanczos_name);
  EXPECT_EQ(solve_modes(M, K, lowest(20, DenseSolver::lapack)).solver(), "lapack dstebz+dstein");
  EXPECT_EQ(solve_modes(M, K, lowest(200, DenseSolver::automatic)).solver(), "lapack dstebz+dstein");
  // More than n / 4 modes: the dsygvx steps, also when lanczos is asked for.
  EXPECT_EQ(solve_modes(M, K, lowest(200, DenseSolver::lanczos)).solver(), "lapack dstebz+dstein");
}

TEST(DenseLanczos, AManyfoldEigenvalueIsNeverReturnedIncomplete) {
  if (!build_info().lapack) GTEST_SKIP() << "no LAPACK in this build";
  // 40 equal lowest eigenvalues: each Krylov space holds one vector of the eigenspace, so
  // the Sturm count finds the band incomplete; the deflated retries or the dsygvx
  // fallback must still give all 20 asked for.
  VectorXd lambda(200);
  for (Index i = 0; i < 200; ++i) lambda[i] = i < 40 ? 2.0 : 3.0 + double(i);
  auto [M, K] = pencil_with_spectrum(lambda, 9);
  const Modes band = solve_modes(M, K, lowest(20, DenseSolver::lanczos));
  ASSERT_EQ(band.count(), 20);
  for (Index j = 0; j < 20; ++j) EXPECT_NEAR(band.omega_squared()[j], 2.0, 1e-10);
  const MatrixXd& P = band.shapes();
  EXPECT_LT((P.transpose() * M * P - MatrixXd::Identity(20, 20)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((K * P - 2.0 * M * P).cwiseAbs().maxCoeff(), 1e-9 * K.cwiseAbs().maxCoeff());
}

TEST(DenseLanczos, BadInputMessagesAreThoseOfTheOtherPaths) {
  if (!build_info().lapack) GTEST_SKIP() << "no LAPACK in this build";
  auto message = [](auto&& f) { return modalcpp_test::invalid_argument_message(f); };
  auto [M, K] = free_chains(120, 1);
  MatrixXd Mfull = M;
  Mfull(0, 1) = Mfull(1, 0) = 0.1;
  for (const MatrixXd& mass : {M, Mfull}) {  // lumped and consistent
    MatrixXd Mneg = mass;
    Mneg(5, 5) = -1.0;
    const std::string lan = message([&] { solve_modes(Mneg, K, lowest(5, DenseSolver::lanczos)); });
    EXPECT_EQ(lan, message([&] { solve_modes(Mneg, K, lowest(5, DenseSolver::lapack)); }));
    EXPECT_EQ(lan.rfind("M: must be positive definite", 0), 0u) << lan;
  }
  const MatrixXd Kneg = K - 0.5 * MatrixXd::Identity(120, 120);
  const std::string lan = message([&] { solve_modes(M, Kneg, lowest(5, DenseSolver::lanczos)); });
  EXPECT_EQ(lan, message([&] { solve_modes(M, Kneg, lowest(5, DenseSolver::lapack)); }));
  EXPECT_EQ(lan.rfind("K: must be positive semi-definite", 0), 0u) << lan;
  ModeSelection no_count;
  no_count.solver = DenseSolver::lanczos;
  EXPECT_EQ(message([&] { solve_modes(M, K, no_count); }).rfind("solver: lanczos computes", 0), 0u);
  EXPECT_EQ(dense_solver_from_string("lanczos"), DenseSolver::lanczos);
  EXPECT_EQ(dense_solver_from_string("auto"), DenseSolver::automatic);
  EXPECT_EQ(dense_solver_from_string("lapack"), DenseSolver::lapack);
  EXPECT_EQ(dense_solver_from_string("eigen"), DenseSolver::eigen);
  EXPECT_EQ(message([] { dense_solver_from_string("arpack"); }).rfind("solver: must be", 0), 0u);
}
