#pragma once
// Accuracy checks: RK4 convergence, CVODE tolerance and work-precision studies against a
// common reference (modalcpp/accuracy.hpp has the overview).
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "modalcpp/accuracy/compare.hpp"
#include "modalcpp/accuracy/reference.hpp"
#include "modalcpp/impact/impact_model.hpp"

namespace modalcpp::accuracy {

// ------------------------------------------------------------------ RK4 convergence

/// Options of convergence_study: the output grid (s), the target (dimensionless) and whether RK4 splits at breakpoints.
struct ConvergenceOptions {
  // Common grid (s). Default: the coarsest dt. Must be an integer multiple of every dt
  // (within 1e-9 relative) and <= t_end. Ignored with a user reference (its grid is
  // used).
  std::optional<double> output_dt;
  // Template of the RK4 runs: split_at_breakpoints and initial_condition are used, dt
  // and output_dt are set by the study.
  Rk4Options rk4;
  ReferenceOptions reference;  // default: CVODE BDF rtol 1e-12, checked at 1e-11
  double accuracy = 1e-6;      // target relative peak-force error for the verdict (> 0)
};

/// One RK4 step dt (s) of a convergence study: its errors against the reference (relative to the peak force) and cost.
struct ConvergenceRow {
  double dt = 0.0;                  // s
  double peak_force = 0.0;          // N (this run's)
  double peak_force_error = 0.0;    // |peak - peak_ref| / peak_ref
  double peak_time_error = 0.0;     // s, signed (run - reference)
  double max_force_error = 0.0;     // max |f - f_ref| / peak_ref on the common grid
  double rms_force_error = 0.0;     // rms |f - f_ref| / peak_ref on the common grid
  // Observed orders between this row and the previous one,
  // p = log(e_prev / e) / log(dt_prev / dt); NaN for the first row, a failed row, or a
  // zero error. `observed_order` uses max_force_error (the integration error at the
  // grid points); `observed_order_peak` uses peak_force_error, which also contains the
  // O(dt^3) error of the parabola that refines RK4's peak between steps and so can be
  // irregular.
  double observed_order = kNaN;
  double observed_order_peak = kNaN;
  long steps = 0;
  long rhs_evaluations = 0;
  double wall_time = 0.0;           // s
  bool failed = false;              // non-finite state (unstable step)
  std::string failure;
  Comparison comparison;            // full metrics against the reference
};

/// RK4 at several steps against a reference: the rows, observed orders and a verdict.
struct ConvergenceStudy {
  double t_end = 0.0;               // s
  double output_dt = 0.0;           // s, spacing of the common grid (NaN if not uniform)
  bool split_at_breakpoints = true;
  long breakpoints_in_window = 0;   // excitation kinks in (0, t_end)
  ReferenceRun reference;
  std::vector<ConvergenceRow> rows; // coarsest first
  double accuracy = 1e-6;           // the target of the verdict
  // The finest run's peak_force_error <= accuracy and its observed_order is > 0.
  bool converged = false;
  // The finest run's peak or max force error is below the reference's estimated error.
  bool reference_limited = false;
  std::string verdict;
  std::vector<std::string> notes;
};

/// dts: RK4 steps (s), non-empty, each > 0 and <= t_end, strictly decreasing.
/// reference: a user reference (checked against the model, t_end and the initial
/// condition); default: make_reference(model, t_end, output_dt, options.reference).
ConvergenceStudy convergence_study(const ImpactModel& model, double t_end,
                                   std::vector<double> dts,
                                   const std::optional<ReferenceRun>& reference = std::nullopt,
                                   const ConvergenceOptions& options = {});

// ------------------------------------------------------------------ CVODE tolerances

/// Options of tolerance_study: the CVODE variant, the output grid (s) and the atol scale (dimensionless).
struct ToleranceOptions {
  // Common grid (s). Default: min(1e-5 s, t_end / 100). Ignored with a user reference.
  std::optional<double> output_dt;
  // Template of the CVODE runs: atol (empty: default_atol(rtol) per run, i.e. scaling
  // with rtol), max_num_steps, max_order, initial_condition are used; variant, rtol and
  // output_dt are set by the study.
  CvodeOptions cvode;
  // When cvode.atol is empty, each run uses atol = default_atol(rtol) * atol_scale (> 0).
  // Measured on the default models, the achieved error follows atol far more than
  // rtol: e.g. smooth case, rtol 1e-6 with atol_scale 1e-4 is as accurate as rtol 1e-10
  // with the default atol.
  double atol_scale = 1.0;
  ReferenceOptions reference = {ReferenceMethod::rk4};
};

/// One CVODE tolerance rtol (dimensionless) of a tolerance study: its errors against the reference and cost.
struct ToleranceRow {
  double rtol = 0.0;
  double peak_force = 0.0;          // N
  double peak_force_error = 0.0;    // relative, as in ConvergenceRow
  double peak_time_error = 0.0;     // s, signed
  double max_force_error = 0.0;     // relative to the reference's peak
  double rms_force_error = 0.0;
  double peak_error_ratio = 0.0;    // peak_force_error / rtol
  double max_error_ratio = 0.0;     // max_force_error / rtol
  long steps = 0;
  long rhs_evaluations = 0;
  long jacobian_evaluations = 0;
  int last_order = 0;
  double wall_time = 0.0;           // s
  bool failed = false;              // CVODE failed (SolverError): failure has the message
  std::string failure;
  Comparison comparison;
};

/// CVODE at several tolerances against a reference: the rows, monotonicity and a verdict.
struct ToleranceStudy {
  double t_end = 0.0;
  double output_dt = 0.0;           // s (NaN: user reference on a non-uniform grid)
  CvodeVariant variant = CvodeVariant::bdf;
  std::string method;               // "cvode-bdf" / "cvode-adams"
  ReferenceRun reference;
  std::vector<ToleranceRow> rows;   // loosest rtol first
  // Errors strictly decrease as rtol tightens (over the rows that did not fail).
  bool peak_error_monotone = false;
  bool max_error_monotone = false;
  double worst_peak_error_ratio = 0.0;  // max over rows of peak_error_ratio
  double worst_max_error_ratio = 0.0;
  // The tightest run's peak or max force error is below the reference's estimate.
  bool reference_limited = false;
  std::string verdict;
  std::vector<std::string> notes;
};

/// rtols: non-empty, each in [1e-14, 1e-1), distinct, any order (sorted loosest first).
ToleranceStudy tolerance_study(const ImpactModel& model, double t_end,
                               std::vector<double> rtols,
                               CvodeVariant variant = CvodeVariant::bdf,
                               const std::optional<ReferenceRun>& reference = std::nullopt,
                               const ToleranceOptions& options = {});

// ------------------------------------------------------------------ work / precision

/// Options of work_precision: the output grid (s) and the atol scale (dimensionless).
struct WorkPrecisionOptions {
  // Common grid (s). Default: the coarsest dt (must be a multiple of every dt), or
  // min(1e-5 s, t_end / 100) without dts. Ignored with a user reference.
  std::optional<double> output_dt;
  Rk4Options rk4;       // template, as in ConvergenceOptions
  CvodeOptions cvode;   // template, as in ToleranceOptions
  double atol_scale = 1.0;  // as in ToleranceOptions
  ReferenceOptions reference = {ReferenceMethod::rk4};
};

/// One point of a work-precision study: a method setting, its relative force errors and its cost (evaluations, s).
struct WorkPrecisionPoint {
  std::string label;                // "rk4 dt=1e-06 s", "cvode-bdf rtol=1e-08"
  std::string method;               // "rk4", "cvode-bdf", "cvode-adams"
  double dt = kNaN;                 // s (RK4)
  double rtol = kNaN;               // (CVODE)
  double peak_force_error = 0.0;    // relative
  double max_force_error = 0.0;     // relative to the reference's peak
  double rms_force_error = 0.0;
  long steps = 0;
  long rhs_evaluations = 0;
  long jacobian_evaluations = 0;
  double wall_time = 0.0;           // s
  bool failed = false;
  std::string failure;
};

struct Recommendation;
enum class CostMeasure : int;

/// A work-precision study of RK4 steps and CVODE tolerances on one reference.
struct WorkPrecision {
  /// The cheapest RK4 step and CVODE tolerance of this study's data that reach
  /// `accuracy` (relative peak-force error, > 0) by `cost`: see recommend.hpp.
  Recommendation recommend(double accuracy, CostMeasure cost) const;
  /// The cheapest point of the study whose max force error (relative to the peak) is at most accuracy.
  Recommendation recommend(double accuracy) const;

  double t_end = 0.0;
  double output_dt = 0.0;
  ReferenceRun reference;
  std::vector<WorkPrecisionPoint> points;  // RK4 (coarsest first), then per variant
                                           // CVODE (loosest first)
  std::vector<std::string> notes;
};

/// dts as in convergence_study, rtols as in tolerance_study (either may be empty, not
/// both); variants non-empty, no repeats.
WorkPrecision work_precision(const ImpactModel& model, double t_end, std::vector<double> dts,
                             std::vector<double> rtols,
                             std::vector<CvodeVariant> variants = {CvodeVariant::bdf,
                                                                   CvodeVariant::adams},
                             const std::optional<ReferenceRun>& reference = std::nullopt,
                             const WorkPrecisionOptions& options = {});

}  // namespace modalcpp::accuracy
