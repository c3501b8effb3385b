// Runs to an accuracy target with an error estimate (modalcpp/accuracy/target.hpp has the
// method: RK4 Richardson triples, CVODE pairs at rtol and rtol / check_factor).
#include "modalcpp/accuracy/target.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include "accuracy/internal.hpp"
#include "modalcpp/accuracy/compare.hpp"
#include "modalcpp/core/errors.hpp"
#include "modalcpp/core/validation.hpp"

namespace modalcpp::accuracy {

namespace {

using detail::fmt;
using Clock = std::chrono::steady_clock;

constexpr double kCvodeMinRtol = 1e-14;   // CvodeOptions::rtol's lower limit
constexpr double kCvodeFirstRtolRatio = 30.0;
constexpr double kCvodeTightestFirstRtol = 1e-8;
constexpr double kCvodeLoosestRtol = 1e-3;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

void check_target(const AccuracyTarget& t, double t_end) {
  check::positive("t_end", t_end);
  if (!(std::isfinite(t.accuracy) && t.accuracy > 0.0 && t.accuracy < 1.0)) {
    check::fail("accuracy", "must be a relative error in (0, 1) (max |F - F_true| / peak "
                            "force), got " + fmt(t.accuracy));
  }
  if (t.output_dt) {
    check::positive("output_dt", *t.output_dt);
    if (*t.output_dt > t_end) {
      check::fail("output_dt", "must be <= t_end (" + fmt(t_end) + " s), got " +
                                   fmt(*t.output_dt) + " s");
    }
  }
  if (t.max_refinements < 0 || t.max_refinements > kMaxRefinements) {
    check::fail("max_refinements", "must be in [0, " + std::to_string(kMaxRefinements) +
                                       "], got " + std::to_string(t.max_refinements));
  }
  check::positive("max_rhs_evaluations", t.max_rhs_evaluations);
  if (!(t.safety > 0.0 && t.safety <= 1.0)) {
    check::fail("safety", "must be in (0, 1], got " + fmt(t.safety));
  }
  if (!(t.check_factor >= 10.0 && t.check_factor <= 100.0)) {
    check::fail("check_factor", "must be in [10, 100] (the check run is that much tighter), got " +
                                    fmt(t.check_factor));
  }
}

// The cost budget of all runs, and the interrupt callback each run gets: it is polled
// every 256 ticks (RK4 steps or CVODE right-hand-side calls), counts them, stops the run
// once the budget is spent, and forwards to the user's callback at the user's period.
class Budget {
 public:
  explicit Budget(const AccuracyTarget& t)
      : user_(t.interrupt ? &t.interrupt : nullptr), period_(t.interrupt_period),
        cap_(t.max_rhs_evaluations), last_user_poll_(Clock::now()) {}

  double used() const { return used_; }
  double cap() const { return cap_; }
  bool exhausted() const { return exhausted_; }
  void charge(double rhs) { used_ += rhs; }

  // Options for one run whose ticks cost `rhs_per_tick` evaluations each.
  InterruptOptions options(double rhs_per_tick) {
    run_ticks_ = 0.0;
    InterruptOptions o;
    o.interrupt_period = 0.0;
    o.interrupt = [this, rhs_per_tick] {
      run_ticks_ += 256.0;
      if (used_ + run_ticks_ * rhs_per_tick > cap_) {
        exhausted_ = true;
        return true;
      }
      if (user_ != nullptr && seconds_since(last_user_poll_) >= period_) {
        last_user_poll_ = Clock::now();
        return (*user_)();
      }
      return false;
    };
    return o;
  }

 private:
  const std::function<bool()>* user_;
  double period_;
  double cap_;
  double used_ = 0.0;
  double run_ticks_ = 0.0;
  bool exhausted_ = false;
  Clock::time_point last_user_poll_;
};

// What the search reached so far, for the message when the target is not met.
struct Reached {
  bool any = false;
  double estimate = kNaN;
  std::string setting;  // "rk4 dt=2.5e-06 s", "cvode-bdf rtol=1e-08 (checked at 1e-07)"
};

[[noreturn]] void not_reached(const AccuracyTarget& t, const Reached& r, const Budget& b,
                              int estimates, const std::string& why) {
  std::ostringstream s;
  s << "accuracy target " << fmt(t.accuracy) << " not reached: ";
  if (r.any) {
    s << "the best error estimate is " << fmt(r.estimate) << " (" << r.setting << ")";
  } else {
    s << "no estimate was made";
  }
  s << " after " << estimates << " estimate" << (estimates == 1 ? "" : "s") << " and "
    << static_cast<long>(b.used()) << " right-hand-side evaluations; " << why
    << ". Loosen the target, raise max_refinements or max_rhs_evaluations (now "
    << fmt(b.cap()) << "), or try the other method";
  throw SolverError(s.str(), "ACCURACY_NOT_REACHED");
}

// max |F_a - F_b| over the common grid / a's peak force (a the finer run); for several
// wheels the largest over the wheels, each on its own peak.
double relative_difference(const ImpactResult& fine, const ImpactResult& coarse) {
  return compare(fine, coarse).force.max_rel;
}
double relative_difference(const MultiWheelResult& fine, const MultiWheelResult& coarse) {
  double d = 0.0;
  for (Eigen::Index k = 0; k < fine.wheel_count(); ++k)
    d = std::max(d, compare(fine.wheel(k), coarse.wheel(k)).force.max_rel);
  return d;
}

// RK4 right-hand-side evaluations of a run at step dt (4 per step; a split step costs 8).
template <class Model>
double rk4_cost(const Model& model, double t_end, double dt) {
  const double breakpoints = static_cast<double>(model.breakpoint_times(t_end).size());
  return 4.0 * (std::ceil(t_end / dt * (1.0 - 1e-12)) + breakpoints);
}

template <class Result>
BasicTargetRun<Result> finish(BasicTargetRun<Result> run, Result result, double estimate,
                              const Budget& budget, Clock::time_point t0) {
  result.error_estimate = estimate;
  run.result = std::move(result);
  run.error_estimate = estimate;
  run.rhs_evaluations = static_cast<long>(budget.used());
  run.wall_time = seconds_since(t0);
  return run;
}

template <class Model, class Result>
BasicTargetRun<Result> rk4_to_accuracy(const Model& model, double t_end, double out,
                                       const AccuracyTarget& t) {
  const Clock::time_point t0 = Clock::now();
  Budget budget(t);
  BasicTargetRun<Result> run;
  run.accuracy = t.accuracy;
  run.method = "rk4";
  run.output_dt = out;
  const double limit = model.rk4_stability_limit().dt;
  // Steps out / k; the triple of m is k = m, 2m, 4m (steps 4h, 2h, h with h = out / 4m).
  long m = static_cast<long>(std::ceil(out / std::min(out, 0.5 * limit) * (1.0 - 1e-12)));
  m = std::max(m, 1L);
  std::map<long, Result> runs;
  Reached reached;

  auto step = [&](long k) { return out / static_cast<double>(k); };
  auto simulate = [&](long k) -> const Result& {
    auto it = runs.find(k);
    if (it != runs.end()) return it->second;
    Rk4Options o;
    static_cast<InterruptOptions&>(o) = budget.options(4.0);
    o.dt = step(k);
    o.output_dt = out;
    o.split_at_breakpoints = t.split_at_breakpoints;
    o.factored_step = t.factored_step;
    o.initial_condition = t.initial_condition;
    o.initial_state = t.initial_state;
    o.check_stability = true;
    Result r;
    try {
      r = model.simulate_rk4(t_end, o);
    } catch (const Interrupted&) {
      if (!budget.exhausted()) throw;
      not_reached(t, reached, budget, run.estimates, "the cost cap stopped the run at dt=" +
                                                          fmt(o.dt) + " s");
    }
    budget.charge(static_cast<double>(r.stats.rhs_evaluations));
    run.trials.push_back({o.dt, kNaN, r.stats.rhs_evaluations, r.stats.wall_time});
    return runs.emplace(k, std::move(r)).first->second;
  };

  for (;;) {  // at most 1 + max_refinements (<= kMaxRefinements) passes: each makes an estimate
    double predicted = 0.0;
    for (long k : {m, 2 * m, 4 * m})
      if (runs.find(k) == runs.end()) predicted += rk4_cost(model, t_end, step(k));
    if (budget.used() + predicted > budget.cap()) {
      not_reached(t, reached, budget, run.estimates,
                  "the next estimate (steps " + fmt(step(m)) + ", " + fmt(step(2 * m)) + ", " +
                      fmt(step(4 * m)) + " s) would need " + fmt(predicted) +
                      " more right-hand-side evaluations, beyond the cost cap");
    }
    const Result& r1 = simulate(m);
    const Result& r2 = simulate(2 * m);
    const Result& r4 = simulate(4 * m);
    const double d12 = relative_difference(r2, r1);
    const double d24 = relative_difference(r4, r2);
    double p;
    if (d24 == 0.0) {
      p = 4.0;
    } else if (d12 == 0.0) {
      p = 1.0;
    } else {
      p = std::log2(d12 / d24);
    }
    const double p_use = std::min(4.0, std::max(1.0, std::isfinite(p) ? p : 1.0));
    const double estimate = d24 / (std::exp2(p_use) - 1.0);
    ++run.estimates;
    run.observed_order = p;
    run.dt = step(4 * m);
    reached.any = true;
    reached.estimate = estimate;
    reached.setting = "rk4 dt=" + fmt(run.dt) + " s, observed order " + fmt(p);
    if (estimate <= t.accuracy) {
      std::ostringstream s;
      s << "rk4 dt=" << fmt(run.dt) << " s: error estimate " << fmt(estimate) << " <= target "
        << fmt(t.accuracy) << " (Richardson from dt, 2 dt, 4 dt: difference "
        << fmt(d24) << " / (2^p - 1), observed order p = " << fmt(p) << ", used "
        << fmt(p_use) << ")";
      run.description = s.str();
      Result best = runs.at(4 * m);
      return finish(std::move(run), std::move(best), estimate, budget, t0);
    }
    if (run.estimates > t.max_refinements) {
      not_reached(t, reached, budget, run.estimates,
                  "the refinements allowed (max_refinements = " +
                      std::to_string(t.max_refinements) + ") are used up");
    }
    // h_new = h (safety accuracy / estimate)^(1/p), on the grid (h_new = out / 4 m_new).
    const double factor = std::pow(t.safety * t.accuracy / estimate, 1.0 / p_use);
    const double m_new = std::ceil(static_cast<double>(m) / factor);
    if (!(m_new * 4.0 * rk4_cost(model, t_end, out) <= 8.0 * budget.cap())) {
      // Far beyond the cap (also guards the conversion to long below).
      not_reached(t, reached, budget, run.estimates,
                  "the step it needs, about " + fmt(step(4 * m) * factor) +
                      " s, would cost far more right-hand-side evaluations than the cost cap");
    }
    m = std::max(m + 1, static_cast<long>(m_new));
  }
}

template <class Model, class Result>
BasicTargetRun<Result> cvode_to_accuracy(const Model& model, double t_end, double out,
                                         const AccuracyTarget& t) {
  const Clock::time_point t0 = Clock::now();
  Budget budget(t);
  BasicTargetRun<Result> run;
  run.accuracy = t.accuracy;
  run.method = t.variant == CvodeVariant::adams ? "cvode-adams" : "cvode-bdf";
  run.output_dt = out;
  std::map<double, Result> runs;
  Reached reached;
  const double cf = t.check_factor;

  auto simulate = [&](double rtol) -> const Result& {
    auto it = runs.find(rtol);
    if (it != runs.end()) return it->second;
    CvodeOptions o;
    static_cast<InterruptOptions&>(o) = budget.options(1.0);
    o.variant = t.variant;
    o.rtol = rtol;
    o.max_num_steps = t.max_num_steps;
    o.output_dt = out;
    o.max_order = t.max_order;
    o.initial_condition = t.initial_condition;
    o.initial_state = t.initial_state;
    Result r;
    try {
      r = model.simulate_cvode(t_end, o);
    } catch (const Interrupted&) {
      if (!budget.exhausted()) throw;
      not_reached(t, reached, budget, run.estimates,
                  "the cost cap stopped the run at rtol=" + fmt(rtol));
    } catch (const SolverError& e) {
      not_reached(t, reached, budget, run.estimates,
                  "the run at rtol=" + fmt(rtol) + " failed: " + e.what());
    }
    budget.charge(static_cast<double>(r.stats.rhs_evaluations));
    run.trials.push_back({kNaN, rtol, r.stats.rhs_evaluations, r.stats.wall_time});
    return runs.emplace(rtol, std::move(r)).first->second;
  };

  double rtol = std::min(kCvodeLoosestRtol,
                         std::max(t.accuracy / kCvodeFirstRtolRatio, kCvodeTightestFirstRtol));
  rtol = std::max(rtol, kCvodeMinRtol * cf);
  for (;;) {  // at most 1 + max_refinements (<= kMaxRefinements) passes: each makes an estimate
    const double tight = rtol / cf;
    const Result& loose_run = simulate(rtol);
    const Result& tight_run = simulate(tight);
    const double estimate = relative_difference(tight_run, loose_run);
    ++run.estimates;
    run.rtol = tight;
    run.check_rtol = rtol;
    reached.any = true;
    reached.estimate = estimate;
    reached.setting = run.method + " rtol=" + fmt(tight) + " (checked at " + fmt(rtol) + ")";
    if (estimate <= t.accuracy) {
      std::ostringstream s;
      s << run.method << " rtol=" << fmt(tight) << ": error estimate " << fmt(estimate)
        << " <= target " << fmt(t.accuracy) << " (the difference from the run at rtol="
        << fmt(rtol) << ", an estimate of that run's error: conservative for this one)";
      run.description = s.str();
      Result best = runs.at(tight);
      return finish(std::move(run), std::move(best), estimate, budget, t0);
    }
    if (run.estimates > t.max_refinements) {
      not_reached(t, reached, budget, run.estimates,
                  "the refinements allowed (max_refinements = " +
                      std::to_string(t.max_refinements) + ") are used up");
    }
    double next = rtol * t.safety * t.accuracy / estimate;
    // Close to the tight rtol already run: reuse it as the next pair's looser run.
    if (next >= tight / 2.0 && next <= tight * 2.0) next = tight;
    if (next / cf < kCvodeMinRtol) {
      not_reached(t, reached, budget, run.estimates,
                  "the target needs rtol of about " + fmt(next) + ", checked at " +
                      fmt(next / cf) + ", below CVODE's limit " + fmt(kCvodeMinRtol));
    }
    rtol = next;
  }
}

template <class Result, class Model>
BasicTargetRun<Result> to_accuracy(const Model& model, double t_end, const AccuracyTarget& settings) {
  check_target(settings, t_end);
  const double out = settings.output_dt ? *settings.output_dt : std::min(1e-5, t_end / 100.0);
  return settings.method == TargetMethod::rk4
             ? rk4_to_accuracy<Model, Result>(model, t_end, out, settings)
             : cvode_to_accuracy<Model, Result>(model, t_end, out, settings);
}

}  // namespace

TargetRun run_to_accuracy(const ImpactModel& model, double t_end, const AccuracyTarget& settings) {
  return to_accuracy<ImpactResult>(model, t_end, settings);
}

MultiWheelTargetRun run_to_accuracy(const MultiWheelModel& model, double t_end,
                                    const AccuracyTarget& settings) {
  return to_accuracy<MultiWheelResult>(model, t_end, settings);
}

ImpactResult simulate_to_accuracy(const ImpactModel& model, double t_end,
                                  const AccuracyTarget& settings) {
  return run_to_accuracy(model, t_end, settings).result;
}

MultiWheelResult simulate_to_accuracy(const MultiWheelModel& model, double t_end,
                                      const AccuracyTarget& settings) {
  return run_to_accuracy(model, t_end, settings).result;
}

}  // namespace modalcpp::accuracy
