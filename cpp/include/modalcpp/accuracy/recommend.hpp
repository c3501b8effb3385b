#pragma once
// Accuracy checks: the cheapest RK4 step or CVODE tolerance that reaches a target, from a
// work-precision study, or from runs to the target (simulate_to_accuracy) on the model
// (modalcpp/accuracy.hpp has the overview).
#include <string>
#include <vector>

#include "modalcpp/accuracy/studies.hpp"
#include "modalcpp/accuracy/target.hpp"

namespace modalcpp::accuracy {

enum class CostMeasure : int { rhs_evaluations, wall_time };

/// One method's cheapest setting that meets an accuracy target: dt (s) or rtol (dimensionless), its error and cost.
struct Choice {
  bool found = false;
  std::string label;
  std::string method;
  double dt = kNaN;                 // s (RK4)
  double rtol = kNaN;               // (CVODE)
  double peak_force_error = kNaN;  // from a study (NaN from runs to a target)
  double error_estimate = kNaN;    // from runs to a target: TargetRun::error_estimate
  long rhs_evaluations = 0;         // of the run; from runs to a target: of the whole search
  double wall_time = 0.0;           // s
};

/// The RK4 and CVODE choices for an accuracy target and the cheaper of the two, with the reasoning as text.
struct Recommendation {
  double accuracy = 0.0;            // the target: relative peak-force error asked for
  CostMeasure cost = CostMeasure::rhs_evaluations;
  Choice rk4;                       // cheapest qualifying RK4 dt
  Choice cvode;                     // cheapest qualifying CVODE rtol (any variant)
  Choice best;                      // the cheaper of the two
  // The reference's estimated peak-force error is <= accuracy / 10 (false when unknown).
  bool reference_resolves_accuracy = false;
  std::string text;
  // recommend(model, ...) only: the runs that reached the target (RK4 first, then one per
  // CVODE variant), and "<method>: <message>" for each that did not.
  std::vector<TargetRun> target_runs;
  std::vector<std::string> failures;
};

// WorkPrecision::recommend(accuracy, cost): a point qualifies when its peak_force_error
// <= accuracy AND every more accurate setting of the same method in the data (smaller
// dt; tighter rtol of the same variant) does too, so that a lucky cancellation at one
// coarse setting is not recommended. Among qualifying points the cheapest by `cost`
// wins. accuracy > 0. This reads a study's data; the text points to
// simulate_to_accuracy (accuracy/target.hpp), which chooses and checks the setting of one
// run.

/// The same machinery as simulate_to_accuracy: runs run_to_accuracy(model, t_end,
/// settings) with RK4 and with CVODE for each of `variants` (settings.method and
/// settings.variant are set per run; its other fields apply to all), and recommends the
/// cheapest by `cost` (the whole search's rhs evaluations or wall time) among those that
/// reached settings.accuracy (here on the force history, TargetRun's definition). A method
/// that does not reach it (SolverError ACCURACY_NOT_REACHED) is listed in `failures`;
/// other errors propagate. reference_resolves_accuracy is false (no reference is
/// involved).
Recommendation recommend(const ImpactModel& model, double t_end, const AccuracyTarget& settings,
                         const std::vector<CvodeVariant>& variants = {CvodeVariant::bdf,
                                                                      CvodeVariant::adams},
                         CostMeasure cost = CostMeasure::rhs_evaluations);

}  // namespace modalcpp::accuracy
