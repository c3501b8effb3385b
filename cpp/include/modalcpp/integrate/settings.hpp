#pragma once
// The settings of the two integrators of this module (integrators.hpp), for any system
// they drive (contact_system.hpp). Models add their own choices (e.g. the initial
// condition) by deriving: ImpactModel's Rk4Options and CvodeOptions.
#include <Eigen/Core>
#include <algorithm>
#include <functional>
#include <optional>

namespace modalcpp {

enum class CvodeVariant { bdf, adams };

// Recorded output is bounded: a run that would record more than kMaxOutputBytes
// (samples x kBytesPerSample per contact: time, force, wheel and rail displacement,
// excitation and compression, six doubles per sample) is refused before it starts
// (InvalidArgument naming output_dt), or, for CVODE recording every internal step (sample
// count unknown up front), stopped when it gets there (SolverError, flag
// "OUTPUT_TOO_LARGE").
inline constexpr double kMaxOutputBytes = 2e9;  // 2 GB
inline constexpr double kBytesPerSample = 48.0;

/// Interrupting a long run (both integrators): `interrupt`, if set, is called at most
/// once every `interrupt_period` seconds of wall time (checked every 256 RK4 steps, CVODE
/// right-hand-side or root-function evaluations, or CVODE returns); when it returns true
/// the run stops with modalcpp::Interrupted (a SolverError with flag "INTERRUPTED" and the
/// time reached). The Python bindings pass one that calls PyErr_CheckSignals, so Ctrl-C
/// stops a run.
struct InterruptOptions {
  std::function<bool()> interrupt;
  double interrupt_period = 0.05;  // s of wall time between polls (0: every check)
};

// The divergence guard of RK4 (always on): a non-finite compression or state, a contact
// force beyond kDivergenceLoadFactor times the contact's static load, or a separation
// beyond kDivergenceLoadFactor times its static compression (modes growing out of
// contact), stops the run with SolverError (flag "RK4_DIVERGED", "RK4 diverged at t =
// ... s: ...").
inline constexpr double kDivergenceLoadFactor = 1000.0;

/// RK4 settings: step dt (s), output grid (s), breakpoint splitting, the stability check.
struct Rk4Settings : InterruptOptions {
  // s, fixed step (0 < dt <= t_end, at most 1e11 steps). Step n ends at (n + 1) dt; the
  // last step is shortened (or lengthened by at most 1e-9 dt) to land on t_end exactly.
  double dt = 1e-6;
  // s; default: every step (including the shortened last one, at t_end). Otherwise it
  // must be an integer multiple of dt (within 1e-9 relative; InvalidArgument if not) and
  // samples are taken every output_dt / dt steps, at the step times k output_dt <= t_end
  // (t_end itself only if it lies on that grid), so the grid is exactly uniform.
  std::optional<double> output_dt;
  // A step that would straddle one of the system's split times (ContactSystem::
  // rk4_split_times: a kink of the excitation, e.g. the bottom of a dip, an element node
  // of a moving track) is split into two sub-steps meeting there, so RK4 keeps its
  // order. The output grid is unchanged (sub-step ends are not recorded). false: plain
  // fixed-step RK4 across the kink (as in the paper).
  bool split_at_breakpoints = true;
  // true: regular steps (length dt, not split) use the system's fixed-step form when it
  // offers one (ContactSystem::Run::use_fixed_step: for ImpactModel the factored form of
  // the RK4 step, the same map evaluated as an affine function of the state and the four
  // stage contact forces; several times faster, equal to round-off). false: every step
  // evaluates the right-hand side stage by stage (the textbook form, the reference).
  bool factored_step = true;
  // true: a dt beyond the system's rk4_stability_limit() is refused (InvalidArgument
  // naming dt, the limit and the mode that sets it). false: the run is attempted anyway
  // (to study the instability); the divergence guard still stops it.
  bool check_stability = true;
};

// With atol left empty (the defaults), CVODE BDF runs at kBdfDefaultToleranceFactor x
// rtol, with default_atol of that tolerance; Adams runs at rtol. On the seven cases of
// docs/accuracy.md BDF's force-history error at the same tolerances is 2-7 x Adams' (its
// error constants are larger, and the global error of a lightly damped oscillation
// accumulates over the run): 40-63 x rtol at rtol 1e-8 without the factor, <= 12 x with
// it (Adams <= 21 x). The factor never takes CVODE's rtol below kBdfToleranceFloor (nor
// leaves a requested rtol below it changed): there the default absolute tolerances reach
// the error test's noise floor (error-test failures multiply, rtol 1e-9 already takes
// ~10 x the steps of 1e-8). An explicit atol leaves rtol as given.
// SolverStats::cvode_rtol records the rtol CVODE got.
inline constexpr double kBdfDefaultToleranceFactor = 0.25;
inline constexpr double kBdfToleranceFloor = 1e-9;
/// The relative tolerance (dimensionless) CVODE runs with for a requested rtol.
inline double default_cvode_rtol(double rtol, CvodeVariant variant) {
  if (variant != CvodeVariant::bdf) return rtol;
  return std::max(kBdfDefaultToleranceFactor * rtol, std::min(rtol, kBdfToleranceFloor));
}

/// Runs longer than these (s) get a tighter default tolerance, in proportion to their
/// length: CVODE controls the error of each step, so the global error of the lightly
/// damped oscillation after an impact grows about linearly with the time integrated
/// (benchmarks/cvode_length_table.py: the four shipped defects with 1x, 2x and 4x their
/// window after the defect, history error / rtol roughly doubling with each doubling).
/// The lengths are the measured worst growth rates turned into a budget: Adams 2.4 x rtol
/// per ms of run (the 20 mm gap at rtol 1e-8), BDF at rtol / 4 0.75 x rtol per ms (the gap
/// at 1e-6), so that a run of any length stays near 25 x rtol of force-history error.
/// They are calibrated on those cases: the contract for another model rests on the same
/// linear growth, not on a proof.
inline constexpr double kAdamsToleranceLength = 0.01;  // s
inline constexpr double kBdfToleranceLength = 0.03;    // s

/// The rtol CVODE gets with the default atol for a run to t_end (s): default_cvode_rtol
/// scaled by min(1, length / t_end) (kAdamsToleranceLength, kBdfToleranceLength), never
/// below the floor min(rtol, kBdfToleranceFloor) (the default atol's noise floor).
inline double default_cvode_rtol(double rtol, CvodeVariant variant, double t_end) {
  const double length =
      variant == CvodeVariant::bdf ? kBdfToleranceLength : kAdamsToleranceLength;
  const double base = default_cvode_rtol(rtol, variant);
  if (!(t_end > length)) return base;
  return std::max(base * (length / t_end), std::min(base, kBdfToleranceFloor));
}

/// CVODE settings: variant, rtol (dimensionless), atol (the states' units), limits, output grid (s).
struct CvodeSettings : InterruptOptions {
  CvodeVariant variant = CvodeVariant::bdf;
  double rtol = 1e-8;                 // in [1e-14, 1)
  // Absolute tolerance per state (size state_size(), all finite and > 0); empty: the
  // system's default_atol(rtol) (see default_cvode_rtol(rtol, variant, t_end) for the
  // rtol it then gets).
  std::optional<Eigen::VectorXd> atol;
  // CVODE mxstep: internal steps allowed while advancing to the next output time (with
  // output_dt) or, when recording every step, to the next stop (excitation breakpoint,
  // contact root or t_end); the driver also counts against it its CVODE calls that
  // return a contact root with no output, step or stop in between (a chattering contact).
  // Exceeding it raises SolverError with flag CV_TOO_MUCH_WORK.
  long max_num_steps = 100000;
  // s; default: every internal step (plus breakpoints and located roots). With
  // output_dt the samples are at exact multiples k * output_dt <= t_end.
  std::optional<double> output_dt;
  int max_order = 0;                  // 0: CVODE default (5 BDF, 12 Adams)
  // The Newton systems I - gamma J solved by the structure the system declares
  // (ContactSystem::newton_structure: block diagonal oscillators or a small dense block,
  // plus one low-rank term per contact; O(n) per setup and per solve, and CVODE's matrix
  // holds only the few numbers that define J) when it declares one (true, default).
  // false, or a system without structure: a dense LU of I - gamma J (the reference).
  bool structured_linear_solver = true;
  // CVODE's vector operations: modalcpp's own serial kernels (true, default; the same
  // floating-point operations in the same order, so the same numbers bit for bit, with
  // less overhead per call) or the SUNDIALS library's serial vector (false; the
  // reference).
  bool library_vector_ops = true;
  // A dense Newton matrix is factored by Eigen's partial-pivoting LU (true, default;
  // blocked and vectorised) or by SUNDIALS' dense solver (false; the reference). The two
  // differ in round-off only.
  bool eigen_dense_lu = true;
};

}  // namespace modalcpp
