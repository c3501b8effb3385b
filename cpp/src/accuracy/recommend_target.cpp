// recommend(model, t_end, settings, ...): the cheapest of the runs to an accuracy target
// (run_to_accuracy) with RK4 and each CVODE variant (modalcpp/accuracy/recommend.hpp).
#include <sstream>

#include "accuracy/internal.hpp"
#include "modalcpp/accuracy/recommend.hpp"
#include "modalcpp/core/errors.hpp"

namespace modalcpp::accuracy {

namespace {

using detail::fmt;

// "rk4 dt=2.5e-06 s" / "cvode-bdf rtol=3.33e-07": the description up to its first ':'.
std::string setting_of(const TargetRun& run) {
  return run.description.substr(0, run.description.find(':'));
}

Choice choice_of(const TargetRun& run) {
  Choice c;
  c.found = true;
  c.label = setting_of(run);
  c.method = run.method;
  c.dt = run.dt;
  c.rtol = run.rtol;
  c.error_estimate = run.error_estimate;
  c.rhs_evaluations = run.rhs_evaluations;
  c.wall_time = run.wall_time;
  return c;
}

}  // namespace

Recommendation recommend(const ImpactModel& model, double t_end, const AccuracyTarget& settings,
                         const std::vector<CvodeVariant>& variants, CostMeasure cost) {
  Recommendation rec;
  rec.accuracy = settings.accuracy;
  rec.cost = cost;
  auto cost_of = [&](const Choice& c) {
    return cost == CostMeasure::rhs_evaluations ? static_cast<double>(c.rhs_evaluations)
                                                : c.wall_time;
  };
  auto attempt = [&](TargetMethod method, CvodeVariant variant, const std::string& name,
                     Choice& into) {
    AccuracyTarget t = settings;
    t.method = method;
    t.variant = variant;
    try {
      rec.target_runs.push_back(run_to_accuracy(model, t_end, t));
    } catch (const Interrupted&) {
      throw;
    } catch (const SolverError& e) {
      if (e.flag() != "ACCURACY_NOT_REACHED") throw;
      rec.failures.push_back(name + ": " + e.what());
      return;
    }
    const Choice c = choice_of(rec.target_runs.back());
    if (!into.found || cost_of(c) < cost_of(into)) into = c;
  };
  attempt(TargetMethod::rk4, CvodeVariant::bdf, "rk4", rec.rk4);
  for (CvodeVariant v : variants) {
    attempt(TargetMethod::cvode, v, v == CvodeVariant::adams ? "cvode-adams" : "cvode-bdf",
            rec.cvode);
  }
  if (rec.rk4.found && (!rec.cvode.found || cost_of(rec.rk4) <= cost_of(rec.cvode))) {
    rec.best = rec.rk4;
  } else if (rec.cvode.found) {
    rec.best = rec.cvode;
  }

  std::ostringstream s;
  s << "target " << fmt(settings.accuracy)
    << " on the force history (max |F - F_true| / peak), runs to the target "
       "(simulate_to_accuracy; Python: model.simulate(t_end, method=..., accuracy=...)):";
  for (const TargetRun& run : rec.target_runs) {
    s << " " << setting_of(run) << " (estimate " << fmt(run.error_estimate) << ", "
      << run.rhs_evaluations << " rhs evaluations in " << run.trials.size() << " runs, "
      << fmt(run.wall_time * 1e3) << " ms);";
  }
  for (const std::string& f : rec.failures) s << " " << f.substr(0, f.find(':')) << ": not reached;";
  if (rec.best.found) {
    s << " cheapest by " << (cost == CostMeasure::rhs_evaluations ? "rhs evaluations" : "wall time")
      << ": " << rec.best.label;
  } else {
    s << " none reaches it";
  }
  rec.text = s.str();
  return rec;
}

}  // namespace modalcpp::accuracy
