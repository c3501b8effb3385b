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
// A moving modal track is time-varying (its shapes at the contact point change every
// stage), so the factored map does not exist: every step is stage by stage, with the
// element-node crossings of the contact point among the split points.
#include <algorithm>
#include <optional>
#include <cmath>
#include <cstring>
#include <iomanip>
#include <sstream>
#include <vector>

#include "impact/integrator_common.hpp"
#include "modalcpp/core/validation.hpp"
#include "modalcpp/impact/impact_model.hpp"

namespace modalcpp {

namespace {

// Two doubles at a time where the compiler offers vector extensions (GCC, Clang: SSE2
// on x86-64, NEON on AArch64, scalar code elsewhere); plain loops otherwise. Element-wise
// IEEE arithmetic either way, so both give the same numbers.
#if defined(__GNUC__) && !defined(MODALCPP_NO_VECTOR_EXTENSIONS)
#define MODALCPP_V2D 1
typedef double v2d __attribute__((vector_size(16)));
inline v2d load2(const double* p) {
  v2d r;
  std::memcpy(&r, p, sizeof r);
  return r;
}
inline void store2(double* p, v2d v) { std::memcpy(p, &v, sizeof v); }
inline v2d splat2(double x) { return v2d{x, x}; }
#endif

// out[i] = pd[i] a[i] + po[i] b[i] + u[i] + sum_j r_j[i] f_j for i < m.
inline void affine_update(Eigen::Index m, const double* __restrict pd,
                          const double* __restrict a, const double* __restrict po,
                          const double* __restrict b, const double* __restrict u,
                          const double* const* r, const double* f, double* __restrict out) {
  const double* __restrict r0 = r[0];
  const double* __restrict r1 = r[1];
  const double* __restrict r2 = r[2];
  const double* __restrict r3 = r[3];
  Eigen::Index i = 0;
#ifdef MODALCPP_V2D
  const v2d f0 = splat2(f[0]), f1 = splat2(f[1]), f2 = splat2(f[2]), f3 = splat2(f[3]);
  for (; i + 2 <= m; i += 2) {
    const v2d x = load2(pd + i) * load2(a + i) + load2(po + i) * load2(b + i) +
                  ((load2(u + i) + load2(r0 + i) * f0) +
                   (load2(r1 + i) * f1 + load2(r2 + i) * f2) + load2(r3 + i) * f3);
    store2(out + i, x);
  }
#endif
  for (; i < m; ++i)
    out[i] = pd[i] * a[i] + po[i] * b[i] +
             ((u[i] + r0[i] * f[0]) + (r1[i] * f[1] + r2[i] * f[2]) + r3[i] * f[3]);
}

// The classical RK4 step of ds/dt = L s + u - v f_c(c.s - r(t)) for a fixed h, in
// factored form (see the file comment). L must have the model's block structure (one
// 2x2 block per wheel mode, one track block); the constructor checks it.
class FactoredRk4Step {
 public:
  FactoredRk4Step(const Eigen::VectorXd& phi, const Eigen::VectorXd& omega2,
                  const Eigen::VectorXd& two_zeta_omega, const TrackStateSpace& track,
                  double load, const Eigen::VectorXd& load_offset, const HertzContact& contact,
                  double h, double series_c = 0.0, double series_offset = 0.0)
      : nw_(phi.size()),
        nt_(track.size()),
        n_(2 * nw_ + nt_),
        contact_(contact),
        series_(series_c != 0.0 || series_offset != 0.0),
        series_c_(series_c),
        series_offset_(series_offset) {
    const Eigen::Index nw = nw_, nt = nt_, n = n_;
    Eigen::VectorXd u = Eigen::VectorXd::Zero(n), v = Eigen::VectorXd::Zero(n),
                    c = Eigen::VectorXd::Zero(n);
    for (Eigen::Index i = 0; i < nw; ++i) {
      u[nw + i] = phi[i] * load + load_offset[i];
      v[nw + i] = phi[i];
      c[i] = phi[i];
    }
    v.tail(nt) = -track.B;
    c.tail(nt) = -track.C.transpose();

    // Stage recursion on affine forms x_i = M_i s + g_i + sum_j N_ij f_j, with L the
    // linear part of the state equation: block diagonal (per wheel mode [[0, 1], [-w^2,
    // -2 zeta w]] on (y_i, v_i), the track's A on its states), so every M_i and P is too.
    // apply_L multiplies by L in O(n (1 + nt)) per column instead of a dense O(n^2) (with
    // dense products the set-up was two thirds of a 1 ms run), summing the nonzero terms
    // in the order of the dense product.
    auto apply_L = [&](const Eigen::MatrixXd& X, Eigen::MatrixXd& Y) {
      const Eigen::Index k = X.cols();
      for (Eigen::Index col = 0; col < k; ++col) {
        for (Eigen::Index i = 0; i < nw; ++i) {
          Y(i, col) = X(nw + i, col);
          Y(nw + i, col) = -omega2[i] * X(i, col) + -two_zeta_omega[i] * X(nw + i, col);
        }
        for (Eigen::Index p = 0; p < nt; ++p) {
          double acc = 0.0;
          for (Eigen::Index q = 0; q < nt; ++q) acc += track.A(p, q) * X(2 * nw + q, col);
          Y(2 * nw + p, col) = acc;
        }
      }
    };
    const double a[4] = {0.0, 0.5 * h, 0.5 * h, h};
    const double b[4] = {h / 6.0, h / 3.0, h / 3.0, h / 6.0};
    const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
    Eigen::MatrixXd M = I, MK(n, n), P = I;
    Eigen::MatrixXd g = Eigen::MatrixXd::Zero(n, 1), gk(n, 1);
    Eigen::VectorXd U = Eigen::VectorXd::Zero(n);
    Eigen::MatrixXd N = Eigen::MatrixXd::Zero(n, 4), NK = Eigen::MatrixXd::Zero(n, 4);
    Eigen::MatrixXd R = Eigen::MatrixXd::Zero(n, 4), W(n, 4);
    for (int i = 0; i < 4; ++i) {
      if (i > 0) {
        M = I + a[i] * MK;
        g = a[i] * gk;
        N = a[i] * NK;  // columns j < i (the others are zero)
      }
      W.col(i) = M.transpose() * c;
      gamma_[i] = c.dot(g.col(0));
      for (int j = 0; j < 4; ++j) beta_[i][j] = j < i ? c.dot(N.col(j)) : 0.0;
      apply_L(M, MK);
      apply_L(g, gk);
      gk.col(0) += u;
      apply_L(N, NK);
      NK.col(i) = -v;
      P += b[i] * MK;
      U += b[i] * gk.col(0);
      R += b[i] * NK;
    }
    // P is block diagonal: per wheel mode [[Pyy, Pyv], [Pvy, Pvv]], and the track block.
    Eigen::MatrixXd rest = P;
    pd_.resize(2 * nw);
    po_.resize(2 * nw);
    for (Eigen::Index i = 0; i < nw; ++i) {
      pd_[i] = P(i, i);
      po_[i] = P(i, nw + i);
      pd_[nw + i] = P(nw + i, nw + i);
      po_[nw + i] = P(nw + i, i);
      rest(i, i) = rest(nw + i, nw + i) = rest(i, nw + i) = rest(nw + i, i) = 0.0;
    }
    rest.bottomRightCorner(nt, nt).setZero();
    structured_ = rest.cwiseAbs().maxCoeff() == 0.0 && P.allFinite() && R.allFinite() &&
                  W.allFinite() && U.allFinite();
    ptt_.resize(static_cast<std::size_t>(nt * nt));
    for (Eigen::Index k = 0; k < nt; ++k)
      for (Eigen::Index j = 0; j < nt; ++j) ptt_[j * nt + k] = P(2 * nw + j, 2 * nw + k);
    u_.assign(U.data(), U.data() + n);
    r_.resize(static_cast<std::size_t>(4 * n));
    w_.resize(static_cast<std::size_t>(4 * n));
    for (int j = 0; j < 4; ++j)
      for (Eigen::Index k = 0; k < n; ++k) {
        r_[j * n + k] = R(k, j);
        w_[j * n + k] = W(k, j);
      }
    next_.resize(static_cast<std::size_t>(n));
  }

  bool structured() const { return structured_; }

  // One step of s (state at the start) given r at the stage times; returns delta at
  // the start.
  double step(double* __restrict s, double r_a, double r_m, double r_b) {
    const Eigen::Index nw = nw_, nt = nt_, n = n_;
    const double* __restrict w0 = w_.data();
    const double* __restrict w1 = w0 + n;
    const double* __restrict w2 = w1 + n;
    const double* __restrict w3 = w2 + n;
    double d[4];
    {
      Eigen::Index k = 0;
#ifdef MODALCPP_V2D
      v2d a0 = splat2(0.0), a1 = a0, a2 = a0, a3 = a0, b0 = a0, b1 = a0, b2 = a0, b3 = a0;
      for (; k + 4 <= n; k += 4) {
        const v2d x = load2(s + k), y = load2(s + k + 2);
        a0 += load2(w0 + k) * x;
        b0 += load2(w0 + k + 2) * y;
        a1 += load2(w1 + k) * x;
        b1 += load2(w1 + k + 2) * y;
        a2 += load2(w2 + k) * x;
        b2 += load2(w2 + k + 2) * y;
        a3 += load2(w3 + k) * x;
        b3 += load2(w3 + k + 2) * y;
      }
      a0 += b0;
      a1 += b1;
      a2 += b2;
      a3 += b3;
      d[0] = a0[0] + a0[1];
      d[1] = a1[0] + a1[1];
      d[2] = a2[0] + a2[1];
      d[3] = a3[0] + a3[1];
#else
      d[0] = d[1] = d[2] = d[3] = 0.0;
#endif
      for (; k < n; ++k) {
        d[0] += w0[k] * s[k];
        d[1] += w1[k] * s[k];
        d[2] += w2[k] * s[k];
        d[3] += w3[k] * s[k];
      }
    }
    double f[4];
    double d1 = d[0] + gamma_[0] - r_a;
    // With a residual flexibility the d_j are free compressions, f_j the series force.
    if (series_) {
      f[0] = contact_.series_force(d1 + series_offset_, series_c_, &d1);
    } else {
      f[0] = contact_.force(d1);
    }
    const double d2 = d[1] + gamma_[1] + beta_[1][0] * f[0] - r_m;
    f[1] = series_ ? contact_.series_force(d2 + series_offset_, series_c_) : contact_.force(d2);
    const double d3 = d[2] + gamma_[2] + beta_[2][0] * f[0] + beta_[2][1] * f[1] - r_m;
    f[2] = series_ ? contact_.series_force(d3 + series_offset_, series_c_) : contact_.force(d3);
    const double d4 =
        d[3] + gamma_[3] + beta_[3][0] * f[0] + beta_[3][1] * f[1] + beta_[3][2] * f[2] - r_b;
    f[3] = series_ ? contact_.series_force(d4 + series_offset_, series_c_) : contact_.force(d4);

    // s_new = P s + U + R f into next_, then back into s.
    double* __restrict out = next_.data();
    const double* r[4] = {r_.data(), r_.data() + n, r_.data() + 2 * n, r_.data() + 3 * n};
    // Wheel displacements (partner: the velocity of the same mode), then velocities.
    affine_update(nw, pd_.data(), s, po_.data(), s + nw, u_.data(), r, f, out);
    const double* rv[4] = {r[0] + nw, r[1] + nw, r[2] + nw, r[3] + nw};
    affine_update(nw, pd_.data() + nw, s + nw, po_.data() + nw, s, u_.data() + nw, rv, f,
                  out + nw);
    // Track block (small, dense).
    const Eigen::Index o = 2 * nw;
    const double* __restrict ptt = ptt_.data();  // row-major nt x nt
    const double* __restrict st = s + o;
    for (Eigen::Index j = 0; j < nt; ++j) {
      const Eigen::Index q = o + j;
      const double* __restrict row = ptt + j * nt;
      double acc = (u_[q] + r[0][q] * f[0]) + (r[1][q] * f[1] + r[2][q] * f[2]) + r[3][q] * f[3];
      for (Eigen::Index k = 0; k < nt; ++k) acc += row[k] * st[k];
      out[q] = acc;
    }
    std::memcpy(s, out, static_cast<std::size_t>(n) * sizeof(double));
    return d1;
  }

 private:
  Eigen::Index nw_, nt_, n_;
  HertzContact contact_;
  bool series_ = false;  // residual flexibility c in series with the contact
  double series_c_ = 0.0, series_offset_ = 0.0;
  std::vector<double> pd_, po_, ptt_, u_, r_, w_, next_;
  double gamma_[4] = {0, 0, 0, 0};
  double beta_[4][4] = {};
  bool structured_ = false;
};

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
  std::optional<FactoredRk4Step> factored;
  if (options.factored_step && !modal_) {
    factored.emplace(phi_, omega2_, two_zeta_omega_, track_, load_, load_offset_, contact_, dt,
                     series_ ? residual_flexibility(0.0) : 0.0, series_ ? wheel_offset_ : 0.0);
    if (!factored->structured()) factored.reset();
  }
  auto regular_step = [&](double ta, double tb) {
    const double r_m = excitation_raw(ta + 0.5 * dt, cursor, slope_unused);
    const double r_b = excitation_raw(tb, cursor, slope_unused);
    const double da = factored->step(s, r_cur, r_m, r_b);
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
    if (factored && ta == t0 && std::abs((t1 - t0) - dt) <= 1e-9 * dt) {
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
