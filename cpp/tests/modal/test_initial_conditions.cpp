#include <gtest/gtest.h>

#include <random>

#include "modalcpp/core/examples.hpp"
#include "modalcpp/modal/initial_conditions.hpp"
#include "modalcpp/modal/modes.hpp"

using namespace modalcpp;

TEST(InitialConditions, AllModesReproduceThePhysicalVector) {
  auto [M, K] = examples::three_dof();
  const Modes modes = solve_modes(M, K);
  const Eigen::Vector3d x(0.3, -1.2, 0.7);
  for (auto method : {TransformMethod::mass, TransformMethod::least_squares,
                      TransformMethod::stiffness}) {
    const Eigen::VectorXd y = to_modal(modes, x, method);
    EXPECT_LT((modes.shapes() * y - x).norm(), 1e-12) << to_string(method);
  }
}

TEST(InitialConditions, MassTransformMinimisesBothDistances) {
  auto [M, K] = examples::spring_chain(Eigen::VectorXd::LinSpaced(8, 1.0, 3.0),
                                       Eigen::VectorXd::Constant(9, 2.0));
  const Modes modes = solve_modes(M, K, {Eigen::Index(3), {}, 1e-10});
  std::mt19937 rng(3);
  std::normal_distribution<double> normal;
  Eigen::VectorXd x(8);
  for (auto& v : x) v = normal(rng);
  const Eigen::VectorXd y = to_modal(modes, x, TransformMethod::mass);
  const double dv = mass_distance(modes, x, y), dd = stiffness_distance(modes, x, y);
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::VectorXd e(3);
    for (auto& v : e) v = 1e-3 * normal(rng);
    // Eq. 17: the M-distance grows by exactly |e|^2.
    EXPECT_NEAR(mass_distance(modes, x, y + e), dv + e.squaredNorm(), 1e-12);
    EXPECT_GE(stiffness_distance(modes, x, y + e), dd);
  }
  // The unweighted fit is not the minimiser of the M-distance here.
  const Eigen::VectorXd yls = to_modal(modes, x, TransformMethod::least_squares);
  EXPECT_GT(mass_distance(modes, x, yls), dv);
  // Eq. 24: stiffness and mass transforms agree for flexible modes.
  EXPECT_LT((to_modal(modes, x, TransformMethod::stiffness) - y).norm(), 1e-12 * y.norm());
}

TEST(InitialConditions, StiffnessRefusesRigidModes) {
  auto [M, K] = examples::free_free_pair();
  const Modes modes = solve_modes(M, K);
  const Eigen::Vector2d x(1.0, 0.5);
  EXPECT_NO_THROW(to_modal(modes, x, TransformMethod::mass));
  try {
    to_modal(modes, x, TransformMethod::stiffness);
    FAIL() << "expected InvalidArgument";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("rigid"), std::string::npos);
  }
}

TEST(InitialConditions, WeightedDistanceAndErrors) {
  const Eigen::Matrix2d W = (Eigen::Matrix2d() << 2, 1, 1, 3).finished();
  EXPECT_DOUBLE_EQ(weighted_distance(W, Eigen::Vector2d(1, 2), Eigen::Vector2d(0, 1)), 7.0);
  EXPECT_THROW(weighted_distance(W, Eigen::Vector3d(1, 2, 3), Eigen::Vector2d(0, 1)),
               InvalidArgument);
  EXPECT_THROW(transform_method_from_string("energy"), InvalidArgument);
}
