// Tests of the state-space tracks: Track base, LumpedTrack, TwoLayerTrack, EquivalentTrack.
#include <gtest/gtest.h>

#include "test_helpers.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <limits>
#include <string>
#include <vector>
#include <unsupported/Eigen/MatrixFunctions>

#include "modalcpp/core/errors.hpp"
#include "modalcpp/track.hpp"

namespace {

using modalcpp_test::vec;
using modalcpp_test::logspace;
using modalcpp_test::kTwoPi;

using namespace modalcpp;
using cd = std::complex<double>;


// A track of the size of the reference fit and a lightly damped one.
TwoLayerTrack real_track() { return TwoLayerTrack(39.8, 5.81e8, 7.35e4, 362.0, 1.72e8, 2.33e5); }
TwoLayerTrack light_track() { return TwoLayerTrack(30.0, 1.2e9, 2.0e3, 150.0, 8.0e7, 5.0e3); }

// ------------------------------------------------------------------ LumpedTrack

TEST(LumpedTrack, ReceptanceStaticsAndStateSpace) {
  const LumpedTrack t(245.0, 1.5e8, 5.51e4);
  const Eigen::VectorXd f = vec({0.0, 10.0, 124.5, 1000.0});
  const Eigen::VectorXcd h = t.receptance(f);
  for (int i = 0; i < f.size(); ++i) {
    const double w = kTwoPi * f[i];
    const cd ref = 1.0 / cd(1.5e8 - 245.0 * w * w, 5.51e4 * w);
    EXPECT_LT(std::abs(h[i] - ref), 1e-13 * std::abs(ref)) << f[i];
  }
  EXPECT_NEAR(t.static_compliance(), 1.0 / 1.5e8, 1e-22);
  const Eigen::VectorXd s0 = t.static_state(1e5);
  ASSERT_EQ(s0.size(), 2);
  EXPECT_NEAR(s0[0], 1e5 / 1.5e8, 1e-17);
  EXPECT_NEAR(s0[1], 0.0, 1e-17);
  EXPECT_NE(t.describe().find("LumpedTrack"), std::string::npos);
}

TEST(LumpedTrack, BadInputsThrow) {
  EXPECT_INVALID(LumpedTrack(0.0, 1e8, 1e4), "mass");
  EXPECT_INVALID(LumpedTrack(-1.0, 1e8, 1e4), "mass");
  EXPECT_INVALID(LumpedTrack(100.0, 0.0, 1e4), "stiffness");
  EXPECT_INVALID(LumpedTrack(100.0, std::nan(""), 1e4), "stiffness");
  EXPECT_INVALID(LumpedTrack(100.0, 1e8, -1.0), "damping");
  EXPECT_INVALID(LumpedTrack(100.0, 1e8, std::numeric_limits<double>::infinity()), "damping");
  LumpedTrack t(100.0, 1e8, 0.0);  // zero damping is allowed
  EXPECT_INVALID(t.receptance(vec({10.0, -1.0})), "f_hz");
  EXPECT_INVALID(t.receptance(vec({std::nan("")})), "f_hz");
  EXPECT_INVALID(t.static_state(std::nan("")), "load");
  t.mass = -3.0;  // public member changed after construction
  EXPECT_INVALID(t.state_space(), "mass");
}

// ------------------------------------------------------------------ TwoLayerTrack

// Receptance from the 2-DOF dynamic stiffness matrix (K + i w C - w^2 M)^-1 [1; 0].
cd two_dof_receptance(const TwoLayerTrack& t, double f) {
  const double w = kTwoPi * f;
  Eigen::Matrix2cd D;
  const cd zp(t.pad_stiffness, w * t.pad_damping), zb(t.ballast_stiffness, w * t.ballast_damping);
  D << zp - t.rail_mass * w * w, -zp, -zp, zp + zb - t.sleeper_mass * w * w;
  return D.inverse()(0, 0);
}

TEST(TwoLayerTrack, ReceptanceMatchesTwoDofDynamicStiffness) {
  for (const TwoLayerTrack& t : {real_track(), light_track()}) {
    const Eigen::VectorXd f = logspace(1.0, 1e4, 300);
    const Eigen::VectorXcd h = t.receptance(f);
    for (int i = 0; i < f.size(); ++i) {
      const cd ref = two_dof_receptance(t, f[i]);
      EXPECT_LT(std::abs(h[i] - ref), 1e-11 * std::abs(ref)) << f[i];
    }
  }
}

TEST(TwoLayerTrack, StaticsArePadAndBallastInSeries) {
  const TwoLayerTrack t = real_track();
  const double cmp = 1.0 / 5.81e8 + 1.0 / 1.72e8;
  EXPECT_NEAR(t.static_compliance(), cmp, 1e-13 * cmp);
  const Eigen::VectorXd s0 = t.static_state(1e5);
  ASSERT_EQ(s0.size(), 4);
  EXPECT_NEAR(s0[0], 1e5 * cmp, 1e-12 * 1e5 * cmp);        // x_r
  EXPECT_NEAR(s0[1], 0.0, 1e-15);                          // v_r
  EXPECT_NEAR(s0[2], 1e5 / 1.72e8, 1e-12 * 1e5 / 1.72e8);  // x_s
  EXPECT_NEAR(s0[3], 0.0, 1e-15);                          // v_s
  // Zero frequency receptance is the static compliance.
  EXPECT_NEAR(t.receptance(vec({0.0}))[0].real(), cmp, 1e-13 * cmp);
}

TEST(TwoLayerTrack, ForcePushesRailDown) {
  // A positive (downward) force gives a positive rail displacement that exceeds the
  // sleeper's, i.e. the pad is compressed; the state-space B acts on v_r only.
  const TrackStateSpace ss = real_track().state_space();
  EXPECT_GT(ss.B[1], 0.0);
  EXPECT_EQ(ss.B[0], 0.0);
  EXPECT_EQ(ss.B[2], 0.0);
  EXPECT_EQ(ss.B[3], 0.0);
  EXPECT_EQ(ss.C[0], 1.0);
  const Eigen::VectorXd s0 = real_track().static_state(1e5);
  EXPECT_GT(s0[0], s0[2]);
  EXPECT_GT(s0[2], 0.0);
}

// Characteristic polynomial det(sI - A) = s^n + c_{n-1} s^{n-1} + ... + c_0 by
// Faddeev-LeVerrier; returned as [c_0 .. c_{n-1}, 1].
Eigen::VectorXd characteristic_polynomial(const Eigen::MatrixXd& A) {
  const Eigen::Index n = A.rows();
  Eigen::VectorXd c(n + 1);
  c[n] = 1.0;
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n);
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  for (Eigen::Index k = 1; k <= n; ++k) {
    M = A * M + c[n - k + 1] * I;
    c[n - k] = -(A * M).trace() / double(k);
  }
  return c;
}

// Numerator N(s) of C (sI - A)^-1 B = N(s)/det(sI - A) from the Markov parameters
// h_k = C A^{k-1} B: N = sum_{j} s^{n-1-j} sum_{i=0}^{j} c_{n-i} h_{j-i+1}.
Eigen::VectorXd numerator_polynomial(const TrackStateSpace& ss, const Eigen::VectorXd& c) {
  const Eigen::Index n = ss.size();
  std::vector<double> h(n + 1);
  Eigen::VectorXd v = ss.B;
  for (Eigen::Index k = 1; k <= n; ++k) {
    h[k] = (ss.C * v)(0, 0);
    v = ss.A * v;
  }
  Eigen::VectorXd num = Eigen::VectorXd::Zero(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    double sum = 0.0;
    for (Eigen::Index i = 0; i <= j; ++i) sum += c[n - i] * h[j - i + 1];
    num[n - 1 - j] = sum;
  }
  return num;
}

TEST(TwoLayerTrack, RationalCoefficientsFromTheStateSpace) {
  // Derive the rational form from the physical state space (independent of the
  // coefficient formulas in equivalent()) and compare: a = a4 det(sI - A), b = a4 N(s).
  // The third: other proportions (a light rail on a heavy, stiff sleeper; was a toy of
  // O(1) values outside the physical ranges of issue 24).
  for (const TwoLayerTrack& t : {real_track(), light_track(),
                                 TwoLayerTrack(20.0, 3.0e8, 5.0e3, 700.0, 1.1e9, 2.5e4)}) {
    const TrackStateSpace ss = t.state_space();
    const Eigen::VectorXd c = characteristic_polynomial(ss.A);
    const Eigen::VectorXd num = numerator_polynomial(ss, c);
    const EquivalentTrack e = t.equivalent();
    ASSERT_EQ(e.a().size(), 5);
    ASSERT_EQ(e.b().size(), 3);
    const double a4 = t.rail_mass * t.sleeper_mass;
    EXPECT_DOUBLE_EQ(e.a()[4], a4);
    for (int k = 0; k < 4; ++k) {
      EXPECT_NEAR(e.a()[k], a4 * c[k], 1e-9 * std::abs(e.a()[k])) << "a" << k;
    }
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(e.b()[k], a4 * num[k], 1e-9 * std::abs(e.b()[k])) << "b" << k;
    }
    EXPECT_NEAR(num[3], 0.0, 1e-9 * std::abs(num[2]));  // strictly proper, deg b = 2
  }
}

// ------------------------------------------------------------------ EquivalentTrack

TEST(EquivalentTrack, ReceptanceEqualsTwoLayerOver1HzTo10kHz) {
  for (const TwoLayerTrack& t : {real_track(), light_track(), TwoLayerTrack::uic60_medium()}) {
    const EquivalentTrack e = t.equivalent();
    const Eigen::VectorXd f = logspace(1.0, 1e4, 600);
    const Eigen::VectorXcd h2 = t.receptance(f), he = e.receptance(f);
    double worst = 0.0;
    for (int i = 0; i < f.size(); ++i) worst = std::max(worst, std::abs(he[i] - h2[i]) / std::abs(h2[i]));
    EXPECT_LT(worst, 1e-10) << t.describe();
    EXPECT_NEAR(e.static_compliance(), t.static_compliance(), 1e-12 * t.static_compliance());
  }
}

TEST(EquivalentTrack, StateSpaceIsWellScaled) {
  // Raw coefficients span ~13 orders (a4 ~ 1e4 .. a0 ~ 1e17); the realisation's A must not.
  const EquivalentTrack e = real_track().equivalent();
  EXPECT_GT(e.a()[0] / e.a()[4], 1e12);
  const TrackStateSpace ss = e.state_space();
  ASSERT_EQ(ss.size(), 4);
  double amax = 0.0, amin = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      const double v = std::abs(ss.A(i, j));
      if (v == 0.0) continue;
      amax = std::max(amax, v);
      amin = std::min(amin, v);
    }
  }
  EXPECT_LT(amax / amin, 100.0);
  // Balanced: off-diagonal row and column norms of each state comparable.
  for (int i = 0; i < 4; ++i) {
    const double r = ss.A.row(i).cwiseAbs().sum() - std::abs(ss.A(i, i));
    const double c = ss.A.col(i).cwiseAbs().sum() - std::abs(ss.A(i, i));
    EXPECT_LT(r / c, 4.0) << i;
    EXPECT_GT(r / c, 0.25) << i;
  }
  // States have the magnitude of x_r: max |C_i| = 1.
  EXPECT_DOUBLE_EQ(ss.C.cwiseAbs().maxCoeff(), 1.0);
}

TEST(EquivalentTrack, StaticStateIsAnEquilibrium) {
  const EquivalentTrack e = real_track().equivalent();
  const TrackStateSpace ss = e.state_space();
  const Eigen::VectorXd s0 = e.static_state(1e5);
  const double x0 = (ss.C * s0)(0, 0);
  EXPECT_NEAR(x0, 1e5 * real_track().static_compliance(), 1e-12 * x0);
  const Eigen::VectorXd res = ss.A * s0 + ss.B * 1e5;
  EXPECT_LT(res.cwiseAbs().maxCoeff(), 1e-12 * (ss.A * s0).cwiseAbs().maxCoeff());
}

// Step response of a unit force from the matrix exponential of the augmented matrix
// [[A, B], [0, 0]] t: its top-right block is the state after a unit step.
double step_response_expm(const TrackStateSpace& ss, double t) {
  const Eigen::Index n = ss.size();
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + 1, n + 1);
  M.topLeftCorner(n, n) = ss.A;
  M.topRightCorner(n, 1) = ss.B;
  const Eigen::MatrixXd E = (M * t).exp();
  return (ss.C * E.topRightCorner(n, 1))(0, 0);
}

// The physical two-layer state space with velocities measured in units of w0 * m
// (states [x_r, v_r / w0, x_s, v_s / w0]): the same x_r, but entries of A of order w0
// instead of k/m ~ 1e7. Eigen's expm does not balance, and on the raw physical A of a
// lightly damped track it loses about 1e-8 relative accuracy (observed), which would
// hide the comparison below.
TrackStateSpace velocity_scaled(const TrackStateSpace& ss, double w0) {
  Eigen::Vector4d t(1.0, w0, 1.0, w0);
  TrackStateSpace out;
  out.A = t.cwiseInverse().asDiagonal() * ss.A * t.asDiagonal();
  out.B = t.cwiseInverse().asDiagonal() * ss.B;
  out.C = ss.C * t.asDiagonal();
  return out;
}

// RK4 with a half-sine force pulse of duration T; returns x_r at each step.
std::vector<double> rk4_pulse(const TrackStateSpace& ss, double amplitude, double T, double dt,
                              int steps) {
  auto force = [&](double t) { return t < T ? amplitude * std::sin(kTwoPi * 0.5 * t / T) : 0.0; };
  auto rhs = [&](double t, const Eigen::VectorXd& s) -> Eigen::VectorXd {
    return ss.A * s + ss.B * force(t);
  };
  Eigen::VectorXd s = Eigen::VectorXd::Zero(ss.size());
  std::vector<double> x;
  x.reserve(steps + 1);
  x.push_back((ss.C * s)(0, 0));
  for (int k = 0; k < steps; ++k) {
    const double t = k * dt;
    const Eigen::VectorXd k1 = rhs(t, s);
    const Eigen::VectorXd k2 = rhs(t + 0.5 * dt, s + 0.5 * dt * k1);
    const Eigen::VectorXd k3 = rhs(t + 0.5 * dt, s + 0.5 * dt * k2);
    const Eigen::VectorXd k4 = rhs(t + dt, s + dt * k3);
    s += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    x.push_back((ss.C * s)(0, 0));
  }
  return x;
}

TEST(EquivalentTrack, TimeDomainStepResponseEqualsTwoLayer) {
  for (const TwoLayerTrack& t : {real_track(), light_track()}) {
    const TrackStateSpace phys =
        velocity_scaled(t.state_space(), std::sqrt(t.pad_stiffness / t.rail_mass));
    const TrackStateSpace eq = t.equivalent().state_space();
    const double xs = t.static_compliance();
    for (double time : {1e-4, 5e-4, 1e-3, 2e-3, 5e-3, 1e-2, 3e-2, 0.1}) {
      const double a = step_response_expm(phys, time), b = step_response_expm(eq, time);
      EXPECT_NEAR(b, a, 1e-10 * xs) << time;
    }
    EXPECT_NEAR(step_response_expm(eq, 5.0), xs, 1e-6 * xs);  // settles to the static compliance
  }
}

TEST(EquivalentTrack, TimeDomainRk4PulseEqualsTwoLayer) {
  // A 1 ms half-sine of 100 kN integrated in both realisations for 20 ms.
  for (const TwoLayerTrack& t : {real_track(), light_track()}) {
    const double dt = 2e-6;
    const int steps = 10000;
    const std::vector<double> a = rk4_pulse(t.state_space(), 1e5, 1e-3, dt, steps);
    const std::vector<double> b = rk4_pulse(t.equivalent().state_space(), 1e5, 1e-3, dt, steps);
    double peak = 0.0, worst = 0.0;
    for (int k = 0; k <= steps; ++k) {
      peak = std::max(peak, std::abs(a[k]));
      worst = std::max(worst, std::abs(a[k] - b[k]));
    }
    EXPECT_GT(peak, 1e-5);  // the pulse moved the rail
    EXPECT_LT(worst, 1e-9 * peak) << t.describe();
  }
}

TEST(EquivalentTrack, GeneralRationalForms) {
  // Spring-damper (first order): receptance 1/(k + i c w).
  const EquivalentTrack kd(vec({2e8, 3e4}), vec({1.0}));
  // Mass-spring-damper: equals LumpedTrack.
  const EquivalentTrack msd(vec({1.5e8, 5.51e4, 245.0}), vec({1.0}));
  const LumpedTrack lumped(245.0, 1.5e8, 5.51e4);
  // Free mass (a0 = a1 = 0, no static stiffness): -1/(m w^2).
  const EquivalentTrack mass(vec({0.0, 0.0, 80.0}), vec({1.0}));
  const Eigen::VectorXd f = logspace(1.0, 1e4, 50);
  const Eigen::VectorXcd h1 = kd.receptance(f), h2 = msd.receptance(f), hl = lumped.receptance(f),
                         h3 = mass.receptance(f);
  for (int i = 0; i < f.size(); ++i) {
    const double w = kTwoPi * f[i];
    const cd r1 = 1.0 / cd(2e8, 3e4 * w);
    EXPECT_LT(std::abs(h1[i] - r1), 1e-12 * std::abs(r1));
    EXPECT_LT(std::abs(h2[i] - hl[i]), 1e-11 * std::abs(hl[i]));
    const cd r3 = -1.0 / (80.0 * w * w);
    EXPECT_LT(std::abs(h3[i] - r3), 1e-11 * std::abs(r3));
  }
  EXPECT_THROW(mass.static_compliance(), SolverError);
  // Trailing zeros in b do not count towards its degree.
  const EquivalentTrack padded(vec({1.5e8, 5.51e4, 245.0}), vec({1.0, 0.0}));
  const cd hp = padded.receptance(vec({100.0}))[0], hlp = lumped.receptance(vec({100.0}))[0];
  EXPECT_LT(std::abs(hp - hlp), 1e-11 * std::abs(hlp));
  EXPECT_NE(msd.describe().find("EquivalentTrack"), std::string::npos);
}

TEST(EquivalentTrack, BadInputsThrow) {
  const double nan = std::nan("");
  EXPECT_INVALID(EquivalentTrack(vec({1.0, 2.0, 3.0}), vec({1.0, 2.0, 3.0})), "b");  // deg b == deg a
  EXPECT_INVALID(EquivalentTrack(vec({1.0, 2.0}), vec({1.0, 2.0, 3.0})), "b");       // deg b > deg a
  EXPECT_INVALID(EquivalentTrack(vec({1.0, 2.0, 0.0}), vec({1.0})), "a");  // zero leading a
  EXPECT_INVALID(EquivalentTrack(vec({1.0}), vec({1.0})), "a");            // order 0
  EXPECT_INVALID(EquivalentTrack(vec({1.0, nan}), vec({1.0})), "a");
  EXPECT_INVALID(EquivalentTrack(vec({1.0, 2.0}), vec({nan})), "b");
  EXPECT_INVALID(EquivalentTrack(vec({1.0, 2.0}), vec({0.0})), "b");  // zero receptance
  EXPECT_INVALID(EquivalentTrack(vec({1.0, 2.0}), Eigen::VectorXd()), "b");
}

TEST(TwoLayerTrack, BadInputsThrow) {
  const double nan = std::nan("");
  EXPECT_INVALID(TwoLayerTrack(0.0, 5e8, 7e4, 360, 1.7e8, 2e5), "rail_mass");
  EXPECT_INVALID(TwoLayerTrack(40, -5e8, 7e4, 360, 1.7e8, 2e5), "pad_stiffness");
  EXPECT_INVALID(TwoLayerTrack(40, 5e8, -7e4, 360, 1.7e8, 2e5), "pad_damping");
  EXPECT_INVALID(TwoLayerTrack(40, 5e8, 7e4, 0.0, 1.7e8, 2e5), "sleeper_mass");
  EXPECT_INVALID(TwoLayerTrack(40, 5e8, 7e4, 360, nan, 2e5), "ballast_stiffness");
  EXPECT_INVALID(TwoLayerTrack(40, 5e8, 7e4, 360, 1.7e8, -1.0), "ballast_damping");
  TwoLayerTrack t(40, 5e8, 0.0, 360, 1.7e8, 0.0);  // undamped is allowed
  t.ballast_stiffness = 0.0;
  EXPECT_INVALID(t.state_space(), "ballast_stiffness");
  EXPECT_INVALID(t.equivalent(), "ballast_stiffness");
}

}  // namespace
