// Wheel flats: new (closed form), rounded (through the envelope), repeating.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "modalcpp/excitation/excitation.hpp"
#include "modalcpp/core/constants.hpp"

using modalcpp::Excitation;
using modalcpp::kPi;

namespace {

constexpr double R = 0.46;
// r(x) of the CONTINUOUS rounded flat z = -(d/2)(1 - cos(2 pi u / l)), u = xi - x0 in
// [0, l], level elsewhere: dense scan of xi, then golden-section refinement around the
// best sample (the maximiser is an interior local maximum there).
double rounded_brute(double l, double pos, double x) {
  const double d = R - std::sqrt(R * R - l * l / 4.0);
  const double x0 = pos - l / 2, x1 = pos + l / 2;
  if (x <= x0 || x >= x1) return 0.0;
  auto f = [&](double xi) {
    const double z =
        (xi <= x0 || xi >= x1) ? 0.0 : -(d / 2) * (1.0 - std::cos(2.0 * kPi * (xi - x0) / l));
    const double u = x - xi;
    return z + std::sqrt(std::max(0.0, R * R - u * u));
  };
  double best = std::max(f(x0), f(x1));
  const int n = 20000;
  const double dx = l / n;
  int ib = 0;
  double fb = -1e300;
  for (int i = 0; i <= n; ++i) {
    const double v = f(x0 + i * dx);
    if (v > fb) {
      fb = v;
      ib = i;
    }
  }
  double lo = x0 + std::max(0, ib - 1) * dx, hi = x0 + std::min(n, ib + 1) * dx;
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int i = 0; i < 200; ++i) {
    const double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
    if (f(a) < f(b)) {
      lo = a;
    } else {
      hi = b;
    }
  }
  best = std::max({best, fb, f(0.5 * (lo + hi))});
  return R - best;
}

}  // namespace

TEST(ExcitationFlat, NewFlatDepthShapeAndBreakpoint) {
  const double l = 0.05, pos = 1.5;
  const Excitation e = Excitation::wheel_flat(l, pos, false, R);
  const double depth = R - std::sqrt(R * R - l * l / 4);
  EXPECT_NEAR(e.r(pos), depth, 1e-16);
  EXPECT_NEAR(e.r(pos), 0.68e-3, 0.005e-3);  // 0.68 mm
  const double beta = std::asin(l / (2 * R));
  for (int i = -100; i <= 100; ++i) {
    const double s = 1.1 * R * beta * i / 100.0;
    const double expected = std::fabs(s) < R * beta ? R * (1 - std::cos(beta - std::fabs(s) / R)) : 0.0;
    EXPECT_NEAR(e.r(pos + s), expected, 1e-16) << s;
  }
  const std::vector<double> bps = e.breakpoints();
  ASSERT_EQ(bps.size(), 1u);
  EXPECT_EQ(bps[0], pos);
  // Slope jumps from +sin(beta) to -sin(beta) at the middle; smooth at |s| = R beta.
  EXPECT_NEAR(e.slope(pos - 1e-12), std::sin(beta - 1e-12 / R), 1e-15);
  EXPECT_NEAR(e.slope(pos + 1e-12), -std::sin(beta - 1e-12 / R), 1e-15);
  EXPECT_NEAR(e.slope(pos - 1e-12) - e.slope(pos), 2 * std::sin(beta), 1e-11);
  EXPECT_NEAR(e.slope(pos + R * beta - 1e-9), 0.0, 1e-8);
  EXPECT_EQ(e.slope(pos + R * beta + 1e-9), 0.0);
  EXPECT_EQ(e.r(pos - R * beta - 1e-9), 0.0);
}

TEST(ExcitationFlat, RoundedFlatMatchesContinuousEnvelope) {
  for (const double l : {0.03, 0.05, 0.1}) {
    const double pos = 0.7;
    const Excitation e = Excitation::wheel_flat(l, pos, true, R);
    const double d = R - std::sqrt(R * R - l * l / 4);
    double max_err = 0.0;
    for (int i = 0; i <= 400; ++i) {
      const double x = pos - 0.6 * l + 1.2 * l * i / 400.0;
      max_err = std::max(max_err, std::fabs(e.r(x) - rounded_brute(l, pos, x)));
    }
    EXPECT_LT(max_err, 1e-10) << "l = " << l;
    // The flat is more curved (radius ~ 4R/pi^2 at its middle) than the wheel: the wheel
    // bridges the middle, so the depth of r is below the flat's depth d.
    const double depth = e.r(pos);
    EXPECT_NEAR(depth, rounded_brute(l, pos, pos), 1e-10);
    EXPECT_LT(depth, d);
    EXPECT_GT(depth, 0.5 * d);
    // One breakpoint: the contact jumps across the middle (symmetric: a kink at pos).
    const std::vector<double> bps = e.breakpoints();
    ASSERT_EQ(bps.size(), 1u) << "l = " << l;
    EXPECT_NEAR(bps[0], pos, 1e-8);
    EXPECT_GT(e.slope(pos - 1e-7) - e.slope(pos + 1e-7), 0.01);
  }
}

TEST(ExcitationFlat, RepeatingFlatIsPeriodic) {
  const double l = 0.05, pos = 0.3, P = 2 * kPi * R;
  for (const bool rounded : {false, true}) {
    const Excitation one = Excitation::wheel_flat(l, pos, rounded, R, false);
    const Excitation rep = Excitation::wheel_flat(l, pos, rounded, R, true);
    for (int k = -3; k <= 7; ++k) {
      for (int i = 0; i <= 50; ++i) {
        const double s = -0.04 + 0.08 * i / 50.0;
        EXPECT_NEAR(rep.r(pos + s + k * P), one.r(pos + s), 1e-14);
        EXPECT_NEAR(rep.slope(pos + s + 0.001 + k * P), one.slope(pos + s + 0.001), 1e-11);
      }
      EXPECT_EQ(rep.r(pos + P / 2 + k * P), 0.0);  // level between flats
    }
    // breakpoints(): the occurrence at `position` only; the window lists every one.
    const std::vector<double> b0 = rep.breakpoints();
    ASSERT_EQ(b0.size(), 1u);
    EXPECT_NEAR(b0[0], pos, 1e-8);
    const std::vector<double> bw = rep.breakpoints(pos - 0.1, pos + 5 * P + 0.1);
    ASSERT_EQ(bw.size(), 6u);
    for (int k = 0; k < 6; ++k) EXPECT_NEAR(bw[k], pos + k * P, 1e-8 + 1e-14 * k * P);
    EXPECT_TRUE(rep.breakpoints(pos + 0.1, pos + P - 0.1).empty());
    EXPECT_EQ(rep.breakpoints(pos - 2 * P - 0.1, pos + 1e-6).size(), 3u);
  }
}
