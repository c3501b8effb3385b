#pragma once
// Accuracy checks: self-checked reference solutions and model fingerprints
// (modalcpp/accuracy.hpp has the overview).
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>

#include "modalcpp/accuracy/compare.hpp"
#include "modalcpp/impact/impact_model.hpp"
#include "modalcpp/impact/impact_result.hpp"

namespace modalcpp::accuracy {

enum class ReferenceMethod { cvode_bdf, rk4 };

/// Options of make_reference: the method, rtol (dimensionless) or dt (s), and the output grid (s).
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

/// A reference solution together with what it was computed from: the model's
/// fingerprint, t_end and the initial condition. Studies refuse a reference from another
/// model (InvalidArgument "reference: computed from a different model").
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

/// 64-bit FNV-1a hash of everything that defines the model's equations: wheel omega,
/// contact shapes and damping; track A, B, C; c_h; load, speed, start; the excitation's
/// breakpoints and r and dr/dx at 64 fixed positions from start - 1 m to start + 3 m
/// and 1e-4 m either side of each breakpoint. Equal models give equal fingerprints;
/// different ones differ with overwhelming probability (an excitation change that
/// touches none of the sampled positions is not detected).
std::uint64_t model_fingerprint(const ImpactModel& model);

/// Computes a self-checked reference on the grid k * output_dt, k * output_dt <= t_end.
/// t_end > 0, 0 < output_dt <= t_end.
ReferenceRun make_reference(const ImpactModel& model, double t_end, double output_dt,
                            const ReferenceOptions& options = {},
                            InitialCondition initial_condition =
                                InitialCondition::paper_transform);
/// Wraps a result the user computed (any grid; see the file comment) as a reference.
ReferenceRun as_reference(const ImpactModel& model, double t_end, ImpactResult result,
                          InitialCondition initial_condition = InitialCondition::paper_transform,
                          std::string description = "user-supplied result");

}  // namespace modalcpp::accuracy
