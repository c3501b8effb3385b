// Rail joints (dipped, step, gap) as rail profiles through the exact circle envelope.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "excitation/terms.hpp"
#include "modalcpp/core/validation.hpp"
#include "modalcpp/excitation/excitation.hpp"

namespace modalcpp {
namespace {

// Chord sag allowed when sampling a curved profile (m). The envelope of the sampled
// profile is within this of the envelope of the continuous one (h is 1-Lipschitz in
// the sup norm of z), far below the 1e-9 m asked for.
constexpr double kSagTolerance = 1e-11;
constexpr double kMaxSamplesPerFlank = 200000.0;

void check_radius(double wheel_radius) { check::positive("wheel_radius", wheel_radius); }

}  // namespace

Excitation Excitation::dipped_joint(double total_angle, double half_length, double position,
                                    JointShape shape, double wheel_radius) {
  check::non_negative("total_angle", total_angle);
  check::positive("half_length", half_length);
  check::finite("position", position);
  if (shape != JointShape::parabolic && shape != JointShape::straight) {
    check::fail("shape", "must be JointShape::parabolic or JointShape::straight");
  }
  check_radius(wheel_radius);
  const double L = half_length, xj = position;
  std::vector<double> x, z;
  double min_jump = 0.0;  // slope jumps reported as breakpoints (see below)
  if (shape == JointShape::straight) {
    const double d = total_angle * L / 2.0;
    x = {xj - L, xj, xj + L};
    z = {0.0, -d, 0.0};
  } else {
    // z = -d (1 - |x - xj|/L)^2 has curvature 2d/L^2 = total_angle / (2L): n uniform
    // chords per flank keep the sag kappa (L/n)^2 / 8 below kSagTolerance.
    const double d = total_angle * L / 4.0;
    const double kappa = total_angle / (2.0 * L);
    const double n_needed = L * std::sqrt(kappa / (8.0 * kSagTolerance));
    const long n =
        static_cast<long>(std::ceil(std::min(std::max(n_needed, 16.0), kMaxSamplesPerFlank)));
    x.reserve(static_cast<std::size_t>(2 * n + 1));
    z.reserve(static_cast<std::size_t>(2 * n + 1));
    for (long i = 0; i <= n; ++i) {  // left flank, up to the bottom at xj
      const double u = static_cast<double>(i) / static_cast<double>(n);
      x.push_back(i == n ? xj : xj - L * (1.0 - u));
      z.push_back(-d * u * u);
    }
    for (long i = 1; i <= n; ++i) {  // right flank
      const double u = static_cast<double>(i) / static_cast<double>(n);
      const double w = 1.0 - u;
      x.push_back(i == n ? xj + L : xj + L * u);
      z.push_back(-d * w * w);
    }
    // The chords of the sampled parabola turn by kappa L / n at each vertex: sampling
    // artefacts, not kinks of the joint. Report only larger slope jumps.
    min_jump = 4.0 * kappa * L / static_cast<double>(n);
  }
  Excitation e;
  e.terms_.push_back(excitation_detail::rail_profile_envelope(x, z, wheel_radius, min_jump));
  return e;
}

Excitation Excitation::step_joint(double height, double position, double wheel_radius) {
  check::finite("height", height);
  check::finite("position", position);
  check_radius(wheel_radius);
  if (!(std::fabs(height) < wheel_radius)) {
    std::ostringstream s;
    s << "must be smaller in magnitude than wheel_radius (" << wheel_radius << "), got "
      << height << "; the wheel cannot roll over such a step";
    check::fail("height", s.str());
  }
  // A vertical wall at `position` (allowed inside the envelope builder).
  const std::vector<double> x = {position, position};
  const std::vector<double> z = {0.0, height};
  Excitation e;
  if (height != 0.0) {
    e.terms_.push_back(excitation_detail::rail_profile_envelope(x, z, wheel_radius));
  }
  return e;
}

Excitation Excitation::gap_joint(double width, double position, double wheel_radius) {
  check::positive("width", width);
  check::finite("position", position);
  check_radius(wheel_radius);
  if (!(width < 2.0 * wheel_radius)) {
    std::ostringstream s;
    s << "must be smaller than the wheel diameter 2 * wheel_radius = "
      << 2.0 * wheel_radius << ", got " << width << "; the wheel would fall in";
    check::fail("width", s.str());
  }
  // Walls down to 10 R: the wheel (reaching R - sqrt(R^2 - width^2/4) < R below the
  // rail top) never touches the bottom.
  const double xl = position - 0.5 * width, xr = position + 0.5 * width;
  const double deep = -10.0 * wheel_radius;
  const std::vector<double> x = {xl, xl, xr, xr};
  const std::vector<double> z = {0.0, deep, deep, 0.0};
  Excitation e;
  e.terms_.push_back(excitation_detail::rail_profile_envelope(x, z, wheel_radius));
  return e;
}

}  // namespace modalcpp
