#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "modalcpp/core/examples.hpp"
#include "modalcpp/modal/modes.hpp"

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
  auto message = [](auto&& f) {
    try {
      f();
    } catch (const InvalidArgument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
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
