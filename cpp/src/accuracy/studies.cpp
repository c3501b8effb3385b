// accuracy studies: RK4 convergence, CVODE tolerance study, work/precision data and the
// recommendation drawn from it. See modalcpp/accuracy.hpp for the definitions.
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "accuracy/internal.hpp"
#include "modalcpp/accuracy.hpp"
#include "modalcpp/core/errors.hpp"
#include "modalcpp/core/validation.hpp"

namespace modalcpp::accuracy {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
using detail::fmt;

const char* method_name(CvodeVariant v) {
  return v == CvodeVariant::adams ? "cvode-adams" : "cvode-bdf";
}

// The reference and the grid the runs are compared on.
struct Prepared {
  ReferenceRun reference;
  double output_dt = kNaN;                // NaN: user reference on a non-uniform grid
  std::optional<double> cvode_output_dt;  // empty: CVODE records every step
  std::vector<std::string> notes;
};

Prepared prepare(const ImpactModel& model, double t_end, const std::optional<ReferenceRun>& user,
                 bool output_dt_given, double output_dt, const ReferenceOptions& options,
                 InitialCondition ic, double auto_rk4_dt) {
  Prepared p;
  if (user) {
    detail::check_reference(*user, model, t_end, ic);
    p.reference = *user;
    if (output_dt_given) {
      p.notes.push_back("options.output_dt is ignored: the runs are compared on the grid of "
                        "the reference given");
    }
    if (std::optional<double> h = detail::uniform_spacing(user->result.time)) {
      p.output_dt = *h;
      p.cvode_output_dt = *h;
    } else {
      p.notes.push_back("the reference's time grid is not uniform: CVODE runs record every "
                        "step and are interpolated onto it (this adds interpolation error)");
    }
  } else {
    p.reference = detail::make_reference(model, t_end, output_dt, options, ic, auto_rk4_dt);
    p.output_dt = output_dt;
    p.cvode_output_dt = output_dt;
  }
  const ReferenceRun& r = p.reference;
  std::ostringstream s;
  s << "reference: " << r.description << "; its estimated error (relative peak force "
    << fmt(r.estimated_peak_force_error) << ", relative max force "
    << fmt(r.estimated_max_force_error) << ")";
  if (std::isnan(r.estimated_peak_force_error)) s << " is unknown (not self-checked)";
  else s << " is the difference from its check run, a conservative estimate";
  p.notes.push_back(s.str());
  return p;
}

struct Run {
  ImpactResult result;
  bool failed = false;
  std::string failure;
};

Run run_rk4(const ImpactModel& model, double t_end, double dt, const Rk4Options& tmpl) {
  Rk4Options o = tmpl;
  o.dt = dt;
  o.output_dt.reset();  // every step: peak_force refined on the step grid
  Run r;
  const Rk4StabilityLimit& lim = model.rk4_stability_limit();
  if (o.check_stability && dt > lim.dt) {
    r.failed = true;
    r.failure = "rk4 dt=" + fmt(dt) + " s: beyond the RK4 stability limit " + fmt(lim.dt) +
                " s set by " + lim.description + " (not run)";
    return r;
  }
  try {
    r.result = model.simulate_rk4(t_end, o);
  } catch (const Interrupted&) {
    throw;
  } catch (const SolverError& e) {
    r.failed = true;
    r.failure = "rk4 dt=" + fmt(dt) + " s: " + e.what();
    return r;
  }
  if (!detail::all_finite(r.result)) {
    r.failed = true;
    r.failure = "rk4 dt=" + fmt(dt) + " s: non-finite state (RK4 is unstable at this step)";
  }
  return r;
}

Run run_cvode(const ImpactModel& model, double t_end, double rtol, CvodeVariant variant,
              const std::optional<double>& output_dt, const CvodeOptions& tmpl,
              double atol_scale) {
  CvodeOptions o = tmpl;
  o.variant = variant;
  o.rtol = rtol;
  o.output_dt = output_dt;
  if (!o.atol && atol_scale != 1.0) o.atol = model.default_atol(rtol) * atol_scale;
  Run r;
  try {
    r.result = model.simulate_cvode(t_end, o);
  } catch (const SolverError& e) {
    r.failed = true;
    r.failure = e.what();
    return r;
  }
  if (!detail::all_finite(r.result)) {
    r.failed = true;
    r.failure = std::string(method_name(variant)) + " rtol=" + fmt(rtol) + ": non-finite result";
  }
  return r;
}

// Observed order between two runs with errors e0 (step h0) and e1 (step h1).
double observed(double e0, double e1, double h0, double h1) {
  if (!(e0 > 0.0 && e1 > 0.0) || !std::isfinite(e0) || !std::isfinite(e1)) return kNaN;
  return std::log(e0 / e1) / std::log(h0 / h1);
}

std::string breakpoint_note(long n, bool split) {
  std::ostringstream s;
  if (split) {
    s << "RK4 steps are split at the " << n
      << " excitation breakpoint(s) in the window (Rk4Options::split_at_breakpoints), so "
         "the kink of r does not lower the order";
  } else {
    s << "RK4 steps are not split at the " << n
      << " excitation breakpoint(s) in the window (kinks of r, where dr/dt jumps): a step "
         "straddling one has an O(dt^2) local error that depends on where the kink falls "
         "within it, so expect the observed order to fall towards 2 or below and to be "
         "irregular; set rk4.split_at_breakpoints = true to keep order 4";
  }
  return s.str();
}

double default_grid(double t_end) { return std::min(1e-5, t_end / 100.0); }

}  // namespace

// ------------------------------------------------------------------ convergence

ConvergenceStudy convergence_study(const ImpactModel& model, double t_end,
                                   std::vector<double> dts,
                                   const std::optional<ReferenceRun>& reference,
                                   const ConvergenceOptions& options) {
  check::positive("t_end", t_end);
  detail::check_dts(dts, t_end);
  check::positive("accuracy", options.accuracy);
  const bool given = options.output_dt.has_value();
  const double odt = given ? *options.output_dt : dts.front();
  if (!reference) detail::check_output_dt(given ? "output_dt" : "dts", odt, dts, t_end, !given);
  const InitialCondition ic = options.rk4.initial_condition;
  Prepared p = prepare(model, t_end, reference, given, odt, options.reference, ic,
                       std::min(detail::kReferenceRk4Dt, dts.back() / 8.0));

  ConvergenceStudy st;
  st.t_end = t_end;
  st.output_dt = p.output_dt;
  st.split_at_breakpoints = options.rk4.split_at_breakpoints;
  st.breakpoints_in_window = static_cast<long>(model.breakpoint_times(t_end).size());
  st.accuracy = options.accuracy;
  st.reference = std::move(p.reference);
  st.notes = std::move(p.notes);
  if (st.breakpoints_in_window > 0) {
    st.notes.push_back(breakpoint_note(st.breakpoints_in_window, st.split_at_breakpoints));
  }

  bool interpolated = false;
  for (double dt : dts) {
    ConvergenceRow row;
    row.dt = dt;
    Run run = run_rk4(model, t_end, dt, options.rk4);
    row.steps = run.result.stats.steps;
    row.rhs_evaluations = run.result.stats.rhs_evaluations;
    row.wall_time = run.result.stats.wall_time;
    if (run.failed) {
      row.failed = true;
      row.failure = run.failure;
      row.peak_force = run.result.peak_force;
      row.peak_force_error = row.max_force_error = row.rms_force_error = kInf;
      row.peak_time_error = kNaN;
    } else {
      row.comparison = detail::against_reference(st.reference, run.result);
      const Comparison& c = row.comparison;
      interpolated = interpolated || c.interpolated;
      row.peak_force = run.result.peak_force;
      row.peak_force_error = c.peak_force_relative;
      row.peak_time_error = c.peak_time_difference;
      row.max_force_error = c.force.max_rel;
      row.rms_force_error = c.force.rms_rel;
    }
    if (!st.rows.empty() && !st.rows.back().failed && !row.failed) {
      const ConvergenceRow& prev = st.rows.back();
      row.observed_order = observed(prev.max_force_error, row.max_force_error, prev.dt, dt);
      row.observed_order_peak =
          observed(prev.peak_force_error, row.peak_force_error, prev.dt, dt);
    }
    st.rows.push_back(std::move(row));
  }
  if (interpolated) {
    st.notes.push_back("some RK4 runs were interpolated onto the reference's grid (its times "
                       "are not all step times): the O(dt^2) interpolation error is part of "
                       "their measured error");
  }

  const ConvergenceRow& fin = st.rows.back();
  const ReferenceRun& ref = st.reference;
  std::ostringstream v;
  if (fin.failed) {
    v << "not converged: the finest run failed (" << fin.failure << ")";
  } else {
    if (fin.peak_force_error < ref.estimated_peak_force_error) {
      st.reference_limited = true;
      st.notes.push_back("the finest run's relative peak-force error (" +
                         fmt(fin.peak_force_error) + ") is below the reference's estimated error (" +
                         fmt(ref.estimated_peak_force_error) +
                         "): it is not resolved; use a more accurate reference (smaller "
                         "reference.rtol, or reference.method = rk4)");
    }
    if (fin.max_force_error < ref.estimated_max_force_error) {
      st.reference_limited = true;
      st.notes.push_back("the finest run's relative max force error (" +
                         fmt(fin.max_force_error) + ") is below the reference's estimated error (" +
                         fmt(ref.estimated_max_force_error) +
                         "): it is not resolved, nor is the last observed order");
    }
    if (std::isfinite(fin.observed_order_peak) && std::isfinite(fin.observed_order) &&
        std::abs(fin.observed_order_peak - fin.observed_order) > 1.0) {
      st.notes.push_back(
          "the peak-force error converges irregularly (last order " +
          fmt(fin.observed_order_peak) + " against " + fmt(fin.observed_order) +
          " for the force on the grid): RK4's peak_force is the vertex of the parabola "
          "through the largest step sample and its neighbours, whose O(dt^3) error depends "
          "on where the peak falls between steps");
    }
    const bool order_ok = std::isfinite(fin.observed_order) && fin.observed_order > 0.0;
    st.converged = fin.peak_force_error <= st.accuracy && order_ok;
    v << (st.converged ? "converged" : "not converged") << ": at dt = " << fmt(fin.dt)
      << " s the relative peak-force error is " << fmt(fin.peak_force_error)
      << (fin.peak_force_error <= st.accuracy ? " <= " : " > ") << "target " << fmt(st.accuracy)
      << " (max force error " << fmt(fin.max_force_error) << ")";
    if (st.rows.size() < 2) {
      v << "; one run only, no observed order";
    } else if (!std::isfinite(fin.observed_order)) {
      v << "; the last observed order is undefined";
    } else {
      v << ", last observed order " << fmt(fin.observed_order);
      if (!order_ok) {
        v << ": the error no longer decreases (";
        if (st.reference_limited) {
          v << "the reference cannot resolve it";
        } else if (st.breakpoints_in_window > 0 && !st.split_at_breakpoints) {
          v << "steps straddle an excitation kink, whose error depends on where the kink "
               "falls within the step";
        } else {
          v << "round-off, or the steps are not in the asymptotic range";
        }
        v << ")";
      }
    }
    if (st.reference_limited) v << " [limited by the reference, see notes]";
  }
  st.verdict = v.str();
  return st;
}

// ------------------------------------------------------------------ tolerances

ToleranceStudy tolerance_study(const ImpactModel& model, double t_end, std::vector<double> rtols,
                               CvodeVariant variant, const std::optional<ReferenceRun>& reference,
                               const ToleranceOptions& options) {
  check::positive("t_end", t_end);
  rtols = detail::checked_rtols(std::move(rtols), false);
  check::positive("options.atol_scale", options.atol_scale);
  const bool given = options.output_dt.has_value();
  const double odt = given ? *options.output_dt : default_grid(t_end);
  if (!reference) detail::check_output_dt("output_dt", odt, {}, t_end, false);
  Prepared p = prepare(model, t_end, reference, given, odt, options.reference,
                       options.cvode.initial_condition, detail::kReferenceRk4Dt);

  ToleranceStudy st;
  st.t_end = t_end;
  st.output_dt = p.output_dt;
  st.variant = variant;
  st.method = method_name(variant);
  st.reference = std::move(p.reference);
  st.notes = std::move(p.notes);
  if (options.cvode.atol) {
    st.notes.push_back("atol is fixed by options.cvode.atol for every run: once it dominates, "
                       "the achieved error stops following rtol");
  } else if (options.atol_scale != 1.0) {
    st.notes.push_back("each run uses atol = default_atol(rtol) * " + fmt(options.atol_scale));
  }

  for (double rtol : rtols) {
    ToleranceRow row;
    row.rtol = rtol;
    Run run = run_cvode(model, t_end, rtol, variant, p.cvode_output_dt, options.cvode,
                        options.atol_scale);
    if (run.failed) {
      row.failed = true;
      row.failure = run.failure;
      row.peak_force_error = row.max_force_error = row.rms_force_error = kInf;
      row.peak_error_ratio = row.max_error_ratio = kInf;
      row.peak_time_error = kNaN;
      st.rows.push_back(std::move(row));
      continue;
    }
    const SolverStats& s = run.result.stats;
    row.steps = s.steps;
    row.rhs_evaluations = s.rhs_evaluations;
    row.jacobian_evaluations = s.jacobian_evaluations;
    row.last_order = s.last_order;
    row.wall_time = s.wall_time;
    row.comparison = detail::against_reference(st.reference, run.result);
    const Comparison& c = row.comparison;
    row.peak_force = run.result.peak_force;
    row.peak_force_error = c.peak_force_relative;
    row.peak_time_error = c.peak_time_difference;
    row.max_force_error = c.force.max_rel;
    row.rms_force_error = c.force.rms_rel;
    row.peak_error_ratio = row.peak_force_error / rtol;
    row.max_error_ratio = row.max_force_error / rtol;
    st.rows.push_back(std::move(row));
  }

  // Monotonicity and worst ratios over the rows that ran.
  std::vector<const ToleranceRow*> ok;
  for (const ToleranceRow& r : st.rows)
    if (!r.failed) ok.push_back(&r);
  st.peak_error_monotone = ok.size() >= 2;
  st.max_error_monotone = ok.size() >= 2;
  for (std::size_t i = 1; i < ok.size(); ++i) {
    if (!(ok[i]->peak_force_error < ok[i - 1]->peak_force_error)) st.peak_error_monotone = false;
    if (!(ok[i]->max_force_error < ok[i - 1]->max_force_error)) st.max_error_monotone = false;
  }
  st.worst_peak_error_ratio = st.worst_max_error_ratio = ok.empty() ? kInf : 0.0;
  for (const ToleranceRow* r : ok) {
    st.worst_peak_error_ratio = std::max(st.worst_peak_error_ratio, r->peak_error_ratio);
    st.worst_max_error_ratio = std::max(st.worst_max_error_ratio, r->max_error_ratio);
  }
  const long failures = static_cast<long>(st.rows.size() - ok.size());
  if (failures > 0) {
    st.notes.push_back(std::to_string(failures) +
                       " run(s) failed (see ToleranceRow::failure); they are left out of the "
                       "monotonicity and ratio summaries");
  }

  std::ostringstream v;
  if (ok.empty()) {
    v << st.method << ": every run failed";
  } else {
    const ToleranceRow& tight = *ok.back();
    if (tight.peak_force_error < st.reference.estimated_peak_force_error ||
        tight.max_force_error < st.reference.estimated_max_force_error) {
      st.reference_limited = true;
      st.notes.push_back("the tightest run's error (relative peak " +
                         fmt(tight.peak_force_error) + ", max " + fmt(tight.max_force_error) +
                         ") is below the reference's estimated error: it is not resolved; "
                         "use a more accurate reference (smaller reference.dt or rtol)");
    }
    v << st.method << ": relative peak-force error "
      << (st.peak_error_monotone ? "falls monotonically" : "does NOT fall monotonically")
      << " from " << fmt(ok.front()->peak_force_error) << " (rtol " << fmt(ok.front()->rtol)
      << ") to " << fmt(tight.peak_force_error) << " (rtol " << fmt(tight.rtol)
      << "), at most " << fmt(st.worst_peak_error_ratio)
      << " x rtol; relative max force error "
      << (st.max_error_monotone ? "falls monotonically" : "does NOT fall monotonically")
      << ", at most " << fmt(st.worst_max_error_ratio) << " x rtol";
    if (st.reference_limited) v << " [limited by the reference, see notes]";
  }
  st.verdict = v.str();
  return st;
}

// ------------------------------------------------------------------ work / precision

WorkPrecision work_precision(const ImpactModel& model, double t_end, std::vector<double> dts,
                             std::vector<double> rtols, std::vector<CvodeVariant> variants,
                             const std::optional<ReferenceRun>& reference,
                             const WorkPrecisionOptions& options) {
  check::positive("t_end", t_end);
  if (dts.empty() && rtols.empty()) {
    check::fail("dts", "and rtols are both empty; pass RK4 steps, CVODE tolerances or both");
  }
  if (!dts.empty()) detail::check_dts(dts, t_end);
  rtols = detail::checked_rtols(std::move(rtols), true);
  if (!rtols.empty()) {
    if (variants.empty()) {
      check::fail("variants", "is empty; pass e.g. {CvodeVariant::bdf, CvodeVariant::adams}");
    }
    for (std::size_t i = 0; i < variants.size(); ++i)
      for (std::size_t j = 0; j < i; ++j)
        if (variants[i] == variants[j])
          check::fail("variants", std::string("lists ") + method_name(variants[i]) + " twice");
  }
  check::positive("options.atol_scale", options.atol_scale);
  if (options.rk4.initial_condition != options.cvode.initial_condition) {
    check::fail("options", "rk4.initial_condition and cvode.initial_condition differ; one "
                           "reference cannot serve both");
  }
  const bool given = options.output_dt.has_value();
  const double odt = given ? *options.output_dt : (dts.empty() ? default_grid(t_end) : dts.front());
  if (!reference) {
    detail::check_output_dt(given || dts.empty() ? "output_dt" : "dts", odt, dts, t_end,
                            !given && !dts.empty());
  }
  const double auto_dt = dts.empty() ? detail::kReferenceRk4Dt
                                     : std::min(detail::kReferenceRk4Dt, dts.back() / 8.0);
  Prepared p = prepare(model, t_end, reference, given, odt, options.reference,
                       options.rk4.initial_condition, auto_dt);

  WorkPrecision wp;
  wp.t_end = t_end;
  wp.output_dt = p.output_dt;
  wp.reference = std::move(p.reference);
  wp.notes = std::move(p.notes);
  const long nbp = static_cast<long>(model.breakpoint_times(t_end).size());
  if (nbp > 0 && !dts.empty()) wp.notes.push_back(breakpoint_note(nbp, options.rk4.split_at_breakpoints));
  wp.notes.push_back("cost: rhs_evaluations does not count CVODE's Jacobian evaluations, LU "
                     "factorisations and root-function calls; wall_time does (on this "
                     "machine's load)");

  auto fill = [&](WorkPrecisionPoint& pt, const Run& run) {
    const SolverStats& s = run.result.stats;
    pt.steps = s.steps;
    pt.rhs_evaluations = s.rhs_evaluations;
    pt.jacobian_evaluations = s.jacobian_evaluations;
    pt.wall_time = s.wall_time;
    if (run.failed) {
      pt.failed = true;
      pt.failure = run.failure;
      pt.peak_force_error = pt.max_force_error = pt.rms_force_error = kInf;
      return;
    }
    const Comparison c = detail::against_reference(wp.reference, run.result);
    pt.peak_force_error = c.peak_force_relative;
    pt.max_force_error = c.force.max_rel;
    pt.rms_force_error = c.force.rms_rel;
  };
  for (double dt : dts) {
    WorkPrecisionPoint pt;
    pt.method = "rk4";
    pt.dt = dt;
    pt.label = "rk4 dt=" + fmt(dt) + " s";
    fill(pt, run_rk4(model, t_end, dt, options.rk4));
    wp.points.push_back(std::move(pt));
  }
  for (CvodeVariant v : variants) {
    for (double rtol : rtols) {
      WorkPrecisionPoint pt;
      pt.method = method_name(v);
      pt.rtol = rtol;
      pt.label = pt.method + " rtol=" + fmt(rtol);
      fill(pt, run_cvode(model, t_end, rtol, v, p.cvode_output_dt, options.cvode,
                         options.atol_scale));
      wp.points.push_back(std::move(pt));
    }
  }
  return wp;
}

Recommendation WorkPrecision::recommend(double accuracy) const {
  return recommend(accuracy, CostMeasure::rhs_evaluations);
}

Recommendation WorkPrecision::recommend(double accuracy, CostMeasure cost) const {
  check::positive("accuracy", accuracy);
  const WorkPrecision& wp = *this;
  const double target = accuracy;
  Recommendation rec;
  rec.accuracy = accuracy;
  rec.cost = cost;
  const double est = wp.reference.estimated_peak_force_error;
  rec.reference_resolves_accuracy = est <= target / 10.0;

  auto cost_of = [&](const WorkPrecisionPoint& p) {
    return cost == CostMeasure::rhs_evaluations ? static_cast<double>(p.rhs_evaluations)
                                                : p.wall_time;
  };
  // More accurate setting of the same method: smaller dt / tighter rtol.
  auto more_accurate = [](const WorkPrecisionPoint& q, const WorkPrecisionPoint& p) {
    if (q.method != p.method) return false;
    return p.method == "rk4" ? q.dt < p.dt : q.rtol < p.rtol;
  };
  auto reaches = [&](const WorkPrecisionPoint& p) {
    return !p.failed && p.peak_force_error <= target;
  };
  auto consider = [&](Choice& c, const WorkPrecisionPoint& p) {
    if (!reaches(p)) return;
    // A more accurate setting that ran and missed the target disqualifies p (a failed
    // run says nothing about accuracy).
    for (const WorkPrecisionPoint& q : wp.points)
      if (more_accurate(q, p) && !q.failed && !(q.peak_force_error <= target)) return;
    const double k = cost == CostMeasure::rhs_evaluations ? static_cast<double>(c.rhs_evaluations)
                                                           : c.wall_time;
    if (c.found && !(cost_of(p) < k)) return;
    c.found = true;
    c.label = p.label;
    c.method = p.method;
    c.dt = p.dt;
    c.rtol = p.rtol;
    c.peak_force_error = p.peak_force_error;
    c.rhs_evaluations = p.rhs_evaluations;
    c.wall_time = p.wall_time;
  };
  for (const WorkPrecisionPoint& p : wp.points) consider(p.method == "rk4" ? rec.rk4 : rec.cvode, p);
  auto choice_cost = [&](const Choice& c) {
    return cost == CostMeasure::rhs_evaluations ? static_cast<double>(c.rhs_evaluations)
                                                : c.wall_time;
  };
  if (rec.rk4.found && (!rec.cvode.found || choice_cost(rec.rk4) <= choice_cost(rec.cvode))) {
    rec.best = rec.rk4;
  } else if (rec.cvode.found) {
    rec.best = rec.cvode;
  }

  std::ostringstream s;
  auto describe = [&](const char* what, const Choice& c) {
    s << what << ": ";
    if (!c.found) {
      s << "none of the runs reaches it";
      return;
    }
    s << c.label << " (peak error " << fmt(c.peak_force_error) << ", " << c.rhs_evaluations
      << " rhs evaluations, " << fmt(c.wall_time * 1e3) << " ms";
    // The least accurate setting of its method that was tried: a cheaper one may do.
    bool least = true;
    for (const WorkPrecisionPoint& q : wp.points) {
      if (q.method != c.method) continue;
      if (c.method == "rk4" ? q.dt > c.dt : q.rtol > c.rtol) least = false;
    }
    if (least) s << "; the least accurate setting tried, a cheaper one may also do";
    s << ")";
  };
  s << "target relative peak-force error " << fmt(target) << ": ";
  describe("RK4", rec.rk4);
  s << "; ";
  describe("CVODE", rec.cvode);
  if (rec.best.found) {
    s << "; cheapest by " << (cost == CostMeasure::rhs_evaluations ? "rhs evaluations" : "wall time")
      << ": " << rec.best.label;
  }
  if (!rec.reference_resolves_accuracy) {
    s << " [the reference's estimated peak-force error (" << fmt(est)
      << ") is not below target / 10: this recommendation is not reliable]";
  }
  s << ". These settings come from this study's data; to choose and check a setting for "
       "one run (with an error estimate of the force history), use simulate_to_accuracy "
       "(accuracy/target.hpp; Python: model.simulate(t_end, method=..., accuracy=...))";
  rec.text = s.str();
  return rec;
}

}  // namespace modalcpp::accuracy
