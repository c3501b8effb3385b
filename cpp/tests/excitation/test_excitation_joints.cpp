// Rail joints: closed forms (straight V, step, gap) and the parabolic dipped joint
// against the continuous-profile envelope.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include "modalcpp/excitation/excitation.hpp"
#include "test_helpers.hpp"

using modalcpp::Excitation;
using modalcpp::JointShape;
using modalcpp_test::vec;

namespace {

constexpr double R = 0.46;

// max over xi in [a, b] of f(xi), f concave: golden-section search.
double concave_max(const std::function<double(double)>& f, double a, double b) {
  if (a > b) return -1e300;
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double lo = a, hi = b;
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  double f1 = f(x1), f2 = f(x2);
  for (int i = 0; i < 200 && hi - lo > 0.0; ++i) {
    if (f1 < f2) {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + g * (hi - lo);
      f2 = f(x2);
    } else {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - g * (hi - lo);
      f1 = f(x1);
    }
  }
  return std::max({f(a), f(b), f1, f2});
}

// r(x) of the CONTINUOUS parabolic dipped joint z = -d (1 - |xi - xj|/L)^2: on each flank
// z is concave, so is z + sqrt(R^2 - (x - xi)^2); the level rail outside contributes the
// nearest point.
double parabolic_brute(double angle, double L, double xj, double x) {
  const double d = angle * L / 4.0;
  auto circle = [x](double xi) {
    const double u = x - xi;
    return std::sqrt(std::max(0.0, R * R - u * u));
  };
  auto z = [=](double xi) {
    const double w = 1.0 - std::fabs(xi - xj) / L;
    return -d * w * w;
  };
  auto f = [&](double xi) { return z(xi) + circle(xi); };
  double h = -1e300;
  const double a = x - R, b = x + R;
  if (a <= xj - L) h = std::max(h, circle(std::min(x, xj - L)));
  if (b >= xj + L) h = std::max(h, circle(std::max(x, xj + L)));
  h = std::max(h, concave_max(f, std::max(a, xj - L), std::min(b, xj)));
  h = std::max(h, concave_max(f, std::max(a, xj), std::min(b, xj + L)));
  return R - h;
}

}  // namespace

TEST(ExcitationJoints, StraightVClosedForm) {
  const double angle = 0.02, L = 0.5, xj = 3.0;
  const Excitation e = Excitation::dipped_joint(angle, L, xj, JointShape::straight, R);
  const double m = angle / 2.0;  // flank slope d / L
  const double d = angle * L / 2.0;
  const double sin_phi = m / std::sqrt(1.0 + m * m);
  const double offset = R * std::sqrt(1.0 + m * m);  // R / cos(phi)
  const double xa = xj - L, xc = xj + L;
  auto expected = [&](double x) {
    if (x <= xa || x >= xc) return 0.0;
    const double u = x < xj ? x - xa : xc - x;  // distance from the nearer outer corner
    if (u <= R * sin_phi) return R - std::sqrt(R * R - u * u);  // arc around the corner
    const double flank_z = -m * u;                                // flank under the wheel
    return R - (flank_z + offset);                                // offset line
  };
  for (int i = 0; i <= 4000; ++i) {
    const double x = xa - 0.2 + (2.0 * L + 0.4) * i / 4000.0;
    EXPECT_NEAR(e.r(x), expected(x), 1e-15) << "x = " << x;
  }
  // Bottom: the offset lines meet at xj, r = d - R (1/cos(phi) - 1).
  EXPECT_NEAR(e.r(xj), d - (offset - R), 1e-15);
  // Exactly one breakpoint, at the bottom; the arcs join tangentially.
  const std::vector<double> bps = e.breakpoints();
  ASSERT_EQ(bps.size(), 1u);
  EXPECT_NEAR(bps[0], xj, 1e-14);
  // The slope of r jumps from +m to -m: by 2 tan(phi) = total_angle exactly.
  EXPECT_NEAR(e.slope(xj - 1e-9), m, 1e-13);
  EXPECT_NEAR(e.slope(xj + 1e-9), -m, 1e-13);
  EXPECT_NEAR(e.slope(xj - 1e-9) - e.slope(xj + 1e-9), angle, 1e-13);
  // Tangential at the corner arcs: slope continuous there.
  const double xt = xa + R * sin_phi;
  EXPECT_NEAR(e.slope(xt - 1e-10), e.slope(xt + 1e-10), 1e-9);
  EXPECT_NEAR(e.slope(xa + 1e-10), 0.0, 1e-9);
}

TEST(ExcitationJoints, ParabolicMatchesContinuousEnvelope) {
  for (const double angle : {0.01, 0.02, 0.03}) {
    const double L = 0.5, xj = 1.0;
    const Excitation e = Excitation::dipped_joint(angle, L, xj, JointShape::parabolic, R);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> ux(xj - L - 0.6, xj + L + 0.6);
    double max_err = 0.0;
    for (int i = 0; i < 1500; ++i) {
      const double x = i < 50 ? xj + (i - 25) * 1e-4 : ux(rng);
      max_err = std::max(max_err, std::fabs(e.r(x) - parabolic_brute(angle, L, xj, x)));
    }
    EXPECT_LT(max_err, 1e-10) << "angle " << angle;
  }
}

TEST(ExcitationJoints, ParabolicBottomDepthBreakpointAndSlopeJump) {
  const double angle = 0.02, L = 0.5, xj = 1.0;
  const double d = angle * L / 4.0;
  const Excitation e = Excitation::dipped_joint(angle, L, xj, JointShape::parabolic, R);
  // At xj the wheel touches both flanks at xj -+ u*, where g(u) = -d (1 - u/L)^2 +
  // sqrt(R^2 - u^2) is stationary: g'(u) = 2d/L (1 - u/L) - u / sqrt(R^2 - u^2) = 0.
  auto dg = [&](double u) { return 2.0 * d / L * (1.0 - u / L) - u / std::sqrt(R * R - u * u); };
  double lo = 0.0, hi = L;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (dg(mid) > 0.0 ? lo : hi) = mid;
  }
  const double u = 0.5 * (lo + hi);
  const double w = 1.0 - u / L;
  const double r_bottom = R - (-d * w * w + std::sqrt(R * R - u * u));
  EXPECT_NEAR(e.r(xj), r_bottom, 1e-10);
  EXPECT_LT(e.r(xj), d);  // the wheel does not reach the bottom of the dip
  // Exactly one breakpoint, at the bottom.
  const std::vector<double> bps = e.breakpoints();
  ASSERT_EQ(bps.size(), 1u);
  EXPECT_NEAR(bps[0], xj, 1e-12);
  // Slope jump: from +z'(contact) to -z'(contact), z' = 2d/L (1 - u*/L). The sampled
  // profile's chord slope differs from the tangent by at most kappa dx / 2 per side
  // (kappa = total_angle / 2L, dx = L / 7906 here): 1.3e-6 in all.
  const double jump_exact = 2.0 * (2.0 * d / L) * w;
  const double jump = e.slope(xj - 1e-12) - e.slope(xj + 1e-12);
  EXPECT_NEAR(jump, jump_exact, 1.3e-6);
  EXPECT_NEAR(jump, angle, 0.02 * angle);  // close to the total angle
  // Smooth elsewhere: the slope varies continuously across the outer ends xj -+ L (at
  // most by 2 delta / R over [x - delta, x + delta], the curvature of the wheel).
  for (const double x : {xj - L, xj + L}) {
    EXPECT_LE(std::fabs(e.slope(x - 1e-10) - e.slope(x + 1e-10)), 2e-10 / R * 1.001);
  }
  EXPECT_EQ(e.r(xj - L - R - 1e-9), 0.0);
  EXPECT_EQ(e.r(xj + L + R + 1e-9), 0.0);
}

TEST(ExcitationJoints, DippedJointSurfaceIsTheProfileUnderTheTrajectory) {
  const double angle = 0.02, L = 0.5, xj = 1.0;
  for (const JointShape shape : {JointShape::parabolic, JointShape::straight}) {
    const double d = angle * L / (shape == JointShape::parabolic ? 4.0 : 2.0);
    const Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(4001, xj - 2.0 * L, xj + 2.0 * L);
    const Eigen::VectorXd z = Excitation::dipped_joint_surface(angle, L, xj, shape, x);
    const Excitation e = Excitation::dipped_joint(angle, L, xj, shape, R);
    for (Eigen::Index i = 0; i < x.size(); ++i) {
      const double u = std::max(0.0, 1.0 - std::abs(x[i] - xj) / L);
      const double want = -d * (shape == JointShape::parabolic ? u * u : u);
      EXPECT_NEAR(z[i], want, 1e-18) << x[i];
      // The wheel centre never goes below the surface: r(x) <= -z(x).
      EXPECT_LE(e.r(x[i]), -z[i] + 1e-10) << x[i];
    }
    // The rail slope changes by the total angle across the joint.
    const Eigen::VectorXd near =
        Excitation::dipped_joint_surface(angle, L, xj, shape, vec({xj - 1e-7, xj, xj + 1e-7}));
    const double jump = (near[2] - near[1]) / 1e-7 - (near[1] - near[0]) / 1e-7;
    EXPECT_NEAR(jump, angle, 1e-6);
    EXPECT_NEAR(near[1], -d, 1e-18);
  }
  EXPECT_INVALID(Excitation::dipped_joint_surface(-0.01, L, xj, JointShape::parabolic, vec({0.0})),
                 "total_angle");
  EXPECT_INVALID(
      Excitation::dipped_joint_surface(angle, L, xj, JointShape::parabolic, vec({std::nan("")})),
      "x");
}

TEST(ExcitationJoints, StepUpFollowsArcAroundCorner) {
  const double H = 0.005, xp = 2.0;
  const Excitation e = Excitation::step_joint(H, xp, R);
  const double x_kink = xp - std::sqrt(R * R - (R - H) * (R - H));
  for (int i = 0; i <= 1000; ++i) {
    const double x = x_kink + (xp - x_kink) * i / 1000.0;
    const double u = x - xp;
    EXPECT_NEAR(e.r(x), R - (H + std::sqrt(R * R - u * u)), 1e-15) << x;
  }
  EXPECT_EQ(e.r(x_kink - 1e-6), 0.0);
  EXPECT_NEAR(e.r(xp + 1e-3), -H, 1e-16);
  EXPECT_NEAR(e.r(xp + 10.0), -H, 1e-16);
  const std::vector<double> bps = e.breakpoints();
  ASSERT_EQ(bps.size(), 1u);
  EXPECT_NEAR(bps[0], x_kink, 1e-14);
  // Arc slope at the kink: (x - xp)/sqrt(R^2 - (x - xp)^2) < 0 (r decreases: centre rises).
  const double uk = x_kink - xp;
  EXPECT_NEAR(e.slope(x_kink + 1e-12), uk / std::sqrt(R * R - uk * uk), 1e-9);
  EXPECT_EQ(e.slope(x_kink - 1e-9), 0.0);
  EXPECT_NEAR(e.slope(xp - 1e-9), 0.0, 1e-8);  // tangential onto the upper level
}

TEST(ExcitationJoints, StepDownLandsWithKink) {
  const double H = -0.004, xp = 2.0;
  const Excitation e = Excitation::step_joint(H, xp, R);
  const double x_land = xp + std::sqrt(R * R - (R + H) * (R + H));
  EXPECT_EQ(e.r(xp - 0.1), 0.0);
  for (int i = 0; i <= 1000; ++i) {
    const double x = xp + (x_land - xp) * i / 1000.0;
    const double u = x - xp;
    EXPECT_NEAR(e.r(x), R - std::sqrt(R * R - u * u), 1e-15) << x;
  }
  EXPECT_NEAR(e.r(x_land + 1e-3), -H, 1e-16);
  const std::vector<double> bps = e.breakpoints();
  ASSERT_EQ(bps.size(), 1u);
  EXPECT_NEAR(bps[0], x_land, 1e-14);
  EXPECT_EQ(e.slope(x_land + 1e-9), 0.0);
  EXPECT_GT(e.slope(x_land - 1e-9), 0.05);  // still descending steeply on the arc
  EXPECT_TRUE(Excitation::step_joint(0.0, xp, R).is_level());
}

TEST(ExcitationJoints, GapArcsMeetAtAKink) {
  const double w = 0.06, xp = -1.0;
  const Excitation e = Excitation::gap_joint(w, xp, R);
  const double xl = xp - w / 2, xr = xp + w / 2;
  for (int i = 0; i <= 1000; ++i) {
    const double x = xl - 0.01 + (w + 0.02) * i / 1000.0;
    double expect = 0.0;
    if (x > xl && x < xr) {
      const double u = x < xp ? x - xl : xr - x;
      expect = R - std::sqrt(R * R - u * u);
    }
    EXPECT_NEAR(e.r(x), expect, 1e-15) << x;
  }
  EXPECT_NEAR(e.r(xp), R - std::sqrt(R * R - w * w / 4), 1e-15);
  const std::vector<double> bps = e.breakpoints();
  ASSERT_EQ(bps.size(), 1u);
  EXPECT_NEAR(bps[0], xp, 1e-14);
  const double s = (w / 2) / std::sqrt(R * R - w * w / 4);
  EXPECT_NEAR(e.slope(xp - 1e-12), s, 1e-9);
  EXPECT_NEAR(e.slope(xp + 1e-12), -s, 1e-9);
}
