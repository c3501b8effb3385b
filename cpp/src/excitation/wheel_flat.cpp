// Wheel flats: the new (chord) flat in closed form, the rounded flat through the
// envelope, and their repetition every wheel circumference.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "excitation/terms.hpp"
#include "modalcpp/core/ranges.hpp"
#include "modalcpp/core/validation.hpp"
#include "modalcpp/excitation/excitation.hpp"

namespace modalcpp {
namespace excitation_detail {

NewFlatTerm::NewFlatTerm(double length, double position, double wheel_radius)
    : radius_(wheel_radius),
      beta_(std::asin(std::min(1.0, length / (2.0 * wheel_radius)))),
      position_(position),
      half_span_(wheel_radius * beta_) {}

double NewFlatTerm::eval(double x, std::size_t& /*hint*/, double& slope) const {
  const double s = x - position_;
  const double a = std::fabs(s);
  if (!(a < half_span_)) {
    slope = 0.0;
    return 0.0;
  }
  // The centre pivots about the flat's corner: r = R (1 - cos(phi)), phi = beta - |s|/R.
  const double phi = beta_ - a / radius_;
  const double sh = std::sin(0.5 * phi);
  slope = (s < 0.0 ? 1.0 : -1.0) * std::sin(phi);  // right-continuous at s = 0
  return 2.0 * radius_ * sh * sh;
}

void NewFlatTerm::append_breakpoints(std::vector<double>& out) const {
  if (half_span_ > 0.0) out.push_back(position_);
}

}  // namespace excitation_detail

Excitation Excitation::wheel_flat(double length, double position, bool rounded,
                                  double wheel_radius, bool repeat) {
  check::finite("length", length);
  check::in_range("position", position, ranges::position);
  check::in_range("wheel_radius", wheel_radius, ranges::wheel_radius);
  const double R = wheel_radius;
  check::in_range("length", length,
                  PhysicalRange{ranges::kMinFeatureLength, R, "m",
                                "a wheel flat's chord: 0.1 mm to the wheel radius; the "
                                "chord can never reach the diameter"});
  // Built around 0 (local coordinates), then placed at `position`: directly (the new
  // flat's own offset, the rounded flat's envelope origin) or by the periodic term.
  const double at = repeat ? 0.0 : position;
  excitation_detail::TermPtr term;
  if (!rounded) {
    term = std::make_shared<const excitation_detail::NewFlatTerm>(length, at, R);
  } else {
    // z = -(d/2)(1 - cos(2 pi u / l)), 0 <= u <= l, d the depth of a new flat of the
    // same chord. Maximum curvature (d/2)(2 pi / l)^2: uniform chords with sag below
    // 1e-11 m (the envelope is then within 1e-11 m of the continuous one).
    const double d = R - std::sqrt((R - 0.5 * length) * (R + 0.5 * length));
    const double k = 2.0 * kPi / length;
    const double kappa = 0.5 * d * k * k;
    const double n_needed = length * std::sqrt(kappa / (8.0 * 1e-11));
    const long n = static_cast<long>(std::ceil(std::min(std::max(n_needed, 64.0), 400000.0)));
    std::vector<double> x(static_cast<std::size_t>(n + 1)), z(x.size());
    const double x0 = -0.5 * length;
    for (long i = 0; i <= n; ++i) {
      const double u = length * static_cast<double>(i) / static_cast<double>(n);
      x[static_cast<std::size_t>(i)] = x0 + u;
      const double sh = std::sin(0.5 * k * u);  // (1 - cos a)/2 = sin^2(a/2)
      z[static_cast<std::size_t>(i)] = -d * sh * sh;
    }
    x.back() = 0.5 * length;
    z.front() = 0.0;
    z.back() = 0.0;
    // Only kinks of the continuous shape's envelope (the contact jumping across the
    // middle, where the flat is more curved than the wheel) are breakpoints, not the
    // slope steps kappa * dx between chords of the sampled cosine.
    const double min_jump = 4.0 * kappa * (length / static_cast<double>(n));
    term = excitation_detail::rail_profile_envelope(x, z, R, min_jump, at);
  }
  if (repeat) {
    term = std::make_shared<const excitation_detail::PeriodicTerm>(
        term, position, 2.0 * kPi * R);
  }
  Excitation e;
  e.terms_.push_back(term);
  return e;
}

}  // namespace modalcpp
