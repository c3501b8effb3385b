// CVODE for MultiWheelModel (multi_wheel_model.hpp): the deviation from the quiet start,
// stops at the excitations' kinks and at the roots of each wheel's compression, and the Newton
// systems solved by the Woodbury identity: I - gamma J = D + U V^T with D block diagonal
// (2x2 per wheel mode and track mode), U = -gamma [k_1 b_1, ..., k_p b_p] and
// V = [c_1, ..., c_p] (b_k: where wheel k's force enters, c_k: d delta_k / ds), so
//   x = D^-1 r - Z (I + V^T Z)^-1 V^T D^-1 r,  Z = D^-1 U  (p = n_wheels),
// O(n p) per solve and setup. CVODE fills a dense J (used only for gamma, read as
// -M(0, n_0) since J(0, n_0) = 1: y_0' = yd_0 of wheel 0), as in cvode_integrator.cpp.
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_config.h>
#include <sundials/sundials_context.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <exception>
#include <memory>
#include <sstream>
#include <type_traits>

#include "impact/integrator_common.hpp"
#include "impact/sundials_compat.hpp"
#include "impact/sundials_handles.hpp"
#include "modalcpp/core/validation.hpp"
#include "modalcpp/impact/multi_wheel_model.hpp"

namespace modalcpp {

namespace {

using detail::sundials::ContextPtr;
using detail::sundials::CvodePtr;
using detail::sundials::MatrixPtr;
using detail::sundials::SolverPtr;
using detail::sundials::VectorPtr;

// The oscillators of the state: (displacement index, velocity index, omega^2, 2 zeta omega).
struct Oscillator {
  Eigen::Index d, v;
  double w2, c;
};

struct MwRun {
  const MultiWheelModel* model = nullptr;
  const double* x0 = nullptr;
  std::vector<double> cb, work;
  std::exception_ptr exception;
  std::string error_message;
  // Woodbury data.
  std::vector<Oscillator> osc;
  Eigen::Index n = 0, m = 0, p = 0, qo = 0, gamma_col = 0;
  std::vector<Eigen::Index> wo, wn;  // per wheel: first state, modes
  std::vector<Eigen::VectorXd> phi_w;
  Eigen::VectorXd ks;                // from the last Jacobian
  Eigen::MatrixXd phis;              // m x p rail shapes at x_k
  Eigen::VectorXd i11, i12, i21, i22;
  Eigen::MatrixXd Z;                 // n x p
  Eigen::PartialPivLU<Eigen::MatrixXd> small;
  const double* full(const double* e) {
    for (std::size_t i = 0; i < cb.size(); ++i) cb[i] = x0[i] + e[i];
    return cb.data();
  }
  // c_k^T x
  double c_dot(Eigen::Index k, const double* x) const {
    double s = 0.0;
    const Eigen::VectorXd& ph = phi_w[static_cast<std::size_t>(k)];
    const Eigen::Index o = wo[static_cast<std::size_t>(k)];
    for (Eigen::Index i = 0; i < ph.size(); ++i) s += ph[i] * x[o + i];
    for (Eigen::Index j = 0; j < m; ++j) s -= phis(j, k) * x[qo + j];
    return s;
  }
  void dinv(const double* r, double* x) const {
    for (std::size_t o = 0; o < osc.size(); ++o) {
      const double a = r[osc[o].d], v = r[osc[o].v];
      x[osc[o].d] = i11[o] * a + i12[o] * v;
      x[osc[o].v] = i21[o] * a + i22[o] * v;
    }
  }
  bool setup(double gamma) {
    const std::size_t no = osc.size();
    for (std::size_t o = 0; o < no; ++o) {
      const double det = 1.0 + gamma * osc[o].c + gamma * gamma * osc[o].w2;
      i11[o] = (1.0 + gamma * osc[o].c) / det;
      i12[o] = gamma / det;
      i21[o] = -gamma * osc[o].w2 / det;
      i22[o] = 1.0 / det;
    }
    Eigen::VectorXd u(n);
    for (Eigen::Index k = 0; k < p; ++k) {
      // u_k = -gamma k_k b_k: b_k = -phi_w at wheel k's velocities, +phi_r at the track's.
      u.setZero();
      const std::size_t kk = static_cast<std::size_t>(k);
      for (Eigen::Index i = 0; i < wn[kk]; ++i)
        u[wo[kk] + wn[kk] + i] = gamma * ks[k] * phi_w[kk][i];
      for (Eigen::Index j = 0; j < m; ++j) u[qo + m + j] = -gamma * ks[k] * phis(j, k);
      dinv(u.data(), Z.col(k).data());
    }
    Eigen::MatrixXd S = Eigen::MatrixXd::Identity(p, p);
    for (Eigen::Index i = 0; i < p; ++i)
      for (Eigen::Index k = 0; k < p; ++k) S(i, k) += c_dot(i, Z.col(k).data());
    small.compute(S);
    return S.allFinite() && std::abs(small.determinant()) > 0.0;
  }
  void solve(const double* r, double* x) const {
    dinv(r, x);
    Eigen::VectorXd vt(p);
    for (Eigen::Index k = 0; k < p; ++k) vt[k] = c_dot(k, x);
    const Eigen::VectorXd y = small.solve(vt);
    for (Eigen::Index i = 0; i < n; ++i) x[i] -= Z.row(i).dot(y);
  }
};

SUNLinearSolver_Type ls_type(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
SUNLinearSolver_ID ls_id(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }
int ls_setup(SUNLinearSolver S, SUNMatrix A) {
  auto* run = static_cast<MwRun*>(S->content);
  const double gamma = -SM_ELEMENT_D(A, 0, run->gamma_col);
  if (!(gamma > 0.0) || !std::isfinite(gamma)) return detail::sundials::ls_fail_unrecoverable;
  return run->setup(gamma) ? detail::sundials::ls_success
                           : detail::sundials::ls_fail_recoverable;
}
int ls_solve(SUNLinearSolver S, SUNMatrix, N_Vector x, N_Vector b, sunrealtype) {
  static_cast<MwRun*>(S->content)->solve(N_VGetArrayPointer(b), N_VGetArrayPointer(x));
  return detail::sundials::ls_success;
}
int ls_free(SUNLinearSolver S) {
  SUNLinSolFreeEmpty(S);
  return detail::sundials::ls_success;
}

int rhs_cb(sunrealtype t, N_Vector y, N_Vector ydot, void* data) {
  auto* run = static_cast<MwRun*>(data);
  try {
    run->model->rhs(t, run->full(N_VGetArrayPointer(y)), N_VGetArrayPointer(ydot), run->work);
    return 0;
  } catch (...) {
    run->exception = std::current_exception();
    return -1;
  }
}

int root_cb(sunrealtype t, N_Vector y, sunrealtype* g, void* data) {
  auto* run = static_cast<MwRun*>(data);
  try {
    const double* s = run->full(N_VGetArrayPointer(y));
    for (Eigen::Index k = 0; k < run->p; ++k) {
      const double d = run->model->compression(k, t, s);
      g[k] = d != 0.0 ? d : -1e-200;
    }
    return 0;
  } catch (...) {
    run->exception = std::current_exception();
    return -1;
  }
}

int jac_cb(sunrealtype t, N_Vector y, N_Vector, SUNMatrix J, void* data, N_Vector, N_Vector,
           N_Vector) {
  auto* run = static_cast<MwRun*>(data);
  try {
    run->model->jacobian(t, run->full(N_VGetArrayPointer(y)), SM_DATA_D(J), SM_ROWS_D(J),
                         run->ks.data(), run->phis.data());
    return 0;
  } catch (...) {
    run->exception = std::current_exception();
    return -1;
  }
}

#if SUNDIALS_VERSION_MAJOR >= 7
void err_cb(int, const char* func, const char*, const char* msg, SUNErrCode code, void* data,
            SUNContext) {
  auto* run = static_cast<MwRun*>(data);
  if (code < 0 && run) run->error_message = std::string(func ? func : "") + ": " + (msg ? msg : "");
}
#else
void err_cb(int code, const char*, const char* function, char* msg, void* data) {
  auto* run = static_cast<MwRun*>(data);
  if (code < 0 && run)
    run->error_message = std::string(function ? function : "") + ": " + (msg ? msg : "");
}
#endif

[[noreturn]] void mw_fail(int flag, void* mem, const MwRun& run, double t) {
  if (run.exception) std::rethrow_exception(run.exception);
  sunrealtype tcur = t;
  if (mem == nullptr || CVodeGetCurrentTime(mem, &tcur) != CV_SUCCESS) tcur = t;
  char* name = CVodeGetReturnFlagName(flag);
  const std::string nm = name ? name : ("CVODE flag " + std::to_string(flag));
  std::free(name);
  std::ostringstream s;
  s << "CVODE (several wheels) failed with " << nm << " at t = " << tcur << " s";
  if (!run.error_message.empty()) s << " (" << run.error_message << ")";
  s << "; check the model inputs, raise max_num_steps or loosen rtol";
  throw SolverError(s.str(), nm, tcur);
}

void mw_check(int flag, const char* what, void* mem, const MwRun& run) {
  if (flag != CV_SUCCESS) {
    (void)what;
    mw_fail(flag, mem, run, 0.0);
  }
}

void add_stats(void* mem, SolverStats& st) {
  long nsteps = 0, nfe = 0, nls = 0, netf = 0, nje = 0, nfels = 0, nni = 0, nnf = 0;
  int ql = 0, qc = 0;
  sunrealtype h0 = 0, hl = 0, hc = 0, tc = 0;
  if (CVodeGetIntegratorStats(mem, &nsteps, &nfe, &nls, &netf, &ql, &qc, &h0, &hl, &hc, &tc) ==
      CV_SUCCESS) {
    st.steps += nsteps;
    st.rhs_evaluations += nfe;
    st.error_test_failures += netf;
    if (nsteps > 0) {
      st.last_order = ql;
      st.last_step = hl;
    }
  }
  if (CVodeGetNonlinSolvStats(mem, &nni, &nnf) == CV_SUCCESS) {
    st.nonlinear_iterations += nni;
    st.nonlinear_convergence_failures += nnf;
  }
  if (CVodeGetNumJacEvals(mem, &nje) == CV_SUCCESS) st.jacobian_evaluations += nje;
  if (CVodeGetNumLinRhsEvals(mem, &nfels) == CV_SUCCESS) st.rhs_evaluations += nfels;
}

}  // namespace

MultiWheelResult MultiWheelModel::simulate_cvode(double t_end, const CvodeOptions& options) const {
  check::positive("t_end", t_end);
  const std::size_t nw = wheels_.size();
  for (std::size_t k = 0; k < nw; ++k) {
    const double lo = track_->end_margin(), hi = track_->length() - track_->end_margin();
    const double a = x0_[k], b = x0_[k] + speed_ * t_end;
    track_->check_contact_path(a, b, (a >= lo && a <= hi) ? "t_end" : "offsets");
  }
  double rtol = options.rtol;  // the rtol CVODE gets (see default_cvode_rtol)
  if (!(rtol >= 1e-14 && rtol < 1.0))
    check::fail("rtol", "must be in [1e-14, 1), got " + std::to_string(rtol));
  if (!options.output_dt)
    check::fail("output_dt", "is required for several wheels with CVODE (they record on a "
                             "uniform grid); give e.g. output_dt = 1e-5");
  const double odt = *options.output_dt;
  check::positive("output_dt", odt);
  if (odt > t_end) check::fail("output_dt", "must be <= t_end");
  if (options.max_num_steps < 1) check::fail("max_num_steps", "must be >= 1");
  const Eigen::Index n = n_, m = m_, qo = offset_of_.back();
  // Absolute tolerances: each wheel's from its single-wheel model, the track's the largest.
  Eigen::VectorXd atol;
  if (options.atol) {
    atol = *options.atol;
    check::size("atol", atol.size(), n, "state_size() of the model");
    for (Eigen::Index i = 0; i < n; ++i)
      if (!(atol[i] > 0.0) || !std::isfinite(atol[i])) check::fail("atol", "must be positive");
  } else {
    rtol = default_cvode_rtol(rtol, options.variant);
    atol = Eigen::VectorXd::Zero(n);
    for (std::size_t k = 0; k < nw; ++k) {
      const ImpactModel single(wheels_[k], *track_, contact_, excitations_[k], loads_[k], speed_,
                               start_ + offsets_[k]);
      const Eigen::VectorXd a = single.default_atol(rtol);
      const Eigen::Index nm = wheels_[k].mode_count();
      atol.segment(offset_of_[k], 2 * nm) = a.head(2 * nm);
      atol.segment(qo, 2 * m) = atol.segment(qo, 2 * m).cwiseMax(a.tail(2 * m));
    }
  }
  const bool adams = options.variant == CvodeVariant::adams;
  const long n_out = static_cast<long>(std::floor(t_end / odt * (1.0 + 1e-12) + 1e-9));
  auto out_time = [&](long k) {
    const double t = static_cast<double>(k) * odt;
    return std::abs(t - t_end) <= 1e-9 * odt ? t_end : t;
  };

  MwRun run;
  run.model = this;
  run.n = n;
  run.m = m;
  run.p = static_cast<Eigen::Index>(nw);
  run.qo = qo;
  run.gamma_col = wheels_[0].mode_count();
  for (std::size_t k = 0; k < nw; ++k) {
    const ModalWheel& w = wheels_[k];
    run.wo.push_back(offset_of_[k]);
    run.wn.push_back(w.mode_count());
    run.phi_w.push_back(w.contact_shapes());
    for (Eigen::Index i = 0; i < w.mode_count(); ++i)
      run.osc.push_back({offset_of_[k] + i, offset_of_[k] + w.mode_count() + i,
                         w.omega()[i] * w.omega()[i], 2.0 * w.damping()[i] * w.omega()[i]});
  }
  for (Eigen::Index j = 0; j < m; ++j) run.osc.push_back({qo + j, qo + m + j, w2_[j], c_[j]});
  const std::size_t no = run.osc.size();
  run.i11.resize(static_cast<Eigen::Index>(no));
  run.i12.resize(static_cast<Eigen::Index>(no));
  run.i21.resize(static_cast<Eigen::Index>(no));
  run.i22.resize(static_cast<Eigen::Index>(no));
  run.ks = Eigen::VectorXd::Zero(run.p);
  run.phis = Eigen::MatrixXd::Zero(m, run.p);
  run.Z = Eigen::MatrixXd::Zero(n, run.p);

  ContextPtr ctx(
      detail::sundials::create_context());
  if (!ctx) throw SolverError("CVODE: SUNContext_Create failed", "SUNContext_Create", 0.0);
#if SUNDIALS_VERSION_MAJOR >= 7
  SUNContext_ClearErrHandlers(ctx.get());
  SUNContext_PushErrHandler(ctx.get(), err_cb, &run);
#endif
  const Eigen::VectorXd x0 = initial_state();
  run.x0 = x0.data();
  run.cb.assign(static_cast<std::size_t>(n), 0.0);
  run.work.assign(nw * static_cast<std::size_t>(m), 0.0);
  VectorPtr y(N_VNew_Serial(static_cast<sunindextype>(n), ctx.get()));
  VectorPtr ab(N_VNew_Serial(static_cast<sunindextype>(n), ctx.get()));
  if (!y || !ab) throw SolverError("CVODE: N_VNew_Serial failed", "N_VNew_Serial", 0.0);
  double* yd = N_VGetArrayPointer(y.get());
  for (Eigen::Index i = 0; i < n; ++i) {
    yd[i] = 0.0;
    N_VGetArrayPointer(ab.get())[i] = atol[i];
  }
  CvodePtr mem(CVodeCreate(adams ? CV_ADAMS : CV_BDF, ctx.get()));
  if (!mem) throw SolverError("CVODE: CVodeCreate failed", "CVodeCreate", 0.0);
  void* cv = mem.get();
#if SUNDIALS_VERSION_MAJOR < 7
  mw_check(CVodeSetErrHandlerFn(cv, err_cb, &run), "CVodeSetErrHandlerFn", cv, run);
#endif
  mw_check(CVodeInit(cv, rhs_cb, 0.0, y.get()), "CVodeInit", cv, run);
  mw_check(CVodeSetUserData(cv, &run), "CVodeSetUserData", cv, run);
  mw_check(CVodeSVtolerances(cv, rtol, ab.get()), "CVodeSVtolerances", cv, run);
  MatrixPtr A(
      SUNDenseMatrix(static_cast<sunindextype>(n), static_cast<sunindextype>(n), ctx.get()));
  SolverPtr LS(SUNLinSolNewEmpty(ctx.get()));
  if (!A || !LS) throw SolverError("CVODE: linear solver setup failed", "SUNLinSolNewEmpty", 0.0);
  LS->content = &run;
  LS->ops->gettype = ls_type;
  LS->ops->getid = ls_id;
  LS->ops->setup = ls_setup;
  LS->ops->solve = ls_solve;
  LS->ops->free = ls_free;
  mw_check(CVodeSetLinearSolver(cv, LS.get(), A.get()), "CVodeSetLinearSolver", cv, run);
  mw_check(CVodeSetJacFn(cv, jac_cb), "CVodeSetJacFn", cv, run);
  mw_check(CVodeSetMaxNumSteps(cv, options.max_num_steps), "CVodeSetMaxNumSteps", cv, run);
  if (options.max_order > 0) mw_check(CVodeSetMaxOrd(cv, options.max_order), "CVodeSetMaxOrd", cv, run);
  mw_check(CVodeRootInit(cv, static_cast<int>(nw), root_cb), "CVodeRootInit", cv, run);

  // Stops only at the wheels' excitation kinks: node crossings of the cubic (C1) track
  // shapes are stepped across, as in cvode_integrator.cpp (breakpoint_times keeps them
  // for RK4's step splitting).
  std::vector<double> ts;
  for (std::size_t w = 0; w < excitations_.size(); ++w) {
    const Excitation& e = excitations_[w];
    const double a = start_ + offsets_[w];
    if (!e.is_level())
      for (double x : e.breakpoints(a, a + speed_ * t_end)) ts.push_back((x - a) / speed_);
  }
  const std::vector<double> bps = detail::times_in_run(std::move(ts), t_end);
  std::size_t ib = 0;
  double seg_end = ib < bps.size() ? bps[ib] : t_end;
  mw_check(CVodeSetStopTime(cv, seg_end), "CVodeSetStopTime", cv, run);

  std::vector<detail::Recorder> rec(nw);
  std::vector<detail::ContactTracker> trackers(nw);
  std::vector<double> d_prev(nw);
  std::vector<Excitation::Cursor> cursors;
  for (std::size_t k = 0; k < nw; ++k) {
    cursors.push_back(excitations_[k].make_cursor());
    rec[k].reserve(static_cast<std::size_t>(n_out) + 1);
  }
  MultiWheelResult out;
  SolverStats& st = out.stats;
  st.method = adams ? "cvode-adams" : "cvode-bdf";
  st.cvode_rtol = rtol;
  const detail::WallClock clock;
  std::vector<double> full(static_cast<std::size_t>(n));
  Eigen::VectorXd phi_r(m);
  double t_prev = 0.0;
  auto record = [&](double t) {
    for (Eigen::Index i = 0; i < n; ++i) full[static_cast<std::size_t>(i)] = x0[i] + yd[i];
    for (std::size_t k = 0; k < nw; ++k) {
      track_->shapes_at(contact_position(static_cast<Eigen::Index>(k), t), phi_r.data(), nullptr);
      const Point p = contact_point(static_cast<Eigen::Index>(k), t, full.data(), phi_r.data(),
                                    cursors[k]);
      rec[k].record(t, ImpactModel::ContactPoint{p.wheel, p.rail, p.excitation, p.compression,
                                                 p.force});
      if (t == 0.0) {
        trackers[k].start(0.0, p.compression);
      } else {
        trackers[k].step(t_prev, d_prev[k], t, p.compression);
      }
      d_prev[k] = p.compression;
    }
    t_prev = t;
  };
  record(0.0);
  const double close_tol = 1e-12 * t_end;
  double t = 0.0;
  bool fresh = true;
  long k = 1;
  auto restart = [&](double t0) {
    add_stats(cv, st);
    int f = CVodeReInit(cv, t0, y.get());
    if (f != CV_SUCCESS) mw_fail(f, cv, run, t0);
    f = CVodeSetStopTime(cv, seg_end);
    if (f != CV_SUCCESS) mw_fail(f, cv, run, t0);
    fresh = true;
  };
  while (true) {
    const bool outputs_left = k <= n_out;
    const double tout = outputs_left ? std::min(out_time(k), seg_end) : seg_end;
    double tret = t;
    int flag = CV_SUCCESS;
    if (fresh && tout - t <= close_tol) {
      tret = tout;
      flag = (tout == seg_end) ? CV_TSTOP_RETURN : CV_SUCCESS;
    } else {
      flag = CVode(cv, tout, y.get(), &tret, CV_NORMAL);
      if (flag < 0) mw_fail(flag, cv, run, t);
      fresh = false;
    }
    t = tret;
    if (flag == CV_ROOT_RETURN) {  // a wheel's compression crosses zero: only C1 there
      ++st.root_events;
      restart(t);
      continue;
    }
    if (flag == CV_TSTOP_RETURN || std::abs(t - seg_end) <= close_tol) {
      t = seg_end;
      if (k <= n_out && std::abs(out_time(k) - seg_end) <= close_tol) {
        record(out_time(k));
        ++k;
      }
      if (seg_end >= t_end) break;
      ++st.breakpoint_stops;
      ++ib;
      seg_end = ib < bps.size() ? bps[ib] : t_end;
      restart(t);
      continue;
    }
    if (outputs_left) {
      record(out_time(k));
      ++k;
    }
  }
  add_stats(cv, st);
  st.wall_time = clock.seconds();
  out.wheels.resize(nw);
  for (std::size_t w = 0; w < nw; ++w) {
    rec[w].fill(out.wheels[w], /*refine_peak=*/true);
    trackers[w].finish(t_end);
    out.wheels[w].contact_loss_intervals = trackers[w].take();
    out.wheels[w].stats = st;
  }
  return out;
}

}  // namespace modalcpp
