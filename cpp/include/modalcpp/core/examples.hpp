#pragma once
// Small systems from the paper and for tests.
#include <Eigen/Core>
#include <utility>

namespace modalcpp::examples {

/// A chain of masses joined by springs: spring k[0] ties mass 0 to the left wall, spring
/// k[i] joins masses i-1 and i, and spring k[n] (if k has n + 1 entries) ties the last
/// mass to the right wall. With n entries in k the right end is free.
/// Returns (M, K).
std::pair<Eigen::MatrixXd, Eigen::MatrixXd> spring_chain(const Eigen::VectorXd& masses,
                                                         const Eigen::VectorXd& springs);

/// The paper's Example 1: m1 = m3 = 1 kg, m2 = 2 kg, k1 = k4 = 1 N/m, k2 = k3 = 2 N/m,
/// fixed at both ends. Natural frequencies 0.66, 1.73, 2.14 rad/s.
std::pair<Eigen::MatrixXd, Eigen::MatrixXd> three_dof();

/// Two masses joined by one spring, free-free: one rigid-body mode.
std::pair<Eigen::MatrixXd, Eigen::MatrixXd> free_free_pair(double m1 = 1.0, double m2 = 2.0,
                                                           double k = 3.0);

}  // namespace modalcpp::examples
