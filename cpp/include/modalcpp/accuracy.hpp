#pragma once
// Accuracy checks a user runs on their own ImpactModel: CVODE against RK4.
//
//   compare(a, b)            metrics of result b against reference a on a's time grid
//   convergence_study(...)   RK4 at a sequence of steps against a reference: errors,
//                            observed order, cost, verdict
//   tolerance_study(...)     CVODE at a set of relative tolerances against a reference:
//                            achieved error, error / tolerance ratio, cost
//   work_precision(...)      both against ONE common reference, as data
//   recommend(wp, target)    the cheapest RK4 dt / CVODE rtol that reach a target error
//
// Units: time s, force N, displacement m; "relative" force errors are divided by the
// REFERENCE's peak force (so a force error and a peak-force error are on one scale),
// relative displacement errors by the reference's max |displacement|.
//
// Common grid. Every study compares its runs with the reference at the reference's
// sample times only, never by interpolating when it can be avoided:
//  * RK4 runs record every step (so their peak_force is the parabola through the
//    largest step sample and its neighbours, as simulate_rk4 without output_dt) and are
//    restricted to the reference's times, which are step times when output_dt is an
//    integer multiple of every dt (the studies check it);
//  * CVODE runs use output_dt = the reference's grid spacing (CVODE's peak_force comes
//    from root-located extrema and does not depend on the output grid).
// Only a user reference on some other grid forces linear interpolation; the
// Comparison then says interpolated = true and the study adds a note.
//
// References (ReferenceOptions; each is self-checked by a second, less accurate run and
// carries that estimate of its own error):
//  * cvode_bdf (default of convergence_study, so that RK4 is judged by an independent
//    method): CVODE BDF at rtol (default 1e-12), checked at check_factor * rtol (10x
//    looser). The estimate |ref - check| is the error of the CHECK run, i.e. a
//    conservative (about 10x high) estimate of the reference's error.
//  * rk4 (default of tolerance_study and work_precision): RK4 at a fine dt (automatic:
//    the largest step <= min(1.25e-7 s, finest study dt / 8) that divides output_dt an
//    even number of times), checked by a run at 2 dt. Both use the stage-by-stage
//    form (Rk4Options::factored_step = false) and split steps at breakpoints. The estimate |ref - check| is again the error of
//    the check run (about 16x the reference's for order 4). Chosen because, for the
//    wheel/rail model, RK4 at ~1e-7 s is both cheaper and more accurate than CVODE at
//    rtol 1e-12..1e-13 (measured on the default dipped joint: CVODE stalls near 2e-9
//    relative force error, RK4 reaches ~1e-11), and it judges CVODE by another method.
// A study flags `reference_limited` (and says so in its notes) when a run's error is
// below the reference's estimated error: that error cannot be measured. The estimates
// are estimates, not bounds: two CVODE runs share systematic errors (measured on the
// smooth case: CVODE rtol 1e-13 differs from RK4 in peak force by 5e-11, 2.4x its
// self-estimate from the 1e-12 run); the max-force estimates held in every case tried.
//
// All results are plain structs (Eigen vectors, std::vector, std::string) for bindings.
// Every function throws InvalidArgument (message starting with the argument's name) on
// bad input; SolverError from a REFERENCE run propagates (with the reference named in
// the message); a failure of one study run (CVODE flag, non-finite RK4 state) is
// recorded in its row (failed = true, failure = message, errors = +inf).
#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "modalcpp/impact_model.hpp"
#include "modalcpp/impact_result.hpp"

namespace modalcpp::accuracy {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// ------------------------------------------------------------------ compare

// Differences b - a of one sampled quantity over the compared samples.
struct SeriesDifference {
  double max_abs = 0.0;  // max |b - a| (N or m)
  double rms_abs = 0.0;  // sqrt(mean (b - a)^2) over the compared samples (N or m)
  double scale = 0.0;    // normaliser: |a.peak_force| (force) or max |a| (displacements)
  // max_abs / scale and rms_abs / scale (0 when the difference is 0, +inf when the
  // difference is not 0 but scale is).
  double max_rel = 0.0;
  double rms_rel = 0.0;
};

struct Comparison {
  Eigen::Index samples = 0;  // samples of a compared
  double t_first = 0.0;      // s, first and last compared time (a's samples)
  double t_last = 0.0;
  // false: identical grids (same size, times equal within 1e-12 of the larger end
  // time), compared sample by sample. true: b was linearly interpolated onto a's times
  // within the overlap of the two spans (that adds an interpolation error of order
  // h^2 |f''| / 8 for b's sample spacing h); `note` says so.
  bool interpolated = false;
  std::string note;
  SeriesDifference force;               // N, scale |a.peak_force| (max |a.force| if 0)
  SeriesDifference wheel_displacement;  // m, scale max |a.wheel_displacement|
  SeriesDifference rail_displacement;   // m, scale max |a.rail_displacement|
  // Each result's own peak_force / peak_time (not resampled).
  double peak_force_a = 0.0;           // N
  double peak_force_b = 0.0;           // N
  double peak_force_difference = 0.0;  // N, b - a
  double peak_force_relative = 0.0;    // |b - a| / |a.peak_force| (as max_rel above)
  double peak_time_difference = 0.0;   // s, b - a
  // Contact-loss intervals.
  long contact_losses_a = 0;
  long contact_losses_b = 0;
  bool contact_losses_mismatch = false;  // counts differ
  // s: max over intervals of |start_b - start_a| and |end_b - end_a| when the counts
  // agree (0 when both have none); NaN on a mismatch.
  double contact_loss_time_difference = 0.0;
};

// Metrics of b against the reference a. Both must have non-empty, finite, strictly
// increasing times and finite force / wheel / rail samples of the same length
// (InvalidArgument "a: ..." / "b: ..."); InvalidArgument "b: time spans do not overlap"
// when no sample of a lies within b's span. compare(r, r) gives exact zeros.
Comparison compare(const ImpactResult& a, const ImpactResult& b);

// ------------------------------------------------------------------ references

enum class ReferenceMethod { cvode_bdf, rk4 };

struct ReferenceOptions {
  ReferenceMethod method = ReferenceMethod::cvode_bdf;
  // cvode_bdf: rtol of the reference run in [1e-14, 1e-1) and the check run at
  // check_factor * rtol (check_factor > 1, check rtol < 1e-1); default atol for each.
  double rtol = 1e-12;
  double check_factor = 10.0;
  // cvode_bdf: both runs use atol = default_atol(rtol) * atol_scale (> 0). On the
  // wheel/rail model the default atol, not rtol, limits CVODE's accuracy (see
  // ToleranceOptions::atol_scale); 1 keeps ImpactModel's default.
  double atol_scale = 1.0;
  long max_num_steps = 1000000;  // CVODE mxstep of both runs (per output interval)
  // rk4: s; 0 = automatic (see the file comment). Otherwise output_dt must be an
  // integer multiple of dt (and the check run uses 2 dt, likewise).
  double dt = 0.0;
};

// A reference solution together with what it was computed from: the model's
// fingerprint, t_end and the initial condition. Studies refuse a reference from another
// model (InvalidArgument "reference: computed from a different model").
struct ReferenceRun {
  ImpactResult result;          // on its output grid; peak_force from the full run
  std::uint64_t model_fingerprint = 0;
  double t_end = 0.0;           // s
  InitialCondition initial_condition = InitialCondition::paper_transform;
  std::string description;      // e.g. "cvode-bdf rtol=1e-12 (checked at rtol=1e-11)"
  // Self-estimated errors, relative to the peak force (see the file comment); NaN when
  // unknown (a user result wrapped by as_reference, unless the user sets them).
  double estimated_peak_force_error = kNaN;
  double estimated_max_force_error = kNaN;
  long rhs_evaluations = 0;     // reference + check run
  double wall_time = 0.0;       // s, reference + check run
};

// 64-bit FNV-1a hash of everything that defines the model's equations: wheel omega,
// contact shapes and damping; track A, B, C; c_h; load, speed, start; the excitation's
// breakpoints and r and dr/dx at 64 fixed positions from start - 1 m to start + 3 m
// and 1e-4 m either side of each breakpoint. Equal models give equal fingerprints;
// different ones differ with overwhelming probability (an excitation change that
// touches none of the sampled positions is not detected).
std::uint64_t model_fingerprint(const ImpactModel& model);

// Computes a self-checked reference on the grid k * output_dt, k * output_dt <= t_end.
// t_end > 0, 0 < output_dt <= t_end.
ReferenceRun make_reference(const ImpactModel& model, double t_end, double output_dt,
                            const ReferenceOptions& options = {},
                            InitialCondition initial_condition =
                                InitialCondition::paper_transform);
// Wraps a result the user computed (any grid; see the file comment) as a reference.
ReferenceRun as_reference(const ImpactModel& model, double t_end, ImpactResult result,
                          InitialCondition initial_condition = InitialCondition::paper_transform,
                          std::string description = "user-supplied result");

// ------------------------------------------------------------------ RK4 convergence

struct ConvergenceOptions {
  // Common grid (s). Default: the coarsest dt. Must be an integer multiple of every dt
  // (within 1e-9 relative) and <= t_end. Ignored with a user reference (its grid is
  // used).
  std::optional<double> output_dt;
  // Template of the RK4 runs: split_at_breakpoints and initial_condition are used, dt
  // and output_dt are set by the study.
  Rk4Options rk4;
  ReferenceOptions reference;  // default: CVODE BDF rtol 1e-12, checked at 1e-11
  double target = 1e-6;        // relative peak-force error for the verdict (> 0)
};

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

struct ConvergenceStudy {
  double t_end = 0.0;               // s
  double output_dt = 0.0;           // s, spacing of the common grid (NaN if not uniform)
  bool split_at_breakpoints = true;
  long breakpoints_in_window = 0;   // excitation kinks in (0, t_end)
  ReferenceRun reference;
  std::vector<ConvergenceRow> rows; // coarsest first
  double target = 1e-6;
  // The finest run's peak_force_error <= target and its observed_order is > 0.
  bool converged = false;
  // The finest run's peak or max force error is below the reference's estimated error.
  bool reference_limited = false;
  std::string verdict;
  std::vector<std::string> notes;
};

// dts: RK4 steps (s), non-empty, each > 0 and <= t_end, strictly decreasing.
// reference: a user reference (checked against the model, t_end and the initial
// condition); default: make_reference(model, t_end, output_dt, options.reference).
ConvergenceStudy convergence_study(const ImpactModel& model, double t_end,
                                   std::vector<double> dts,
                                   const std::optional<ReferenceRun>& reference = std::nullopt,
                                   const ConvergenceOptions& options = {});

// ------------------------------------------------------------------ CVODE tolerances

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

// rtols: non-empty, each in [1e-14, 1e-1), distinct, any order (sorted loosest first).
ToleranceStudy tolerance_study(const ImpactModel& model, double t_end,
                               std::vector<double> rtols,
                               CvodeVariant variant = CvodeVariant::bdf,
                               const std::optional<ReferenceRun>& reference = std::nullopt,
                               const ToleranceOptions& options = {});

// ------------------------------------------------------------------ work / precision

struct WorkPrecisionOptions {
  // Common grid (s). Default: the coarsest dt (must be a multiple of every dt), or
  // min(1e-5 s, t_end / 100) without dts. Ignored with a user reference.
  std::optional<double> output_dt;
  Rk4Options rk4;       // template, as in ConvergenceOptions
  CvodeOptions cvode;   // template, as in ToleranceOptions
  double atol_scale = 1.0;  // as in ToleranceOptions
  ReferenceOptions reference = {ReferenceMethod::rk4};
};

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

struct WorkPrecision {
  double t_end = 0.0;
  double output_dt = 0.0;
  ReferenceRun reference;
  std::vector<WorkPrecisionPoint> points;  // RK4 (coarsest first), then per variant
                                           // CVODE (loosest first)
  std::vector<std::string> notes;
};

// dts as in convergence_study, rtols as in tolerance_study (either may be empty, not
// both); variants non-empty, no repeats.
WorkPrecision work_precision(const ImpactModel& model, double t_end, std::vector<double> dts,
                             std::vector<double> rtols,
                             std::vector<CvodeVariant> variants = {CvodeVariant::bdf,
                                                                   CvodeVariant::adams},
                             const std::optional<ReferenceRun>& reference = std::nullopt,
                             const WorkPrecisionOptions& options = {});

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
Recommendation recommend(const WorkPrecision& wp, double target,
                         CostMeasure cost = CostMeasure::rhs_evaluations);

}  // namespace modalcpp::accuracy
