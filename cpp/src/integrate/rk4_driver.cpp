// Classical fixed-step RK4 for any ContactSystem (integrators.hpp).
//
// Grid: step n ends at (n + 1) dt; the last step is shortened (or lengthened by at most
// 1e-9 dt) to land on t_end exactly. With split_at_breakpoints a step straddling one of
// the system's split times is done as two sub-steps meeting there (not recorded).
// Recording: every step (including the possibly shortened last one), or every
// m = output_dt / dt steps (output_dt must be an integer multiple of dt), at times
// n dt <= t_end (the state of the step's end; the last sample on the grid is labelled n dt
// and evaluated at t_end, within 1e-9 dt of it). The step loop does not allocate: stage
// buffers are preallocated, the recorder is reserved for the exact sample count and the
// system's right-hand side works in place. (Only a contact loss/regain event appends to
// an interval list.)
//
// Contact tracking: the compressions at the start of each (sub-)step come with the
// first stage's right-hand side (or the fixed step), and a sign change between two of
// them is located by linear interpolation (ContactTracker::step).
//
// Fixed steps (Rk4Settings::factored_step): a regular step (length dt, not split) is
// handed to the system's fixed-step form when Run::use_fixed_step(dt) says it has one
// (ImpactModel: the factored RK4 step, factored_rk4_step.hpp and
// factored_modal_rk4_step.hpp); every other step goes stage by stage.
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <memory>
#include <sstream>
#include <vector>

#include "integrate/recorder.hpp"
#include "modalcpp/core/validation.hpp"
#include "modalcpp/integrate/integrators.hpp"

namespace modalcpp {

namespace {

// The step grid of a run (validated settings).
struct Rk4Grid {
  double dt = 0.0;
  long n_steps = 0;
  bool last_on_grid = false;  // n_steps dt is t_end (within 1e-9 dt)
  long stride = 1;            // steps per output sample
  bool every_step = true;
  std::size_t n_records = 0;
};

Rk4Grid rk4_grid(double t_end, const Rk4Settings& settings) {
  Rk4Grid g;
  g.dt = settings.dt;
  const double dt = g.dt;
  check::positive("dt", dt);
  if (dt > t_end) {
    std::ostringstream s;
    s << "must be <= t_end (" << t_end << " s), got " << dt << " s";
    check::fail("dt", s.str());
  }
  const double ratio = t_end / dt;
  if (ratio > 1e11) {
    std::ostringstream s;
    s << "gives " << ratio << " steps up to t_end; use a larger dt (at most 1e11 steps)";
    check::fail("dt", s.str());
  }
  // Number of steps: the last one ends exactly at t_end.
  g.n_steps = std::max(1L, static_cast<long>(std::ceil(ratio - 1e-9)));
  g.last_on_grid = std::abs(static_cast<double>(g.n_steps) * dt - t_end) <= 1e-9 * dt;
  if (settings.output_dt) {
    const double odt = *settings.output_dt;
    check::positive("output_dt", odt);
    if (odt > t_end) {
      std::ostringstream s;
      s << "must be <= t_end (" << t_end << " s), got " << odt << " s";
      check::fail("output_dt", s.str());
    }
    const double q = odt / dt;
    const double m = std::round(q);
    if (m < 1.0 || std::abs(q - m) > 1e-9 * q) {
      std::ostringstream s;
      s << "must be an integer multiple of dt (within 1e-9 relative): output_dt / dt = " << q
        << "; RK4 records at step times only, so choose e.g. output_dt = "
        << std::max(1.0, m) * dt << " s";
      check::fail("output_dt", s.str());
    }
    g.stride = static_cast<long>(m);
    g.every_step = false;
  }
  if (g.every_step) {
    g.n_records = static_cast<std::size_t>(g.n_steps) + 1;
  } else {
    const long last = g.last_on_grid ? g.n_steps : g.n_steps - 1;
    g.n_records = static_cast<std::size_t>(last / g.stride) + 1;
  }
  return g;
}

void check_rk4_stability(const ContactSystem& system, double dt) {
  const Rk4StabilityLimit& lim = system.rk4_stability_limit();
  if (dt > lim.dt) {
    // The suggested step: the limit rounded down to 3 significant digits.
    const double p10 = std::pow(10.0, std::floor(std::log10(lim.dt)) - 2.0);
    std::ostringstream s;
    s << dt << " s exceeds the RK4 stability limit " << std::setprecision(4) << lim.dt
      << " s set by " << lim.description << " of the model linearised about its static "
      << "state; use dt <= " << std::setprecision(3) << std::floor(lim.dt / p10) * p10
      << " s (smaller for accuracy) or method='cvode'";
    check::fail("dt", s.str());
  }
}

// The divergence guard (settings.hpp): SolverError RK4_DIVERGED at t when contact k's
// compression delta is non-finite or beyond its bounds, or the state is non-finite.
class DivergenceGuard {
 public:
  DivergenceGuard(const ContactSystem& system, double dt) : system_(system), dt_(dt) {
    for (Eigen::Index k = 0; k < system.contact_count(); ++k) {
      const ContactInfo c = system.contact_info(k);
      upper_.push_back(c.law.static_compression(kDivergenceLoadFactor * c.load));
      lower_.push_back(-kDivergenceLoadFactor * c.law.static_compression(c.load));
    }
  }
  void check(double t, const std::vector<double>& delta, const Eigen::Map<Eigen::VectorXd>& s,
             bool whole_state) const {
    for (std::size_t k = 0; k < delta.size(); ++k)
      if (!(delta[k] <= upper_[k] && delta[k] >= lower_[k])) fail(t, k, delta[k], false);
    if (whole_state && !s.allFinite()) fail(t, 0, delta.empty() ? 0.0 : delta[0], true);
  }

 private:
  [[noreturn]] void fail(double t, std::size_t k, double delta, bool state_nonfinite) const {
    const ContactInfo c = system_.contact_info(static_cast<Eigen::Index>(k));
    const std::string of = system_.contact_count() > 1 ? " of contact " + std::to_string(k) : "";
    std::ostringstream s;
    s << "RK4 diverged at t = " << t << " s: ";
    if (state_nonfinite) {
      s << "non-finite state";
    } else if (!std::isfinite(delta)) {
      s << "non-finite contact compression" << of << " (" << delta << ")";
    } else if (delta < 0.0) {
      s << "the wheel" << of << " is " << -delta << " m above the rail, beyond "
        << kDivergenceLoadFactor << " x the static compression "
        << c.law.static_compression(c.load) << " m";
    } else {
      s << "contact force" << of << " " << c.law.force(delta) << " N (compression " << delta
        << " m) beyond " << kDivergenceLoadFactor << " x the static load " << c.load << " N";
    }
    const Rk4StabilityLimit& lim = system_.rk4_stability_limit();
    s << "; dt = " << dt_ << " s, the stability limit of the linearised model is " << lim.dt
      << " s (set by " << lim.description << "); use a smaller dt or method='cvode'";
    throw SolverError(s.str(), "RK4_DIVERGED", t);
  }
  const ContactSystem& system_;
  double dt_;
  std::vector<double> upper_, lower_;
};

// The state of one run: the state vector and stage buffers, the recorder, the trackers.
class Rk4Run {
 public:
  Rk4Run(const ContactSystem& system, const Eigen::VectorXd& x0, const Rk4Grid& grid,
         const Rk4Settings& settings, double t_end)
      : p_(system.contact_count()), n_(system.state_size()), grid_(grid), t_end_(t_end),
        run_(system.start_run()), x_(x0), work_(static_cast<std::size_t>(5 * n_)),
        rec_(p_), trackers_(static_cast<std::size_t>(p_)),
        d_last_(static_cast<std::size_t>(p_)), d_start_(static_cast<std::size_t>(p_)),
        samples_(static_cast<std::size_t>(p_)), guard_(system, grid.dt),
        poller_(settings, "RK4") {
    if (settings.split_at_breakpoints) bps_ = system.rk4_split_times(t_end);
    fixed_ = settings.factored_step && run_->use_fixed_step(grid.dt);
    rec_.reserve(grid.n_records);
  }

  Trajectory run() {
    const detail::WallClock clock;
    double* s = x_.data();
    for (Eigen::Index k = 0; k < p_; ++k)
      d_last_[static_cast<std::size_t>(k)] = run_->compression(k, 0.0, s);
    for (std::size_t k = 0; k < trackers_.size(); ++k) trackers_[k].start(0.0, d_last_[k]);
    record(0.0, 0.0);
    const Eigen::Map<Eigen::VectorXd> S(s, n_);
    guard_.check(0.0, d_last_, S, true);
    const double dt = grid_.dt;
    long until_record = grid_.stride;  // steps to the next output sample
    for (long step = 0; step < grid_.n_steps; ++step) {
      const double t0 = static_cast<double>(step) * dt;
      const double t1 = (step + 1 == grid_.n_steps) ? t_end_ : static_cast<double>(step + 1) * dt;
      advance(t0, t1);
      const long nn = step + 1;
      guard_.check(t_last_, d_last_, S, (nn & 255) == 0);
      poller_.tick(t1);
      if (grid_.every_step) {
        record(t1, t1);
      } else if (--until_record == 0) {
        until_record = grid_.stride;
        if (nn < grid_.n_steps || grid_.last_on_grid) record(static_cast<double>(nn) * dt, t1);
      }
    }
    for (Eigen::Index k = 0; k < p_; ++k)
      d_start_[static_cast<std::size_t>(k)] = run_->compression(k, t_end_, s);
    guard_.check(t_end_, d_start_, S, true);
    for (std::size_t k = 0; k < trackers_.size(); ++k) {
      trackers_[k].step(t_last_, d_last_[k], t_end_, d_start_[k]);
      trackers_[k].finish(t_end_);
    }
    Trajectory out;
    rec_.fill(out, /*refine_peak=*/true);
    for (detail::ContactTracker& tr : trackers_) out.contact_loss_intervals.push_back(tr.take());
    out.stats.method = "rk4";
    out.stats.steps = steps_;
    out.stats.rhs_evaluations = 4 * steps_;  // (equivalent ones in the fixed-step form)
    out.stats.last_order = 4;
    out.stats.last_step = h_last_;
    out.stats.breakpoint_stops = splits_;
    out.stats.wall_time = clock.seconds();
    return out;
  }

 private:
  // The step [t0, t1] of the grid, split at the split times inside it.
  void advance(double t0, double t1) {
    const double dt = grid_.dt;
    double ta = t0;
    const double tiny = 1e-9 * (t1 - t0);
    while (ib_ < bps_.size() && bps_[ib_] <= ta + tiny) ++ib_;
    while (ib_ < bps_.size() && bps_[ib_] < t1 - tiny) {
      stage_step(ta, bps_[ib_]);
      ta = bps_[ib_];
      ++ib_;
      ++splits_;
    }
    if (fixed_ && ta == t0 && std::abs((t1 - t0) - dt) <= 1e-9 * dt) {
      run_->fixed_step(t0, t1, x_.data(), d_start_.data());
      track(t0);
      ++steps_;
      h_last_ = dt;
    } else {
      stage_step(ta, t1);
    }
  }

  // One RK4 step from ta to tb (tb exact end time), stage by stage.
  void stage_step(double ta, double tb) {
    const Eigen::Index n = n_;
    double* s = x_.data();
    double* k1 = work_.data();
    double* k2 = k1 + n;
    double* k3 = k2 + n;
    double* k4 = k3 + n;
    double* tmp = k4 + n;
    using Vec = Eigen::Map<Eigen::VectorXd>;
    Vec S(s, n), K1(k1, n), K2(k2, n), K3(k3, n), K4(k4, n), T(tmp, n);
    const double h = tb - ta;
    const double h2 = 0.5 * h;
    const double h6 = h / 6.0;
    run_->rhs(ta, s, k1, d_start_.data());
    track(ta);
    T.noalias() = S + h2 * K1;
    run_->rhs(ta + h2, tmp, k2, nullptr);
    T.noalias() = S + h2 * K2;
    run_->rhs(ta + h2, tmp, k3, nullptr);
    T.noalias() = S + h * K3;
    run_->rhs(tb, tmp, k4, nullptr);
    S.noalias() += h6 * (K1 + 2.0 * (K2 + K3) + K4);
    ++steps_;
    h_last_ = h;
  }

  // The compressions d_start_ at the start ta of a (sub-)step: sign changes since the last.
  void track(double ta) {
    if (!(ta > t_last_)) return;
    for (std::size_t k = 0; k < trackers_.size(); ++k) {
      trackers_[k].step(t_last_, d_last_[k], ta, d_start_[k]);
      d_last_[k] = d_start_[k];
    }
    t_last_ = ta;
  }

  // A sample labelled t of the current state, the state at t_state.
  void record(double t, double t_state) {
    for (Eigen::Index k = 0; k < p_; ++k)
      samples_[static_cast<std::size_t>(k)] = run_->sample(k, t_state, x_.data());
    rec_.record(t, samples_.data());
  }

  const Eigen::Index p_, n_;
  const Rk4Grid grid_;
  const double t_end_;
  std::unique_ptr<ContactSystem::Run> run_;
  Eigen::VectorXd x_;
  std::vector<double> work_;
  std::vector<double> bps_;
  std::size_t ib_ = 0;
  bool fixed_ = false;
  detail::Recorder rec_;
  std::vector<detail::ContactTracker> trackers_;
  std::vector<double> d_last_, d_start_;  // compressions at t_last_, at a step's start
  std::vector<ContactSample> samples_;
  double t_last_ = 0.0;
  long steps_ = 0, splits_ = 0;
  double h_last_ = 0.0;
  DivergenceGuard guard_;
  detail::InterruptPoller poller_;
};

}  // namespace

Trajectory integrate_rk4(const ContactSystem& system, double t_end, const Eigen::VectorXd& x0,
                         const Rk4Settings& settings) {
  check::positive("t_end", t_end);
  system.check_run(t_end);
  const Rk4Grid grid = rk4_grid(t_end, settings);
  detail::check_output_size(static_cast<double>(grid.n_records), grid.every_step, t_end,
                            system.contact_count());
  if (settings.check_stability) check_rk4_stability(system, grid.dt);
  check::size("initial_condition", x0.size(), system.state_size(), "state_size() of the model");
  check::finite("initial_condition", x0);
  Rk4Run run(system, x0, grid, settings, t_end);
  return run.run();
}

}  // namespace modalcpp
