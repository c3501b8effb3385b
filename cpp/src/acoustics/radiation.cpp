// Cylinder radiation efficiencies (see radiation.hpp).
#include "modalcpp/acoustics/radiation.hpp"

#include <cmath>
#include <sstream>

#include "modalcpp/core/constants.hpp"
#include "modalcpp/core/ranges.hpp"
#include "modalcpp/core/validation.hpp"

namespace modalcpp::acoustics {

namespace {
double j_n(int n, double x) { return std::cyl_bessel_j(static_cast<double>(n), x); }
double y_n(int n, double x) {
  // Y_{-1} = -Y_1
  if (n < 0) return -std::cyl_neumann(1.0, x);
  return std::cyl_neumann(static_cast<double>(n), x);
}
double jn(int n, double x) { return n < 0 ? -j_n(1, x) : j_n(n, x); }
}  // namespace

Eigen::VectorXd cylinder_radiation_efficiency(const Eigen::VectorXd& kr, int n) {
  if (n < 0 || n > 60) {
    std::ostringstream s;
    s << "must be in [0, 60], got " << n;
    check::fail("n", s.str());
  }
  check::finite("kr", kr);
  Eigen::VectorXd out(kr.size());
  for (Eigen::Index i = 0; i < kr.size(); ++i) {
    const double x = kr[i];
    if (!(x > 0.0)) check::fail("kr", "must be positive");
    check::in_range("kr", x, ranges::helmholtz_number);
    // H_n' = (H_{n-1} - H_{n+1}) / 2, |H'|^2 = J'^2 + Y'^2
    const double jd = 0.5 * (jn(n - 1, x) - jn(n + 1, x));
    const double yd = 0.5 * (y_n(n - 1, x) - y_n(n + 1, x));
    const double h2 = jd * jd + yd * yd;
    // Y_n diverges as kr -> 0: |H'|^2 overflows (or inf - inf is NaN) where the
    // efficiency is below any double; its limit there is 0.
    out[i] = std::isfinite(h2) ? 2.0 / (kPi * x * h2) : 0.0;
  }
  return out;
}

Eigen::VectorXd rail_radiation_ratio(const Eigen::VectorXd& f_hz, double perimeter,
                                     const Air& air) {
  check::in_range("perimeter", perimeter, ranges::radiator_size);
  check::in_range("air.speed_of_sound", air.speed_of_sound, ranges::speed_of_sound);
  check::in_range("air.density", air.density, ranges::air_density);
  check::finite("f_hz", f_hz);
  const double r = perimeter / kTwoPi;
  const Eigen::VectorXd kr = (f_hz.array() * (kTwoPi * r / air.speed_of_sound)).matrix();
  for (Eigen::Index i = 0; i < f_hz.size(); ++i)
    if (!(f_hz[i] > 0.0)) check::fail("f_hz", "must be positive");
  check::in_range("f_hz", f_hz, ranges::acoustic_frequency);
  return (0.5 * cylinder_radiation_efficiency(kr, 1).array()).matrix();
}

}  // namespace modalcpp::acoustics
