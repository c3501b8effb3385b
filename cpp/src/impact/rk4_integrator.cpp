// Classical fixed-step RK4 for ImpactModel (the paper's integrator).
//
// Grid: step n ends at (n + 1) dt; the last step is shortened (or lengthened by at most
// 1e-9 dt) to land on t_end exactly. With split_at_breakpoints a step straddling an
// excitation breakpoint is done as two sub-steps meeting there (not recorded).
// Recording: every step (including the possibly shortened last one), or every
// m = output_dt / dt steps (output_dt must be an integer multiple of dt), at times
// n dt <= t_end. The step loop does not allocate: stage buffers are preallocated, the
// recorder is reserved for the exact sample count and the right-hand side is the raw
// kernel with an Excitation::Cursor. (Only a contact loss/regain event appends to the
// interval list.)
//
// Factored step (Rk4Options::factored_step, default): wheel and track are linear and
// the contact enters through one scalar, so the classical RK4 step is an affine map
//   s_new = P s + U + sum_j R_j f_j,   f_j = f_c(delta_j),
//   delta_j = w_j . s + gamma_j + sum_{i<j} beta_ji f_i - r(t_j)
// of the state and the four stage contact forces. P, U, R_j, w_j, gamma_j, beta_ji are
// built once per run for dt from the same stage recursion (k_i = L x_i + u - v f_i,
// x_i = s + a_i k_{i-1}), so the map is RK4 itself, not an approximation of it; per
// step only four dot products, four Hertz evaluations and a block-diagonal update are
// left. Steps of another length (split at a breakpoint, the last one) use the
// stage-by-stage evaluation of the right-hand side.
// A moving modal track is time-varying: its input and output vectors are the shapes at
// the contact point, which change every stage. Its oscillators are still fixed 2x2
// blocks, so the same recursion factors per mode with the shapes at the stage positions
// as per-step vectors (factored_modal_rk4_step.hpp): O(m) per step, two new shape rows
// (the midpoint and the end). The element-node crossings of the contact point stay among
// the split points (as before; such split steps are stage by stage), so every factored
// step lies inside one element.
#include <algorithm>
#include <optional>
#include <cmath>
#include <cstring>
#include <iomanip>
#include <sstream>
#include <vector>

#include "impact/factored_modal_rk4_step.hpp"
#include "impact/factored_rk4_step.hpp"
#include "impact/integrator_common.hpp"
#include "modalcpp/core/validation.hpp"
#include "modalcpp/impact/impact_model.hpp"

namespace modalcpp {

namespace {

// SolverError RK4_DIVERGED at t: the compression delta is non-finite or beyond the bound,
// or (state != nullptr) a state is non-finite.
[[noreturn]] void throw_diverged(const ImpactModel& model, double t, double delta, double dt,
                                 bool state_nonfinite) {
  std::ostringstream s;
  s << "RK4 diverged at t = " << t << " s: ";
  if (state_nonfinite) {
    s << "non-finite state";
  } else if (!std::isfinite(delta)) {
    s << "non-finite contact compression (" << delta << ")";
  } else if (delta < 0.0) {
    s << "the wheel is " << -delta << " m above the rail, beyond " << kDivergenceLoadFactor
      << " x the static compression " << model.static_compression() << " m";
  } else {
    s << "contact force " << model.contact().force(delta) << " N (compression " << delta
      << " m) beyond " << kDivergenceLoadFactor << " x the static load " << model.load()
      << " N";
  }
  const Rk4StabilityLimit& lim = model.rk4_stability_limit();
  s << "; dt = " << dt << " s, the stability limit of the linearised model is " << lim.dt
    << " s (set by " << lim.description << "); use a smaller dt or method='cvode'";
  throw SolverError(s.str(), "RK4_DIVERGED", t);
}

}  // namespace

ImpactResult ImpactModel::simulate_rk4(double t_end, const Rk4Options& options) const {
  check::positive("t_end", t_end);
  check_contact_path(t_end);
  const double dt = options.dt;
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
  const long n_steps = std::max(1L, static_cast<long>(std::ceil(ratio - 1e-9)));
  const bool last_on_grid = std::abs(static_cast<double>(n_steps) * dt - t_end) <= 1e-9 * dt;

  long stride = 1;
  bool every_step = true;
  if (options.output_dt) {
    const double odt = *options.output_dt;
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
    stride = static_cast<long>(m);
    every_step = false;
  }

  std::size_t n_records;
  if (every_step) {
    n_records = static_cast<std::size_t>(n_steps) + 1;
  } else {
    const long last = last_on_grid ? n_steps : n_steps - 1;
    n_records = static_cast<std::size_t>(last / stride) + 1;
  }
  detail::check_output_size(static_cast<double>(n_records), every_step, t_end);
  if (options.check_stability) {
    const Rk4StabilityLimit& lim = rk4_stability_limit();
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

  const Eigen::Index n = state_size();
  Eigen::VectorXd x = initial_state(options.initial_condition, options.initial_state);
  std::vector<double> work(static_cast<std::size_t>(5 * n));
  double* s = x.data();
  double* k1 = work.data();
  double* k2 = k1 + n;
  double* k3 = k2 + n;
  double* k4 = k3 + n;
  double* tmp = k4 + n;

  const std::vector<double> bps =
      options.split_at_breakpoints ? breakpoint_times(t_end) : std::vector<double>{};
  std::size_t ib = 0;
  long splits = 0;  // steps split at a breakpoint

  detail::Recorder rec;
  rec.reserve(n_records);

  Excitation::Cursor cursor = excitation_.make_cursor();
  detail::ContactTracker tracker;
  double t_last = 0.0;
  double d_last = compression_raw(0.0, s, cursor);
  tracker.start(0.0, d_last);
  long steps = 0;
  double h_last = dt;

  const detail::WallClock clock;
  rec.record(*this, 0.0, s, cursor);

  // r at the current time of the state: each step evaluates the excitation at its
  // midpoint and its end only (the start is the previous end).
  double slope_unused;
  double r_cur = excitation_raw(0.0, cursor, slope_unused);
  using Vec = Eigen::Map<Eigen::VectorXd>;
  Vec S(s, n), K1(k1, n), K2(k2, n), K3(k3, n), K4(k4, n), T(tmp, n);

  // One RK4 step from ta to tb (tb exact end time).
  auto rk4_step = [&](double ta, double tb) {
    const double h = tb - ta;
    const double h2 = 0.5 * h;
    const double h6 = h / 6.0;
    const double r_m = excitation_raw(ta + h2, cursor, slope_unused);
    const double r_b = excitation_raw(tb, cursor, slope_unused);
    const double da = rhs_given_excitation(ta, r_cur, s, k1);
    if (ta > t_last) {
      tracker.step(t_last, d_last, ta, da);
      t_last = ta;
      d_last = da;
    }
    T.noalias() = S + h2 * K1;
    rhs_given_excitation(ta + h2, r_m, tmp, k2);
    T.noalias() = S + h2 * K2;
    rhs_given_excitation(ta + h2, r_m, tmp, k3);
    T.noalias() = S + h * K3;
    rhs_given_excitation(tb, r_b, tmp, k4);
    S.noalias() += h6 * (K1 + 2.0 * (K2 + K3) + K4);
    r_cur = r_b;
    ++steps;
    h_last = h;
  };

  // The factored form of the same step for the regular length dt.
  std::optional<detail::FactoredRk4Step> factored;
  if (options.factored_step && !modal_) {
    factored.emplace(phi_, omega2_, two_zeta_omega_, track_, load_, load_offset_, contact_, dt,
                     series_ ? residual_flexibility(0.0) : 0.0, series_ ? wheel_offset_ : 0.0);
    if (!factored->structured()) factored.reset();
  }
  // On a moving modal track: the factored step with the shapes at the stage positions.
  std::optional<detail::FactoredModalRk4Step> factored_modal;
  if (options.factored_step && modal_) {
    factored_modal.emplace(phi_, omega2_, two_zeta_omega_, load_, load_offset_, contact_, dt,
                           *modal_, series_, wheel_c_, wheel_offset_);
    if (!factored_modal->structured()) factored_modal.reset();
  }
  auto regular_step = [&](double ta, double tb) {
    const double r_m = excitation_raw(ta + 0.5 * dt, cursor, slope_unused);
    const double r_b = excitation_raw(tb, cursor, slope_unused);
    const double da =
        factored ? factored->step(s, r_cur, r_m, r_b)
                 : factored_modal->step(s, contact_position(ta), contact_position(ta + 0.5 * dt),
                                        contact_position(tb), r_cur, r_m, r_b);
    if (ta > t_last) {
      tracker.step(t_last, d_last, ta, da);
      t_last = ta;
      d_last = da;
    }
    r_cur = r_b;
    ++steps;
    h_last = dt;
  };

  // Divergence guard: delta beyond the compression of kDivergenceLoadFactor x W, or NaN
  // (the comparison is false for NaN); the whole state is checked every 256 steps.
  // A separation (delta < 0) beyond kDivergenceLoadFactor static compressions (~0.1 m for
  // the default case) is no physical flight either: unstable wheel modes growing out of
  // contact.
  const double delta_bound = contact_.static_compression(kDivergenceLoadFactor * load_);
  const double lift_bound = -kDivergenceLoadFactor * delta0_;
  detail::InterruptPoller poller(options, "RK4");
  auto guard = [&](double t, double delta, bool whole_state) {
    if (!(delta <= delta_bound && delta >= lift_bound)) throw_diverged(*this, t, delta, dt, false);
    if (whole_state && !S.allFinite()) throw_diverged(*this, t, delta, dt, true);
  };
  guard(0.0, d_last, true);

  long until_record = stride;  // steps to the next output sample
  for (long step = 0; step < n_steps; ++step) {
    const double t0 = static_cast<double>(step) * dt;
    const double t1 = (step + 1 == n_steps) ? t_end : static_cast<double>(step + 1) * dt;
    double ta = t0;
    const double tiny = 1e-9 * (t1 - t0);
    while (ib < bps.size() && bps[ib] <= ta + tiny) ++ib;
    while (ib < bps.size() && bps[ib] < t1 - tiny) {
      rk4_step(ta, bps[ib]);
      ta = bps[ib];
      ++ib;
      ++splits;
    }
    if ((factored || factored_modal) && ta == t0 && std::abs((t1 - t0) - dt) <= 1e-9 * dt) {
      regular_step(t0, t1);
    } else {
      rk4_step(ta, t1);
    }
    const long nn = step + 1;
    guard(t_last, d_last, (nn & 255) == 0);
    poller.tick(t1);
    if (every_step) {
      rec.record(t1, contact_point_given_excitation(t1, r_cur, s));
    } else if (--until_record == 0) {
      until_record = stride;
      if (nn < n_steps || last_on_grid)
        rec.record(static_cast<double>(nn) * dt,
                   contact_point_given_excitation(static_cast<double>(nn) * dt, r_cur, s));
    }
  }
  const double d_end = contact_point_given_excitation(t_end, r_cur, s).compression;
  guard(t_end, d_end, true);
  tracker.step(t_last, d_last, t_end, d_end);
  tracker.finish(t_end);
  const double wall = clock.seconds();

  ImpactResult out;
  rec.fill(out, /*refine_peak=*/true);
  out.contact_loss_intervals = tracker.take();
  out.stats.method = "rk4";
  out.stats.steps = steps;
  out.stats.rhs_evaluations = 4 * steps;  // (equivalent ones in the factored form)
  out.stats.last_order = 4;
  out.stats.last_step = h_last;
  out.stats.breakpoint_stops = splits;
  out.stats.wall_time = wall;
  return out;
}

}  // namespace modalcpp
