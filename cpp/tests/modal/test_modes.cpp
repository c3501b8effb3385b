#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <string>
#include <vector>

#include "modalcpp/core/build_info.hpp"
#include "modalcpp/core/examples.hpp"
#include "modalcpp/modal/modes.hpp"
#include "test_helpers.hpp"

using namespace modalcpp;

namespace {
std::pair<Eigen::MatrixXd, Eigen::MatrixXd> random_spd_pair(int n, unsigned seed) {
  std::srand(seed);
  Eigen::MatrixXd a = Eigen::MatrixXd::Random(n, n), b = Eigen::MatrixXd::Random(n, n);
  Eigen::MatrixXd M = a * a.transpose() + n * Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd K = b * b.transpose() + 0.1 * Eigen::MatrixXd::Identity(n, n);
  return {M, K};
}
}  // namespace

TEST(Modes, ThreeDofFrequenciesMatchClosedForm) {
  auto [M, K] = examples::three_dof();
  const Modes modes = solve_modes(M, K);
  // det(K - w^2 M) = 0 with K = [[3,-2,0],[-2,4,-2],[0,-2,3]], M = diag(1,2,1):
  // (3 - l) [(4 - 2l)(3 - l) - 8] = 0  ->  l = 3 and 2 l^2 - 10 l + 4 = 0.
  const double l1 = (10.0 - std::sqrt(68.0)) / 4.0, l3 = (10.0 + std::sqrt(68.0)) / 4.0;
  EXPECT_NEAR(modes.omega()[0], std::sqrt(l1), 1e-12);
  EXPECT_NEAR(modes.omega()[1], std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(modes.omega()[2], std::sqrt(l3), 1e-12);
  // The paper's rounded values.
  EXPECT_NEAR(modes.omega()[0], 0.66, 5e-3);
  EXPECT_NEAR(modes.omega()[1], 1.73, 5e-3);
  EXPECT_NEAR(modes.omega()[2], 2.14, 5e-3);
  const Eigen::MatrixXd I = modes.shapes().transpose() * M * modes.shapes();
  EXPECT_LT((I - Eigen::MatrixXd::Identity(3, 3)).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Modes, SatisfiesEigenEquationAndSignConvention) {
  auto [M, K] = random_spd_pair(40, 7);
  const Modes modes = solve_modes(M, K);
  for (Eigen::Index j = 0; j < modes.count(); ++j) {
    const Eigen::VectorXd p = modes.shapes().col(j);
    const double w2 = modes.omega()[j] * modes.omega()[j];
    EXPECT_LT((K * p - w2 * M * p).norm(), 1e-10 * K.norm() * p.norm());
    Eigen::Index imax;
    p.cwiseAbs().maxCoeff(&imax);
    EXPECT_GT(p[imax], 0.0);
    if (j > 0) {
      EXPECT_GE(modes.omega()[j], modes.omega()[j - 1]);
    }
  }
}

TEST(Modes, Eq24HoldsOnRandomSystems) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    auto [M, K] = random_spd_pair(25, seed);
    const Modes modes = solve_modes(M, K, ModeSelection{Eigen::Index(10), {}, 1e-10});
    const Eigen::MatrixXd& P = modes.shapes();
    const Eigen::MatrixXd lhs = P.transpose() * M;
    Eigen::MatrixXd rhs = P.transpose() * K;
    rhs.array().colwise() /= modes.omega_squared().array();
    EXPECT_LT((lhs - rhs).cwiseAbs().maxCoeff(), 1e-9 * lhs.cwiseAbs().maxCoeff());
  }
}

TEST(Modes, SelectionByCountAndMaxOmega) {
  auto [M, K] = examples::three_dof();
  EXPECT_EQ(solve_modes(M, K, {Eigen::Index(1), {}, 1e-10}).count(), 1);
  EXPECT_EQ(solve_modes(M, K, {{}, 1.8, 1e-10}).count(), 2);
  EXPECT_THROW(solve_modes(M, K, {{}, 0.1, 1e-10}), InvalidArgument);
  EXPECT_THROW(solve_modes(M, K, {Eigen::Index(0), {}, 1e-10}), InvalidArgument);
  EXPECT_THROW(solve_modes(M, K, {Eigen::Index(4), {}, 1e-10}), InvalidArgument);
}

TEST(Modes, FreeFreeHasFlaggedRigidMode) {
  auto [M, K] = examples::free_free_pair(1.0, 2.0, 3.0);
  const Modes modes = solve_modes(M, K);
  ASSERT_EQ(modes.count(), 2);
  EXPECT_TRUE(modes.is_rigid()[0]);
  EXPECT_FALSE(modes.is_rigid()[1]);
  EXPECT_EQ(modes.omega()[0], 0.0);
  // omega^2 = k (1/m1 + 1/m2)
  EXPECT_NEAR(modes.omega()[1], std::sqrt(3.0 * 1.5), 1e-12);
  // Rigid mode: equal displacement of both masses, normalised by the total mass.
  EXPECT_NEAR(modes.shapes()(0, 0), 1.0 / std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(modes.shapes()(1, 0), 1.0 / std::sqrt(3.0), 1e-12);
}

TEST(Modes, BadInputThrowsNamingTheArgument) {
  auto [M, K] = examples::three_dof();
  auto message = [](auto&& f) { return modalcpp_test::invalid_argument_message(f); };
  Eigen::MatrixXd A = M;
  A(0, 1) = 0.5;
  EXPECT_EQ(message([&] { solve_modes(A, K); }).rfind("M:", 0), 0u);
  EXPECT_NE(message([&] { solve_modes(A, K); }).find("symmetric"), std::string::npos);
  Eigen::MatrixXd Mneg = M;
  Mneg(1, 1) = -2.0;
  EXPECT_NE(message([&] { solve_modes(Mneg, K); }).find("positive definite"), std::string::npos);
  EXPECT_EQ(message([&] { solve_modes(M, Eigen::MatrixXd::Identity(2, 2)); }).rfind("K:", 0), 0u);
  EXPECT_EQ(message([&] { solve_modes(Eigen::MatrixXd::Zero(3, 2), K); }).rfind("M:", 0), 0u);
  Eigen::MatrixXd Knan = K;
  Knan(2, 2) = NAN;
  EXPECT_NE(message([&] { solve_modes(M, Knan); }).find("NaN"), std::string::npos);
  Eigen::MatrixXd Kneg = -K;
  EXPECT_NE(message([&] { solve_modes(M, Kneg); }).find("semi-definite"), std::string::npos);
}

// ---------------------------------------------------------------- LAPACK and Eigen paths
namespace {
bool have_lapack() { return build_info().lapack; }

ModeSelection with_solver(ModeSelection s, DenseSolver solver) {
  s.solver = solver;
  return s;
}

// Same modes to round-off: eigenvalues to 1e-12 of the largest, each shape to 1e-9 (both
// signed by the same convention), for well-separated eigenvalues.
void expect_same_modes(const Modes& a, const Modes& b) {
  ASSERT_EQ(a.count(), b.count());
  const double wmax = std::max(a.omega().maxCoeff(), 1.0);
  for (Eigen::Index j = 0; j < a.count(); ++j) {
    EXPECT_NEAR(a.omega()[j] * a.omega()[j], b.omega()[j] * b.omega()[j], 1e-12 * wmax * wmax);
    EXPECT_EQ(a.is_rigid()[j], b.is_rigid()[j]);
    EXPECT_LT((a.shapes().col(j) - b.shapes().col(j)).cwiseAbs().maxCoeff(),
              1e-9 * a.shapes().col(j).cwiseAbs().maxCoeff())
        << "mode " << j;
  }
}

// The M-orthogonal projector onto the span of the shapes, P P^T M: the same for any basis
// of a degenerate eigenspace.
Eigen::MatrixXd projector(const Modes& modes, Eigen::Index first, Eigen::Index count) {
  const Eigen::MatrixXd P = modes.shapes().middleCols(first, count);
  return P * P.transpose() * modes.mass();
}

// A pencil with every eigenvalue double: two copies of a chain, mixed by a congruence.
std::pair<Eigen::MatrixXd, Eigen::MatrixXd> doubled_pair(unsigned seed, bool free_free) {
  const Eigen::Vector4d masses(1.0, 2.0, 1.5, 0.5);
  // Clamped at the left (wall spring 4) or free-free; springs 3, 1, 2 between the masses.
  Eigen::MatrixXd Mc = masses.asDiagonal(), Kc = Eigen::MatrixXd::Zero(4, 4);
  const double between[] = {3.0, 1.0, 2.0};
  for (int i = 0; i < 3; ++i) {
    Kc(i, i) += between[i];
    Kc(i + 1, i + 1) += between[i];
    Kc(i, i + 1) -= between[i];
    Kc(i + 1, i) -= between[i];
  }
  if (!free_free) Kc(0, 0) += 4.0;
  const Eigen::Index c = Mc.rows();
  Eigen::MatrixXd M0 = Eigen::MatrixXd::Zero(2 * c, 2 * c), K0 = M0;
  M0.topLeftCorner(c, c) = M0.bottomRightCorner(c, c) = Mc;
  K0.topLeftCorner(c, c) = K0.bottomRightCorner(c, c) = Kc;
  std::srand(seed);
  const Eigen::MatrixXd T =
      Eigen::MatrixXd::Identity(2 * c, 2 * c) + 0.3 * Eigen::MatrixXd::Random(2 * c, 2 * c);
  Eigen::MatrixXd M = T.transpose() * M0 * T, K = T.transpose() * K0 * T;
  return {0.5 * (M + M.transpose()), 0.5 * (K + K.transpose())};
}
}  // namespace

TEST(ModesLapack, BuildInfoNamesTheDenseSolver) {
  const BuildInfo b = build_info();
  EXPECT_EQ(b.dense_eigensolver, b.lapack ? "lapack dsygvd, dstebz+dstein or dpotrf + lanczos for a band" : "eigen");
  EXPECT_EQ(b.blas, b.lapack);
  // The file serving LAPACK (on Debian: the alternative .../openblas-pthread/liblapack.so.3).
  if (b.lapack) EXPECT_NE(b.lapack_library.find(".so"), std::string::npos) << b.lapack_library;
  if (!b.lapack) EXPECT_EQ(b.lapack_library, "");
  auto [M, K] = examples::three_dof();
  EXPECT_EQ(solve_modes(M, K).solver(), b.lapack ? "lapack dsygvd" : "eigen");
  EXPECT_EQ(solve_modes(M, K, with_solver({}, DenseSolver::eigen)).solver(), "eigen");
  if (!b.lapack) {
    EXPECT_THROW(solve_modes(M, K, with_solver({}, DenseSolver::lapack)), InvalidArgument);
  }
}

TEST(ModesLapack, FullSpectrumAgreesWithEigen) {
  if (!have_lapack()) GTEST_SKIP() << "built without LAPACK";
  for (unsigned seed : {3u, 7u}) {
    auto [M, K] = random_spd_pair(40, seed);
    const Modes lap = solve_modes(M, K, with_solver({}, DenseSolver::lapack));
    const Modes eig = solve_modes(M, K, with_solver({}, DenseSolver::eigen));
    EXPECT_EQ(lap.solver(), "lapack dsygvd");
    expect_same_modes(lap, eig);
    const Eigen::MatrixXd I = lap.shapes().transpose() * M * lap.shapes();
    EXPECT_LT((I - Eigen::MatrixXd::Identity(40, 40)).cwiseAbs().maxCoeff(), 1e-12);
  }
  auto [M3, K3] = examples::three_dof();
  expect_same_modes(solve_modes(M3, K3, with_solver({}, DenseSolver::lapack)),
                    solve_modes(M3, K3, with_solver({}, DenseSolver::eigen)));
}

TEST(ModesLapack, BandByCountAgreesWithEigen) {
  if (!have_lapack()) GTEST_SKIP() << "built without LAPACK";
  auto [M, K] = random_spd_pair(40, 11);
  // 5 and 20 (= n / 2) through the band; 21 through dsygvd, then truncated.
  for (Eigen::Index count : {1, 5, 20, 21}) {
    const ModeSelection s{count, {}, 1e-10};
    const Modes lap = solve_modes(M, K, with_solver(s, DenseSolver::lapack));
    EXPECT_EQ(lap.solver(), count <= 20 ? "lapack dstebz+dstein" : "lapack dsygvd");
    expect_same_modes(lap, solve_modes(M, K, with_solver(s, DenseSolver::eigen)));
    const Eigen::MatrixXd I = lap.shapes().transpose() * M * lap.shapes();
    EXPECT_LT((I - Eigen::MatrixXd::Identity(count, count)).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(ModesLapack, BandByMaxOmegaAgreesWithEigen) {
  if (!have_lapack()) GTEST_SKIP() << "built without LAPACK";
  auto [M, K] = random_spd_pair(40, 5);
  const Modes all = solve_modes(M, K, with_solver({}, DenseSolver::eigen));
  for (Eigen::Index keep : {1, 7, 39, 40}) {
    // Halfway between two natural frequencies (above the largest for 40).
    const double w = keep < 40 ? 0.5 * (all.omega()[keep - 1] + all.omega()[keep])
                               : 2.0 * all.omega()[39];
    const ModeSelection s{{}, w, 1e-10};
    const Modes lap = solve_modes(M, K, with_solver(s, DenseSolver::lapack));
    EXPECT_EQ(lap.solver(), "lapack dstebz+dstein");
    EXPECT_EQ(lap.count(), keep);
    expect_same_modes(lap, solve_modes(M, K, with_solver(s, DenseSolver::eigen)));
  }
  // Below the lowest: the same message from both paths, naming the lowest frequency.
  auto message = [&](DenseSolver solver) {
    try {
      solve_modes(M, K, with_solver({{}, 0.5 * all.omega()[0], 1e-10}, solver));
    } catch (const InvalidArgument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  const std::string lap = message(DenseSolver::lapack), eig = message(DenseSolver::eigen);
  EXPECT_EQ(lap.rfind("max_omega: selects no mode: the lowest natural frequency is ", 0), 0u) << lap;
  EXPECT_EQ(lap.substr(0, 66), eig.substr(0, 66));
}

TEST(ModesLapack, DegenerateEigenspacesAgreeWithEigen) {
  if (!have_lapack()) GTEST_SKIP() << "built without LAPACK";
  for (bool free_free : {false, true}) {
    auto [M, K] = doubled_pair(4, free_free);
    const Modes eig = solve_modes(M, K, with_solver({}, DenseSolver::eigen));
    for (const ModeSelection& s : {ModeSelection{}, ModeSelection{Eigen::Index(4), {}, 1e-10},
                                   ModeSelection{{}, 0.5 * (eig.omega()[3] + eig.omega()[4]), 1e-10}}) {
      const Modes lap = solve_modes(M, K, with_solver(s, DenseSolver::lapack));
      ASSERT_EQ(lap.count(), s.count || s.max_omega ? 4 : 8);
      const double wmax = eig.omega().maxCoeff();
      for (Eigen::Index j = 0; j < lap.count(); ++j) {
        EXPECT_NEAR(lap.omega()[j], eig.omega()[j], 1e-12 * wmax);
        EXPECT_EQ(lap.is_rigid()[j], eig.is_rigid()[j]);
      }
      // Each double eigenvalue: the same eigenspace, an M-orthonormal basis of it.
      for (Eigen::Index j = 0; j < lap.count(); j += 2) {
        EXPECT_LT((projector(lap, j, 2) - projector(eig, j, 2)).cwiseAbs().maxCoeff(), 1e-9)
            << "pair " << j;
      }
      const Eigen::MatrixXd I = lap.shapes().transpose() * M * lap.shapes();
      EXPECT_LT((I - Eigen::MatrixXd::Identity(lap.count(), lap.count())).cwiseAbs().maxCoeff(),
                1e-12);
    }
    // Free-free: two rigid modes (omega exactly 0), flagged.
    EXPECT_EQ(eig.is_rigid().count(), free_free ? 2 : 0);
    if (free_free) {
      EXPECT_EQ(eig.omega()[0], 0.0);
      EXPECT_EQ(eig.omega()[1], 0.0);
    }
  }
}

TEST(ModesLapack, FreeFreeRigidModeThroughTheBand) {
  if (!have_lapack()) GTEST_SKIP() << "built without LAPACK";
  auto [M, K] = examples::free_free_pair(1.0, 2.0, 3.0);
  for (const ModeSelection& s : {ModeSelection{Eigen::Index(1), {}, 1e-10},
                                 ModeSelection{{}, 0.0, 1e-10}, ModeSelection{{}, 3.0, 1e-10}}) {
    const Modes modes = solve_modes(M, K, with_solver(s, DenseSolver::lapack));
    EXPECT_EQ(modes.solver(), "lapack dstebz+dstein");
    ASSERT_EQ(modes.count(), s.max_omega && *s.max_omega == 3.0 ? 2 : 1);
    EXPECT_TRUE(modes.is_rigid()[0]);
    EXPECT_EQ(modes.omega()[0], 0.0);
    EXPECT_NEAR(modes.shapes()(0, 0), 1.0 / std::sqrt(3.0), 1e-12);
    EXPECT_NEAR(modes.shapes()(1, 0), 1.0 / std::sqrt(3.0), 1e-12);
    if (modes.count() == 2) EXPECT_NEAR(modes.omega()[1], std::sqrt(3.0 * 1.5), 1e-12);
  }
}

TEST(ModesLapack, BadMatricesGiveTheSameMessagesOnEveryPath) {
  auto [M, K] = examples::three_dof();
  Eigen::MatrixXd Mneg = M;
  Mneg(1, 1) = -2.0;
  const Eigen::MatrixXd Kneg = -K;
  auto message = [](const Eigen::MatrixXd& m, const Eigen::MatrixXd& k, const ModeSelection& s) {
    try {
      solve_modes(m, k, s);
    } catch (const InvalidArgument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  const std::string not_pd =
      "M: must be positive definite (its Cholesky factorisation failed); check for zero or "
      "negative masses";
  std::vector<DenseSolver> solvers{DenseSolver::eigen};
  if (have_lapack()) solvers.push_back(DenseSolver::lapack);
  for (DenseSolver solver : solvers) {
    for (const ModeSelection& s : {ModeSelection{}, ModeSelection{Eigen::Index(1), {}, 1e-10},
                                   ModeSelection{{}, 2.0, 1e-10}}) {
      EXPECT_EQ(message(Mneg, K, with_solver(s, solver)), not_pd);
      EXPECT_EQ(message(M, Kneg, with_solver(s, solver))
                    .rfind("K: must be positive semi-definite, but the eigenvalue omega^2 = ", 0),
                0u);
    }
  }
}
