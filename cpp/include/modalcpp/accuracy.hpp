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
//                            in a work-precision study's data;
//   recommend(model, t_end, target)   the cheapest of the runs to the target below
//   run_to_accuracy(...)     one run that meets a target on the force history, with an
//                            error estimate from a second (RK4: third) run
//                            (simulate_to_accuracy: just the result)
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
#include "modalcpp/accuracy/compare.hpp"
#include "modalcpp/accuracy/recommend.hpp"
#include "modalcpp/accuracy/reference.hpp"
#include "modalcpp/accuracy/studies.hpp"
#include "modalcpp/accuracy/target.hpp"
