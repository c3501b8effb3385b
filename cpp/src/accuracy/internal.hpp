#pragma once
// Internal to modalcpp: helpers shared by accuracy/compare.cpp, accuracy/reference.cpp
// and accuracy/studies.cpp. Not installed, not part of the API.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "modalcpp/accuracy.hpp"

namespace modalcpp::accuracy::detail {

// The checks of compare(): non-empty, finite, strictly increasing times; force and
// displacements of the same length and finite (InvalidArgument "<who>: ...").
void check_result(const std::string& who, const ImpactResult& r);

// Tolerance for "the same time" on two grids: 1e-12 of the larger end time.
double time_tolerance(const Eigen::VectorXd& a, const Eigen::VectorXd& b);

// `fine` restricted to `times` when every entry of `times` is one of fine's sample times
// (within time_tolerance); the copy takes `times` as its time axis and keeps fine's
// peak, contact-loss intervals and stats. nullopt otherwise.
std::optional<ImpactResult> restrict_to_times(const ImpactResult& fine,
                                              const Eigen::VectorXd& times);

// Every sampled quantity (and the peak) finite.
bool all_finite(const ImpactResult& r);

// Compares a run with the reference: restricted to the reference's times when they are
// sample times of the run, else compare(reference, run) (interpolated).
Comparison against_reference(const ReferenceRun& reference, const ImpactResult& run);

// Throws InvalidArgument ("reference: ...") unless `reference` was computed from
// `model` up to t_end with initial condition `ic`.
void check_reference(const ReferenceRun& reference, const ImpactModel& model, double t_end,
                     InitialCondition ic);

// The grid spacing h when times = k h (k = 0, 1, ...) within 1e-9 h; nullopt otherwise.
std::optional<double> uniform_spacing(const Eigen::VectorXd& times);

// Largest step <= target_dt that divides output_dt: output_dt / ceil(output_dt / target).
double divide_grid(double target_dt, double output_dt);

// "1e-06", "2.5e-07" (%.3g).
std::string fmt(double v);

// dts: non-empty, finite, > 0, <= t_end, strictly decreasing (InvalidArgument "dts").
void check_dts(const std::vector<double>& dts, double t_end);
// rtols: non-empty, each in [1e-14, 1e-1), distinct; returned sorted loosest first.
std::vector<double> checked_rtols(std::vector<double> rtols, bool allow_empty);
// output_dt (named `name`): > 0, <= t_end, an integer multiple of every dt.
void check_output_dt(const std::string& name, double output_dt, const std::vector<double>& dts,
                     double t_end, bool defaulted);

// make_reference with the automatic RK4 step bounded by auto_rk4_dt (s) instead of the
// default 1.25e-7 s (studies pass min(1.25e-7, finest dt / 8)).
ReferenceRun make_reference(const ImpactModel& model, double t_end, double output_dt,
                            const ReferenceOptions& options, InitialCondition ic,
                            double auto_rk4_dt);

// The automatic bound on the RK4 reference step (s).
inline constexpr double kReferenceRk4Dt = 1.25e-7;

}  // namespace modalcpp::accuracy::detail
