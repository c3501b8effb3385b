// Excitation: level rail, harmonic, trajectories, sums, cursors, argument checks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "modalcpp/core/errors.hpp"
#include "modalcpp/excitation/excitation.hpp"
#include "modalcpp/core/constants.hpp"

using modalcpp::Excitation;
using modalcpp::kPi;
using modalcpp::Interpolation;
using modalcpp::InvalidArgument;
using modalcpp::JointShape;

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

Eigen::VectorXd vec(std::initializer_list<double> v) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (const double a : v) out[i++] = a;
  return out;
}

// A mix of every kind of term, for cursor tests.
Excitation composite() {
  const Eigen::VectorXd xt = Eigen::VectorXd::LinSpaced(40, -2.0, 2.0);
  Eigen::VectorXd rt(40);
  for (int i = 0; i < 40; ++i) rt[i] = 1e-4 * std::sin(3.0 * xt[i]) * (i % 3);
  return Excitation::dipped_joint(0.02, 0.5, 0.0) +
         Excitation::dipped_joint(0.01, 0.3, 1.3, JointShape::straight) +
         Excitation::harmonic(2e-5, 0.05, 0.3) + Excitation::wheel_flat(0.05, -1.0, false, 0.46, true) +
         Excitation::wheel_flat(0.04, 0.6, true, 0.46, true) + Excitation::step_joint(0.001, 2.5) +
         Excitation::gap_joint(0.02, -2.5) + Excitation::from_trajectory(xt, rt) +
         Excitation::from_trajectory(xt, rt, Interpolation::cubic);
}

}  // namespace

TEST(Excitation, DefaultIsLevelRail) {
  const Excitation e;
  EXPECT_TRUE(e.is_level());
  EXPECT_EQ(e.r(1.23), 0.0);
  EXPECT_EQ(e.slope(-4.0), 0.0);
  EXPECT_TRUE(e.breakpoints().empty());
  EXPECT_TRUE(e.breakpoints(-1.0, 1.0).empty());
  Excitation::Cursor c = e.make_cursor();
  double s = 1.0;
  EXPECT_EQ(e.evaluate(0.5, c, s), 0.0);
  EXPECT_EQ(s, 0.0);
  EXPECT_FALSE(Excitation::harmonic(1e-5, 0.1).is_level());
}

TEST(Excitation, Harmonic) {
  const double A = -3e-5, lambda = 0.08, phase = 0.7;
  const Excitation e = Excitation::harmonic(A, lambda, phase);
  for (const double x : {-1.0, 0.0, 0.013, 0.5, 7.25}) {
    const double a = 2 * kPi * x / lambda + phase;
    EXPECT_NEAR(e.r(x), A * std::sin(a), 1e-18);
    EXPECT_NEAR(e.slope(x), A * 2 * kPi / lambda * std::cos(a), 1e-15);
  }
  EXPECT_TRUE(e.breakpoints().empty());
  EXPECT_TRUE(e.breakpoints(-10.0, 10.0).empty());
  EXPECT_EQ(Excitation::harmonic(0.0, 1.0).r(0.3), 0.0);
}

TEST(Excitation, TrajectoryLinear) {
  const Eigen::VectorXd x = vec({0, 1, 2, 3, 4});
  const Eigen::VectorXd r = vec({0, 1, 2, 2, 0});
  const Excitation e = Excitation::from_trajectory(x, r);
  EXPECT_DOUBLE_EQ(e.r(0.5), 0.5);
  EXPECT_DOUBLE_EQ(e.r(1.5), 1.5);
  EXPECT_DOUBLE_EQ(e.r(2.5), 2.0);
  EXPECT_DOUBLE_EQ(e.r(3.25), 1.5);
  EXPECT_DOUBLE_EQ(e.slope(3.25), -2.0);
  EXPECT_DOUBLE_EQ(e.slope(0.5), 1.0);
  EXPECT_EQ(e.r(-1.0), 0.0);  // held
  EXPECT_EQ(e.slope(-1.0), 0.0);
  EXPECT_EQ(e.r(10.0), 0.0);
  EXPECT_EQ(e.slope(10.0), 0.0);
  // Kinks at 2, 3 and the ends (slope jumps to/from 0); x = 1 is not a kink.
  EXPECT_EQ(e.breakpoints(), (std::vector<double>{0, 2, 3, 4}));
  // kink_tolerance in rad: atan(1) = 0.785, atan(2) = 1.107.
  EXPECT_EQ(Excitation::from_trajectory(x, r, Interpolation::linear, 0.9).breakpoints(),
            (std::vector<double>{3, 4}));
  EXPECT_TRUE(
      Excitation::from_trajectory(x, r, Interpolation::linear, 1.2).breakpoints().empty());
  // Level ends: no breakpoint there.
  const Excitation flat_ends = Excitation::from_trajectory(vec({0, 1, 2, 3}), vec({1, 1, 2, 2}));
  EXPECT_EQ(flat_ends.breakpoints(), (std::vector<double>{1, 2}));
  EXPECT_EQ(flat_ends.r(-5.0), 1.0);
  EXPECT_EQ(flat_ends.r(5.0), 2.0);
}

TEST(Excitation, TrajectoryCubicInterpolatesAndConvergesAtFourthOrder) {
  // f = sin on [0, pi]: f'' = 0 at both ends, so the natural spline is 4th order.
  std::vector<double> errors;
  for (const int n : {10, 20, 40, 80}) {
    const Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(n + 1, 0.0, kPi);
    const Eigen::VectorXd r = x.array().sin();
    const Excitation e = Excitation::from_trajectory(x, r, Interpolation::cubic);
    for (int i = 0; i <= n; ++i) EXPECT_NEAR(e.r(x[i]), r[i], 1e-15);
    double err = 0.0;
    for (int i = 0; i <= 5000; ++i) {
      const double xq = kPi * i / 5000.0;
      err = std::max(err, std::fabs(e.r(xq) - std::sin(xq)));
    }
    errors.push_back(err);
    // C1 (indeed C2) at the knots: no interior breakpoints; the ends kink (slope +-1 -> 0).
    EXPECT_EQ(e.breakpoints(), (std::vector<double>{0.0, x[n]}));
    for (int i = 1; i < n; ++i) {
      EXPECT_NEAR(e.slope(x[i] - 1e-9), e.slope(x[i] + 1e-9), 1e-8);
    }
    EXPECT_NEAR(e.slope(kPi / 3), std::cos(kPi / 3), 20.0 / (n * n));
  }
  for (std::size_t i = 1; i < errors.size(); ++i) {
    const double ratio = errors[i - 1] / errors[i];
    EXPECT_GT(ratio, 13.0) << "refinement " << i;
    EXPECT_LT(ratio, 19.0) << "refinement " << i;
  }
  // Two samples: the spline is the straight line.
  const Excitation two = Excitation::from_trajectory(vec({0, 2}), vec({1, 3}), Interpolation::cubic);
  EXPECT_DOUBLE_EQ(two.r(0.5), 1.5);
  EXPECT_DOUBLE_EQ(two.slope(1.5), 1.0);
}

TEST(Excitation, SumAddsValuesAndMergesBreakpoints) {
  const Excitation a = Excitation::dipped_joint(0.02, 0.5, 1.0, JointShape::straight);
  const Excitation b = Excitation::harmonic(1e-5, 0.1);
  const Excitation c = Excitation::step_joint(-0.002, 1.2);
  const Excitation sum = a + b + c + a;  // a twice: its breakpoint appears once
  for (const double x : {0.0, 0.6, 0.99, 1.0, 1.05, 1.2, 1.23, 3.0}) {
    EXPECT_NEAR(sum.r(x), 2 * a.r(x) + b.r(x) + c.r(x), 1e-17);
    EXPECT_NEAR(sum.slope(x), 2 * a.slope(x) + b.slope(x) + c.slope(x), 1e-14);
  }
  std::vector<double> expected = a.breakpoints();
  for (const double v : c.breakpoints()) expected.push_back(v);
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(sum.breakpoints(), expected);
  EXPECT_EQ(expected.size(), 2u);
  EXPECT_TRUE((Excitation() + Excitation()).is_level());
  EXPECT_EQ((Excitation() + b).r(0.37), b.r(0.37));
}

TEST(Excitation, CursorEqualsBinarySearch) {
  const Excitation e = composite();
  // Increasing sweep with steps from 1e-7 m up to a few mm (time-stepping-like).
  Excitation::Cursor c = e.make_cursor();
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> logstep(std::log(1e-7), std::log(3e-3));
  int n = 0;
  for (double x = -3.5; x < 3.5; x += std::exp(logstep(rng)), ++n) {
    double s = 0.0;
    const double r = e.evaluate(x, c, s);
    ASSERT_EQ(r, e.r(x)) << x;
    ASSERT_EQ(s, e.slope(x)) << x;
  }
  EXPECT_GT(n, 1000);
  // Exactly on piece starts and breakpoints.
  for (const double b : e.breakpoints(-3.5, 3.5)) {
    double s = 0.0;
    ASSERT_EQ(e.evaluate(b, c, s), e.r(b));
    ASSERT_EQ(s, e.slope(b));
  }
  // Random jumps, forward and backward, with the same cursor.
  std::uniform_real_distribution<double> ux(-4.0, 4.0);
  for (int i = 0; i < 20000; ++i) {
    const double x = ux(rng);
    double s = 0.0;
    const double r = e.evaluate(x, c, s);
    ASSERT_EQ(r, e.r(x)) << x;
    ASSERT_EQ(s, e.slope(x)) << x;
  }
  // Vector versions agree with the scalar ones.
  const Eigen::VectorXd xs = Eigen::VectorXd::LinSpaced(3001, -3.0, 3.0);
  const Eigen::VectorXd rs = e.r(xs), ss = e.slope(xs);
  for (Eigen::Index i = 0; i < xs.size(); ++i) {
    ASSERT_EQ(rs[i], e.r(xs[i]));
    ASSERT_EQ(ss[i], e.slope(xs[i]));
  }
}

TEST(Excitation, SharedBetweenThreadsWithOwnCursors) {
  const Excitation e = composite();
  const Eigen::VectorXd xs = Eigen::VectorXd::LinSpaced(20001, -3.0, 3.0);
  const Eigen::VectorXd ref = e.r(xs);
  std::vector<double> worst(2, 0.0);
  std::vector<std::thread> threads;
  for (int t = 0; t < 2; ++t) {
    threads.emplace_back([&, t] {
      Excitation::Cursor c = e.make_cursor();
      double s = 0.0;
      for (Eigen::Index i = 0; i < xs.size(); ++i) {
        worst[t] = std::max(worst[t], std::fabs(e.evaluate(xs[i], c, s) - ref[i]));
      }
    });
  }
  for (auto& th : threads) th.join();
  EXPECT_EQ(worst[0], 0.0);
  EXPECT_EQ(worst[1], 0.0);
}

namespace {

void expect_invalid(const std::function<void()>& f, const std::string& name) {
  try {
    f();
    ADD_FAILURE() << "no InvalidArgument thrown; expected one naming '" << name << "'";
  } catch (const InvalidArgument& ex) {
    const std::string msg = ex.what();
    EXPECT_EQ(msg.rfind(name + ":", 0), 0u) << "message: " << msg;
  } catch (...) {
    ADD_FAILURE() << "wrong exception type; expected InvalidArgument naming '" << name << "'";
  }
}

}  // namespace

TEST(Excitation, BadInputsThrowInvalidArgumentNamingTheArgument) {
  const Eigen::VectorXd x = vec({0, 1, 2});
  const Eigen::VectorXd r = vec({0, 1e-3, 0});
  // from_trajectory
  expect_invalid([&] { Excitation::from_trajectory(vec({0, 1, 1}), r); }, "x");
  expect_invalid([&] { Excitation::from_trajectory(vec({0, 2, 1}), r); }, "x");
  expect_invalid([&] { Excitation::from_trajectory(vec({0, kNaN, 2}), r); }, "x");
  expect_invalid([&] { Excitation::from_trajectory(vec({0, 1, kInf}), r); }, "x");
  expect_invalid([&] { Excitation::from_trajectory(vec({0}), vec({0})); }, "x");
  expect_invalid([&] { Excitation::from_trajectory(x, vec({0, 1})); }, "r");
  expect_invalid([&] { Excitation::from_trajectory(x, vec({0, kNaN, 1})); }, "r");
  expect_invalid([&] { Excitation::from_trajectory(x, r, Interpolation::cubic, -1.0); },
                 "kink_tolerance");
  expect_invalid([&] { Excitation::from_trajectory(x, r, Interpolation::linear, kNaN); },
                 "kink_tolerance");
  expect_invalid(
      [&] { Excitation::from_trajectory(x, r, static_cast<Interpolation>(9)); },
      "interpolation");
  // from_rail_profile
  expect_invalid([&] { Excitation::from_rail_profile(vec({1, 0}), vec({0, 0}), 0.46); }, "x");
  expect_invalid([&] { Excitation::from_rail_profile(vec({0, kNaN}), vec({0, 0}), 0.46); }, "x");
  expect_invalid([&] { Excitation::from_rail_profile(vec({0}), vec({0}), 0.46); }, "x");
  expect_invalid([&] { Excitation::from_rail_profile(x, vec({0, 0}), 0.46); }, "z");
  expect_invalid([&] { Excitation::from_rail_profile(x, vec({0, kNaN, 0}), 0.46); }, "z");
  expect_invalid([&] { Excitation::from_rail_profile(x, r, 0.0); }, "wheel_radius");
  expect_invalid([&] { Excitation::from_rail_profile(x, r, -0.46); }, "wheel_radius");
  expect_invalid([&] { Excitation::from_rail_profile(x, r, kNaN); }, "wheel_radius");
  // harmonic
  expect_invalid([] { Excitation::harmonic(kNaN, 0.1); }, "amplitude");
  expect_invalid([] { Excitation::harmonic(1e-5, 0.0); }, "wavelength");
  expect_invalid([] { Excitation::harmonic(1e-5, -0.1); }, "wavelength");
  expect_invalid([] { Excitation::harmonic(1e-5, kInf); }, "wavelength");
  expect_invalid([] { Excitation::harmonic(1e-5, 0.1, kNaN); }, "phase");
  // dipped_joint
  expect_invalid([] { Excitation::dipped_joint(-0.01, 0.5, 0.0); }, "total_angle");
  expect_invalid([] { Excitation::dipped_joint(kNaN, 0.5, 0.0); }, "total_angle");
  expect_invalid([] { Excitation::dipped_joint(0.02, 0.0, 0.0); }, "half_length");
  expect_invalid([] { Excitation::dipped_joint(0.02, -1.0, 0.0); }, "half_length");
  expect_invalid([] { Excitation::dipped_joint(0.02, 0.5, kNaN); }, "position");
  expect_invalid([] { Excitation::dipped_joint(0.02, 0.5, 0.0, static_cast<JointShape>(5)); },
                 "shape");
  expect_invalid([] { Excitation::dipped_joint(0.02, 0.5, 0.0, JointShape::straight, 0.0); },
                 "wheel_radius");
  // step_joint
  expect_invalid([] { Excitation::step_joint(kNaN, 0.0); }, "height");
  expect_invalid([] { Excitation::step_joint(0.46, 0.0, 0.46); }, "height");
  expect_invalid([] { Excitation::step_joint(-0.5, 0.0, 0.46); }, "height");
  expect_invalid([] { Excitation::step_joint(0.001, kInf); }, "position");
  expect_invalid([] { Excitation::step_joint(0.001, 0.0, -1.0); }, "wheel_radius");
  // gap_joint
  expect_invalid([] { Excitation::gap_joint(0.0, 0.0); }, "width");
  expect_invalid([] { Excitation::gap_joint(-0.01, 0.0); }, "width");
  expect_invalid([] { Excitation::gap_joint(0.92, 0.0, 0.46); }, "width");
  expect_invalid([] { Excitation::gap_joint(0.01, kNaN); }, "position");
  expect_invalid([] { Excitation::gap_joint(0.01, 0.0, 0.0); }, "wheel_radius");
  // wheel_flat
  expect_invalid([] { Excitation::wheel_flat(0.0, 0.0); }, "length");
  expect_invalid([] { Excitation::wheel_flat(-0.05, 0.0); }, "length");
  expect_invalid([] { Excitation::wheel_flat(0.93, 0.0, false, 0.46); }, "length");
  expect_invalid([] { Excitation::wheel_flat(0.93, 0.0, true, 0.46, true); }, "length");
  expect_invalid([] { Excitation::wheel_flat(kNaN, 0.0); }, "length");
  expect_invalid([] { Excitation::wheel_flat(0.05, kNaN); }, "position");
  expect_invalid([] { Excitation::wheel_flat(0.05, 0.0, false, 0.0); }, "wheel_radius");
  // evaluation and breakpoints
  const Excitation e = Excitation::harmonic(1e-5, 0.1) + Excitation::step_joint(0.001, 0.0);
  expect_invalid([&] { e.r(kNaN); }, "x");
  expect_invalid([&] { e.slope(kInf); }, "x");
  expect_invalid([&] { e.r(vec({0.0, kNaN})); }, "x");
  expect_invalid([&] { e.slope(vec({kNaN})); }, "x");
  expect_invalid(
      [&] {
        Excitation::Cursor c = e.make_cursor();
        double s = 0.0;
        e.evaluate(kNaN, c, s);
      },
      "x");
  expect_invalid(
      [&] {
        Excitation::Cursor c;  // not from make_cursor()
        double s = 0.0;
        e.evaluate(0.1, c, s);
      },
      "cursor");
  expect_invalid([&] { e.breakpoints(kNaN, 1.0); }, "x_min");
  expect_invalid([&] { e.breakpoints(0.0, kInf); }, "x_max");
  expect_invalid([&] { e.breakpoints(1.0, 0.0); }, "x_max");
  const Excitation rep = Excitation::wheel_flat(0.05, 0.0, false, 0.46, true);
  expect_invalid([&] { rep.breakpoints(0.0, 1e12); }, "x_max");
}

// A cursor's forward search (a coarse time step skips many pieces of a fine envelope:
// gallop from the hint, then bisect) finds the piece a cursor-free evaluation finds, so
// the value and slope are the same bit for bit, for strides from a fraction of a piece to
// the whole table, forward and, after a jump back, from a stale hint.
TEST(Excitation, CursorSweepsWithAnyStrideEqualTheCursorFreeEvaluation) {
  const Excitation dip = Excitation::dipped_joint(0.02, 0.5, 0.6);
  for (double stride : {1e-7, 3e-6, 1e-5, 6.7e-4, 2e-3, 0.05, 0.4, 1.3}) {
    Excitation::Cursor c = dip.make_cursor();
    // At most 20 000 evaluations per stride (fine strides sweep the dip's first part,
    // from just before it begins at 0.1 m).
    const double x0 = stride < 0.01 ? 0.09 : -0.2;
    const double x_end = std::min(1.4, x0 + 2e4 * stride);
    for (double x = x0; x < x_end; x += stride) {
      double s_cursor = 0.0;
      const double r_cursor = dip.evaluate(x, c, s_cursor);
      EXPECT_EQ(r_cursor, dip.r(x)) << "x = " << x << ", stride " << stride;
      EXPECT_EQ(s_cursor, dip.slope(x)) << "x = " << x << ", stride " << stride;
    }
  }
  Excitation::Cursor c = dip.make_cursor();
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> pos(0.05, 1.15);
  for (int i = 0; i < 2000; ++i) {
    const double x = pos(gen);
    double s = 0.0;
    EXPECT_EQ(dip.evaluate(x, c, s), dip.r(x)) << "x = " << x;
    EXPECT_EQ(s, dip.slope(x)) << "x = " << x;
  }
}
