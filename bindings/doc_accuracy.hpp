// Docstrings of the accuracy bindings (numpydoc; units in parentheses), kept apart
// from the .def calls so that help(), the API reference and _core.pyi show them.
#pragma once

namespace modalcpp_bindings::doc_accuracy {

inline constexpr const char* SeriesDifference_max_abs = R"doc(Largest absolute difference (the series' unit: N or m).)doc";

inline constexpr const char* SeriesDifference_rms_abs = R"doc(r.m.s. absolute difference (the series' unit).)doc";

inline constexpr const char* SeriesDifference_scale = R"doc(The reference's scale the relative errors divide by (the series' unit: its peak).)doc";

inline constexpr const char* SeriesDifference_max_rel = R"doc(Largest difference relative to the scale (dimensionless).)doc";

inline constexpr const char* SeriesDifference_rms_rel = R"doc(r.m.s. difference relative to the scale (dimensionless).)doc";

inline constexpr const char* Comparison_samples = R"doc(Samples compared.)doc";

inline constexpr const char* Comparison_t_first = R"doc(First compared time (s).)doc";

inline constexpr const char* Comparison_t_last = R"doc(Last compared time (s).)doc";

inline constexpr const char* Comparison_interpolated = R"doc(Whether b was interpolated onto a's grid.)doc";

inline constexpr const char* Comparison_note = R"doc(What the comparison did.)doc";

inline constexpr const char* Comparison_force = R"doc(Contact-force differences (SeriesDifference, N).)doc";

inline constexpr const char* Comparison_wheel_displacement = R"doc(Wheel-displacement differences (SeriesDifference, m).)doc";

inline constexpr const char* Comparison_rail_displacement = R"doc(Rail-displacement differences (SeriesDifference, m).)doc";

inline constexpr const char* Comparison_peak_force_a = R"doc(Peak force of a (N).)doc";

inline constexpr const char* Comparison_peak_force_b = R"doc(Peak force of b (N).)doc";

inline constexpr const char* Comparison_peak_force_difference = R"doc(Peak force of b minus a (N).)doc";

inline constexpr const char* Comparison_peak_force_relative = R"doc(Peak-force difference relative to a's peak (dimensionless).)doc";

inline constexpr const char* Comparison_peak_time_difference = R"doc(Peak time of b minus a (s).)doc";

inline constexpr const char* Comparison_contact_losses_a = R"doc(Contact losses of a.)doc";

inline constexpr const char* Comparison_contact_losses_b = R"doc(Contact losses of b.)doc";

inline constexpr const char* Comparison_contact_losses_mismatch = R"doc(Whether the numbers of contact losses differ.)doc";

inline constexpr const char* Comparison_contact_loss_time_difference = R"doc(Largest difference of the loss and regain times (s).)doc";

inline constexpr const char* ReferenceRun_result = R"doc(The run's ImpactResult.)doc";

inline constexpr const char* ReferenceRun_model_fingerprint = R"doc(A hash of the model the run belongs to.)doc";

inline constexpr const char* ReferenceRun_t_end = R"doc(End time (s).)doc";

inline constexpr const char* ReferenceRun_description = R"doc(How the run was made.)doc";

inline constexpr const char* ReferenceRun_estimated_peak_force_error = R"doc(Estimated relative peak-force error of the reference (dimensionless).)doc";

inline constexpr const char* ReferenceRun_estimated_max_force_error = R"doc(Estimated relative max force error of the reference (dimensionless).)doc";

inline constexpr const char* ReferenceRun_rhs_evaluations = R"doc(Right-hand-side evaluations.)doc";

inline constexpr const char* ReferenceRun_wall_time = R"doc(Wall-clock time (s).)doc";

inline constexpr const char* ConvergenceRow_dt = R"doc(RK4 step (s).)doc";

inline constexpr const char* ConvergenceRow_peak_force = R"doc(Peak force (N).)doc";

inline constexpr const char* ConvergenceRow_peak_force_error = R"doc(Peak-force error relative to the reference's peak (dimensionless).)doc";

inline constexpr const char* ConvergenceRow_peak_time_error = R"doc(Peak-time error (s).)doc";

inline constexpr const char* ConvergenceRow_max_force_error = R"doc(Max force error over the grid relative to the reference's peak (dimensionless).)doc";

inline constexpr const char* ConvergenceRow_rms_force_error = R"doc(r.m.s. force error relative to the reference's peak (dimensionless).)doc";

inline constexpr const char* ConvergenceRow_observed_order = R"doc(Observed convergence order (dimensionless).)doc";

inline constexpr const char* ConvergenceRow_observed_order_peak = R"doc(Observed order of the peak-force error (dimensionless).)doc";

inline constexpr const char* ConvergenceRow_steps = R"doc(Steps taken.)doc";

inline constexpr const char* ConvergenceRow_rhs_evaluations = R"doc(Right-hand-side evaluations.)doc";

inline constexpr const char* ConvergenceRow_wall_time = R"doc(Wall-clock time (s).)doc";

inline constexpr const char* ConvergenceRow_failed = R"doc(Whether the run failed.)doc";

inline constexpr const char* ConvergenceRow_failure = R"doc(Why it failed ('' otherwise).)doc";

inline constexpr const char* ConvergenceRow_comparison = R"doc(The comparison with the reference (Comparison).)doc";

inline constexpr const char* ConvergenceStudy_t_end = R"doc(End time (s).)doc";

inline constexpr const char* ConvergenceStudy_output_dt = R"doc(Output grid spacing (s).)doc";

inline constexpr const char* ConvergenceStudy_split_at_breakpoints = R"doc(Whether RK4 split its steps at breakpoints.)doc";

inline constexpr const char* ConvergenceStudy_breakpoints_in_window = R"doc(Breakpoints inside the compared window.)doc";

inline constexpr const char* ConvergenceStudy_reference = R"doc(The reference run (ReferenceRun).)doc";

inline constexpr const char* ConvergenceStudy_rows = R"doc(One row per step or tolerance.)doc";

inline constexpr const char* ConvergenceStudy_accuracy = R"doc(The target relative force error (dimensionless).)doc";

inline constexpr const char* ConvergenceStudy_converged = R"doc(Whether the study reached the target.)doc";

inline constexpr const char* ConvergenceStudy_reference_limited = R"doc(Whether the reference's own error limits the study.)doc";

inline constexpr const char* ConvergenceStudy_verdict = R"doc(The study's conclusion in words.)doc";

inline constexpr const char* ConvergenceStudy_notes = R"doc(Remarks on the study.)doc";

inline constexpr const char* ToleranceRow_rtol = R"doc(CVODE relative tolerance (dimensionless).)doc";

inline constexpr const char* ToleranceRow_peak_force = R"doc(Peak force (N).)doc";

inline constexpr const char* ToleranceRow_peak_force_error = R"doc(Peak-force error relative to the reference's peak (dimensionless).)doc";

inline constexpr const char* ToleranceRow_peak_time_error = R"doc(Peak-time error (s).)doc";

inline constexpr const char* ToleranceRow_max_force_error = R"doc(Max force error over the grid relative to the reference's peak (dimensionless).)doc";

inline constexpr const char* ToleranceRow_rms_force_error = R"doc(r.m.s. force error relative to the reference's peak (dimensionless).)doc";

inline constexpr const char* ToleranceRow_peak_error_ratio = R"doc(Peak-force error divided by rtol (dimensionless).)doc";

inline constexpr const char* ToleranceRow_max_error_ratio = R"doc(Max force error divided by rtol (dimensionless).)doc";

inline constexpr const char* ToleranceRow_steps = R"doc(Steps taken.)doc";

inline constexpr const char* ToleranceRow_rhs_evaluations = R"doc(Right-hand-side evaluations.)doc";

inline constexpr const char* ToleranceRow_jacobian_evaluations = R"doc(Jacobian evaluations.)doc";

inline constexpr const char* ToleranceRow_last_order = R"doc(CVODE's last order.)doc";

inline constexpr const char* ToleranceRow_wall_time = R"doc(Wall-clock time (s).)doc";

inline constexpr const char* ToleranceRow_failed = R"doc(Whether the run failed.)doc";

inline constexpr const char* ToleranceRow_failure = R"doc(Why it failed ('' otherwise).)doc";

inline constexpr const char* ToleranceRow_comparison = R"doc(The comparison with the reference (Comparison).)doc";

inline constexpr const char* ToleranceStudy_t_end = R"doc(End time (s).)doc";

inline constexpr const char* ToleranceStudy_output_dt = R"doc(Output grid spacing (s).)doc";

inline constexpr const char* ToleranceStudy_method = R"doc('rk4' or 'cvode' (with its variant).)doc";

inline constexpr const char* ToleranceStudy_reference = R"doc(The reference run (ReferenceRun).)doc";

inline constexpr const char* ToleranceStudy_rows = R"doc(One row per step or tolerance.)doc";

inline constexpr const char* ToleranceStudy_peak_error_monotone = R"doc(Whether the peak-force error falls with rtol.)doc";

inline constexpr const char* ToleranceStudy_max_error_monotone = R"doc(Whether the max force error falls with rtol.)doc";

inline constexpr const char* ToleranceStudy_worst_peak_error_ratio = R"doc(Largest peak error / rtol (dimensionless).)doc";

inline constexpr const char* ToleranceStudy_worst_max_error_ratio = R"doc(Largest max error / rtol (dimensionless).)doc";

inline constexpr const char* ToleranceStudy_reference_limited = R"doc(Whether the reference's own error limits the study.)doc";

inline constexpr const char* ToleranceStudy_verdict = R"doc(The study's conclusion in words.)doc";

inline constexpr const char* ToleranceStudy_notes = R"doc(Remarks on the study.)doc";

inline constexpr const char* WorkPrecisionPoint_label = R"doc(The point's label.)doc";

inline constexpr const char* WorkPrecisionPoint_method = R"doc('rk4' or 'cvode' (with its variant).)doc";

inline constexpr const char* WorkPrecisionPoint_dt = R"doc(RK4 step (s).)doc";

inline constexpr const char* WorkPrecisionPoint_rtol = R"doc(CVODE relative tolerance (dimensionless).)doc";

inline constexpr const char* WorkPrecisionPoint_peak_force_error = R"doc(Peak-force error relative to the reference's peak (dimensionless).)doc";

inline constexpr const char* WorkPrecisionPoint_max_force_error = R"doc(Max force error over the grid relative to the reference's peak (dimensionless).)doc";

inline constexpr const char* WorkPrecisionPoint_rms_force_error = R"doc(r.m.s. force error relative to the reference's peak (dimensionless).)doc";

inline constexpr const char* WorkPrecisionPoint_steps = R"doc(Steps taken.)doc";

inline constexpr const char* WorkPrecisionPoint_rhs_evaluations = R"doc(Right-hand-side evaluations.)doc";

inline constexpr const char* WorkPrecisionPoint_jacobian_evaluations = R"doc(Jacobian evaluations.)doc";

inline constexpr const char* WorkPrecisionPoint_wall_time = R"doc(Wall-clock time (s).)doc";

inline constexpr const char* WorkPrecisionPoint_failed = R"doc(Whether the run failed.)doc";

inline constexpr const char* WorkPrecisionPoint_failure = R"doc(Why it failed ('' otherwise).)doc";

inline constexpr const char* WorkPrecision_t_end = R"doc(End time (s).)doc";

inline constexpr const char* WorkPrecision_output_dt = R"doc(Output grid spacing (s).)doc";

inline constexpr const char* WorkPrecision_reference = R"doc(The reference run (ReferenceRun).)doc";

inline constexpr const char* WorkPrecision_points = R"doc(The work-precision points.)doc";

inline constexpr const char* WorkPrecision_notes = R"doc(Remarks on the study.)doc";

inline constexpr const char* TargetTrial_dt = R"doc(RK4 step (s).)doc";

inline constexpr const char* TargetTrial_rtol = R"doc(CVODE relative tolerance (dimensionless).)doc";

inline constexpr const char* TargetTrial_rhs_evaluations = R"doc(Right-hand-side evaluations.)doc";

inline constexpr const char* TargetTrial_wall_time = R"doc(Wall-clock time (s).)doc";

inline constexpr const char* Choice_found = R"doc(Whether a setting meets the target.)doc";

inline constexpr const char* Choice_label = R"doc(The point's label.)doc";

inline constexpr const char* Choice_method = R"doc('rk4' or 'cvode' (with its variant).)doc";

inline constexpr const char* Choice_dt = R"doc(RK4 step (s).)doc";

inline constexpr const char* Choice_rtol = R"doc(CVODE relative tolerance (dimensionless).)doc";

inline constexpr const char* Choice_peak_force_error = R"doc(Peak-force error relative to the reference's peak (dimensionless).)doc";

inline constexpr const char* Choice_error_estimate = R"doc(The estimated relative force error (dimensionless).)doc";

inline constexpr const char* Choice_rhs_evaluations = R"doc(Right-hand-side evaluations.)doc";

inline constexpr const char* Choice_wall_time = R"doc(Wall-clock time (s).)doc";

inline constexpr const char* Recommendation_accuracy = R"doc(The target relative force error (dimensionless).)doc";

inline constexpr const char* Recommendation_rk4 = R"doc(The RK4 choice (Choice).)doc";

inline constexpr const char* Recommendation_cvode = R"doc(The CVODE choice (Choice).)doc";

inline constexpr const char* Recommendation_best = R"doc(The cheaper of the two (Choice).)doc";

inline constexpr const char* Recommendation_reference_resolves_accuracy = R"doc(Whether the reference is accurate enough to judge the target.)doc";

inline constexpr const char* Recommendation_text = R"doc(The recommendation in words.)doc";

inline constexpr const char* Recommendation_target_runs = R"doc(The runs to the target made for it.)doc";

inline constexpr const char* Recommendation_failures = R"doc(Runs that failed, with the reason.)doc";

inline constexpr const char* Run_result = R"doc(The run's ImpactResult.)doc";

inline constexpr const char* Run_accuracy = R"doc(The target relative force error (dimensionless).)doc";

inline constexpr const char* Run_error_estimate = R"doc(The estimated relative force error (dimensionless).)doc";

inline constexpr const char* Run_method = R"doc('rk4' or 'cvode' (with its variant).)doc";

inline constexpr const char* Run_dt = R"doc(RK4 step (s).)doc";

inline constexpr const char* Run_rtol = R"doc(CVODE relative tolerance (dimensionless).)doc";

inline constexpr const char* Run_check_rtol = R"doc(The tolerance of the checking run (dimensionless).)doc";

inline constexpr const char* Run_observed_order = R"doc(Observed convergence order (dimensionless).)doc";

inline constexpr const char* Run_output_dt = R"doc(Output grid spacing (s).)doc";

inline constexpr const char* Run_estimates = R"doc(The error estimate of each refinement (dimensionless).)doc";

inline constexpr const char* Run_trials = R"doc(The runs tried (TargetTrial).)doc";

inline constexpr const char* Run_rhs_evaluations = R"doc(Right-hand-side evaluations.)doc";

inline constexpr const char* Run_wall_time = R"doc(Wall-clock time (s).)doc";

inline constexpr const char* Run_description = R"doc(How the run was made.)doc";

inline constexpr const char* compare = R"doc(Compare two runs of one model (b against the reference a).

Parameters
----------
a : ImpactResult
    The reference.
b : ImpactResult
    The run.

Returns
-------
Comparison
    Differences (N, m, s; relative ones dimensionless).)doc";

inline constexpr const char* model_fingerprint = R"doc(A hash of a model's parameters (to match runs to models).

Parameters
----------
model : ImpactModel
    The model.

Returns
-------
str
    Hex digest.)doc";

inline constexpr const char* make_reference = R"doc(A tight reference run (CVODE at rtol 1e-12 by default, or RK4 at dt).

Parameters
----------
model : ImpactModel
    The model.
t_end : float
    End time (s).
output_dt : float
    Output grid (s).
method : str
    'cvode' or 'rk4'.
rtol : float
    CVODE relative tolerance (dimensionless).
dt : float
    RK4 step (s); 0: automatic.

Returns
-------
ReferenceRun
    The reference.)doc";

inline constexpr const char* as_reference = R"doc(Wrap a result as a reference for the studies.

Parameters
----------
model : ImpactModel
    The model.
t_end : float
    End time (s).
result : ImpactResult
    The run.
description : str
    How it was made.

Returns
-------
ReferenceRun
    The reference.)doc";

inline constexpr const char* convergence_study = R"doc(RK4 at several steps against a reference: errors and observed orders.

Parameters
----------
model : ImpactModel
    The model.
t_end : float
    End time (s).
dts : list of float
    Steps (s).
reference : ReferenceRun or None
    The reference; None: made here.
output_dt : float or None
    Output grid (s).
accuracy : float
    Target relative error (dimensionless).
split_at_breakpoints : bool
    RK4 splits steps at breakpoints.

Returns
-------
ConvergenceStudy
    The study.)doc";

inline constexpr const char* tolerance_study = R"doc(CVODE at several tolerances against a reference.

Parameters
----------
model : ImpactModel
    The model.
t_end : float
    End time (s).
rtols : list of float
    Relative tolerances (dimensionless).
variant : str
    'bdf' or 'adams'.
reference : ReferenceRun or None
    The reference.
output_dt : float or None
    Output grid (s).
atol_scale : float
    Factor on the default atol (dimensionless).

Returns
-------
ToleranceStudy
    The study.)doc";

inline constexpr const char* WorkPrecision_recommend = R"doc(The cheapest setting of the study that meets a target.

Parameters
----------
accuracy : float
    Target relative force error (dimensionless).
cost : str
    'rhs_evaluations' or 'wall_time'.

Returns
-------
Recommendation
    The choice.)doc";

inline constexpr const char* work_precision = R"doc(RK4 steps and CVODE tolerances on one reference: error against cost.

Parameters
----------
model : ImpactModel
    The model.
t_end : float
    End time (s).
dts : list of float
    RK4 steps (s).
rtols : list of float
    CVODE tolerances (dimensionless).
variants : list of str
    CVODE variants.
reference : ReferenceRun or None
    The reference.
output_dt : float or None
    Output grid (s).
atol_scale : float
    Factor on the default atol (dimensionless).

Returns
-------
WorkPrecision
    The study.)doc";

inline constexpr const char* run_to_accuracy = R"doc(A run whose step or tolerance is chosen to meet a force-error target, checked by further runs.

Parameters
----------
model : ImpactModel
    The model.
t_end : float
    End time (s).
accuracy : float
    Target relative force error (dimensionless).
method : str
    'rk4' or 'cvode'.
output_dt : float or None
    Output grid (s).
variant : str
    'bdf' or 'adams'.
max_num_steps : int
    CVODE's step limit.
max_order : int
    CVODE's maximum order.
split_at_breakpoints : bool
    RK4 option.
initial_condition : str
    The initial-condition transform.
initial_state : ndarray or None
    A state vector instead.
max_refinements : int
    Refinements allowed.
max_rhs_evaluations : float
    Budget of right-hand-side evaluations.
safety : float
    Safety factor on the estimate (dimensionless).
check_factor : float
    Step or tolerance ratio of the checking run (dimensionless).)doc";

inline constexpr const char* recommend = R"doc(RK4 and CVODE runs to a target, the cheaper recommended.

Parameters
----------
model : ImpactModel
    The model.
t_end : float
    End time (s).
accuracy : float
    Target relative force error (dimensionless).
output_dt : float or None
    Output grid (s).
variants : list of str
    CVODE variants.
cost : str
    'rhs_evaluations' or 'wall_time'.

Returns
-------
Recommendation
    The choice.)doc";

inline constexpr const char* SeriesDifference_class = R"doc(Differences of one time series between two runs (absolute in its unit, relative dimensionless).)doc";

inline constexpr const char* Comparison_class = R"doc(A run compared with a reference: force and displacement differences, peaks, contact losses.)doc";

inline constexpr const char* ReferenceRun_class = R"doc(A reference run for the accuracy studies, with its estimated error.)doc";

inline constexpr const char* ConvergenceRow_class = R"doc(One RK4 step of a convergence study.)doc";

inline constexpr const char* ConvergenceStudy_class = R"doc(RK4 at several steps against a reference.)doc";

inline constexpr const char* ToleranceRow_class = R"doc(One CVODE tolerance of a tolerance study.)doc";

inline constexpr const char* ToleranceStudy_class = R"doc(CVODE at several tolerances against a reference.)doc";

inline constexpr const char* WorkPrecisionPoint_class = R"doc(One point of a work-precision study: error against cost.)doc";

inline constexpr const char* WorkPrecision_class = R"doc(A work-precision study of RK4 and CVODE on one reference.)doc";

inline constexpr const char* TargetTrial_class = R"doc(One run tried on the way to an accuracy target.)doc";

inline constexpr const char* Run_class = R"doc(A run to an accuracy target: the result, its error estimate and the runs it took.)doc";

inline constexpr const char* Choice_class = R"doc(One method's cheapest setting that meets a target.)doc";

inline constexpr const char* Recommendation_class = R"doc(The RK4 and CVODE choices for a target and the cheaper of the two.)doc";

}  // namespace modalcpp_bindings::doc_accuracy
