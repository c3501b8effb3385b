// ImpactModel building blocks: initial state, right-hand side, Jacobian, input checks,
// and ImpactResult::spectrum.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <random>
#include <string>

#include "modalcpp/contact.hpp"
#include "modalcpp/core/errors.hpp"
#include "modalcpp/excitation.hpp"
#include "modalcpp/impact/impact_model.hpp"
#include "modalcpp/track.hpp"
#include "modalcpp/wheel.hpp"
#include "modalcpp/core/constants.hpp"

namespace modalcpp {
namespace {
TwoLayerTrack default_track() { return TwoLayerTrack(39.8, 5.81e8, 7.35e4, 362, 1.72e8, 2.33e5); }

ImpactModel dipped_model(double start = 0.0) {
  return ImpactModel(ModalWheel::representative(), default_track(), HertzContact(),
                     Excitation::dipped_joint(0.02, 0.5, 0.51235), 1e5, 120.0 / 3.6, start);
}

// Expects `f` to throw InvalidArgument whose message starts with "name:".
template <class F>
void expect_invalid(const std::string& name, F&& f) {
  try {
    f();
    ADD_FAILURE() << "no exception for " << name;
  } catch (const InvalidArgument& e) {
    EXPECT_EQ(std::string(e.what()).rfind(name + ":", 0), 0u)
        << "message does not start with '" << name << ":': " << e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "wrong exception type for " << name << ": " << e.what();
  }
}

// Central differences of the right-hand side, column j stepped by h[j].
Eigen::MatrixXd fd_jacobian(const ImpactModel& m, double t, const Eigen::VectorXd& s,
                            const Eigen::VectorXd& h) {
  const Eigen::Index n = s.size();
  Eigen::MatrixXd J(n, n);
  Excitation::Cursor c = m.excitation().make_cursor();
  Eigen::VectorXd sp = s, sm = s, fp(n), fm(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    sp[j] = s[j] + h[j];
    sm[j] = s[j] - h[j];
    m.rhs(t, sp, fp, c);
    m.rhs(t, sm, fm, c);
    J.col(j) = (fp - fm) / (sp[j] - sm[j]);
    sp[j] = sm[j] = s[j];
  }
  return J;
}

// Entry-wise comparison: |J - Jfd| <= rtol |J| + 1e-10 (largest contribution of row i
// at the state scales) / scale_j.
void expect_jacobian_close(const Eigen::MatrixXd& J, const Eigen::MatrixXd& Jfd,
                           const Eigen::VectorXd& scale, double rtol) {
  const Eigen::Index n = J.rows();
  int bad = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double row = (J.row(i).cwiseAbs().transpose().cwiseProduct(scale)).maxCoeff();
    for (Eigen::Index j = 0; j < n; ++j) {
      const double tol = rtol * std::abs(J(i, j)) + 1e-10 * row / scale[j];
      if (std::abs(J(i, j) - Jfd(i, j)) > tol && bad++ < 10) {
        ADD_FAILURE() << "J(" << i << "," << j << ") = " << J(i, j) << " vs FD " << Jfd(i, j);
      }
    }
  }
}

TEST(ImpactModel, StateLayoutAndQuietStartOnLevelRail) {
  const TwoLayerTrack track = default_track();
  const ModalWheel wheel = ModalWheel::representative();
  const HertzContact hertz;
  const ImpactModel m(wheel, track, hertz, Excitation(), 1e5);
  ASSERT_EQ(m.wheel_mode_count(), 13);
  ASSERT_EQ(m.track_state_count(), 4);
  ASSERT_EQ(m.state_size(), 30);
  const Eigen::VectorXd x0 = m.initial_state();
  const double delta0 = std::cbrt((1e5 / 9.41e10) * (1e5 / 9.41e10));
  EXPECT_NEAR(m.static_compression(), delta0, 1e-15);
  const double x_r0 = m.rail_displacement(x0);
  EXPECT_NEAR(x_r0, 1e5 * track.static_compliance(), 1e-12 * std::abs(x_r0));
  EXPECT_NEAR(m.wheel_displacement(x0), x_r0 + delta0, 1e-15);
  EXPECT_NEAR(m.compression(0.0, x0), delta0, 1e-12 * delta0);
  // Flexible modes and all velocities zero; the rigid mode carries the displacement.
  for (Eigen::Index i = 1; i < 13; ++i) EXPECT_EQ(x0[i], 0.0);
  for (Eigen::Index i = 13; i < 26; ++i) EXPECT_EQ(x0[i], 0.0);
  EXPECT_NEAR(x0[0], (x_r0 + delta0) * std::sqrt(600.0), 1e-12);
  // An equilibrium: every derivative vanishes to round-off.
  Excitation::Cursor c = m.excitation().make_cursor();
  Eigen::VectorXd ds(30);
  m.rhs(0.0, x0, ds, c);
  const Eigen::VectorXd scale = m.default_atol(1.0);
  for (Eigen::Index i = 0; i < 30; ++i) {
    // ds_i in units of its state's scale per (1 / contact frequency ~ 1e-4 s)
    EXPECT_LT(std::abs(ds[i]) * 1e-4, 1e-12 * scale[i]) << "i = " << i << " ds = " << ds[i];
  }
}

TEST(ImpactModel, QuietStartOnASlopeFollowsTheExcitation) {
  // Start inside the dip (x = 0.3 m: on the descending parabola, slope > 0).
  const ImpactModel m = dipped_model(0.3);
  const Eigen::VectorXd x0 = m.initial_state();
  const double slope = m.excitation().slope(0.3);
  ASSERT_GT(slope, 1e-3);
  const double v_w = m.wheel().contact_shapes().dot(x0.segment(13, 13));
  EXPECT_NEAR(v_w, m.speed() * slope, 1e-12 * m.speed() * slope);
  Excitation::Cursor c = m.excitation().make_cursor();
  EXPECT_NEAR(m.compression(0.0, x0), m.static_compression(), 1e-12 * m.static_compression());
  // d delta / dt = 0 at the start: the wheel moves with the excitation.
  EXPECT_LT(std::abs(m.compression_rate_raw(0.0, x0.data(), c)), 1e-12 * m.speed() * slope);
}

TEST(ImpactModel, ZeroModalInitialStateHasNoWheelMotion) {
  const ImpactModel m = dipped_model();
  const Eigen::VectorXd z = m.initial_state_zero_modal();
  EXPECT_TRUE(z.head(26).isZero(0.0));
  EXPECT_TRUE(z.tail(4).isApprox(m.initial_state().tail(4)));
  EXPECT_TRUE(z.isApprox(m.initial_state(InitialCondition::zero_modal)));
  // The wheel hangs at x_w = 0 above a statically deflected rail: out of contact.
  EXPECT_LT(m.compression(0.0, z), 0.0);
}

TEST(ImpactModel, JacobianMatchesCentralDifferencesInContact) {
  const ImpactModel m = dipped_model();
  const double t = 0.51235 / m.speed() + 2e-4;  // just after the bottom of the dip
  Eigen::VectorXd s = m.initial_state();
  const Eigen::VectorXd scale = m.default_atol(1.0);
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (Eigen::Index i = 0; i < s.size(); ++i) s[i] += 0.05 * scale[i] * u(gen);
  // Put the contact into compression ~1.5 delta0 at t (r(t) > 0 in the dip).
  Excitation::Cursor c = m.excitation().make_cursor();
  const double d = m.compression(t, s, c);
  s[0] += (1.5 * m.static_compression() - d) / m.wheel().contact_shapes()[0];
  ASSERT_NEAR(m.compression(t, s, c), 1.5 * m.static_compression(), 1e-9);
  const Eigen::MatrixXd J = m.jacobian(t, s);
  const Eigen::MatrixXd Jfd = fd_jacobian(m, t, s, 1e-5 * scale);
  expect_jacobian_close(J, Jfd, scale, 1e-6);
  // The contact term is present: d(ydot_1')/d y_1 = -w_1^2 - k phi_1^2.
  const double k = HertzContact().stiffness(1.5 * m.static_compression());
  const double phi1 = m.wheel().contact_shapes()[1];
  const double w1 = m.wheel().omega()[1];
  EXPECT_NEAR(J(14, 1), -w1 * w1 - k * phi1 * phi1, 1e-9 * w1 * w1);
  EXPECT_NEAR(J(13, 1), -k * phi1 * m.wheel().contact_shapes()[0], 1e-6 * k * phi1 * 0.04);
  // The preallocated overload gives the same matrix.
  Eigen::MatrixXd J2(30, 30);
  J2.setConstant(123.0);
  m.jacobian(t, s, J2, c);
  EXPECT_EQ((J - J2).cwiseAbs().maxCoeff(), 0.0);
}

TEST(ImpactModel, JacobianMatchesCentralDifferencesOutOfContact) {
  const ImpactModel m = dipped_model();
  const double t = 0.004;
  const Eigen::VectorXd s = m.initial_state_zero_modal();
  ASSERT_LT(m.compression(t, s), -1e-4);
  const Eigen::VectorXd scale = m.default_atol(1.0);
  const Eigen::MatrixXd J = m.jacobian(t, s);
  const Eigen::MatrixXd Jfd = fd_jacobian(m, t, s, 1e-5 * scale);
  expect_jacobian_close(J, Jfd, scale, 1e-6);
  // No contact coupling: the wheel rows do not see the track and vice versa.
  EXPECT_TRUE(J.block(13, 26, 13, 4).isZero(0.0));
  EXPECT_TRUE(J.block(26, 0, 4, 13).isZero(0.0));
}

TEST(ImpactModel, BreakpointTimesMapTheExcitation) {
  const ImpactModel m = dipped_model(0.1);
  const std::vector<double> bt = m.breakpoint_times(0.1);
  ASSERT_EQ(bt.size(), 1u);  // the bottom of the dip, x = 0.51235
  EXPECT_NEAR(bt[0], (0.51235 - 0.1) / m.speed(), 1e-12);
  EXPECT_TRUE(m.breakpoint_times(0.001).empty());  // not reached by then
  const ImpactModel level(ModalWheel::representative(), default_track(), HertzContact(),
                          Excitation());
  EXPECT_TRUE(level.breakpoint_times(1.0).empty());
}

TEST(ImpactModel, DefaultAtolIsPositiveAndScalesWithRtol) {
  const ImpactModel m = dipped_model();
  const Eigen::VectorXd a = m.default_atol(1e-8);
  ASSERT_EQ(a.size(), 30);
  EXPECT_TRUE((a.array() > 0.0).all());
  EXPECT_TRUE(a.isApprox(1e-2 * m.default_atol(1e-6), 1e-14));
  // Rigid-mode displacement scale: its static value (~1 mm at the contact point), times
  // the factor that makes the achieved error track rtol.
  EXPECT_EQ(kDefaultAtolFactor, 1e-3);
  EXPECT_NEAR(a[0], 1e-3 * 1e-8 * std::abs(m.initial_state()[0]), 1e-23);
}

TEST(ImpactModel, RejectsBadConstructorArguments) {
  const ModalWheel w = ModalWheel::representative();
  const TwoLayerTrack t = default_track();
  expect_invalid("load", [&] { ImpactModel(w, t, HertzContact(), Excitation(), 0.0); });
  expect_invalid("load", [&] { ImpactModel(w, t, HertzContact(), Excitation(), -1.0); });
  expect_invalid("speed", [&] { ImpactModel(w, t, HertzContact(), Excitation(), 1e5, 0.0); });
  expect_invalid("speed",
                 [&] { ImpactModel(w, t, HertzContact(), Excitation(), 1e5, std::nan("")); });
  expect_invalid("start", [&] {
    ImpactModel(w, t, HertzContact(), Excitation(), 1e5, 30.0, std::nan(""));
  });
  expect_invalid("start", [&] {
    ImpactModel(w, t, HertzContact(), Excitation(), 1e5, 30.0, INFINITY);
  });
}

TEST(ImpactModel, RejectsBadSimulationArguments) {
  const ImpactModel m(ModalWheel::representative(), default_track(), HertzContact(),
                      Excitation());
  auto rk4 = [&](double t_end, double dt, std::optional<double> odt = std::nullopt) {
    Rk4Options o;
    o.dt = dt;
    o.output_dt = odt;
    m.simulate_rk4(t_end, o);
  };
  expect_invalid("t_end", [&] { rk4(0.0, 1e-6); });
  expect_invalid("t_end", [&] { rk4(-1.0, 1e-6); });
  expect_invalid("t_end", [&] { rk4(std::nan(""), 1e-6); });
  expect_invalid("dt", [&] { rk4(1e-3, 0.0); });
  expect_invalid("dt", [&] { rk4(1e-3, -1e-6); });
  expect_invalid("dt", [&] { rk4(1e-3, 2e-3); });
  expect_invalid("output_dt", [&] { rk4(1e-3, 1e-6, 0.0); });
  expect_invalid("output_dt", [&] { rk4(1e-3, 1e-6, 2.5e-6); });  // not a multiple
  expect_invalid("output_dt", [&] { rk4(1e-3, 1e-6, 2e-3); });    // beyond t_end
  try {
    rk4(1e-3, 1e-6, 2.5e-6);
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("integer multiple of dt"), std::string::npos);
  }

  auto cv = [&](const CvodeOptions& o) { m.simulate_cvode(1e-3, o); };
  CvodeOptions o;
  expect_invalid("t_end", [&] { m.simulate_cvode(0.0, o); });
  for (double bad : {0.0, 1.0, 1e-15, -1e-8, 2.0, std::nan("")}) {
    CvodeOptions b;
    b.rtol = bad;
    expect_invalid("rtol", [&] { cv(b); });
  }
  {
    CvodeOptions b;
    b.rtol = 1e-14;  // the smallest allowed
    b.output_dt = 1e-4;
    EXPECT_NO_THROW(m.simulate_cvode(1e-4, b));
  }
  {
    CvodeOptions b;
    b.atol = Eigen::VectorXd::Constant(29, 1e-12);
    expect_invalid("atol", [&] { cv(b); });
    b.atol = Eigen::VectorXd::Constant(30, 1e-12);
    (*b.atol)[5] = 0.0;
    expect_invalid("atol", [&] { cv(b); });
    (*b.atol)[5] = -1.0;
    expect_invalid("atol", [&] { cv(b); });
  }
  {
    CvodeOptions b;
    b.max_num_steps = 0;
    expect_invalid("max_num_steps", [&] { cv(b); });
  }
  {
    CvodeOptions b;
    b.output_dt = -1e-5;
    expect_invalid("output_dt", [&] { cv(b); });
    b.output_dt = 0.0;
    expect_invalid("output_dt", [&] { cv(b); });
  }
  {
    CvodeOptions b;
    b.max_order = 6;  // BDF allows 1..5
    expect_invalid("max_order", [&] { cv(b); });
    b.variant = CvodeVariant::adams;
    b.max_order = 13;
    expect_invalid("max_order", [&] { cv(b); });
  }
  {
    Eigen::VectorXd s(29), ds(30);
    Excitation::Cursor c = m.excitation().make_cursor();
    expect_invalid("s", [&] { m.rhs(0.0, s, ds, c); });
  }
}

// ------------------------------------------------------------------ spectrum

ImpactResult sampled(const Eigen::VectorXd& t, const Eigen::VectorXd& f) {
  ImpactResult r;
  r.time = t;
  r.contact_force = f;
  return r;
}

TEST(ImpactResultSpectrum, SinusoidAtABinGivesItsAmplitude) {
  for (Eigen::Index n : {1000, 1024, 997}) {
    const double dt = 1e-5;
    const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(n, 0.0, dt * static_cast<double>(n - 1));
    const Eigen::Index bin = 37;
    const double f0 = static_cast<double>(bin) / (static_cast<double>(n) * dt);
    const double amp = 1234.5;
    Eigen::VectorXd f(n);
    for (Eigen::Index i = 0; i < n; ++i) f[i] = 1e5 + amp * std::sin(2.0 * kPi * f0 * t[i] + 0.3);
    const ImpactResult r = sampled(t, f);
    for (SpectrumWindow w : {SpectrumWindow::none, SpectrumWindow::hann}) {
      const Spectrum sp = r.spectrum(w);
      ASSERT_EQ(sp.frequency.size(), n / 2 + 1);
      EXPECT_NEAR(sp.frequency[bin], f0, 1e-9 * f0);
      EXPECT_NEAR(sp.amplitude[bin], amp, 1e-9 * amp) << "n = " << n;
      EXPECT_LT(sp.amplitude[0], 1e-9 * amp);  // the mean (static load) is removed
      // Away from the line: nothing (rectangular) / nothing beyond the neighbours (Hann).
      for (Eigen::Index k = 0; k < sp.amplitude.size(); ++k) {
        if (std::abs(k - bin) > 1) {
          EXPECT_LT(sp.amplitude[k], 1e-9 * amp) << k;
        }
      }
      if (w == SpectrumWindow::hann) {
        EXPECT_NEAR(sp.amplitude[bin - 1], amp / 2, 1e-9 * amp);
        EXPECT_NEAR(sp.amplitude[bin + 1], amp / 2, 1e-9 * amp);
      }
    }
  }
}

TEST(ImpactResultSpectrum, MatchesADirectDftForAnyLength) {
  std::mt19937 gen(3);
  std::normal_distribution<double> g;
  for (Eigen::Index n : {2, 3, 97, 128, 210}) {
    Eigen::VectorXd t(n), f(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      t[i] = 2e-6 * static_cast<double>(i);
      f[i] = g(gen);
    }
    const Spectrum sp = sampled(t, f).spectrum(SpectrumWindow::none);
    const double mean = f.mean();
    for (Eigen::Index k = 0; k <= n / 2; ++k) {
      std::complex<double> x = 0.0;
      for (Eigen::Index i = 0; i < n; ++i)
        x += (f[i] - mean) * std::polar(1.0, -2.0 * kPi * static_cast<double>(k * i) /
                                                 static_cast<double>(n));
      const double single = (k == 0 || (n % 2 == 0 && k == n / 2)) ? 1.0 : 2.0;
      EXPECT_NEAR(sp.amplitude[k], single * std::abs(x) / static_cast<double>(n), 1e-12)
          << "n = " << n << " k = " << k;
    }
  }
}

TEST(ImpactResultSpectrum, NeedsAUniformGrid) {
  Eigen::VectorXd t(5), f(5);
  t << 0.0, 1e-6, 2e-6, 3.5e-6, 4e-6;
  f.setOnes();
  expect_invalid("time", [&] { sampled(t, f).spectrum(); });
  try {
    sampled(t, f).spectrum();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("output_dt"), std::string::npos) << e.what();
  }
  expect_invalid("time", [&] { sampled(Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1)).spectrum(); });
}

// with_excitation: the derived model runs as a model built from scratch with that
// excitation, bit for bit (RK4 and CVODE), and shares the stability limit's cache: the
// limit it returns is the very object the first model computed.
TEST(ImpactModelWithExcitation, RunsAsAFreshModelAndSharesTheStabilityLimit) {
  const ImpactModel base = dipped_model();
  const Rk4StabilityLimit& lim = base.rk4_stability_limit();
  for (const Excitation& e : {Excitation::step_joint(-1e-3, 0.1), Excitation::gap_joint(0.02, 0.1),
                              Excitation()}) {
    const ImpactModel derived = base.with_excitation(e);
    const ImpactModel fresh(ModalWheel::representative(), default_track(), HertzContact(), e,
                            1e5, 120.0 / 3.6, 0.0);
    EXPECT_EQ(&derived.rk4_stability_limit(), &lim);
    EXPECT_EQ(derived.rk4_stability_limit().dt, fresh.rk4_stability_limit().dt);
    Rk4Options ro;
    ro.dt = 2e-5;
    const ImpactResult a = derived.simulate_rk4(0.01, ro), b = fresh.simulate_rk4(0.01, ro);
    EXPECT_TRUE((a.contact_force.array() == b.contact_force.array()).all());
    EXPECT_TRUE((a.excitation.array() == b.excitation.array()).all());
    CvodeOptions co;
    co.rtol = 1e-6;
    const ImpactResult c = derived.simulate_cvode(0.01, co), d = fresh.simulate_cvode(0.01, co);
    ASSERT_EQ(c.time.size(), d.time.size());
    EXPECT_TRUE((c.contact_force.array() == d.contact_force.array()).all());
    EXPECT_EQ(c.peak_force, d.peak_force);
  }
  // The base model keeps its own excitation.
  EXPECT_FALSE(base.excitation().is_level());
}

}  // namespace
}  // namespace modalcpp
