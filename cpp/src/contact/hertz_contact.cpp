// Non-linear Hertzian contact spring (paper Eq. 29).
#include "modalcpp/contact/hertz_contact.hpp"

#include <algorithm>
#include <cmath>

#include "modalcpp/core/validation.hpp"

namespace modalcpp {

HertzContact::HertzContact(double c_h) : c_h_(c_h) { check::positive("c_h", c_h); }

Eigen::VectorXd HertzContact::force(const Eigen::Ref<const Eigen::VectorXd>& delta) const {
  return delta.unaryExpr([this](double d) { return force(d); });
}

Eigen::VectorXd HertzContact::stiffness(const Eigen::Ref<const Eigen::VectorXd>& delta) const {
  return delta.unaryExpr([this](double d) { return stiffness(d); });
}

double HertzContact::series_force_solve(double u, double c, double* delta) const {
  if (!(u > 0.0)) {  // out of contact (or NaN: propagate it)
    if (delta != nullptr) *delta = u;
    return u <= 0.0 ? 0.0 : u;
  }
  // h(s) = s^2 + a s^3 - u, a = c c_h: increasing and convex on s >= 0, h(0) = -u < 0.
  // Both sqrt(u) and cbrt(u / a) bound the root from above; Newton from above on a convex
  // increasing function decreases monotonically to the root. The bracket [lo, hi] guards
  // against round-off (a step leaving it is replaced by bisection).
  const double a = c * c_h_;
  double hi = std::min(std::sqrt(u), std::cbrt(u / a));
  double lo = 0.0;
  double s = hi;
  for (int it = 0; it < 100; ++it) {
    const double h = s * s * (1.0 + a * s) - u;
    if (h == 0.0) break;
    if (h > 0.0) {
      hi = s;
    } else {
      lo = s;
    }
    const double step = h / (s * (2.0 + 3.0 * a * s));
    if (std::abs(step) <= 4e-16 * s) {
      s -= step;
      break;
    }
    double next = s - step;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    s = next;
    if (hi - lo <= 4e-16 * hi) break;
  }
  const double d = s * s;
  if (delta != nullptr) *delta = d;
  return c_h_ * d * s;
}

double HertzContact::static_compression(double load) const {
  check::non_negative("load", load);
  return std::cbrt((load / c_h_) * (load / c_h_));
}

double HertzContact::linear_stiffness(double load) const {
  check::non_negative("load", load);
  return 1.5 * std::pow(c_h_, 2.0 / 3.0) * std::cbrt(load);
}

}  // namespace modalcpp
