#pragma once
// Accuracy checks: the cheapest RK4 step or CVODE tolerance that reaches a target, from a
// work-precision study (modalcpp/accuracy.hpp has the overview).
#include <string>
#include <vector>

#include "modalcpp/accuracy/studies.hpp"

namespace modalcpp::accuracy {

enum class CostMeasure { rhs_evaluations, wall_time };

struct Choice {
  bool found = false;
  std::string label;
  std::string method;
  double dt = kNaN;                 // s (RK4)
  double rtol = kNaN;               // (CVODE)
  double peak_force_error = kNaN;
  long rhs_evaluations = 0;
  double wall_time = 0.0;           // s
};

struct Recommendation {
  double target = 0.0;              // relative peak-force error asked for
  CostMeasure cost = CostMeasure::rhs_evaluations;
  Choice rk4;                       // cheapest qualifying RK4 dt
  Choice cvode;                     // cheapest qualifying CVODE rtol (any variant)
  Choice best;                      // the cheaper of the two
  // The reference's estimated peak-force error is <= target / 10 (false when unknown).
  bool reference_resolves_target = false;
  std::string text;
};

// A point qualifies when its peak_force_error <= target AND every more accurate
// setting of the same method in the data (smaller dt; tighter rtol of the same
// variant) does too, so that a lucky cancellation at one coarse setting is not
// recommended. Among qualifying points the cheapest by `cost` wins. target > 0.
// This reads a study's data; the text points to simulate_to_accuracy
// (accuracy/target.hpp), which chooses and checks the setting of one run.
Recommendation recommend(const WorkPrecision& wp, double target,
                         CostMeasure cost = CostMeasure::rhs_evaluations);

}  // namespace modalcpp::accuracy
