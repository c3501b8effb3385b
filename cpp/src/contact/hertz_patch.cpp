// The Hertz contact ellipse (see hertz_patch.hpp): the eccentricity by bisection on the
// curvature ratio, then the semi-axes, pressure and approach in closed form.
#include "modalcpp/contact/hertz_patch.hpp"

#include <cmath>
#include <sstream>

#include "modalcpp/core/constants.hpp"
#include "modalcpp/core/ranges.hpp"
#include "modalcpp/core/validation.hpp"

namespace modalcpp {

namespace {
// (E / (1 - e^2) - K) / (K - E) for e^2 = m in (0, 1): increasing from 1 (m -> 0) to inf.
double curvature_ratio(double m) {
  const double e = std::sqrt(m);
  const double K = std::comp_ellint_1(e), E = std::comp_ellint_2(e);
  return (E / (1.0 - m) - K) / (K - E);
}
}  // namespace

HertzPatch hertz_patch(double wheel_radius, double rail_radius, double load, double youngs_modulus,
                       double poisson_ratio, double wheel_transverse_radius) {
  check::in_range("wheel_radius", wheel_radius, ranges::wheel_radius);
  check::in_range("rail_radius", rail_radius, ranges::rail_head_radius);
  check::in_range("load", load, ranges::wheel_load);
  check::in_range("youngs_modulus", youngs_modulus, ranges::youngs_modulus);
  if (!(wheel_transverse_radius >= ranges::rail_head_radius.lo))
    check::fail("wheel_transverse_radius", "must be at least 0.01 m (infinite for a cylindrical tread)");
  if (!(poisson_ratio >= 0.0 && poisson_ratio < 0.5)) {
    std::ostringstream s;
    s << "must be in [0, 0.5), got " << poisson_ratio;
    check::fail("poisson_ratio", s.str());
  }
  const double e_star = youngs_modulus / (2.0 * (1.0 - poisson_ratio * poisson_ratio));
  const double A = 0.5 / wheel_radius;                                           // along
  const double B = 0.5 * (1.0 / rail_radius + 1.0 / wheel_transverse_radius);  // across
  const double small = std::min(A, B), large = std::max(A, B);
  HertzPatch out;
  double p, q, K;
  const double ratio = large / small;
  if (ratio - 1.0 < 1e-12) {  // circular
    p = q = std::cbrt(3.0 * load * (0.5 / small) / (4.0 * e_star));
    K = kPi / 2.0;
  } else {
    double lo = 0.0, hi = 1.0;
    for (int it = 0; it < 200; ++it) {  // bisection on m = e^2 (monotone)
      const double mid = 0.5 * (lo + hi);
      if (mid <= 0.0 || mid >= 1.0) break;
      (curvature_ratio(mid) < ratio ? lo : hi) = mid;
      if (hi - lo < 1e-15) break;
    }
    const double m = 0.5 * (lo + hi), e = std::sqrt(m);
    K = std::comp_ellint_1(e);
    const double E = std::comp_ellint_2(e);
    p = std::cbrt(3.0 * load * (K - E) / (2.0 * kPi * e_star * small * m));
    q = p * std::sqrt(1.0 - m);
  }
  // p lies along the smaller curvature
  out.a = A <= B ? p : q;
  out.b = A <= B ? q : p;
  out.max_pressure = 3.0 * load / (2.0 * kPi * p * q);
  out.approach = out.max_pressure * q * K / e_star;
  out.c_h = load / std::pow(out.approach, 1.5);
  return out;
}

}  // namespace modalcpp
