// ImpactModel::simulate_rk4: quiet start, linearised steady state, order of accuracy,
// breakpoint splitting, loss of contact, threads, output grid.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <thread>

#include "modalcpp/contact.hpp"
#include "modalcpp/core/errors.hpp"
#include "modalcpp/excitation.hpp"
#include "modalcpp/impact/impact_model.hpp"
#include "modalcpp/track.hpp"
#include "modalcpp/wheel.hpp"
#include "test_helpers.hpp"
#include "modalcpp/core/constants.hpp"

// Counting global operator new (this test binary only) for the allocation-free check.
namespace {
thread_local long g_allocations = 0;
}  // namespace
void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
// GCC flags free() on memory from operator new, not knowing that it is this file's own
// malloc-based replacement.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
// The nothrow forms too (std::stable_sort's temporary buffer uses them): replacing only
// some of the forms pairs this file's free() with the runtime's new under AddressSanitizer.
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  ++g_allocations;
  return std::malloc(n ? n : 1);
}
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

namespace modalcpp {
namespace {
constexpr double kW = 1e5;
constexpr double kV = 120.0 / 3.6;

TwoLayerTrack default_track() { return TwoLayerTrack(39.8, 5.81e8, 7.35e4, 362, 1.72e8, 2.33e5); }
LumpedTrack lumped_track() { return LumpedTrack(60.0, 1.2e8, 1.5e5); }

double max_relative_deviation(const Eigen::VectorXd& f, double ref) {
  return (f.array() - ref).abs().maxCoeff() / ref;
}

TEST(Rk4, QuietStartKeepsTheStaticLoadLumpedTrack) {
  const ImpactModel m(ModalWheel::representative(), lumped_track(), HertzContact(),
                      Excitation(), kW, kV);
  Rk4Options o;
  o.dt = 1e-6;
  const ImpactResult r = m.simulate_rk4(0.1, o);
  ASSERT_EQ(r.time.size(), 100001);
  EXPECT_DOUBLE_EQ(r.time[r.time.size() - 1], 0.1);
  EXPECT_LT(max_relative_deviation(r.contact_force, kW), 1e-9);
  EXPECT_TRUE(r.in_contact.all());
  EXPECT_TRUE(r.contact_loss_intervals.empty());
  EXPECT_EQ(r.stats.steps, 100000);  // t_end / dt
}

// Step and evaluation counts follow from the grid: ceil(t_end / dt) regular steps, plus
// one sub-step for every breakpoint strictly inside a step; four evaluations per step.
TEST(Rk4, StepCountIncludesTheSubStepsAtBreakpoints) {
  const ImpactModel m(ModalWheel::representative(), lumped_track(), HertzContact(),
                      Excitation::dipped_joint(0.02, 0.5, 0.51235), kW, kV);
  Rk4Options o;
  o.dt = 1e-6;
  const double t_end = 0.04;
  const std::vector<double> bps = m.breakpoint_times(t_end);
  long inside = 0;
  for (double t : bps) {
    const double k = t / o.dt;
    if (std::abs(k - std::round(k)) > 1e-6) ++inside;
  }
  ASSERT_GE(inside, 1);
  const ImpactResult r = m.simulate_rk4(t_end, o);
  EXPECT_EQ(r.stats.breakpoint_stops, inside);
  EXPECT_EQ(r.stats.steps, 40000 + inside);
  EXPECT_EQ(r.stats.rhs_evaluations, 4 * (40000 + inside));
  o.split_at_breakpoints = false;
  const ImpactResult plain = m.simulate_rk4(t_end, o);
  EXPECT_EQ(plain.stats.steps, 40000);
  EXPECT_EQ(plain.stats.breakpoint_stops, 0);
}

TEST(Rk4, QuietStartKeepsTheStaticLoadTwoLayerTrack) {
  const ImpactModel m(ModalWheel::representative(), default_track(), HertzContact(),
                      Excitation(), kW, kV);
  Rk4Options o;
  o.dt = 1e-6;
  const ImpactResult r = m.simulate_rk4(0.1, o);
  EXPECT_LT(max_relative_deviation(r.contact_force, kW), 1e-9);
  const double x_r0 = kW * default_track().static_compliance();
  EXPECT_LT((r.rail_displacement.array() - x_r0).abs().maxCoeff(), 1e-9 * x_r0);
}

TEST(Rk4, ZeroModalInitialConditionsDisturbTheForce) {
  for (int which = 0; which < 2; ++which) {
    const ImpactModel m =
        which == 0 ? ImpactModel(ModalWheel::representative(), lumped_track(), HertzContact(),
                                 Excitation(), kW, kV)
                   : ImpactModel(ModalWheel::representative(), default_track(), HertzContact(),
                                 Excitation(), kW, kV);
    Rk4Options o;
    o.dt = 1e-6;
    o.initial_condition = InitialCondition::zero_modal;
    const ImpactResult r = m.simulate_rk4(0.1, o);
    const double dev = max_relative_deviation(r.contact_force, kW);
    EXPECT_GT(dev, 0.01);
    std::printf("[ info ] zero modal start, track %d: max |f - W| / W = %.3g, peak %.4g N\n",
                which, dev, r.peak_force);
    // It starts out of contact (the wheel hangs above the deflected rail) and lands.
    ASSERT_FALSE(r.contact_loss_intervals.empty());
    EXPECT_EQ(r.contact_loss_intervals.front().first, 0.0);
    EXPECT_GT(r.contact_loss_intervals.front().second, 0.0);
  }
}

// Linearised frequency-domain answer. With r = a e^{i w t} and f = W + F e^{i w t}:
// the force pushes the wheel up (x_w = -alpha_w F) and the rail down (x_r = alpha_r F),
// and F = k_H (x_w - x_r - r), so F = -a / (alpha_w + alpha_r + 1 / k_H).
std::complex<double> linear_force(const ImpactModel& m, const Track& track, double a,
                                  double f_hz) {
  Eigen::VectorXd f(1);
  f << f_hz;
  const std::complex<double> aw = m.wheel().receptance(f)[0];
  const std::complex<double> ar = track.receptance(f)[0];
  const double kh = m.contact().linear_stiffness(m.load());
  return -a / (aw + ar + 1.0 / kh);
}


TEST(Rk4, SmallHarmonicExcitationMatchesTheLinearisedReceptance) {
  // A damped wheel (two flexible modes, 5 %) on a damped lumped track; 300 Hz lies
  // between the wheel/track resonance (~65 Hz) and the contact resonance (~1 kHz).
  Eigen::VectorXd fw(2), mw(2), zw(2);
  fw << 1500, 3000;
  mw << 100, 150;
  zw << 0.05, 0.05;
  const ModalWheel wheel(600.0, fw, mw, zw);
  const LumpedTrack track(40.0, 1e8, 2e5);
  const double f_hz = 300.0, a = 1e-7;
  const double wavelength = kV / f_hz;
  const ImpactModel m(wheel, track, HertzContact(), Excitation::harmonic(a, wavelength), kW, kV);
  Rk4Options o;
  o.dt = 1e-6;
  o.output_dt = 1e-5;
  const ImpactResult r = m.simulate_rk4(0.1, o);
  EXPECT_TRUE(r.in_contact.all());
  const std::complex<double> got = modalcpp_test::fit_harmonic(r, 2.0 * kPi * f_hz, 0.05);  // 15 periods
  const std::complex<double> want = linear_force(m, track, a, f_hz);
  std::printf("[ info ] linear check: |F| simulated %.6g N, linearised %.6g N; phase %.5f vs %.5f\n",
              std::abs(got), std::abs(want), std::arg(got), std::arg(want));
  EXPECT_LT(std::abs(got - want) / std::abs(want), 1e-2);
  // The sign convention matters: the opposite sign is far off.
  EXPECT_GT(std::abs(got + want) / std::abs(want), 1.0);
}

TEST(Rk4, FourthOrderOnASmoothCase) {
  // Representative wheel, two-layer track, harmonic roughness (no kinks, contact kept).
  const ImpactModel m(ModalWheel::representative(), default_track(), HertzContact(),
                      Excitation::harmonic(2e-6, 0.05), kW, kV);
  const double t_end = 0.01;
  auto run = [&](double dt) {
    Rk4Options o;
    o.dt = dt;
    o.output_dt = 8e-6;
    return m.simulate_rk4(t_end, o);
  };
  const ImpactResult ref = run(2.5e-7);
  ASSERT_TRUE(ref.in_contact.all());
  double err[3];
  const double dts[3] = {4e-6, 2e-6, 1e-6};
  for (int i = 0; i < 3; ++i) {
    const ImpactResult r = run(dts[i]);
    ASSERT_EQ(r.time.size(), ref.time.size());
    err[i] = (r.contact_force - ref.contact_force).cwiseAbs().maxCoeff();
  }
  const double p1 = std::log2(err[0] / err[1]), p2 = std::log2(err[1] / err[2]);
  std::printf("[ info ] RK4 force errors %.3g %.3g %.3g N: observed orders %.3f %.3f\n", err[0],
              err[1], err[2], p1, p2);
  EXPECT_GT(err[2], 0.0);
  EXPECT_NEAR(p1, 4.0, 0.3);
  EXPECT_NEAR(p2, 4.0, 0.3);
}

TEST(Rk4, SplittingAtTheDipBottomRestoresAccuracy) {
  // The bottom of the dip (a kink of r) at a time that is not on the dt grid.
  const ImpactModel m(ModalWheel::representative(), default_track(), HertzContact(),
                      Excitation::dipped_joint(0.02, 0.5, 0.51235), kW, kV);
  const std::vector<double> bp = m.breakpoint_times(0.03);
  ASSERT_EQ(bp.size(), 1u);
  const double frac = bp[0] / 1e-6 - std::floor(bp[0] / 1e-6);
  ASSERT_GT(frac, 0.1);
  ASSERT_LT(frac, 0.9);
  auto run = [&](double dt, bool split) {
    Rk4Options o;
    o.dt = dt;
    o.output_dt = 1e-5;
    o.split_at_breakpoints = split;
    return m.simulate_rk4(0.03, o);
  };
  const ImpactResult ref = run(1e-7, true);
  const ImpactResult with = run(1e-6, true), without = run(1e-6, false);
  EXPECT_EQ(with.stats.breakpoint_stops, 1);
  EXPECT_EQ(without.stats.breakpoint_stops, 0);
  EXPECT_EQ(with.stats.steps, 30001);
  const double e_with = (with.contact_force - ref.contact_force).cwiseAbs().maxCoeff();
  const double e_without = (without.contact_force - ref.contact_force).cwiseAbs().maxCoeff();
  std::printf("[ info ] dt 1e-6, force error vs dt 1e-7: split %.3g N, not split %.3g N\n",
              e_with, e_without);
  EXPECT_LT(e_with, 0.1 * e_without);
}

// Total dip angle 20 mrad (parabolic) or 40 mrad (straight V: sharp convex corners at
// the ends and a concave kink at the bottom).
ImpactModel dip_model(JointShape shape, double total_angle = 0.02) {
  return ImpactModel(ModalWheel::representative(), default_track(), HertzContact(),
                     Excitation::dipped_joint(total_angle, 0.5, 0.51235, shape), kW, kV);
}

TEST(Rk4, StraightDipLosesContactParabolicDipDoesNot) {
  // On this track a straight 20 mrad dip only unloads the wheel to ~5 kN (the rail
  // springs back up under the unloading wheel); 40 mrad makes it fly.
  Rk4Options o;
  o.dt = 1e-6;
  const ImpactResult straight = dip_model(JointShape::straight, 0.04).simulate_rk4(0.04, o);
  const ImpactResult parabolic = dip_model(JointShape::parabolic).simulate_rk4(0.04, o);
  ASSERT_FALSE(straight.contact_loss_intervals.empty());
  for (const auto& iv : straight.contact_loss_intervals) {
    EXPECT_LT(iv.first, iv.second);
    std::printf("[ info ] straight dip: contact lost %.6f .. %.6f s\n", iv.first, iv.second);
  }
  // Consistent with the samples: zero force inside each interval, positive outside
  // (located by linear interpolation between steps, so compare away from the ends).
  for (Eigen::Index i = 0; i < straight.time.size(); ++i) {
    const double t = straight.time[i];
    bool inside = false, near_end = false;
    for (const auto& iv : straight.contact_loss_intervals) {
      inside = inside || (t > iv.first && t < iv.second);
      near_end = near_end || std::abs(t - iv.first) < 1e-6 || std::abs(t - iv.second) < 1e-6;
    }
    if (near_end) continue;
    EXPECT_EQ(straight.in_contact[i], !inside) << "t = " << t;
    EXPECT_EQ(straight.contact_force[i] == 0.0, inside) << "t = " << t;
  }
  // The first loss follows the entry corner (x = 0.01235 m).
  EXPECT_GT(straight.contact_loss_intervals.front().first, 0.01235 / kV);
  EXPECT_LT(straight.contact_loss_intervals.front().first, 0.01235 / kV + 2e-3);
  EXPECT_TRUE(parabolic.contact_loss_intervals.empty());
  EXPECT_TRUE(parabolic.in_contact.all());
  EXPECT_GT(parabolic.peak_force, 2.0 * kW);
  // The straight 20 mrad dip: close to, but not, losing contact.
  const ImpactResult straight20 = dip_model(JointShape::straight).simulate_rk4(0.04, o);
  std::printf("[ info ] straight 20 mrad dip: minimum force %.4g N, %zu losses\n",
              straight20.contact_force.minCoeff(), straight20.contact_loss_intervals.size());
}

TEST(Rk4, OutputGridAndPeakRefinement) {
  const ImpactModel m = dip_model(JointShape::parabolic);
  Rk4Options every;
  every.dt = 1e-6;
  Rk4Options coarse = every;
  coarse.output_dt = 2e-5;
  const ImpactResult a = m.simulate_rk4(0.03, every);
  const ImpactResult b = m.simulate_rk4(0.03, coarse);
  ASSERT_EQ(b.time.size(), 1501);
  for (Eigen::Index i = 0; i < b.time.size(); ++i) {
    EXPECT_EQ(b.time[i], static_cast<double>(20 * i) * 1e-6);
    EXPECT_EQ(b.contact_force[i], a.contact_force[20 * i]);  // same steps, subsampled
  }
  EXPECT_NO_THROW(b.spectrum());
  EXPECT_NO_THROW(a.spectrum());  // every step of a t_end that is a multiple of dt
}

TEST(Rk4, ParabolaRefinesThePeakOfCoarseSamples) {
  // One trajectory (dt = 0.1 us) sampled on 0.1, 1 and 7 us grids.
  const ImpactModel m = dip_model(JointShape::parabolic);
  Rk4Options o;
  o.dt = 1e-7;
  const ImpactResult fine = m.simulate_rk4(0.03, o);
  EXPECT_GE(fine.peak_force, fine.contact_force.maxCoeff());
  for (int stride : {10, 70}) {
    o.output_dt = stride * 1e-7;
    const ImpactResult r = m.simulate_rk4(0.03, o);
    const double raw_err = fine.peak_force - r.contact_force.maxCoeff();
    const double refined_err = std::abs(fine.peak_force - r.peak_force);
    std::printf("[ info ] peak %.10g N at %.8f s; %.1f us samples: max sample off by %.3g N, "
                "refined by %.3g N\n",
                fine.peak_force, fine.peak_time, stride * 0.1, raw_err, refined_err);
    EXPECT_GT(raw_err, 0.0);
    EXPECT_LT(refined_err, 0.25 * raw_err);
    EXPECT_NEAR(r.peak_time, fine.peak_time, 0.2 * stride * 1e-7);
  }
}

TEST(Rk4, LastStepLandsOnTEnd) {
  const ImpactModel m = dip_model(JointShape::parabolic);
  Rk4Options o;
  o.dt = 1e-6;
  const ImpactResult c = m.simulate_rk4(1.005e-4, o);
  ASSERT_EQ(c.time.size(), 102);
  EXPECT_EQ(c.time[101], 1.005e-4);
  EXPECT_NEAR(c.stats.last_step, 0.5e-6, 1e-15);
  EXPECT_THROW(c.spectrum(), InvalidArgument);  // the shortened last interval
  o.output_dt = 1e-5;                            // grid samples only: 0 .. 1e-4
  const ImpactResult d = m.simulate_rk4(1.005e-4, o);
  EXPECT_EQ(d.time.size(), 11);
  EXPECT_DOUBLE_EQ(d.time[10], 1e-4);
  EXPECT_NO_THROW(d.spectrum());
}

TEST(Rk4, FactoredStepEqualsTheStageByStageStep) {
  for (int which = 0; which < 3; ++which) {
    const ImpactModel m =
        which == 0   ? dip_model(JointShape::parabolic)
        : which == 1 ? dip_model(JointShape::straight, 0.04)
                     : ImpactModel(ModalWheel::representative(), lumped_track(), HertzContact(),
                                   Excitation::harmonic(2e-6, 0.05), kW, kV);
    Rk4Options a;
    a.dt = 1e-6;
    Rk4Options b = a;
    b.factored_step = false;
    const ImpactResult fa = m.simulate_rk4(0.04, a), fb = m.simulate_rk4(0.04, b);
    const double dev = (fa.contact_force - fb.contact_force).cwiseAbs().maxCoeff();
    const double ddev = (fa.wheel_displacement - fb.wheel_displacement).cwiseAbs().maxCoeff();
    std::printf("[ info ] case %d: factored vs stage-by-stage: max |df| = %.3g N (peak %.6g N), "
                "max |dx_w| = %.3g m; %.1f vs %.1f ns/step\n",
                which, dev, fa.peak_force, ddev, 1e9 * fa.stats.wall_time / fa.stats.steps,
                1e9 * fb.stats.wall_time / fb.stats.steps);
    EXPECT_LT(dev, 1e-9 * fa.peak_force);
    EXPECT_LT(ddev, 1e-12);
    EXPECT_EQ(fa.contact_loss_intervals.size(), fb.contact_loss_intervals.size());
    for (std::size_t i = 0; i < std::min(fa.contact_loss_intervals.size(),
                                         fb.contact_loss_intervals.size()); ++i) {
      EXPECT_NEAR(fa.contact_loss_intervals[i].first, fb.contact_loss_intervals[i].first, 1e-12);
      EXPECT_NEAR(fa.contact_loss_intervals[i].second, fb.contact_loss_intervals[i].second,
                  1e-12);
    }
  }
}

TEST(Rk4, FactoredStepEqualsTheStageByStageStepForAWheelWithManyModes) {
  // 200 wheel modes (a rigid one and 199 up to 4 kHz, as an FE wheel's band could give):
  // the factored step's set-up goes block by block, and must still be the RK4 step.
  const int nw = 200;
  Eigen::VectorXd omega(nw), phi(nw), zeta(nw);
  for (int i = 0; i < nw; ++i) {
    omega[i] = i == 0 ? 0.0 : 2.0 * kPi * 20.0 * i;
    phi[i] = i == 0 ? 1.0 / std::sqrt(600.0) : 0.02 * std::cos(0.37 * i) / (1.0 + 0.01 * i);
    zeta[i] = i == 0 ? 0.0 : 1e-3 * (1.0 + 0.01 * i);
  }
  const ImpactModel m(ModalWheel::from_modes(omega, phi, zeta), default_track(), HertzContact(),
                      Excitation::dipped_joint(0.02, 0.5, 0.1), kW, kV);
  Rk4Options a;
  a.dt = 1e-6;
  Rk4Options b = a;
  b.factored_step = false;
  const ImpactResult fa = m.simulate_rk4(0.006, a), fb = m.simulate_rk4(0.006, b);
  const double dev = (fa.contact_force - fb.contact_force).cwiseAbs().maxCoeff();
  std::printf("[ info ] %d wheel modes: factored vs stage-by-stage: max |df| = %.3g N (peak %.6g "
              "N)\n", nw, dev, fa.peak_force);
  EXPECT_GT(fa.peak_force, 1.2 * kW);
  EXPECT_LT(dev, 1e-9 * fa.peak_force);
  EXPECT_GT(dev, 0.0);  // round-off differs: the factored step ran
  EXPECT_LT((fa.wheel_displacement - fb.wheel_displacement).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Rk4, StepLoopDoesNotAllocate) {
  // Same number of samples, twice the steps: a step loop that allocated would show up
  // as more allocations for the longer run.
  for (int which = 0; which < 2; ++which) {
    const ImpactModel m =
        which == 0 ? ImpactModel(ModalWheel::representative(), default_track(), HertzContact(),
                                 Excitation(), kW, kV)
                   : dip_model(JointShape::parabolic);
    m.rk4_stability_limit();  // computed once per model (cached), not per step
    for (bool factored : {true, false}) {
      Rk4Options a;
      a.dt = 1e-6;
      a.factored_step = factored;
      a.output_dt = 1e-3;
      Rk4Options b = a;
      b.output_dt = 2e-3;
      long counts[2];
      for (int k = 0; k < 2; ++k) {
        const long before = g_allocations;
        const ImpactResult r = m.simulate_rk4(k == 0 ? 0.02 : 0.04, k == 0 ? a : b);
        counts[k] = g_allocations - before;
        EXPECT_EQ(r.time.size(), 21);
        EXPECT_TRUE(r.contact_loss_intervals.empty());
      }
      EXPECT_GT(counts[0], 0);  // the counter works (setup and result allocate)
      EXPECT_EQ(counts[0], counts[1]) << "excitation " << which << " factored " << factored;
    }
  }
}

TEST(Rk4, TwoThreadsGiveTheSequentialResults) {
  const ImpactModel m1 = dip_model(JointShape::parabolic);
  const ImpactModel m2 = dip_model(JointShape::straight, 0.04);
  Rk4Options o;
  o.dt = 1e-6;
  const ImpactResult s1 = m1.simulate_rk4(0.03, o), s2 = m2.simulate_rk4(0.03, o);
  ImpactResult p1, p2;
  std::thread a([&] { p1 = m1.simulate_rk4(0.03, o); });
  std::thread b([&] { p2 = m2.simulate_rk4(0.03, o); });
  a.join();
  b.join();
  EXPECT_EQ(p1.contact_force, s1.contact_force);
  EXPECT_EQ(p2.contact_force, s2.contact_force);
  EXPECT_EQ(p2.contact_loss_intervals, s2.contact_loss_intervals);
  EXPECT_NE(s1.contact_force, s2.contact_force);
}

// The time per step is measured in benchmarks/bench_rk4_step.py; here only what those
// runs must satisfy: the output grid and a measured wall time.
TEST(Rk4, RunsReportTheirGridAndWallTime) {
  const ImpactModel m(ModalWheel::representative(), default_track(), HertzContact(),
                      Excitation::dipped_joint(0.02, 0.5, 0.51235), kW, kV);
  Rk4Options o;
  o.dt = 1e-6;
  o.output_dt = 1e-4;
  for (bool factored : {true, false}) {
    o.factored_step = factored;
    const ImpactResult r = m.simulate_rk4(0.1, o);
    ASSERT_EQ(r.time.size(), 1001);
    EXPECT_GT(r.stats.wall_time, 0.0);
  }
}

}  // namespace
}  // namespace modalcpp
