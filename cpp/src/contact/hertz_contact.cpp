// Non-linear Hertzian contact spring (paper Eq. 29).
#include "modalcpp/contact/hertz_contact.hpp"

#include <algorithm>
#include <cmath>

#include "modalcpp/core/ranges.hpp"
#include "modalcpp/core/validation.hpp"

namespace modalcpp {

HertzContact::HertzContact(double c_h) : c_h_(c_h) {
  check::in_range("c_h", c_h, ranges::hertz_constant);
}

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
  // sqrt(u) bounds the root from above (and cbrt(u / a), tighter when a sqrt(u) > 1).
  // Start from the linearised series spring at u, delta ~ u - c f / (1 + c k) with
  // f = c_h u^1.5, k = 1.5 c_h sqrt(u) (within ~1e-3 of the root for c k up to ~1), then
  // Newton kept in the bracket [lo, hi] (bisection if a step leaves it). Quadratic
  // convergence: once a step is below 1e-8 s, the next error is below ~1e-16 s, so that
  // step is the last (2-3 iterations for the wheel/rail range; 6e-16 worst relative
  // error of delta against bisection for c from 1e-13 to 1e-5 m/N, u from 1e-12 to 1e-2 m).
  const double a = c * c_h_;
  const double r = std::sqrt(u);
  double hi = a * r <= 1.0 ? r : std::min(r, std::cbrt(u / a));
  double lo = 0.0;
  const double guess = u * (1.0 - a * r / (1.0 + 1.5 * a * r));
  double s = guess > 0.0 ? std::sqrt(guess) : 0.5 * hi;
  if (!(s < hi)) s = hi;
  // Bounded whatever the input (a NaN or infinite u included): at most
  // kMaxSeriesIterations steps, far more than the 2-3 the converging Newton needs and
  // than the ~60 bisections that take the bracket to round-off.
  constexpr int kMaxSeriesIterations = 100;
  for (int it = 0; it < kMaxSeriesIterations; ++it) {
    const double h = s * s * (1.0 + a * s) - u;
    if (h == 0.0) break;
    if (h > 0.0) {
      hi = s;
    } else {
      lo = s;
    }
    const double step = h / (s * (2.0 + 3.0 * a * s));
    double next = s - step;
    if (std::abs(step) <= 1e-8 * s) {
      s = next;
      break;
    }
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
