// modalcpp::accuracy::run_to_accuracy / simulate_to_accuracy: the estimate meets the
// target and is honest against a much finer RK4 run, refusal of an impossible target and
// of a cost cap, bad arguments. (The seven shipped cases at three targets:
// tests/test_accuracy_target.py.)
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

constexpr double kTEnd = 0.02;     // s: through the bottom of the dip (15.4 ms)
constexpr double kOutputDt = 1e-5;

// The default case: 20 mrad parabolic dipped joint, half length 0.5 m, 120 km/h.
ImpactModel dip_model() {
  return ImpactModel(ModalWheel::representative(), TwoLayerTrack::uic60_medium(),
                     HertzContact(9.41e10),
                     Excitation::dipped_joint(0.02, 0.5, 0.51235, JointShape::parabolic), 1e5,
                     120.0 / 3.6);
}

// max |F - F_ref| / peak on the grid, F_ref RK4 at 1/32 of the coarsest step the target
// search may use (out / 32; the search's first triple has 4h <= out), checked converged
// against twice its step.
double true_error(const ImpactModel& model, const ImpactResult& r) {
  static const ImpactResult ref = [&] {
    Rk4Options o;
    o.dt = kOutputDt / 32.0;
    o.output_dt = kOutputDt;
    ImpactResult fine = model.simulate_rk4(kTEnd, o);
    o.dt = kOutputDt / 16.0;
    const ImpactResult check = model.simulate_rk4(kTEnd, o);
    // Its own error is ~ difference / 15 (~1e-10): far below every estimate checked.
    EXPECT_LT(acc::compare(fine, check).force.max_rel, 3e-9);
    return fine;
  }();
  return acc::compare(ref, r).force.max_rel;
}

TEST(AccuracyTarget, Rk4MeetsTheTargetAndTheEstimateIsHonest) {
  const ImpactModel model = dip_model();
  for (double target : {1e-3, 1e-8}) {  // met by the first triple / refined
    acc::AccuracyTarget t;
    t.accuracy = target;
    t.output_dt = kOutputDt;
    const acc::TargetRun run = acc::run_to_accuracy(model, kTEnd, t);
    ASSERT_TRUE(run.result.error_estimate.has_value());
    EXPECT_EQ(*run.result.error_estimate, run.error_estimate);
    EXPECT_LE(run.error_estimate, target);
    EXPECT_EQ(run.method, "rk4");
    EXPECT_EQ(run.result.stats.method, "rk4");
    // The returned run is the finest of the runs made, at the step reported, with the
    // steps of the last triple (dt, 2 dt, 4 dt) among them.
    ASSERT_GE(run.trials.size(), 3u);
    for (double f : {1.0, 2.0, 4.0}) {
      bool found = false;
      for (const acc::TargetTrial& trial : run.trials)
        found = found || std::abs(trial.dt - f * run.dt) < 1e-9 * run.dt;
      EXPECT_TRUE(found) << f << " x dt";
    }
    for (const acc::TargetTrial& trial : run.trials) EXPECT_GE(trial.dt, run.dt * (1 - 1e-12));
    long total = 0;
    for (const acc::TargetTrial& trial : run.trials) total += trial.rhs_evaluations;
    EXPECT_EQ(run.rhs_evaluations, total);
    const double err = true_error(model, run.result);
    std::printf("[ info ] rk4 target %.0e: dt %.3g s, estimate %.3g, true %.3g, order %.2f, "
                "%ld rhs, %zu runs\n", target, run.dt, run.error_estimate, err,
                run.observed_order, run.rhs_evaluations, run.trials.size());
    EXPECT_LE(err, 2.0 * run.error_estimate);
    EXPECT_LE(err, target);
  }
}

TEST(AccuracyTarget, CvodeMeetsTheTargetAndReturnsTheTighterRun) {
  const ImpactModel model = dip_model();
  for (CvodeVariant v : {CvodeVariant::bdf, CvodeVariant::adams}) {
    acc::AccuracyTarget t;
    t.accuracy = 1e-4;
    t.method = acc::TargetMethod::cvode;
    t.variant = v;
    t.output_dt = kOutputDt;
    const acc::TargetRun run = acc::run_to_accuracy(model, kTEnd, t);
    EXPECT_LE(run.error_estimate, 1e-4);
    ASSERT_TRUE(run.result.error_estimate.has_value());
    EXPECT_DOUBLE_EQ(run.check_rtol, 10.0 * run.rtol);
    EXPECT_EQ(run.result.stats.method, v == CvodeVariant::bdf ? "cvode-bdf" : "cvode-adams");
    EXPECT_EQ(run.result.time.size(), static_cast<Eigen::Index>(kTEnd / kOutputDt + 1.5));
    const double err = true_error(model, run.result);
    std::printf("[ info ] %s target 1e-4: rtol %.3g, estimate %.3g, true %.3g, %ld rhs\n",
                run.method.c_str(), run.rtol, run.error_estimate, err, run.rhs_evaluations);
    EXPECT_LE(err, 2.0 * run.error_estimate);
  }
}

TEST(AccuracyTarget, SimulateToAccuracyReturnsTheRunOnly) {
  const ImpactModel model = dip_model();
  acc::AccuracyTarget t;
  t.accuracy = 1e-3;
  const ImpactResult r = acc::simulate_to_accuracy(model, kTEnd, t);
  ASSERT_TRUE(r.error_estimate.has_value());
  EXPECT_LE(*r.error_estimate, 1e-3);
  // Default grid: min(1e-5 s, t_end / 100).
  EXPECT_NEAR(r.time[1] - r.time[0], 1e-5, 1e-15);
  // Plain runs carry no estimate.
  EXPECT_FALSE(model.simulate_rk4(kTEnd).error_estimate.has_value());
}

void expect_not_reached(const std::function<void()>& f, const std::string& words) {
  try {
    f();
    ADD_FAILURE() << "no SolverError";
  } catch (const Interrupted& e) {
    ADD_FAILURE() << "Interrupted instead of ACCURACY_NOT_REACHED: " << e.what();
  } catch (const SolverError& e) {
    const std::string m = e.what();
    EXPECT_EQ(e.flag(), "ACCURACY_NOT_REACHED");
    EXPECT_EQ(m.rfind("accuracy target ", 0), 0u) << m;
    EXPECT_NE(m.find(words), std::string::npos) << "\"" << m << "\" lacks \"" << words << "\"";
  }
}

TEST(AccuracyTarget, AnImpossibleTargetRaisesWithTheValueReached) {
  const ImpactModel model = dip_model();
  acc::AccuracyTarget t;
  t.accuracy = 1e-14;
  t.output_dt = kOutputDt;
  expect_not_reached([&] { acc::run_to_accuracy(model, kTEnd, t); },
                     "the best error estimate is ");
  t.method = acc::TargetMethod::cvode;
  expect_not_reached([&] { acc::run_to_accuracy(model, kTEnd, t); },
                     "the best error estimate is ");
}

TEST(AccuracyTarget, TheCostCapStopsTheSearch) {
  const ImpactModel model = dip_model();
  acc::AccuracyTarget t;
  t.accuracy = 1e-6;
  t.output_dt = kOutputDt;
  t.max_rhs_evaluations = 1e4;  // below the first triple's predicted cost
  expect_not_reached([&] { acc::run_to_accuracy(model, kTEnd, t); }, "cost cap");
  t.method = acc::TargetMethod::cvode;  // counted during the run
  t.max_rhs_evaluations = 2e3;
  expect_not_reached([&] { acc::run_to_accuracy(model, kTEnd, t); }, "cost cap");
  // No refinement allowed and a first estimate that misses: says so.
  t.max_rhs_evaluations = 5e7;
  t.max_refinements = 0;
  t.accuracy = 1e-9;
  t.method = acc::TargetMethod::rk4;
  expect_not_reached([&] { acc::run_to_accuracy(model, kTEnd, t); }, "refinements");
}

TEST(AccuracyTarget, TheUsersInterruptStopsTheSearch) {
  const ImpactModel model = dip_model();
  for (acc::TargetMethod method : {acc::TargetMethod::rk4, acc::TargetMethod::cvode}) {
    acc::AccuracyTarget t;
    t.accuracy = 1e-6;
    t.method = method;
    t.interrupt_period = 0.0;
    int polls = 0;
    t.interrupt = [&polls] { return ++polls == 3; };
    try {
      acc::run_to_accuracy(model, kTEnd, t);
      ADD_FAILURE() << "not interrupted";
    } catch (const Interrupted& e) {
      EXPECT_EQ(e.flag(), "INTERRUPTED");
    }
    EXPECT_EQ(polls, 3);
  }
}

TEST(AccuracyTarget, RecommendForAModelIsTheCheapestRunToTheTarget) {
  const ImpactModel model = dip_model();
  acc::AccuracyTarget t;
  t.accuracy = 1e-4;
  t.output_dt = kOutputDt;
  const acc::Recommendation rec = acc::recommend(model, kTEnd, t);
  ASSERT_EQ(rec.target_runs.size(), 3u);  // rk4, cvode-bdf, cvode-adams
  EXPECT_TRUE(rec.failures.empty());
  EXPECT_EQ(rec.target_runs[0].method, "rk4");
  EXPECT_EQ(rec.target_runs[1].method, "cvode-bdf");
  EXPECT_EQ(rec.target_runs[2].method, "cvode-adams");
  // Each run is what run_to_accuracy gives on its own (the same machinery).
  t.method = acc::TargetMethod::cvode;
  t.variant = CvodeVariant::adams;
  const acc::TargetRun alone = acc::run_to_accuracy(model, kTEnd, t);
  EXPECT_EQ(alone.error_estimate, rec.target_runs[2].error_estimate);
  EXPECT_EQ(alone.rhs_evaluations, rec.target_runs[2].rhs_evaluations);
  ASSERT_TRUE(rec.rk4.found && rec.cvode.found && rec.best.found);
  EXPECT_EQ(rec.rk4.rhs_evaluations, rec.target_runs[0].rhs_evaluations);
  EXPECT_EQ(rec.cvode.rhs_evaluations, std::min(rec.target_runs[1].rhs_evaluations,
                                                rec.target_runs[2].rhs_evaluations));
  EXPECT_EQ(rec.best.rhs_evaluations,
            std::min(rec.rk4.rhs_evaluations, rec.cvode.rhs_evaluations));
  for (const acc::Choice* c : {&rec.rk4, &rec.cvode}) EXPECT_LE(c->error_estimate, 1e-4);
  EXPECT_NE(rec.text.find("simulate_to_accuracy"), std::string::npos) << rec.text;
  EXPECT_NE(rec.text.find("cheapest by rhs evaluations: " + rec.best.label), std::string::npos)
      << rec.text;
  std::printf("[ info ] %s\n", rec.text.c_str());

  t.accuracy = 1e-14;
  t.max_rhs_evaluations = 1e5;
  const acc::Recommendation none = acc::recommend(model, kTEnd, t, {CvodeVariant::adams});
  EXPECT_TRUE(none.target_runs.empty());
  ASSERT_EQ(none.failures.size(), 2u);
  EXPECT_EQ(none.failures[0].rfind("rk4: accuracy target 1e-14 not reached", 0), 0u);
  EXPECT_EQ(none.failures[1].rfind("cvode-adams: accuracy target", 0), 0u);
  EXPECT_FALSE(none.best.found);
  EXPECT_NE(none.text.find("none reaches it"), std::string::npos) << none.text;
}

void expect_invalid(const std::function<void()>& f, const std::string& name) {
  try {
    f();
    ADD_FAILURE() << "no InvalidArgument naming " << name;
  } catch (const InvalidArgument& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind(name + ":", 0), 0u) << m;
  }
}

TEST(AccuracyTarget, BadArgumentsNameTheArgument) {
  const ImpactModel model = dip_model();
  auto with = [&](const std::function<void(acc::AccuracyTarget&)>& set, double t_end = kTEnd) {
    return [&model, set, t_end] {
      acc::AccuracyTarget t;
      set(t);
      acc::simulate_to_accuracy(model, t_end, t);
    };
  };
  for (double bad : {0.0, -1e-4, 1.0, std::numeric_limits<double>::quiet_NaN(),
                     std::numeric_limits<double>::infinity()}) {
    expect_invalid(with([bad](acc::AccuracyTarget& t) { t.accuracy = bad; }), "accuracy");
  }
  expect_invalid(with([](acc::AccuracyTarget&) {}, -1.0), "t_end");
  expect_invalid(with([](acc::AccuracyTarget& t) { t.output_dt = 0.0; }), "output_dt");
  expect_invalid(with([](acc::AccuracyTarget& t) { t.output_dt = 1.0; }), "output_dt");
  expect_invalid(with([](acc::AccuracyTarget& t) { t.max_refinements = -1; }),
                 "max_refinements");
  expect_invalid(with([](acc::AccuracyTarget& t) { t.max_rhs_evaluations = 0.0; }),
                 "max_rhs_evaluations");
  expect_invalid(with([](acc::AccuracyTarget& t) { t.safety = 1.5; }), "safety");
  expect_invalid(with([](acc::AccuracyTarget& t) { t.check_factor = 2.0; }), "check_factor");
}

}  // namespace
}  // namespace modalcpp
