#pragma once
// Accuracy checks: a run that meets an accuracy target on the contact force, with an
// error estimate from a second run (modalcpp/accuracy.hpp has the overview).
//
// The target, and the estimate, are on the contact-force history: the max over the
// output grid of |F - F_true| divided by the peak force (ImpactResult::error_estimate).
//
// RK4 (TargetMethod::rk4). Every estimate comes from three runs at steps 4h, 2h and h on
// the common output grid (h = output_dt / (4 m), so that all three land on it): with
// d1 = max|F_4h - F_2h| / peak and d2 = max|F_2h - F_h| / peak, the observed order
// p = log2(d1 / d2), clamped to [1, 4], and the Richardson estimate of the error of the
// run at h is d2 / (2^p - 1) (d2 / 15 in the asymptotic range of order 4; a lower observed
// order gives a larger, more cautious estimate; an order above 4 is not trusted). The
// run at h, the finest, is returned, and the estimate refers to it. The first triple has
// 4h <= min(output_dt, stability limit / 2); when its estimate misses the target, h is
// chosen from the observed error constant, h_new = h (safety accuracy / estimate)^(1/p),
// rounded down to the grid, and a new triple is run (runs at steps already run are
// reused).
//
// CVODE (TargetMethod::cvode, either variant, default atol). Each estimate comes from a
// pair: rtol and rtol / check_factor (10 x tighter), both on the output grid; the
// estimate is max|F_rtol - F_tight| / peak, an estimate of the LOOSER run's error. The
// TIGHTER run is returned: its error is expected to be about check_factor times smaller,
// so the estimate is conservative for it. The first rtol is accuracy / 30 (the largest
// achieved-error / rtol ratio measured on the shipped cases is about 100, most are
// below 30; docs/accuracy.md), but not below 1e-8 (a tighter target first measures the
// ratio at 1e-8); a missed target chooses rtol_new = rtol safety accuracy / estimate.
//
// Either way at most 1 + max_refinements estimates are made and the total cost of all
// runs is capped at max_rhs_evaluations right-hand-side evaluations (RK4: predicted
// before each run; CVODE: counted during the run and stopped at the cap). When the
// target is not met, SolverError (flag "ACCURACY_NOT_REACHED") says the best estimate
// reached, at which setting and cost, and why it stopped (refinements used up, the
// cost cap, CVODE's rtol limit 1e-14 for the check run).
//
// Several wheels (MultiWheelModel): the same search, the estimate being the largest over
// the wheels of each wheel's max |F_k - F_k,true| / its own peak force.
//
// The estimates are estimates, not bounds (measured against a 16x finer RK4 reference
// on the shipped cases: docs/accuracy.md, tests/test_accuracy_target.py).
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "modalcpp/accuracy/compare.hpp"
#include "modalcpp/impact/impact_model.hpp"
#include "modalcpp/impact/impact_result.hpp"
#include "modalcpp/impact/multi_wheel_model.hpp"

namespace modalcpp::accuracy {

enum class TargetMethod { rk4, cvode };

// The most refinements a run to a target may make (each is at least one more run).
inline constexpr int kMaxRefinements = 50;

/// An accuracy target for run_to_accuracy: the relative force error, the method and the limits on refinements and cost.
struct AccuracyTarget : InterruptOptions {
  // Target: max over the output grid of |F - F_true| / peak force, in (0, 1).
  double accuracy = 1e-4;
  TargetMethod method = TargetMethod::rk4;
  // The common output grid of all runs (s), 0 < output_dt <= t_end. Default:
  // min(1e-5 s, t_end / 100).
  std::optional<double> output_dt;
  // Further estimates after the first one when it misses the target (0 ..
  // kMaxRefinements).
  int max_refinements = 2;
  // Cap on the right-hand-side evaluations of all runs together (> 0).
  double max_rhs_evaluations = 5e7;
  // The next setting aims at safety x accuracy (in (0, 1]).
  double safety = 0.5;
  // CVODE: the check run is at rtol / check_factor (in [10, 100]).
  double check_factor = 10.0;
  // RK4 options of every run (Rk4Options).
  bool split_at_breakpoints = true;
  bool factored_step = true;
  // CVODE options of every run (CvodeOptions); atol is always the default.
  CvodeVariant variant = CvodeVariant::bdf;
  long max_num_steps = 100000;
  int max_order = 0;
  InitialCondition initial_condition = InitialCondition::paper_transform;
  std::optional<Eigen::VectorXd> initial_state;
};

/// One run made on the way (in the order they were run).
struct TargetTrial {
  double dt = kNaN;           // s (RK4)
  double rtol = kNaN;         // (CVODE)
  long rhs_evaluations = 0;
  double wall_time = 0.0;     // s
};

/// A run to an accuracy target: the result, its error estimate (dimensionless), the step (s) or tolerance and the runs it took.
template <class Result>
struct BasicTargetRun {
  Result result;                    // the returned run; result.error_estimate is set
  double accuracy = 0.0;            // the target
  double error_estimate = 0.0;      // = *result.error_estimate
  std::string method;               // "rk4", "cvode-bdf", "cvode-adams"
  double dt = kNaN;                 // s, RK4: the returned run's step
  double rtol = kNaN;               // CVODE: the returned run's rtol
  double check_rtol = kNaN;         // CVODE: the looser run it was compared with
  double observed_order = kNaN;     // RK4: p of the last estimate (before clamping)
  double output_dt = 0.0;           // s, the common grid
  int estimates = 0;                // estimates made (1 + refinements used)
  std::vector<TargetTrial> trials;  // every run, including the returned one
  long rhs_evaluations = 0;         // all runs
  double wall_time = 0.0;           // s, all runs
  std::string description;          // e.g. "rk4 dt=2.5e-06 s: estimate 3.1e-07 (...)"
};
// One wheel (ImpactModel) and several (MultiWheelModel: the estimate is the largest of
// the wheels' estimates, each on its own peak force).
using TargetRun = BasicTargetRun<ImpactResult>;
using MultiWheelTargetRun = BasicTargetRun<MultiWheelResult>;

/// Runs the model to the accuracy target (see the file comment). InvalidArgument naming
/// the argument on bad input (settings.accuracy not in (0, 1) or NaN, output_dt,
/// max_refinements beyond kMaxRefinements, ...); SolverError "ACCURACY_NOT_REACHED" when
/// the target is not met; SolverError of a run (e.g. CVODE's) and Interrupted propagate.
TargetRun run_to_accuracy(const ImpactModel& model, double t_end, const AccuracyTarget& settings);
/// run_to_accuracy for several wheels: the largest of the wheels' estimates, each relative to its own peak force.
MultiWheelTargetRun run_to_accuracy(const MultiWheelModel& model, double t_end,
                                    const AccuracyTarget& settings);

/// The returned run only: run_to_accuracy(...).result.
ImpactResult simulate_to_accuracy(const ImpactModel& model, double t_end,
                                  const AccuracyTarget& settings);
/// simulate_to_accuracy for several wheels: the result of run_to_accuracy.
MultiWheelResult simulate_to_accuracy(const MultiWheelModel& model, double t_end,
                                      const AccuracyTarget& settings);

}  // namespace modalcpp::accuracy
