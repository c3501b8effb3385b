// ImpactModel::simulate_cvode: quiet start, agreement with a fine RK4, linearised steady
// state, loss of contact (roots), breakpoints, failures, threads, output grid.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <string>
#include <thread>

#include "modalcpp/contact.hpp"
#include "modalcpp/core/errors.hpp"
#include "modalcpp/excitation.hpp"
#include "modalcpp/impact/impact_model.hpp"
#include "modalcpp/track.hpp"
#include "modalcpp/wheel.hpp"
#include "test_helpers.hpp"
#include "modalcpp/core/constants.hpp"

namespace modalcpp {
namespace {
constexpr double kW = 1e5;
constexpr double kV = 120.0 / 3.6;

TwoLayerTrack default_track() { return TwoLayerTrack(39.8, 5.81e8, 7.35e4, 362, 1.72e8, 2.33e5); }
LumpedTrack lumped_track() { return LumpedTrack(60.0, 1.2e8, 1.5e5); }

// 20 mrad parabolic (the default-like case) or 40 mrad straight (loses contact).
ImpactModel dip_model(JointShape shape = JointShape::parabolic) {
  const double angle = shape == JointShape::parabolic ? 0.02 : 0.04;
  return ImpactModel(ModalWheel::representative(), default_track(), HertzContact(),
                     Excitation::dipped_joint(angle, 0.5, 0.51235, shape), kW, kV);
}

void print_stats(const char* what, const ImpactResult& r) {
  const SolverStats& s = r.stats;
  std::printf(
      "[ info ] %s %s: peak %.10g N at %.8f s; steps %ld, rhs %ld, jac %ld, newton %ld, "
      "conv fails %ld, err fails %ld, roots %ld, breakpoint stops %ld, extrema %ld, order %d, "
      "last h %.3g s, %.1f ms\n",
      what, s.method.c_str(), r.peak_force, r.peak_time, s.steps, s.rhs_evaluations,
      s.jacobian_evaluations, s.nonlinear_iterations, s.nonlinear_convergence_failures,
      s.error_test_failures, s.root_events, s.breakpoint_stops, s.force_extrema, s.last_order,
      s.last_step, s.wall_time * 1e3);
}

TEST(Cvode, QuietStartKeepsTheStaticLoad) {
  for (int which = 0; which < 2; ++which) {
    for (CvodeVariant v : {CvodeVariant::bdf, CvodeVariant::adams}) {
      const ImpactModel m =
          which == 0 ? ImpactModel(ModalWheel::representative(), lumped_track(),
                                   HertzContact(), Excitation(), kW, kV)
                     : ImpactModel(ModalWheel::representative(), default_track(),
                                   HertzContact(), Excitation(), kW, kV);
      CvodeOptions o;
      o.variant = v;
      o.rtol = 1e-10;
      for (bool grid : {false, true}) {
        if (grid) o.output_dt = 1e-4;
        const ImpactResult r = m.simulate_cvode(0.1, o);
        ASSERT_GE(r.time.size(), 2);
        EXPECT_DOUBLE_EQ(r.time[r.time.size() - 1], 0.1);
        EXPECT_LT((r.contact_force.array() - kW).abs().maxCoeff(), 1e-9 * kW)
            << r.stats.method << " track " << which;
        EXPECT_TRUE(r.contact_loss_intervals.empty());
        EXPECT_EQ(r.stats.root_events, 0);
        if (grid) {
          EXPECT_EQ(r.time.size(), 1001);
        }
      }
    }
  }
}

TEST(Cvode, ZeroModalInitialConditionsDisturbTheForce) {
  const ImpactModel m(ModalWheel::representative(), default_track(), HertzContact(),
                      Excitation(), kW, kV);
  CvodeOptions o;
  o.rtol = 1e-10;
  o.initial_condition = InitialCondition::zero_modal;
  const ImpactResult r = m.simulate_cvode(0.1, o);
  EXPECT_GT((r.contact_force.array() - kW).abs().maxCoeff(), 0.01 * kW);
  ASSERT_FALSE(r.contact_loss_intervals.empty());
  EXPECT_EQ(r.contact_loss_intervals.front().first, 0.0);
  EXPECT_GE(r.stats.root_events, 1);  // at least the landing
}

TEST(Cvode, BdfAndAdamsAgreeWithAFineRk4AtADippedJoint) {
  const ImpactModel m = dip_model();
  const double t_end = 0.04;
  Rk4Options ro;
  ro.dt = 1e-7;
  ro.output_dt = 1e-6;
  const ImpactResult ref = m.simulate_rk4(t_end, ro);
  std::printf("[ info ] rk4 dt 1e-7: peak %.10g N at %.8f s, %ld steps, %.1f ms\n",
              ref.peak_force, ref.peak_time, ref.stats.steps, ref.stats.wall_time * 1e3);
  ASSERT_GT(ref.peak_force, 2.0 * kW);
  for (CvodeVariant v : {CvodeVariant::bdf, CvodeVariant::adams}) {
    CvodeOptions o;
    o.variant = v;
    o.rtol = 1e-10;
    const ImpactResult every = m.simulate_cvode(t_end, o);
    print_stats("dipped joint, every step", every);
    EXPECT_LT(std::abs(every.peak_force - ref.peak_force), 1e-6 * ref.peak_force);
    EXPECT_NEAR(every.peak_time, ref.peak_time, 2e-6);
    EXPECT_EQ(every.stats.breakpoint_stops, 1);
    EXPECT_GT(every.stats.jacobian_evaluations, 0);
    EXPECT_GT(every.stats.force_extrema, 0);
    EXPECT_TRUE(every.contact_loss_intervals.empty());
    // Same output grid as the reference: the whole force history agrees.
    o.output_dt = 1e-6;
    const ImpactResult grid = m.simulate_cvode(t_end, o);
    ASSERT_EQ(grid.time.size(), ref.time.size());
    EXPECT_EQ(grid.time, ref.time);
    const double dev = (grid.contact_force - ref.contact_force).cwiseAbs().maxCoeff();
    std::printf("[ info ]   on the 1 us grid: max |f - f_rk4| = %.3g N\n", dev);
    EXPECT_LT(dev, 1e-5 * ref.peak_force);
    EXPECT_LT(std::abs(grid.peak_force - ref.peak_force), 1e-6 * ref.peak_force);
  }
}

TEST(Cvode, StraightDipLosesContactAndRootsLocateIt) {
  const ImpactModel m = dip_model(JointShape::straight);
  Rk4Options ro;
  ro.dt = 1e-7;
  ro.output_dt = 1e-6;
  const ImpactResult ref = m.simulate_rk4(0.04, ro);
  ASSERT_FALSE(ref.contact_loss_intervals.empty());
  for (CvodeVariant v : {CvodeVariant::bdf, CvodeVariant::adams}) {
    CvodeOptions o;
    o.variant = v;
    o.rtol = 1e-9;
    const ImpactResult r = m.simulate_cvode(0.04, o);
    print_stats("straight dip", r);
    ASSERT_FALSE(r.contact_loss_intervals.empty());
    EXPECT_EQ(r.stats.root_events, static_cast<long>(2 * r.contact_loss_intervals.size()));
    ASSERT_EQ(r.contact_loss_intervals.size(), ref.contact_loss_intervals.size());
    for (std::size_t i = 0; i < r.contact_loss_intervals.size(); ++i) {
      std::printf("[ info ]   lost %.8f .. %.8f s (rk4 %.8f .. %.8f)\n",
                  r.contact_loss_intervals[i].first, r.contact_loss_intervals[i].second,
                  ref.contact_loss_intervals[i].first, ref.contact_loss_intervals[i].second);
      EXPECT_NEAR(r.contact_loss_intervals[i].first, ref.contact_loss_intervals[i].first, 1e-7);
      EXPECT_NEAR(r.contact_loss_intervals[i].second, ref.contact_loss_intervals[i].second,
                  1e-7);
    }
    EXPECT_LT(std::abs(r.peak_force - ref.peak_force), 1e-5 * ref.peak_force);
  }
  {
    // With an output grid too (roots and restarts between output times).
    CvodeOptions g;
    g.rtol = 1e-9;
    g.output_dt = 1e-6;
    const ImpactResult r = m.simulate_cvode(0.04, g);
    ASSERT_EQ(r.time.size(), ref.time.size());
    // One root per sign change of delta in the fine RK4 reference (dt = 0.1 us, sign
    // changes located step by step): a loss, and a landing unless still lost at t_end.
    long sign_changes = 0;
    for (const auto& iv : ref.contact_loss_intervals) sign_changes += iv.second < 0.04 ? 2 : 1;
    EXPECT_GE(sign_changes, 2);
    EXPECT_EQ(r.stats.root_events, sign_changes);
    const double dev = (r.contact_force - ref.contact_force).cwiseAbs().maxCoeff();
    std::printf("[ info ] straight dip on the 1 us grid: max |f - f_rk4| = %.3g N\n", dev);
    EXPECT_LT(dev, 1e-4 * ref.peak_force);
    // The in-contact flags agree except possibly at a sample right at a loss / landing.
    EXPECT_LE((r.in_contact != ref.in_contact).count(), 4);
    EXPECT_GT((!r.in_contact).count(), 1000);
  }
  CvodeOptions o;
  o.rtol = 1e-9;
  const ImpactResult parabolic = dip_model(JointShape::parabolic).simulate_cvode(0.04, o);
  EXPECT_TRUE(parabolic.contact_loss_intervals.empty());
  EXPECT_EQ(parabolic.stats.root_events, 0);
}


TEST(Cvode, SmallHarmonicExcitationMatchesTheLinearisedReceptance) {
  Eigen::VectorXd fw(2), mw(2), zw(2);
  fw << 1500, 3000;
  mw << 100, 150;
  zw << 0.05, 0.05;
  const ModalWheel wheel(600.0, fw, mw, zw);
  const LumpedTrack track(40.0, 1e8, 2e5);
  const double f_hz = 300.0, a = 1e-7;
  const ImpactModel m(wheel, track, HertzContact(), Excitation::harmonic(a, kV / f_hz), kW, kV);
  CvodeOptions o;
  o.rtol = 1e-9;
  o.output_dt = 1e-5;
  const ImpactResult r = m.simulate_cvode(0.1, o);
  EXPECT_TRUE(r.in_contact.all());
  Eigen::VectorXd f(1);
  f << f_hz;
  const std::complex<double> want =
      -a / (wheel.receptance(f)[0] + track.receptance(f)[0] + 1.0 / HertzContact().linear_stiffness(kW));
  const std::complex<double> got = modalcpp_test::fit_harmonic(r, 2.0 * kPi * f_hz, 0.05);
  std::printf("[ info ] linear check (cvode): |F| %.6g vs %.6g N\n", std::abs(got), std::abs(want));
  EXPECT_LT(std::abs(got - want) / std::abs(want), 1e-2);
}

TEST(Cvode, TooMuchWorkRaisesSolverErrorNamingTheFlag) {
  const ImpactModel m = dip_model();
  for (bool grid : {true, false}) {
    CvodeOptions o;
    o.max_num_steps = 10;
    if (grid) o.output_dt = 1e-3;
    try {
      m.simulate_cvode(0.04, o);
      ADD_FAILURE() << "no SolverError";
    } catch (const SolverError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find("CV_TOO_MUCH_WORK"), std::string::npos) << msg;
      EXPECT_NE(msg.find("max_num_steps"), std::string::npos) << msg;
      EXPECT_NE(msg.find("currently 10"), std::string::npos) << msg;
      EXPECT_EQ(e.flag(), "CV_TOO_MUCH_WORK");
      EXPECT_GT(e.time(), 0.0);
      EXPECT_LT(e.time(), 1e-3);
      std::printf("[ info ] %s\n", msg.c_str());
    }
  }
}

TEST(Cvode, TwoThreadsGiveTheSequentialResults) {
  const ImpactModel m1 = dip_model(JointShape::parabolic);
  const ImpactModel m2 = dip_model(JointShape::straight);
  CvodeOptions o1, o2;
  o1.rtol = 1e-9;
  o2.rtol = 1e-9;
  o2.variant = CvodeVariant::adams;
  const ImpactResult s1 = m1.simulate_cvode(0.03, o1), s2 = m2.simulate_cvode(0.03, o2);
  ImpactResult p1, p2;
  std::thread a([&] { p1 = m1.simulate_cvode(0.03, o1); });
  std::thread b([&] { p2 = m2.simulate_cvode(0.03, o2); });
  a.join();
  b.join();
  EXPECT_EQ(p1.time, s1.time);
  EXPECT_EQ(p1.contact_force, s1.contact_force);
  EXPECT_EQ(p2.time, s2.time);
  EXPECT_EQ(p2.contact_force, s2.contact_force);
  EXPECT_EQ(p2.contact_loss_intervals, s2.contact_loss_intervals);
  EXPECT_EQ(p1.stats.steps, s1.stats.steps);
}

TEST(Cvode, OutputTimesAreExactMultiples) {
  const ImpactModel m = dip_model();
  CvodeOptions o;
  o.output_dt = 3e-5;
  const ImpactResult r = m.simulate_cvode(0.0301, o);  // 0.0301 is not a multiple
  ASSERT_EQ(r.time.size(), 1004);                      // 0, 3e-5, ..., 0.03009
  for (Eigen::Index i = 0; i < r.time.size(); ++i)
    EXPECT_EQ(r.time[i], static_cast<double>(i) * 3e-5);
  EXPECT_NO_THROW(r.spectrum());
  // Every-step output is increasing and contains the breakpoint exactly.
  o.output_dt.reset();
  const ImpactResult e = m.simulate_cvode(0.03, o);
  const double tb = m.breakpoint_times(0.03).at(0);
  bool found = false;
  for (Eigen::Index i = 1; i < e.time.size(); ++i) {
    EXPECT_GT(e.time[i], e.time[i - 1]);
    found = found || e.time[i] == tb;
  }
  EXPECT_TRUE(found);
  EXPECT_THROW(e.spectrum(), InvalidArgument);
}

TEST(Cvode, UserAtolIsUsed) {
  const ImpactModel m = dip_model();
  CvodeOptions loose, tight;
  loose.rtol = tight.rtol = 1e-6;
  loose.atol = Eigen::VectorXd::Constant(m.state_size(), 1e-3);  // far too loose
  const ImpactResult a = m.simulate_cvode(0.03, loose), b = m.simulate_cvode(0.03, tight);
  EXPECT_LT(a.stats.steps, b.stats.steps);
}

TEST(Cvode, BdfDefaultsRunAtAQuarterOfRtolAboveTheFloor) {
  // default_cvode_rtol: BDF at rtol / 4, never below 1e-9 (nor a requested rtol below it
  // changed); Adams at rtol.
  EXPECT_DOUBLE_EQ(default_cvode_rtol(1e-6, CvodeVariant::bdf), 2.5e-7);
  EXPECT_DOUBLE_EQ(default_cvode_rtol(1e-8, CvodeVariant::bdf), 2.5e-9);
  EXPECT_DOUBLE_EQ(default_cvode_rtol(2e-9, CvodeVariant::bdf), 1e-9);
  EXPECT_DOUBLE_EQ(default_cvode_rtol(1e-9, CvodeVariant::bdf), 1e-9);
  EXPECT_DOUBLE_EQ(default_cvode_rtol(1e-11, CvodeVariant::bdf), 1e-11);
  EXPECT_DOUBLE_EQ(default_cvode_rtol(1e-6, CvodeVariant::adams), 1e-6);
  const ImpactModel m = dip_model();
  CvodeOptions bdf, adams, explicit_atol;
  bdf.rtol = adams.rtol = explicit_atol.rtol = 1e-6;
  bdf.output_dt = adams.output_dt = explicit_atol.output_dt = 1e-5;
  adams.variant = CvodeVariant::adams;
  explicit_atol.atol = m.default_atol(1e-6);
  EXPECT_DOUBLE_EQ(m.simulate_cvode(0.01, bdf).stats.cvode_rtol, 2.5e-7);
  EXPECT_DOUBLE_EQ(m.simulate_cvode(0.01, adams).stats.cvode_rtol, 1e-6);
  EXPECT_DOUBLE_EQ(m.simulate_cvode(0.01, explicit_atol).stats.cvode_rtol, 1e-6);
}

TEST(Cvode, LongRunsGetATolerancePerLength) {
  // default_cvode_rtol(rtol, variant, t_end): x min(1, length / t_end), Adams' length
  // 10 ms, BDF's 30 ms, never below min(base, 1e-9).
  EXPECT_DOUBLE_EQ(default_cvode_rtol(1e-6, CvodeVariant::adams, 0.01), 1e-6);
  EXPECT_DOUBLE_EQ(default_cvode_rtol(1e-6, CvodeVariant::adams, 0.04), 2.5e-7);
  EXPECT_DOUBLE_EQ(default_cvode_rtol(1e-6, CvodeVariant::bdf, 0.03), 2.5e-7);
  EXPECT_DOUBLE_EQ(default_cvode_rtol(1e-6, CvodeVariant::bdf, 0.06), 1.25e-7);
  EXPECT_DOUBLE_EQ(default_cvode_rtol(1e-8, CvodeVariant::bdf, 0.3), 1e-9);
  EXPECT_DOUBLE_EQ(default_cvode_rtol(1e-8, CvodeVariant::adams, 1.0), 1e-9);
  EXPECT_DOUBLE_EQ(default_cvode_rtol(1e-11, CvodeVariant::adams, 1.0), 1e-11);
  const ImpactModel m = dip_model();
  CvodeOptions adams, explicit_atol;
  adams.rtol = explicit_atol.rtol = 1e-6;
  adams.output_dt = explicit_atol.output_dt = 1e-5;
  adams.variant = explicit_atol.variant = CvodeVariant::adams;
  explicit_atol.atol = m.default_atol(1e-6);
  EXPECT_DOUBLE_EQ(m.simulate_cvode(0.02, adams).stats.cvode_rtol, 5e-7);
  EXPECT_DOUBLE_EQ(m.simulate_cvode(0.02, explicit_atol).stats.cvode_rtol, 1e-6);
}

}  // namespace
}  // namespace modalcpp
