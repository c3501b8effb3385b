// Rail joints (dipped, step, gap) as rail profiles through the exact circle envelope.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "excitation/terms.hpp"
#include "modalcpp/core/ranges.hpp"
#include "modalcpp/core/validation.hpp"
#include "modalcpp/excitation/excitation.hpp"

namespace modalcpp {
namespace {

// Chord sag allowed when sampling a curved profile (m). The envelope of the sampled
// profile is within this of the envelope of the continuous one (h is 1-Lipschitz in
// the sup norm of z), far below the 1e-9 m asked for.
constexpr double kSagTolerance = 1e-11;
constexpr double kMaxSamplesPerFlank = 200000.0;

void check_radius(double wheel_radius) {
  check::in_range("wheel_radius", wheel_radius, ranges::wheel_radius);
}

void check_dipped_joint(double total_angle, double half_length, double position,
                        JointShape shape) {
  check::in_range("total_angle", total_angle, ranges::dip_angle);
  check::in_range("half_length", half_length, ranges::dip_half_length);
  check::in_range("position", position, ranges::position);
  if (shape != JointShape::parabolic && shape != JointShape::straight) {
    check::fail("shape", "must be JointShape::parabolic or JointShape::straight");
  }
}

// The dip's depth at the joint (m): total_angle L / 4 (parabolic), total_angle L / 2
// (straight), so that the rail slope changes by total_angle across the joint.
double dip_depth(double total_angle, double half_length, JointShape shape) {
  return total_angle * half_length / (shape == JointShape::parabolic ? 4.0 : 2.0);
}

// z at u = 1 - |x - x_j| / L in [0, 1] (u = 1 at the joint): -d u^2 or -d u.
double dip_surface(double depth, JointShape shape, double u) {
  return -depth * (shape == JointShape::parabolic ? u * u : u);
}

}  // namespace

Eigen::VectorXd Excitation::dipped_joint_surface(double total_angle, double half_length,
                                                 double position, JointShape shape,
                                                 const Eigen::VectorXd& x) {
  check_dipped_joint(total_angle, half_length, position, shape);
  check::finite("x", x);
  const double d = dip_depth(total_angle, half_length, shape);
  Eigen::VectorXd z(x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double u = std::max(0.0, 1.0 - std::abs(x[i] - position) / half_length);
    z[i] = dip_surface(d, shape, u);
  }
  return z;
}

Excitation Excitation::dipped_joint(double total_angle, double half_length, double position,
                                    JointShape shape, double wheel_radius) {
  check_dipped_joint(total_angle, half_length, position, shape);
  check_radius(wheel_radius);
  // Built around x = 0 and placed at `position` (local coordinates, see PiecewiseTerm).
  const double L = half_length, xj = 0.0;
  const double d = dip_depth(total_angle, half_length, shape);
  std::vector<double> x, z;
  double min_jump = 0.0;  // slope jumps reported as breakpoints (see below)
  if (shape == JointShape::straight) {
    x = {xj - L, xj, xj + L};
    z = {0.0, dip_surface(d, shape, 1.0), 0.0};
  } else {
    // z = -d (1 - |x - xj|/L)^2 has curvature 2d/L^2 = total_angle / (2L): n uniform
    // chords per flank keep the sag kappa (L/n)^2 / 8 below kSagTolerance.
    const double kappa = total_angle / (2.0 * L);
    const double n_needed = L * std::sqrt(kappa / (8.0 * kSagTolerance));
    const long n =
        static_cast<long>(std::ceil(std::min(std::max(n_needed, 16.0), kMaxSamplesPerFlank)));
    x.reserve(static_cast<std::size_t>(2 * n + 1));
    z.reserve(static_cast<std::size_t>(2 * n + 1));
    for (long i = 0; i <= n; ++i) {  // left flank, up to the bottom at xj
      const double u = static_cast<double>(i) / static_cast<double>(n);
      x.push_back(i == n ? xj : xj - L * (1.0 - u));
      z.push_back(dip_surface(d, shape, u));
    }
    for (long i = 1; i <= n; ++i) {  // right flank
      const double u = static_cast<double>(i) / static_cast<double>(n);
      const double w = 1.0 - u;
      x.push_back(i == n ? xj + L : xj + L * u);
      z.push_back(dip_surface(d, shape, w));
    }
    // The chords of the sampled parabola turn by kappa L / n at each vertex: sampling
    // artefacts, not kinks of the joint. Report only larger slope jumps.
    min_jump = 4.0 * kappa * L / static_cast<double>(n);
  }
  Excitation e;
  e.terms_.push_back(
      excitation_detail::rail_profile_envelope(x, z, wheel_radius, min_jump, position));
  return e;
}

Excitation Excitation::step_joint(double height, double position, double wheel_radius) {
  check::finite("height", height);
  check::in_range("position", position, ranges::position);
  check_radius(wheel_radius);
  check::in_range("height", height, ranges::step_height);
  if (!(std::fabs(height) < wheel_radius)) {
    std::ostringstream s;
    s << "must be smaller in magnitude than wheel_radius (" << wheel_radius << "), got "
      << height << "; the wheel cannot roll over such a step";
    check::fail("height", s.str());
  }
  // A vertical wall at `position` (allowed inside the envelope builder), built at 0.
  const std::vector<double> x = {0.0, 0.0};
  const std::vector<double> z = {0.0, height};
  Excitation e;
  if (height != 0.0) {
    e.terms_.push_back(
        excitation_detail::rail_profile_envelope(x, z, wheel_radius, 0.0, position));
  }
  return e;
}

Excitation Excitation::gap_joint(double width, double position, double wheel_radius) {
  check::in_range("position", position, ranges::position);
  check_radius(wheel_radius);
  check::in_range("width", width,
                  PhysicalRange{ranges::kMinFeatureLength, wheel_radius, "m",
                                "a gap's width: 0.1 mm to the wheel radius; the wheel would "
                                "fall into a wider opening"});
  // Walls down to 10 R: the wheel (reaching R - sqrt(R^2 - width^2/4) < R below the
  // rail top) never touches the bottom.
  const double xl = -0.5 * width, xr = 0.5 * width;  // built at 0, placed at position
  const double deep = -10.0 * wheel_radius;
  const std::vector<double> x = {xl, xl, xr, xr};
  const std::vector<double> z = {0.0, deep, deep, 0.0};
  Excitation e;
  e.terms_.push_back(
      excitation_detail::rail_profile_envelope(x, z, wheel_radius, 0.0, position));
  return e;
}

}  // namespace modalcpp
