// modalcpp::accuracy: compare(), RK4 convergence (smooth and dipped-joint cases), CVODE
// tolerance study, work/precision and recommendation, fingerprints, bad arguments.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <string>

#include "modalcpp/accuracy.hpp"
#include "modalcpp/contact.hpp"
#include "modalcpp/core/errors.hpp"
#include "modalcpp/excitation.hpp"
#include "modalcpp/impact/impact_model.hpp"
#include "modalcpp/track.hpp"
#include "modalcpp/wheel.hpp"

namespace modalcpp {
namespace {

namespace acc = modalcpp::accuracy;

constexpr double kW = 1e5;
constexpr double kV = 120.0 / 3.6;

// Small harmonic roughness: 1 um at 0.08 m (417 Hz at 120 km/h); contact is never lost.
ImpactModel smooth_model(double amplitude = 1e-6, double wavelength = 0.08, double load = kW,
                         double speed = kV, double start = 0.0) {
  return ImpactModel(ModalWheel::representative(), TwoLayerTrack::uic60_medium(),
                     HertzContact(9.41e10), Excitation::harmonic(amplitude, wavelength), load,
                     speed, start);
}

// The default case: 20 mrad parabolic dipped joint, half length 0.5 m; the kink (bottom)
// is at x = 0.51235 m, t = 15.37 ms, not on any step grid used here.
ImpactModel dip_model(JointShape shape = JointShape::parabolic, double angle = 0.02) {
  return ImpactModel(ModalWheel::representative(), TwoLayerTrack::uic60_medium(),
                     HertzContact(9.41e10), Excitation::dipped_joint(angle, 0.5, 0.51235, shape),
                     kW, kV);
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

bool any_note(const std::vector<std::string>& notes, const std::string& part) {
  return std::any_of(notes.begin(), notes.end(),
                     [&](const std::string& n) { return contains(n, part); });
}

// f must throw InvalidArgument whose message starts with "<name>:" and contains `words`.
void expect_invalid(const std::function<void()>& f, const std::string& name,
                    const std::string& words) {
  try {
    f();
    ADD_FAILURE() << "no InvalidArgument (expected \"" << name << ": ... " << words << "\")";
  } catch (const InvalidArgument& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind(name + ":", 0), 0u) << m;
    EXPECT_TRUE(contains(m, words)) << "\"" << m << "\" lacks \"" << words << "\"";
  }
}

void print_study(const char* what, const acc::ConvergenceStudy& s) {
  std::printf("[ info ] %s: reference %s, est. errors peak %.3g max %.3g\n", what,
              s.reference.description.c_str(), s.reference.estimated_peak_force_error,
              s.reference.estimated_max_force_error);
  for (const acc::ConvergenceRow& r : s.rows) {
    std::printf("[ info ]   dt %.3g: peak err %.3e max err %.3e rms %.3e order %.3f "
                "(peak %.3f) rhs %ld %.2f ms\n",
                r.dt, r.peak_force_error, r.max_force_error, r.rms_force_error,
                r.observed_order, r.observed_order_peak, r.rhs_evaluations, r.wall_time * 1e3);
  }
  std::printf("[ info ]   %s\n", s.verdict.c_str());
}

// ------------------------------------------------------------------ compare

TEST(AccuracyCompare, ResultComparedWithItselfGivesExactZeros) {
  // A 40 mrad straight dip loses contact: the interval metrics are exercised too.
  const ImpactModel m = dip_model(JointShape::straight, 0.04);
  Rk4Options o;
  o.dt = 2e-6;
  const ImpactResult r = m.simulate_rk4(0.025, o);
  ASSERT_FALSE(r.contact_loss_intervals.empty());
  const acc::Comparison c = acc::compare(r, r);
  EXPECT_FALSE(c.interpolated);
  EXPECT_TRUE(c.note.empty());
  EXPECT_EQ(c.samples, r.time.size());
  EXPECT_EQ(c.t_first, 0.0);
  EXPECT_EQ(c.t_last, 0.025);
  for (const acc::SeriesDifference* d : {&c.force, &c.wheel_displacement, &c.rail_displacement}) {
    EXPECT_EQ(d->max_abs, 0.0);
    EXPECT_EQ(d->rms_abs, 0.0);
    EXPECT_EQ(d->max_rel, 0.0);
    EXPECT_EQ(d->rms_rel, 0.0);
    EXPECT_GT(d->scale, 0.0);
  }
  EXPECT_EQ(c.force.scale, r.peak_force);
  EXPECT_EQ(c.peak_force_difference, 0.0);
  EXPECT_EQ(c.peak_force_relative, 0.0);
  EXPECT_EQ(c.peak_time_difference, 0.0);
  EXPECT_EQ(c.contact_losses_a, static_cast<long>(r.contact_loss_intervals.size()));
  EXPECT_EQ(c.contact_losses_b, c.contact_losses_a);
  EXPECT_FALSE(c.contact_losses_mismatch);
  EXPECT_EQ(c.contact_loss_time_difference, 0.0);
}

TEST(AccuracyCompare, DifferentGridsAreInterpolatedAndSaySo) {
  const ImpactModel m = smooth_model(2e-5, 0.05);  // larger, faster roughness: visible f''
  Rk4Options o;
  o.dt = 1e-6;
  const ImpactResult fine = m.simulate_rk4(0.005, o);
  o.output_dt = 4e-6;
  const ImpactResult coarse = m.simulate_rk4(0.005, o);  // the same steps, every 4th kept
  ASSERT_EQ(coarse.time.size(), 1251);

  // Coarse against fine: fine is "interpolated" at its own nodes: exact.
  const acc::Comparison c1 = acc::compare(coarse, fine);
  EXPECT_TRUE(c1.interpolated);
  EXPECT_TRUE(contains(c1.note, "interpolated"));
  EXPECT_EQ(c1.samples, coarse.time.size());
  EXPECT_EQ(c1.force.max_abs, 0.0);
  EXPECT_EQ(c1.wheel_displacement.max_abs, 0.0);
  EXPECT_EQ(c1.rail_displacement.max_abs, 0.0);
  // Each result keeps its own peak: the parabola on the 4 us grid differs.
  EXPECT_NE(c1.peak_force_difference, 0.0);
  EXPECT_EQ(c1.peak_force_a, coarse.peak_force);
  EXPECT_EQ(c1.peak_force_b, fine.peak_force);

  // Fine against coarse: linear interpolation error h^2 |f''| / 8 at mid-intervals.
  const acc::Comparison c2 = acc::compare(fine, coarse);
  EXPECT_TRUE(c2.interpolated);
  EXPECT_TRUE(contains(c2.note, "interpolated linearly"));
  EXPECT_EQ(c2.samples, fine.time.size());
  double f2 = 0.0;  // max |f''| from second differences of the fine samples
  for (Eigen::Index i = 1; i + 1 < fine.time.size(); ++i) {
    f2 = std::max(f2, std::abs(fine.contact_force[i + 1] - 2.0 * fine.contact_force[i] +
                               fine.contact_force[i - 1]) / (1e-6 * 1e-6));
  }
  const double bound = 4e-6 * 4e-6 * f2 / 8.0;
  std::printf("[ info ] interpolation: max |df| %.4g N, h^2 max|f''|/8 = %.4g N\n",
              c2.force.max_abs, bound);
  EXPECT_GT(c2.force.max_abs, 0.5 * bound);
  EXPECT_LT(c2.force.max_abs, 1.1 * bound);

  // Partial overlap: only a's samples within b's span are compared, and the note says so.
  ImpactResult half = fine;
  const Eigen::Index nh = 2001;  // t <= 2 ms
  half.time = fine.time.head(nh);
  half.contact_force = fine.contact_force.head(nh);
  half.wheel_displacement = fine.wheel_displacement.head(nh);
  half.rail_displacement = fine.rail_displacement.head(nh);
  const acc::Comparison c3 = acc::compare(coarse, half);
  EXPECT_TRUE(c3.interpolated);
  EXPECT_EQ(c3.samples, 501);
  EXPECT_DOUBLE_EQ(c3.t_last, 2e-3);
  EXPECT_EQ(c3.force.max_abs, 0.0);
  EXPECT_TRUE(contains(c3.note, "not compared"));

  // Disjoint spans cannot be compared.
  ImpactResult later = fine;
  later.time.array() += 0.01;
  expect_invalid([&] { acc::compare(fine, later); }, "b", "time spans do not overlap");
}

TEST(AccuracyCompare, RejectsMalformedResults) {
  const ImpactModel m = smooth_model();
  Rk4Options o;
  o.dt = 1e-5;
  const ImpactResult r = m.simulate_rk4(0.001, o);
  expect_invalid([&] { acc::compare(ImpactResult{}, r); }, "a", "no samples");
  ImpactResult bad = r;
  bad.contact_force.conservativeResize(bad.contact_force.size() - 1);
  expect_invalid([&] { acc::compare(r, bad); }, "b", "contact_force has");
  bad = r;
  bad.time[3] = bad.time[2];
  expect_invalid([&] { acc::compare(r, bad); }, "b", "strictly increasing");
  bad = r;
  bad.wheel_displacement[5] = std::numeric_limits<double>::quiet_NaN();
  expect_invalid([&] { acc::compare(bad, r); }, "a", "not finite");
}

// ------------------------------------------------------------------ RK4 convergence

TEST(AccuracyStudy, SmoothCaseRk4ConvergesAtOrderFour) {
  const ImpactModel m = smooth_model();
  const double t_end = 0.01;
  // Reference: RK4 at 1.25e-7 s (16x finer than the finest run), self-checked at 2.5e-7 s.
  acc::ConvergenceOptions o;
  o.reference.method = acc::ReferenceMethod::rk4;
  const acc::ConvergenceStudy s =
      acc::convergence_study(m, t_end, {1.6e-5, 8e-6, 4e-6, 2e-6}, std::nullopt, o);
  print_study("smooth, RK4 reference", s);
  EXPECT_TRUE(contains(s.reference.description, "rk4 dt=1.25e-07 s"));
  EXPECT_TRUE(s.reference.result.contact_loss_intervals.empty());
  EXPECT_TRUE(s.reference.result.in_contact.all());
  EXPECT_EQ(s.output_dt, 1.6e-5);
  ASSERT_EQ(s.rows.size(), 4u);
  EXPECT_TRUE(std::isnan(s.rows[0].observed_order));
  for (std::size_t i = 0; i < s.rows.size(); ++i) {
    const acc::ConvergenceRow& r = s.rows[i];
    EXPECT_FALSE(r.failed);
    EXPECT_FALSE(r.comparison.interpolated) << "dt " << r.dt;
    // The measured error is far above what the reference can resolve.
    EXPECT_GT(r.max_force_error, 100.0 * s.reference.estimated_max_force_error) << "dt " << r.dt;
    EXPECT_EQ(r.rhs_evaluations, 4 * r.steps);
    if (i == 0) continue;
    EXPECT_NEAR(r.observed_order, 4.0, 0.3) << "dt " << r.dt;
    const double p = std::log(s.rows[i - 1].max_force_error / r.max_force_error) / std::log(2.0);
    EXPECT_NEAR(r.observed_order, p, 1e-12);
  }
  EXPECT_FALSE(s.reference_limited);
  EXPECT_TRUE(s.converged) << s.verdict;
  EXPECT_EQ(s.verdict.rfind("converged", 0), 0u) << s.verdict;

  // The independent CVODE BDF reference (rtol 1e-13) confirms the errors it can resolve.
  acc::ConvergenceOptions oc;
  oc.reference.rtol = 1e-13;
  oc.output_dt = 1.6e-5;
  const acc::ConvergenceStudy sc =
      acc::convergence_study(m, t_end, {1.6e-5, 8e-6}, std::nullopt, oc);
  print_study("smooth, CVODE reference", sc);
  EXPECT_TRUE(contains(sc.reference.description, "cvode-bdf rtol=1e-13"));
  // Both measurements of one run's max force error may differ by at most the two
  // references' errors (triangle inequality in the max norm), which their self-estimates
  // stand for. (The peak self-estimate is not a bound: CVODE's 1e-12 and 1e-13 runs
  // agree on the peak better than either agrees with RK4, so the peak is only checked
  // where the run's own error dominates.)
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_GT(sc.rows[i].max_force_error, 10.0 * sc.reference.estimated_max_force_error);
    EXPECT_LE(std::abs(sc.rows[i].max_force_error - s.rows[i].max_force_error),
              sc.reference.estimated_max_force_error + s.reference.estimated_max_force_error)
        << "dt " << sc.rows[i].dt;
  }
  EXPECT_NEAR(sc.rows[0].peak_force_error / s.rows[0].peak_force_error, 1.0, 0.01);
}

TEST(AccuracyStudy, DippedJointFinestRk4AgreesWithTightCvode) {
  const ImpactModel m = dip_model();
  const double t_end = 0.018;  // the kink at 15.4 ms and the peak after it are inside
  const acc::ConvergenceStudy s = acc::convergence_study(m, t_end, {8e-6, 4e-6, 2e-6, 1e-6});
  print_study("dipped joint, default reference", s);
  for (const std::string& n : s.notes) std::printf("[ info ]   note: %s\n", n.c_str());
  EXPECT_TRUE(contains(s.reference.description, "cvode-bdf rtol=1e-12 (checked at rtol=1e-11)"));
  EXPECT_GT(s.reference.result.peak_force, 2.0 * kW);
  EXPECT_GT(s.reference.result.peak_time, 0.0154);
  EXPECT_EQ(s.breakpoints_in_window, 1);
  EXPECT_TRUE(any_note(s.notes, "split at the 1 excitation breakpoint"));
  ASSERT_EQ(s.rows.size(), 4u);
  // The finest run agrees with the tight CVODE reference to 1e-6 in peak force.
  EXPECT_EQ(s.rows.back().dt, 1e-6);
  EXPECT_LT(s.rows.back().peak_force_error, 1e-6);
  // Steps split at the kink: order 4 on the force history, as measured.
  for (std::size_t i = 1; i < s.rows.size(); ++i) {
    EXPECT_NEAR(s.rows[i].observed_order, 4.0, 0.3) << "dt " << s.rows[i].dt;
  }
  EXPECT_TRUE(s.converged) << s.verdict;

  // Plain RK4 across the kink (as in the paper), against the same reference: the study
  // must show the order collapse, not hide it.
  acc::ConvergenceOptions o;
  o.rk4.split_at_breakpoints = false;
  const acc::ConvergenceStudy p = acc::convergence_study(m, t_end, {8e-6, 4e-6, 2e-6, 1e-6},
                                                         s.reference, o);
  print_study("dipped joint, steps straddle the kink", p);
  EXPECT_TRUE(any_note(p.notes, "not split at the 1 excitation breakpoint"));
  EXPECT_FALSE(p.reference_limited);
  for (std::size_t i = 0; i < p.rows.size(); ++i) {
    EXPECT_GT(p.rows[i].max_force_error, s.rows[i].max_force_error) << "dt " << p.rows[i].dt;
    if (i > 0) {
      EXPECT_LT(p.rows[i].observed_order, 3.0) << "dt " << p.rows[i].dt;
    }
  }
  EXPECT_FALSE(p.converged);
  EXPECT_TRUE(contains(p.verdict, "kink")) << p.verdict;
}

// ------------------------------------------------------------------ CVODE tolerances

TEST(AccuracyStudy, CvodeErrorFallsWithTheTolerance) {
  const ImpactModel m = smooth_model();
  const double t_end = 0.01;
  for (CvodeVariant v : {CvodeVariant::bdf, CvodeVariant::adams}) {
    // Any order is accepted; rows come out loosest first.
    const acc::ToleranceStudy s = acc::tolerance_study(m, t_end, {1e-7, 1e-5, 1e-8, 1e-6}, v);
    std::printf("[ info ] %s against %s (est. peak err %.2g):\n", s.method.c_str(),
                s.reference.description.c_str(), s.reference.estimated_peak_force_error);
    for (const acc::ToleranceRow& r : s.rows) {
      std::printf("[ info ]   rtol %.0e: peak err %.3e (%.3g x rtol) max err %.3e (%.3g x "
                  "rtol) steps %ld rhs %ld jac %ld %.2f ms\n",
                  r.rtol, r.peak_force_error, r.peak_error_ratio, r.max_force_error,
                  r.max_error_ratio, r.steps, r.rhs_evaluations, r.jacobian_evaluations,
                  r.wall_time * 1e3);
    }
    std::printf("[ info ]   %s\n", s.verdict.c_str());
    EXPECT_TRUE(contains(s.reference.description, "rk4 dt="));
    EXPECT_EQ(s.output_dt, 1e-5);
    ASSERT_EQ(s.rows.size(), 4u);
    const double expected[] = {1e-5, 1e-6, 1e-7, 1e-8};
    for (std::size_t i = 0; i < 4; ++i) {
      const acc::ToleranceRow& r = s.rows[i];
      EXPECT_EQ(r.rtol, expected[i]);
      ASSERT_FALSE(r.failed) << r.failure;
      EXPECT_FALSE(r.comparison.interpolated);
      // Resolvable against the reference, and the tolerance holds (issue 10's goal: peak
      // within 10 x rtol, force history within 30 x rtol). The peak error of the loosest
      // runs can be far below rtol by luck (Adams rtol 1e-5: 7e-4 x rtol), so it is
      // bounded, not required to fall; the history error must fall.
      EXPECT_GT(r.peak_force_error, 100.0 * s.reference.estimated_peak_force_error);
      EXPECT_LE(r.peak_force_error, 10.0 * r.rtol) << s.method << " rtol " << r.rtol;
      EXPECT_LE(r.max_force_error, 30.0 * r.rtol) << s.method << " rtol " << r.rtol;
      EXPECT_DOUBLE_EQ(r.peak_error_ratio, r.peak_force_error / r.rtol);
      EXPECT_GT(r.rhs_evaluations, 0);
      EXPECT_GT(r.jacobian_evaluations, 0);
      if (i > 0) {
        EXPECT_LT(r.max_force_error, s.rows[i - 1].max_force_error);
      }
    }
    EXPECT_TRUE(s.max_error_monotone) << s.verdict;
    EXPECT_LE(s.worst_peak_error_ratio, 10.0);
    EXPECT_FALSE(s.reference_limited);
    EXPECT_GT(s.rows.back().rhs_evaluations, s.rows.front().rhs_evaluations);

    // With a 100x tighter atol (same rtols, same reference) every run is more accurate:
    // the default atol, not rtol, limits CVODE here.
    acc::ToleranceOptions o;
    o.atol_scale = 1e-2;
    const acc::ToleranceStudy t =
        acc::tolerance_study(m, t_end, {1e-5, 1e-6, 1e-7, 1e-8}, v, s.reference, o);
    ASSERT_EQ(t.rows.size(), 4u);
    EXPECT_TRUE(any_note(t.notes, "default_atol(rtol) * 0.01"));
    for (std::size_t i = 0; i < 4; ++i) {
      std::printf("[ info ]   atol x 0.01, rtol %.0e: peak err %.3e max err %.3e rhs %ld\n",
                  t.rows[i].rtol, t.rows[i].peak_force_error, t.rows[i].max_force_error,
                  t.rows[i].rhs_evaluations);
      EXPECT_LT(t.rows[i].max_force_error, s.rows[i].max_force_error) << "rtol " << t.rows[i].rtol;
      EXPECT_LT(t.rows[i].peak_force_error, s.rows[i].peak_force_error) << "rtol " << t.rows[i].rtol;
    }
  }
}

// ------------------------------------------------------------------ work / precision

TEST(AccuracyStudy, WorkPrecisionUsesOneReferenceAndRecommends) {
  const ImpactModel m = smooth_model();
  const double t_end = 0.005;
  const acc::WorkPrecision wp =
      acc::work_precision(m, t_end, {1.6e-5, 8e-6, 4e-6}, {1e-8, 1e-4, 1e-6});
  EXPECT_TRUE(contains(wp.reference.description, "rk4 dt=1.25e-07 s"));
  ASSERT_EQ(wp.points.size(), 3u + 2u * 3u);
  EXPECT_EQ(wp.points[0].label, "rk4 dt=1.6e-05 s");
  EXPECT_EQ(wp.points[3].label, "cvode-bdf rtol=0.0001");
  EXPECT_EQ(wp.points[8].label, "cvode-adams rtol=1e-08");
  for (const acc::WorkPrecisionPoint& p : wp.points) {
    std::printf("[ info ] %-24s peak err %.3e max err %.3e rhs %ld %.2f ms\n", p.label.c_str(),
                p.peak_force_error, p.max_force_error, p.rhs_evaluations, p.wall_time * 1e3);
    EXPECT_FALSE(p.failed) << p.failure;
  }

  // One point reproduced by hand against the common reference.
  Rk4Options o;
  o.dt = 8e-6;
  const ImpactResult every = m.simulate_rk4(t_end, o);
  o.output_dt = 1.6e-5;
  const ImpactResult grid = m.simulate_rk4(t_end, o);  // same steps, on the common grid
  EXPECT_EQ(acc::compare(wp.reference.result, grid).force.max_rel, wp.points[1].max_force_error);
  EXPECT_EQ(acc::compare(wp.reference.result, every).peak_force_relative,
            wp.points[1].peak_force_error);

  for (double target : {1e-4, 1e-6}) {
    const acc::Recommendation rec = wp.recommend(target);
    std::printf("[ info ] %s\n", rec.text.c_str());
    EXPECT_TRUE(rec.reference_resolves_accuracy);
    ASSERT_TRUE(rec.rk4.found);
    ASSERT_TRUE(rec.cvode.found);
    // Invariants: the choice and every more accurate setting reach the target, and no
    // other qualifying point of the method is cheaper.
    for (const acc::Choice* c : {&rec.rk4, &rec.cvode}) {
      EXPECT_LE(c->peak_force_error, target);
      for (const acc::WorkPrecisionPoint& p : wp.points) {
        if (p.method != c->method) continue;
        const bool tighter = c->method == "rk4" ? p.dt < c->dt : p.rtol < c->rtol;
        if (tighter) {
          EXPECT_LE(p.peak_force_error, target) << p.label;
        }
      }
    }
    EXPECT_EQ(rec.best.label,
              rec.rk4.rhs_evaluations <= rec.cvode.rhs_evaluations ? rec.rk4.label
                                                                   : rec.cvode.label);
  }
  const acc::Recommendation none = wp.recommend(1e-15);
  EXPECT_FALSE(none.rk4.found);
  EXPECT_FALSE(none.cvode.found);
  EXPECT_FALSE(none.best.found);
  EXPECT_TRUE(contains(none.text, "none of the runs reaches it"));
  EXPECT_TRUE(contains(none.text, "not reliable"));  // 1e-15 is below what the ref resolves
}

acc::WorkPrecisionPoint point(const std::string& method, double setting, double err, long rhs,
                              double wall, bool failed = false) {
  acc::WorkPrecisionPoint p;
  p.method = method;
  if (method == "rk4") p.dt = setting;
  else p.rtol = setting;
  p.label = method + " " + std::to_string(setting);
  p.peak_force_error = failed ? std::numeric_limits<double>::infinity() : err;
  p.rhs_evaluations = rhs;
  p.wall_time = wall;
  p.failed = failed;
  return p;
}

TEST(AccuracyRecommend, SkipsALuckyCoarseSettingAndPicksTheCheapest) {
  acc::WorkPrecision wp;
  wp.reference.estimated_peak_force_error = 1e-9;
  wp.points = {
      point("rk4", 4e-6, 5e-7, 100, 1e-3),  // lucky: 2e-6 misses the target
      point("rk4", 2e-6, 3e-6, 200, 2e-3),
      point("rk4", 1e-6, 2e-7, 400, 4e-3),
      point("rk4", 5e-7, 1e-8, 800, 8e-3),
      point("cvode-bdf", 1e-6, 2e-6, 50, 9e-3),
      point("cvode-bdf", 1e-8, 5e-7, 80, 2e-2),
      point("cvode-bdf", 1e-10, 1e-8, 150, 3e-2),
      point("cvode-adams", 1e-8, 9e-7, 60, 5e-2),
      point("cvode-adams", 1e-10, 0.0, 0, 0.0, /*failed=*/true),  // says nothing
  };
  const acc::Recommendation r = wp.recommend(1e-6);
  EXPECT_TRUE(r.reference_resolves_accuracy);
  EXPECT_EQ(r.rk4.dt, 1e-6);
  EXPECT_EQ(r.rk4.rhs_evaluations, 400);
  EXPECT_EQ(r.cvode.method, "cvode-adams");
  EXPECT_EQ(r.cvode.rtol, 1e-8);
  EXPECT_EQ(r.best.label, r.cvode.label);
  // By wall time RK4 wins.
  const acc::Recommendation w = wp.recommend(1e-6, acc::CostMeasure::wall_time);
  EXPECT_EQ(w.rk4.dt, 1e-6);
  EXPECT_EQ(w.cvode.method, "cvode-bdf");
  EXPECT_EQ(w.cvode.rtol, 1e-8);
  EXPECT_EQ(w.best.label, w.rk4.label);
  // An unknown reference error makes the recommendation unreliable, and says so.
  wp.reference.estimated_peak_force_error = acc::kNaN;
  const acc::Recommendation u = wp.recommend(1e-6);
  EXPECT_FALSE(u.reference_resolves_accuracy);
  EXPECT_TRUE(contains(u.text, "not reliable"));
  expect_invalid([&] { wp.recommend(0.0); }, "accuracy", "positive");
}

// ------------------------------------------------------------------ fingerprints, arguments

TEST(AccuracyFingerprint, EqualModelsMatchAndAnyParameterChangesIt) {
  const std::uint64_t f = acc::model_fingerprint(smooth_model());
  EXPECT_EQ(acc::model_fingerprint(smooth_model()), f);
  EXPECT_NE(acc::model_fingerprint(smooth_model(1.01e-6)), f);
  EXPECT_NE(acc::model_fingerprint(smooth_model(1e-6, 0.081)), f);
  EXPECT_NE(acc::model_fingerprint(smooth_model(1e-6, 0.08, 1.01e5)), f);
  EXPECT_NE(acc::model_fingerprint(smooth_model(1e-6, 0.08, kW, 100.0 / 3.6)), f);
  EXPECT_NE(acc::model_fingerprint(smooth_model(1e-6, 0.08, kW, kV, 0.1)), f);
  const ImpactModel other_ch(ModalWheel::representative(), TwoLayerTrack::uic60_medium(),
                             HertzContact(9.0e10), Excitation::harmonic(1e-6, 0.08), kW, kV);
  EXPECT_NE(acc::model_fingerprint(other_ch), f);
  const ImpactModel other_track(ModalWheel::representative(),
                                TwoLayerTrack(39.8, 5.81e8, 7.35e4, 362, 1.72e8, 2.33e5),
                                HertzContact(9.41e10), Excitation::harmonic(1e-6, 0.08), kW, kV);
  EXPECT_NE(acc::model_fingerprint(other_track), f);
  EXPECT_NE(acc::model_fingerprint(dip_model()), acc::model_fingerprint(dip_model(
                                                     JointShape::parabolic, 0.021)));
}

TEST(AccuracyArguments, BadArgumentsThrowNamingTheArgument) {
  const ImpactModel m = smooth_model();
  const double t_end = 0.005;
  auto conv = [&](std::vector<double> dts) {
    return [&m, t_end, dts] { acc::convergence_study(m, t_end, dts); };
  };
  expect_invalid(conv({}), "dts", "is empty");
  expect_invalid(conv({4e-6, 4e-6}), "dts", "strictly decreasing");
  expect_invalid(conv({2e-6, 4e-6}), "dts", "strictly decreasing");
  expect_invalid(conv({0.01}), "dts", "exceeds t_end");
  expect_invalid(conv({-1e-6}), "dts", "positive");
  expect_invalid(conv({std::numeric_limits<double>::quiet_NaN()}), "dts", "positive");
  expect_invalid(conv({8e-6, 3e-6}), "dts", "integer multiple");
  expect_invalid([&] { acc::convergence_study(m, -1.0, {1e-6}); }, "t_end", "positive");
  {
    acc::ConvergenceOptions o;
    o.output_dt = 5e-6;
    expect_invalid([&] { acc::convergence_study(m, t_end, {2e-6}, std::nullopt, o); },
                   "output_dt", "integer multiple");
    o.output_dt.reset();
    o.accuracy = 0.0;
    expect_invalid([&] { acc::convergence_study(m, t_end, {2e-6}, std::nullopt, o); },
                   "accuracy", "positive");
    o.accuracy = 1e-6;
    o.reference.rtol = 1e-15;
    expect_invalid([&] { acc::convergence_study(m, t_end, {2e-6}, std::nullopt, o); },
                   "reference.rtol", "[1e-14, 1e-1)");
    o.reference.rtol = 1e-12;
    o.reference.check_factor = 1.0;
    expect_invalid([&] { acc::convergence_study(m, t_end, {2e-6}, std::nullopt, o); },
                   "reference.check_factor", "> 1");
    o.reference = {acc::ReferenceMethod::rk4};
    o.reference.dt = 3e-7;
    expect_invalid([&] { acc::convergence_study(m, t_end, {2e-6}, std::nullopt, o); },
                   "reference.dt", "integer multiple of 2 dt");
  }

  // References: another model, another window, another initial condition.
  Rk4Options ro;
  ro.dt = 1e-5;
  ro.output_dt = 1e-5;
  const ImpactResult r = m.simulate_rk4(t_end, ro);
  const acc::ReferenceRun mine = acc::as_reference(m, t_end, r);
  const acc::ReferenceRun theirs = acc::as_reference(dip_model(), t_end, r);
  EXPECT_NO_THROW(acc::convergence_study(m, t_end, {1e-5}, mine));
  expect_invalid([&] { acc::convergence_study(m, t_end, {1e-5}, theirs); }, "reference",
                 "computed from a different model");
  expect_invalid([&] { acc::tolerance_study(m, t_end, {1e-6}, CvodeVariant::bdf, theirs); },
                 "reference", "computed from a different model");
  expect_invalid([&] { acc::work_precision(m, t_end, {1e-5}, {}, {}, theirs); }, "reference",
                 "computed from a different model");
  acc::ReferenceRun shorter = mine;
  shorter.t_end = 0.004;
  expect_invalid([&] { acc::convergence_study(m, t_end, {1e-5}, shorter); }, "reference",
                 "computed up to t_end");
  acc::ReferenceRun zero_modal = mine;
  zero_modal.initial_condition = InitialCondition::zero_modal;
  expect_invalid([&] { acc::convergence_study(m, t_end, {1e-5}, zero_modal); }, "reference",
                 "initial condition");
  expect_invalid([&] { acc::as_reference(m, 0.004, r); }, "result", "covers [0, 0.005] s");

  // Tolerances.
  auto tol = [&](std::vector<double> rtols) {
    return [&m, t_end, rtols] { acc::tolerance_study(m, t_end, rtols); };
  };
  expect_invalid(tol({}), "rtols", "is empty");
  expect_invalid(tol({1e-15}), "rtols", "outside [1e-14, 1e-1)");
  expect_invalid(tol({1e-6, 0.1}), "rtols", "rtols[1] = 0.1 is outside");
  expect_invalid(tol({std::numeric_limits<double>::quiet_NaN()}), "rtols", "outside");
  expect_invalid(tol({1e-6, 1e-7, 1e-6}), "rtols", "1e-06 twice");
  {
    acc::ToleranceOptions o;
    o.atol_scale = 0.0;
    expect_invalid([&] { acc::tolerance_study(m, t_end, {1e-6}, CvodeVariant::bdf, {}, o); },
                   "options.atol_scale", "positive");
  }

  // Work / precision.
  expect_invalid([&] { acc::work_precision(m, t_end, {}, {}); }, "dts", "both empty");
  expect_invalid([&] { acc::work_precision(m, t_end, {}, {1e-6}, {}); }, "variants", "is empty");
  expect_invalid(
      [&] {
        acc::work_precision(m, t_end, {}, {1e-6}, {CvodeVariant::adams, CvodeVariant::adams});
      },
      "variants", "cvode-adams twice");
  expect_invalid([&] { acc::work_precision(m, t_end, {4e-6, 4e-6}, {1e-6}); }, "dts",
                 "strictly decreasing");
}

}  // namespace
}  // namespace modalcpp
