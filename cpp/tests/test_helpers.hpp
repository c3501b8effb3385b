#pragma once
// Helpers shared by the C++ unit tests.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <initializer_list>
#include <string>

#include "modalcpp/errors.hpp"

// Expects modalcpp::InvalidArgument whose message starts with `name` followed by ':'.
#define EXPECT_INVALID(statement, name)                                              \
  do {                                                                               \
    try {                                                                            \
      statement;                                                                     \
      ADD_FAILURE() << "no InvalidArgument from: " #statement;                       \
    } catch (const modalcpp::InvalidArgument& e) {                                   \
      EXPECT_EQ(std::string(e.what()).rfind(std::string(name) + ":", 0), 0u)         \
          << "message '" << e.what() << "' does not start with '" << name << ":'";   \
    }                                                                                \
  } while (0)

namespace modalcpp_test {

constexpr double kTwoPi = 6.283185307179586476925286766559;

inline Eigen::VectorXd vec(std::initializer_list<double> v) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double x : v) out[i++] = x;
  return out;
}

// n points from f0 to f1, equally spaced in log.
inline Eigen::VectorXd logspace(double f0, double f1, int n) {
  Eigen::VectorXd f(n);
  for (int i = 0; i < n; ++i) f[i] = f0 * std::pow(f1 / f0, i / (n - 1.0));
  return f;
}

}  // namespace modalcpp_test
