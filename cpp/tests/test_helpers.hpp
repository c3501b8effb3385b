#pragma once
// Helpers shared by the C++ unit tests.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <complex>
#include <initializer_list>
#include <string>

#include "modalcpp/core/errors.hpp"
#include "modalcpp/impact/impact_result.hpp"
#include "modalcpp/core/constants.hpp"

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
using modalcpp::kPi;
using modalcpp::kTwoPi;

// The message of the InvalidArgument that f() throws, or "no exception".
template <class F>
std::string invalid_argument_message(F&& f) {
  try {
    f();
  } catch (const modalcpp::InvalidArgument& e) {
    return e.what();
  }
  return "no exception";
}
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

// Complex amplitude F of f(t) - mean = Im(F e^{i w t}), by least squares over the
// samples with t >= t0.
inline std::complex<double> fit_harmonic(const modalcpp::ImpactResult& r, double w, double t0) {
  double ss = 0, sc = 0, cc = 0, ys = 0, yc = 0, n = 0, mean = 0;
  for (Eigen::Index i = 0; i < r.time.size(); ++i)
    if (r.time[i] >= t0) {
      mean += r.contact_force[i];
      n += 1;
    }
  mean /= n;
  for (Eigen::Index i = 0; i < r.time.size(); ++i) {
    if (r.time[i] < t0) continue;
    const double s = std::sin(w * r.time[i]), c = std::cos(w * r.time[i]);
    const double y = r.contact_force[i] - mean;
    ss += s * s;
    sc += s * c;
    cc += c * c;
    ys += y * s;
    yc += y * c;
  }
  const double det = ss * cc - sc * sc;
  const double p = (ys * cc - yc * sc) / det;  // coefficient of sin
  const double q = (yc * ss - ys * sc) / det;  // coefficient of cos
  return {p, q};                               // Im((p + i q) e^{iwt}) = p sin + q cos
}

}  // namespace modalcpp_test
