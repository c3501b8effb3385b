#pragma once
/// \file
/// The Hertz contact ellipse of a wheel on a rail from their radii and the load.
#include <limits>

namespace modalcpp {

/// The elliptical Hertz contact of two bodies of the same elastic material.
struct HertzPatch {
  double a = 0.0;             ///< semi-axis along the rail (rolling direction), m
  double b = 0.0;             ///< semi-axis across the rail, m
  double approach = 0.0;      ///< mutual approach delta (m) under the load
  double max_pressure = 0.0;  ///< p0 (Pa)
  double c_h = 0.0;           ///< Hertz constant load / delta^1.5 (N/m^1.5)
};

/// Hertz (1882) as in K. L. Johnson, Contact Mechanics (CUP 1985), 3.4 and 4.2: two
/// bodies of Young's modulus E and Poisson ratio nu each (E* = E / (2 (1 - nu^2))) with
/// relative curvatures A = 1 / (2 R_x) along the rail and B = 1 / (2 R_y) across it,
/// where 1 / R_x = 1 / wheel_radius (the rail is straight along its length) and
/// 1 / R_y = 1 / rail_radius + 1 / wheel_transverse_radius (the rail head's transverse
/// radius and the wheel tread's, infinite for a cylindrical tread). With e the
/// eccentricity of the ellipse (semi-axes p >= q, e^2 = 1 - q^2 / p^2, p along the
/// smaller curvature) and K(e), E(e) the complete elliptic integrals:
///   (larger / smaller curvature) = (E(e) / (1 - e^2) - K(e)) / (K(e) - E(e)),
///   p^3 = 3 W (K(e) - E(e)) / (2 pi E* A_small e^2),  q = p sqrt(1 - e^2),
///   p0 = 3 W / (2 pi p q),  delta = p0 q K(e) / E*.
/// In the circular limit (A = B) p = q = (3 W R / (4 E*))^(1/3), R = 1 / (2 A).
/// Ranges (core/ranges.hpp; InvalidArgument naming the argument, its value and the range):
/// wheel_radius in [0.05, 2] m, rail_radius in [0.01, 100] m, load in [1, 1e6] N,
/// youngs_modulus in [1e9, 1e12] Pa, wheel_transverse_radius >= 0.01 m (may be infinite),
/// 0 <= poisson_ratio < 0.5.
HertzPatch hertz_patch(double wheel_radius, double rail_radius, double load,
                       double youngs_modulus = 2.1e11, double poisson_ratio = 0.3,
                       double wheel_transverse_radius = std::numeric_limits<double>::infinity());

}  // namespace modalcpp
