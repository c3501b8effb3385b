// CVODE (SUNDIALS >= 6.4; BDF or Adams, Newton iteration with a dense direct solver and
// the analytic Jacobian) for ImpactModel.
//
// Discontinuities are never stepped across:
//  * excitation breakpoints (kinks of r): CVodeSetStopTime at each, CVodeReInit there.
//    A moving modal track's element-node crossings (in breakpoint_times, where RK4
//    splits its steps) are not stops: the cubic shape functions are C1 there, so the
//    right-hand side is C1 in t and CVODE's error control steps across without losing
//    its order (a restart at each crossing cost a first-order start every few mm);
//  * contact loss/regain (the Hertz law is only C1 at delta = 0): root function
//    g0 = delta, CVodeReInit at each root.
// A second root function g1 = d delta / dt locates the extrema of delta (force extrema
// while in contact) exactly; they only feed peak_force, the solver is not restarted.
// The integrated vector is the deviation e = x - x0 from the initial state (Run::full
// adds x0 back for every model call), so that rtol and atol act on the dynamics and not on
// the large static offsets (rigid wheel displacement, static rail deflection).
// Everything a run needs (cursor, error text, exception) lives in a per-call struct
// given to CVODE as user data: no globals, runs in several threads are independent.
//
// Moving modal track (CvodeOptions::structured_linear_solver): every state belongs to
// one damped oscillator (a wheel mode [y_i, yd_i] or a track mode [q_k, qd_k]) and the
// contact couples them through one scalar, so J = J_lin + k b c^T with J_lin block
// diagonal (2x2 per oscillator), c = d delta / ds = [phi_w, 0, -phi(x_c), 0], b = [0,
// -phi_w, 0, phi(x_c)] and k the Hertz stiffness. The Newton matrix I - gamma J = D -
// gamma k b c^T is solved by Sherman-Morrison with the 2x2 inverses of D: O(n) per
// setup and per solve instead of an O(n^3) dense LU (a 500-state run: minutes -> well
// under a second of linear algebra). CVODE's matrix is a contact matrix
// (cvode_contact_matrix.hpp) holding k and phi(x_c) of its saved Jacobian, so nothing is
// O(n^2) either; the setup takes gamma from CVODE.
//
// Every other track (same option): the wheel modes are 2x2 blocks and the track a small
// dense block, so the same rank-one structure is solved by BlockNewton
// (block_newton.hpp), and CVODE's "matrix" is only the contact stiffness of its saved
// Jacobian (cvode_contact_matrix.hpp): no n x n storage or work anywhere.
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_config.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <memory>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "impact/block_newton.hpp"
#include "impact/cvode_contact_matrix.hpp"
#include "impact/cvode_dense_lu.hpp"
#include "impact/cvode_vector_ops.hpp"
#include "impact/integrator_common.hpp"
#include "impact/sundials_compat.hpp"
#include "impact/sundials_handles.hpp"
#include "modalcpp/core/errors.hpp"
#include "modalcpp/core/validation.hpp"
#include "modalcpp/impact/impact_model.hpp"

namespace modalcpp {

namespace {

using detail::sundials::ContextPtr;
using detail::sundials::CvodePtr;
using detail::sundials::MatrixPtr;
using detail::sundials::SolverPtr;
using detail::sundials::VectorPtr;

std::string flag_name(long flag) {
  char* name = CVodeGetReturnFlagName(flag);  // malloc'ed by SUNDIALS
  std::string s = name ? name : ("CVODE flag " + std::to_string(flag));
  std::free(name);
  return s;
}

// The structured Newton solver of a moving modal track (see the file comment).
// Oscillator o < n_w is wheel mode o (states o, n_w + o); o = n_w + k is track mode k
// (states 2 n_w + k, 2 n_w + m + k).
struct StructuredNewton {
  Eigen::Index nw = 0, m = 0, n = 0;
  Eigen::VectorXd w2, cw;       // per oscillator: omega^2, 2 zeta omega
  Eigen::VectorXd phi_w;        // wheel contact shapes
  // From the last Jacobian evaluation.
  double k = 0.0;
  Eigen::VectorXd phi_c;        // track shapes at x_c
  // From the last setup.
  Eigen::VectorXd i11, i12, i21, i22;  // 2x2 inverses of D per oscillator
  Eigen::VectorXd z;            // D^-1 u, u = -gamma k b
  double denom = 1.0;           // 1 + c^T z

  explicit StructuredNewton(const ImpactModel& model) {
    const ModalTrack& mt = *model.modal_track();
    nw = model.wheel_mode_count();
    m = mt.mode_count();
    n = model.state_size();
    const Eigen::Index no = nw + m;
    w2.resize(no);
    cw.resize(no);
    const ModalWheel& w = model.wheel();
    for (Eigen::Index i = 0; i < nw; ++i) {
      w2[i] = w.omega()[i] * w.omega()[i];
      cw[i] = 2.0 * w.damping()[i] * w.omega()[i];
    }
    for (Eigen::Index j = 0; j < m; ++j) {
      w2[nw + j] = mt.omega()[j] * mt.omega()[j];
      cw[nw + j] = 2.0 * mt.damping()[j] * mt.omega()[j];
    }
    phi_w = w.contact_shapes();
    phi_c = Eigen::VectorXd::Zero(m);
    i11.resize(no);
    i12.resize(no);
    i21.resize(no);
    i22.resize(no);
    z = Eigen::VectorXd::Zero(n);
  }
  Eigen::Index disp(Eigen::Index o) const { return o < nw ? o : nw + o; }
  Eigen::Index vel(Eigen::Index o) const { return o < nw ? nw + o : nw + m + o; }
  // c^T x
  double c_dot(const double* x) const {
    double s = 0.0;
    for (Eigen::Index i = 0; i < nw; ++i) s += phi_w[i] * x[i];
    for (Eigen::Index j = 0; j < m; ++j) s -= phi_c[j] * x[2 * nw + j];
    return s;
  }
  void setup(double gamma) {
    const Eigen::Index no = nw + m;
    for (Eigen::Index o = 0; o < no; ++o) {
      // D block [[1, -g], [g w2, 1 + g c]].
      const double det = 1.0 + gamma * cw[o] + gamma * gamma * w2[o];
      i11[o] = (1.0 + gamma * cw[o]) / det;
      i12[o] = gamma / det;
      i21[o] = -gamma * w2[o] / det;
      i22[o] = 1.0 / det;
      // u has only velocity entries: -gamma k b_vel (b = -phi_w, +phi_c there).
      const double b = o < nw ? -phi_w[o] : phi_c[o - nw];
      const double u = -gamma * k * b;
      z[disp(o)] = i12[o] * u;
      z[vel(o)] = i22[o] * u;
    }
    denom = 1.0 + c_dot(z.data());
  }
  void solve(const double* r, double* x) const {
    const Eigen::Index no = nw + m;
    for (Eigen::Index o = 0; o < no; ++o) {
      const double a = r[disp(o)], v = r[vel(o)];
      x[disp(o)] = i11[o] * a + i12[o] * v;
      x[vel(o)] = i21[o] * a + i22[o] * v;
    }
    const double s = c_dot(x) / denom;
    for (Eigen::Index i = 0; i < n; ++i) x[i] -= z[i] * s;
  }
};

// Per-call data handed to every CVODE callback.
struct Run {
  const ImpactModel* model = nullptr;
  Excitation::Cursor cursor;
  std::string error_message;  // last error reported by SUNDIALS
  std::exception_ptr exception;
  StructuredNewton* structured = nullptr;  // moving modal track with the structured solver
  detail::BlockNewton* block = nullptr;    // other tracks with the structured solver
  void* cvode = nullptr;                   // the CVODE memory (for BlockNewton's setup)
  detail::InterruptPoller* poller = nullptr;  // polled from the right-hand side
  // CVODE integrates the deviation e = x - x0 from the initial state x0 (the static
  // state of the quiet start), so that its tolerances act on the dynamics rather than on
  // the static offsets. full(e) is x0 + e, in a buffer of the run (one per caller: the
  // callbacks use `cb`, the main loop `out`).
  const double* x0 = nullptr;
  std::vector<double> cb, out;
  static const double* full(const double* x0, const double* e, std::vector<double>& buf) {
    const std::size_t n = buf.size();
    for (std::size_t i = 0; i < n; ++i) buf[i] = x0[i] + e[i];
    return buf.data();
  }
  const double* full_cb(const double* e) { return full(x0, e, cb); }
  const double* full_out(const double* e) { return full(x0, e, out); }
};

// The SUNLinearSolver around StructuredNewton (content: the Run).
SUNLinearSolver_Type structured_type(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
SUNLinearSolver_ID structured_id(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }
int structured_setup(SUNLinearSolver S, SUNMatrix A) {
  auto* run = static_cast<Run*>(S->content);
  sunrealtype gamma = 0.0;
  if (CVodeGetCurrentGamma(run->cvode, &gamma) != CV_SUCCESS || !(gamma > 0.0) ||
      !std::isfinite(gamma))
    return detail::sundials::ls_fail_unrecoverable;
  // The saved Jacobian's parameters: [k, phi(x_c)].
  StructuredNewton& sn = *run->structured;
  const std::vector<double>& saved = detail::contact_matrix_data(A);
  sn.k = saved[0];
  for (Eigen::Index j = 0; j < sn.m; ++j) sn.phi_c[j] = saved[1 + static_cast<std::size_t>(j)];
  sn.setup(gamma);
  return std::isfinite(run->structured->denom) && run->structured->denom != 0.0
             ? detail::sundials::ls_success
             : detail::sundials::ls_fail_recoverable;
}
int structured_solve(SUNLinearSolver S, SUNMatrix, N_Vector x, N_Vector b, sunrealtype) {
  auto* run = static_cast<Run*>(S->content);
  run->structured->solve(N_VGetArrayPointer(b), N_VGetArrayPointer(x));
  return detail::sundials::ls_success;
}
// The SUNLinearSolver around BlockNewton (content: the Run); its matrix is a contact
// matrix holding the saved Jacobian's contact stiffness, and gamma is CVODE's current one
// (the gamma of the I - gamma J it is asked to factor).
int block_setup(SUNLinearSolver S, SUNMatrix A) {
  auto* run = static_cast<Run*>(S->content);
  sunrealtype gamma = 0.0;
  if (CVodeGetCurrentGamma(run->cvode, &gamma) != CV_SUCCESS || !(gamma > 0.0))
    return detail::sundials::ls_fail_unrecoverable;
  return run->block->setup(gamma, detail::contact_matrix_data(A)[0])
             ? detail::sundials::ls_success
             : detail::sundials::ls_fail_recoverable;
}
int block_solve(SUNLinearSolver S, SUNMatrix, N_Vector x, N_Vector b, sunrealtype) {
  auto* run = static_cast<Run*>(S->content);
  run->block->solve(N_VGetArrayPointer(b), N_VGetArrayPointer(x));
  return detail::sundials::ls_success;
}
int structured_free(SUNLinearSolver S) {
  SUNLinSolFreeEmpty(S);
  return detail::sundials::ls_success;
}

#if SUNDIALS_VERSION_MAJOR >= 7
void error_handler(int /*line*/, const char* func, const char* /*file*/, const char* msg,
                   SUNErrCode code, void* data, SUNContext /*ctx*/) {
  auto* run = static_cast<Run*>(data);
  if (code < 0 && run) run->error_message = std::string(func ? func : "") + ": " + (msg ? msg : "");
}
#else
void error_handler(int code, const char* /*module*/, const char* function, char* msg, void* data) {
  auto* run = static_cast<Run*>(data);
  if (code < 0 && run)
    run->error_message = std::string(function ? function : "") + ": " + (msg ? msg : "");
}
#endif

int rhs_fn(sunrealtype t, N_Vector y, N_Vector ydot, void* data) {
  auto* run = static_cast<Run*>(data);
  try {
    run->model->rhs_raw(t, run->full_cb(N_VGetArrayPointer(y)), N_VGetArrayPointer(ydot),
                        run->cursor);
    if (run->poller) run->poller->tick(t);  // Interrupted: CVode fails, fail() rethrows
    return 0;
  } catch (...) {
    run->exception = std::current_exception();
    return -1;
  }
}

int root_fn(sunrealtype t, N_Vector y, sunrealtype* g, void* data) {
  auto* run = static_cast<Run*>(data);
  try {
    const double* s = run->full_cb(N_VGetArrayPointer(y));
    // Never return an exact zero: CVODE reports CV_ILL_INPUT ("root found at and very
    // near t") when a component is exactly 0 at a root and just after it, which happens
    // for d delta / dt right after a quiet start. delta == 0 counts as out of contact
    // (force zero), consistently with in_contact = delta > 0. The stand-in 1e-200 is
    // physically nothing but large enough that CVODE's sign test g_lo * g_hi < 0 does
    // not underflow to zero against a neighbouring value of ~1e-20.
    constexpr double kNotZero = 1e-200;
    const double d = run->model->compression_raw(t, s, run->cursor);
    const double rate = run->model->compression_rate_raw(t, s, run->cursor);
    g[0] = d != 0.0 ? d : -kNotZero;
    g[1] = rate != 0.0 ? rate : kNotZero;
    return 0;
  } catch (...) {
    run->exception = std::current_exception();
    return -1;
  }
}

int jac_fn(sunrealtype t, N_Vector y, N_Vector /*fy*/, SUNMatrix J, void* data, N_Vector,
           N_Vector, N_Vector) {
  auto* run = static_cast<Run*>(data);
  try {
    const double* s = run->full_cb(N_VGetArrayPointer(y));
    run->model->jacobian_raw(t, s, SM_DATA_D(J), SM_ROWS_D(J), run->cursor);
    return 0;
  } catch (...) {
    run->exception = std::current_exception();
    return -1;
  }
}

// The Jacobian for StructuredNewton: [k, phi(x_c)] at (t, y).
int structured_jac_fn(sunrealtype t, N_Vector y, N_Vector, SUNMatrix J, void* data, N_Vector,
                      N_Vector, N_Vector) {
  auto* run = static_cast<Run*>(data);
  try {
    const double* s = run->full_cb(N_VGetArrayPointer(y));
    std::vector<double>& saved = detail::contact_matrix_data(J);
    saved[0] = run->model->contact_stiffness_raw(t, s, run->cursor);
    run->model->modal_track()->shapes_at(run->model->contact_position(t), saved.data() + 1,
                                         nullptr);
    return 0;
  } catch (...) {
    run->exception = std::current_exception();
    return -1;
  }
}

// The Jacobian for BlockNewton: the contact stiffness at (t, y).
int block_jac_fn(sunrealtype t, N_Vector y, N_Vector, SUNMatrix J, void* data, N_Vector,
                 N_Vector, N_Vector) {
  auto* run = static_cast<Run*>(data);
  try {
    const double* s = run->full_cb(N_VGetArrayPointer(y));
    detail::contact_matrix_data(J)[0] =
        run->model->contact_stiffness_raw(t, s, run->cursor);
    return 0;
  } catch (...) {
    run->exception = std::current_exception();
    return -1;
  }
}

// Where CVODE stops and restarts: the times in (0, t_end) at which the wheel passes a
// kink of the excitation (see the file comment).
std::vector<double> cvode_stop_times(const ImpactModel& m, double t_end) {
  std::vector<double> ts;
  if (!m.excitation().is_level())
    for (double x : m.excitation().breakpoints(m.start(), m.start() + m.speed() * t_end))
      ts.push_back((x - m.start()) / m.speed());
  return detail::times_in_run(std::move(ts), t_end);
}

// Stats of the current CVODE segment (counters restart at every CVodeReInit).
void add_segment_stats(void* mem, SolverStats& st) {
  long nsteps = 0, nfevals = 0, nlinsetups = 0, netfails = 0;
  int qlast = 0, qcur = 0;
  sunrealtype hinused = 0, hlast = 0, hcur = 0, tcur = 0;
  if (CVodeGetIntegratorStats(mem, &nsteps, &nfevals, &nlinsetups, &netfails, &qlast, &qcur,
                              &hinused, &hlast, &hcur, &tcur) == CV_SUCCESS) {
    st.steps += nsteps;
    st.rhs_evaluations += nfevals;
    st.error_test_failures += netfails;
    if (nsteps > 0) {
      st.last_order = qlast;
      st.last_step = hlast;
    }
  }
  long nniters = 0, nncfails = 0;
  if (CVodeGetNonlinSolvStats(mem, &nniters, &nncfails) == CV_SUCCESS) {
    st.nonlinear_iterations += nniters;
    st.nonlinear_convergence_failures += nncfails;
  }
  long nje = 0, nfels = 0;
  if (CVodeGetNumJacEvals(mem, &nje) == CV_SUCCESS) st.jacobian_evaluations += nje;
  if (CVodeGetNumLinRhsEvals(mem, &nfels) == CV_SUCCESS) st.rhs_evaluations += nfels;
}

std::string advice(int flag, long max_num_steps) {
  std::ostringstream s;
  switch (flag) {
    case CV_TOO_MUCH_WORK:
      s << "raise max_num_steps (it counts steps per output interval, or between stops when "
           "every step is recorded; currently "
        << max_num_steps << ")";
      break;
    case CV_TOO_MUCH_ACC:
      s << "loosen rtol / atol (more accuracy than double precision allows was asked for)";
      break;
    case CV_ERR_FAILURE:
    case CV_CONV_FAILURE:
      s << "check the model (units, stiffness, a non-finite input) or try the other "
           "variant (bdf / adams) or a looser rtol";
      break;
    case CV_TOO_CLOSE:
      s << "use a larger output_dt or t_end";
      break;
    case CV_RHSFUNC_FAIL:
    case CV_FIRST_RHSFUNC_ERR:
    case CV_REPTD_RHSFUNC_ERR:
    case CV_UNREC_RHSFUNC_ERR:
    case CV_RTFUNC_FAIL:
    case CV_LSETUP_FAIL:
    case CV_LSOLVE_FAIL:
      s << "the right-hand side, root function or linear solver failed: check that the "
           "model inputs are finite";
      break;
    default:
      s << "check the options (rtol, atol, max_order, output_dt) and the model inputs";
  }
  return s.str();
}

[[noreturn]] void fail(int flag, void* mem, const Run& run, double t_fallback,
                       const std::string& method, long max_num_steps) {
  if (run.exception) std::rethrow_exception(run.exception);
  sunrealtype tcur = t_fallback;
  if (mem == nullptr || CVodeGetCurrentTime(mem, &tcur) != CV_SUCCESS) tcur = t_fallback;
  const std::string name = flag_name(flag);
  std::ostringstream s;
  s << "CVODE (" << method << ") failed with " << name << " at t = " << tcur << " s";
  if (!run.error_message.empty()) s << " (" << run.error_message << ")";
  s << "; " << advice(flag, max_num_steps);
  throw SolverError(s.str(), name, tcur);
}

void check_setup(int flag, const char* what, void* mem, const Run& run,
                 const std::string& method) {
  if (flag == CV_SUCCESS) return;
  std::ostringstream s;
  s << "CVODE (" << method << ") setup failed in " << what << " with " << flag_name(flag);
  if (!run.error_message.empty()) s << " (" << run.error_message << ")";
  (void)mem;
  throw SolverError(s.str(), flag_name(flag), 0.0);
}

}  // namespace

ImpactResult ImpactModel::simulate_cvode(double t_end, const CvodeOptions& options) const {
  check::positive("t_end", t_end);
  check_contact_path(t_end);
  double rtol = options.rtol;  // the rtol CVODE gets (see default_cvode_rtol)
  check::finite("rtol", rtol);
  if (!(rtol >= 1e-14 && rtol < 1.0)) {
    std::ostringstream s;
    s << "must be in [1e-14, 1), got " << rtol;
    check::fail("rtol", s.str());
  }
  const Eigen::Index n = state_size();
  Eigen::VectorXd atol;
  if (options.atol) {
    atol = *options.atol;
    check::size("atol", atol.size(), n, "state_size() of the model");
    check::finite("atol", atol);
    for (Eigen::Index i = 0; i < n; ++i) {
      if (!(atol[i] > 0.0)) {
        std::ostringstream s;
        s << "must be positive, got " << atol[i] << " at index " << i;
        check::fail("atol", s.str());
      }
    }
  } else {
    rtol = default_cvode_rtol(rtol, options.variant);
    atol = default_atol(rtol);
  }
  if (options.max_num_steps < 1) {
    check::fail("max_num_steps",
                "must be >= 1, got " + std::to_string(options.max_num_steps));
  }
  const bool adams = options.variant == CvodeVariant::adams;
  const int order_cap = adams ? 12 : 5;
  if (options.max_order < 0 || options.max_order > order_cap) {
    check::fail("max_order", "must be 0 (CVODE default) or 1.." + std::to_string(order_cap) +
                                 (adams ? " for Adams" : " for BDF") + ", got " +
                                 std::to_string(options.max_order));
  }
  const bool every_step = !options.output_dt.has_value();
  double odt = 0.0;
  long n_out = 0;
  if (!every_step) {
    odt = *options.output_dt;
    check::positive("output_dt", odt);
    if (odt > t_end) {
      std::ostringstream s;
      s << "must be <= t_end (" << t_end << " s), got " << odt << " s";
      check::fail("output_dt", s.str());
    }
    n_out = static_cast<long>(std::floor(t_end / odt * (1.0 + 1e-12) + 1e-9));
    detail::check_output_size(static_cast<double>(n_out) + 1.0, false, t_end);
  }
  auto out_time = [&](long k) {
    const double t = static_cast<double>(k) * odt;
    return std::abs(t - t_end) <= 1e-9 * odt ? t_end : t;
  };
  const std::string method = adams ? "cvode-adams" : "cvode-bdf";

  // ------------------------------------------------------------ set up
  Run run;
  run.model = this;
  detail::InterruptPoller poller(options, "CVODE (" + method + ")");
  if (poller.active()) run.poller = &poller;
  run.cursor = excitation_.make_cursor();

  ContextPtr ctx(detail::sundials::create_context());
  if (!ctx) throw SolverError("CVODE: SUNContext_Create failed", "SUNContext_Create", 0.0);
#if SUNDIALS_VERSION_MAJOR >= 7
  SUNContext_ClearErrHandlers(ctx.get());
  SUNContext_PushErrHandler(ctx.get(), error_handler, &run);
#endif

  const Eigen::VectorXd x0 = initial_state(options.initial_condition, options.initial_state);
  VectorPtr y(N_VNew_Serial(static_cast<sunindextype>(n), ctx.get()));
  VectorPtr abstol(N_VNew_Serial(static_cast<sunindextype>(n), ctx.get()));
  if (!y || !abstol) throw SolverError("CVODE: N_VNew_Serial failed", "N_VNew_Serial", 0.0);
  if (options.library_vector_ops) detail::use_library_vector_ops(y.get());  // before CVodeInit
  double* yd = N_VGetArrayPointer(y.get());
  for (Eigen::Index i = 0; i < n; ++i) {
    yd[i] = 0.0;  // the deviation from x0
    N_VGetArrayPointer(abstol.get())[i] = atol[i];
  }
  run.x0 = x0.data();
  run.cb.assign(static_cast<std::size_t>(n), 0.0);
  run.out.assign(static_cast<std::size_t>(n), 0.0);

  CvodePtr mem(CVodeCreate(adams ? CV_ADAMS : CV_BDF, ctx.get()));
  if (!mem) throw SolverError("CVODE: CVodeCreate failed", "CVodeCreate", 0.0);
  void* cv = mem.get();
#if SUNDIALS_VERSION_MAJOR < 7
  check_setup(CVodeSetErrHandlerFn(cv, error_handler, &run), "CVodeSetErrHandlerFn", cv, run,
              method);
#endif
  check_setup(CVodeInit(cv, rhs_fn, 0.0, y.get()), "CVodeInit", cv, run, method);
  check_setup(CVodeSetUserData(cv, &run), "CVodeSetUserData", cv, run, method);
  check_setup(CVodeSVtolerances(cv, rtol, abstol.get()), "CVodeSVtolerances", cv, run, method);
  run.cvode = cv;
  std::unique_ptr<detail::BlockNewton> block;
  if (!modal_track() && options.structured_linear_solver)
    block = std::make_unique<detail::BlockNewton>(phi_, omega2_, two_zeta_omega_, track_);
  const bool structured_modal = modal_track() && options.structured_linear_solver;
  MatrixPtr A(block              ? detail::make_contact_matrix(ctx.get(), 1)
              : structured_modal ? detail::make_contact_matrix(
                                       ctx.get(), 1 + static_cast<std::size_t>(m_))
                                 : SUNDenseMatrix(static_cast<sunindextype>(n),
                                                  static_cast<sunindextype>(n), ctx.get()));
  if (!A) throw SolverError("CVODE: creating the Jacobian matrix failed", "SUNMatNew", 0.0);
  std::unique_ptr<StructuredNewton> structured;
  SolverPtr LS;
  if (block) {
    run.block = block.get();
    LS.reset(SUNLinSolNewEmpty(ctx.get()));
    if (!LS) throw SolverError("CVODE: SUNLinSolNewEmpty failed", "SUNLinSolNewEmpty", 0.0);
    LS->content = &run;
    LS->ops->gettype = structured_type;
    LS->ops->getid = structured_id;
    LS->ops->setup = block_setup;
    LS->ops->solve = block_solve;
    LS->ops->free = structured_free;
  } else if (structured_modal) {
    structured = std::make_unique<StructuredNewton>(*this);
    run.structured = structured.get();
    LS.reset(SUNLinSolNewEmpty(ctx.get()));
    if (!LS) throw SolverError("CVODE: SUNLinSolNewEmpty failed", "SUNLinSolNewEmpty", 0.0);
    LS->content = &run;
    LS->ops->gettype = structured_type;
    LS->ops->getid = structured_id;
    LS->ops->setup = structured_setup;
    LS->ops->solve = structured_solve;
    LS->ops->free = structured_free;
  } else if (options.eigen_dense_lu) {
    LS.reset(detail::make_eigen_dense_solver(ctx.get(), static_cast<long>(n)));
  } else {
    LS.reset(SUNLinSol_Dense(y.get(), A.get(), ctx.get()));
  }
  if (!LS) throw SolverError("CVODE: creating the linear solver failed", "SUNLinSolNew", 0.0);
  check_setup(CVodeSetLinearSolver(cv, LS.get(), A.get()), "CVodeSetLinearSolver", cv, run,
              method);
  check_setup(CVodeSetJacFn(cv, block              ? block_jac_fn
                               : structured_modal ? structured_jac_fn
                                                  : jac_fn),
              "CVodeSetJacFn", cv, run, method);
  check_setup(CVodeSetMaxNumSteps(cv, options.max_num_steps), "CVodeSetMaxNumSteps", cv, run,
              method);
  if (options.max_order > 0)
    check_setup(CVodeSetMaxOrd(cv, options.max_order), "CVodeSetMaxOrd", cv, run, method);
  check_setup(CVodeRootInit(cv, 2, root_fn), "CVodeRootInit", cv, run, method);

  // ------------------------------------------------------------ integrate
  const std::vector<double> bps = cvode_stop_times(*this, t_end);
  std::size_t ib = 0;
  double seg_end = ib < bps.size() ? bps[ib] : t_end;
  check_setup(CVodeSetStopTime(cv, seg_end), "CVodeSetStopTime", cv, run, method);

  detail::Recorder rec;
  if (!every_step) rec.reserve(static_cast<std::size_t>(n_out) + 1);
  detail::ContactTracker tracker;
  ImpactResult out;
  SolverStats& st = out.stats;
  st.method = method;
  st.cvode_rtol = rtol;
  double peak_f = -1.0, peak_t = 0.0;  // from located extrema

  const double close_tol = 1e-12 * t_end;
  double t = 0.0;
  bool fresh = true;         // no step taken since (re)initialisation
  long steps_since_stop = 0; // every-step mode: enforces max_num_steps per stop interval
  long k = 1;                // next output index
  int rootsfound[2] = {0, 0};

  const detail::WallClock clock;
  tracker.start(0.0, compression_raw(0.0, run.full_out(yd), run.cursor));
  rec.record(*this, 0.0, run.full_out(yd), run.cursor);

  // Every-step mode: a root or stop can coincide with the previous sample (e.g. the
  // extremum of delta at a breakpoint); keep the time axis strictly increasing.
  const std::size_t max_samples = static_cast<std::size_t>(kMaxOutputBytes / kBytesPerSample);
  auto record_step = [&](double tr) {
    if (rec.size() > 0 && !(tr > rec.time().back())) return;
    if (rec.size() >= max_samples) {
      std::ostringstream s;
      s << "CVODE (" << method << ") stopped at t = " << tr << " s: recording every internal "
        << "step has reached " << rec.size() << " samples x " << kBytesPerSample << " bytes, the "
        << kMaxOutputBytes << "-byte (2 GB) bound on recorded output; set output_dt";
      throw SolverError(s.str(), "OUTPUT_TOO_LARGE", tr);
    }
    rec.record(*this, tr, run.full_out(yd), run.cursor);
  };

  auto restart = [&](double t0) {
    add_segment_stats(cv, st);
    const int f = CVodeReInit(cv, t0, y.get());
    if (f != CV_SUCCESS) fail(f, cv, run, t0, method, options.max_num_steps);
    const int g = CVodeSetStopTime(cv, seg_end);
    if (g != CV_SUCCESS) fail(g, cv, run, t0, method, options.max_num_steps);
    fresh = true;
    steps_since_stop = 0;
  };

  while (true) {
    const bool outputs_left = !every_step && k <= n_out;
    const double tout = outputs_left ? std::min(out_time(k), seg_end) : seg_end;
    double tret = t;
    int flag = CV_SUCCESS;
    if (fresh && tout - t <= close_tol) {
      tret = tout;  // already there (within 1e-12 t_end): no step needed
      flag = (tout == seg_end) ? CV_TSTOP_RETURN : CV_SUCCESS;
    } else {
      flag = CVode(cv, tout, y.get(), &tret, every_step ? CV_ONE_STEP : CV_NORMAL);
      if (flag < 0) fail(flag, cv, run, t, method, options.max_num_steps);
      fresh = false;
    }
    t = tret;

    if (flag == CV_ROOT_RETURN) {
      if (CVodeGetRootInfo(cv, rootsfound) != CV_SUCCESS) rootsfound[0] = rootsfound[1] = 0;
      const ImpactModel::ContactPoint p = contact_point_raw(t, run.full_out(yd), run.cursor);
      if (rootsfound[1] != 0) {
        ++st.force_extrema;
        if (p.force > peak_f) {
          peak_f = p.force;
          peak_t = t;
        }
      }
      if (every_step) record_step(t);
      // CVODE can return a root without flagging a component (when its sign test
      // underflows); treat that as a root of delta too if delta is ~0 there.
      const bool unflagged = rootsfound[0] == 0 && rootsfound[1] == 0;
      if (rootsfound[0] != 0 ||
          (unflagged && std::abs(p.compression) <= 1e-9 * static_compression())) {
        // A root of delta: the solution is only C1 here, so CVODE is restarted. The
        // direction is taken from d delta / dt at the root, not from rootsfound: delta
        // is noise (~1e-17 m) within a few ulps of t around the root and CVODE's
        // direction flag can come out reversed there. A root that does not change the
        // contact state (a repeat of the one just handled) is ignored.
        const double rate = compression_rate_raw(t, run.full_out(yd), run.cursor);
        const bool changed = rate > 0.0 ? tracker.regain(t) : rate < 0.0 && tracker.loss(t);
        if (changed) {
          ++st.root_events;
          restart(t);
        }
      }
      continue;
    }

    if (flag == CV_TSTOP_RETURN || std::abs(t - seg_end) <= close_tol) {
      t = seg_end;
      if (every_step) {
        record_step(t);
      } else if (k <= n_out && std::abs(out_time(k) - seg_end) <= close_tol) {
        rec.record(*this, out_time(k), run.full_out(yd), run.cursor);
        ++k;
      }
      if (seg_end >= t_end) break;
      ++st.breakpoint_stops;
      ++ib;
      seg_end = ib < bps.size() ? bps[ib] : t_end;
      restart(t);
      continue;
    }

    // CV_SUCCESS: an output time (CV_NORMAL) or one internal step (CV_ONE_STEP).
    if (every_step) {
      record_step(t);
      if (++steps_since_stop > options.max_num_steps) {
        std::ostringstream s;
        s << "CVODE (" << method << ") failed with CV_TOO_MUCH_WORK at t = " << t
          << " s (more than max_num_steps internal steps since the last stop); "
          << advice(CV_TOO_MUCH_WORK, options.max_num_steps);
        throw SolverError(s.str(), "CV_TOO_MUCH_WORK", t);
      }
    } else if (outputs_left) {
      rec.record(*this, out_time(k), run.full_out(yd), run.cursor);
      ++k;
    }
  }
  add_segment_stats(cv, st);
  tracker.finish(t_end);
  st.wall_time = clock.seconds();

  rec.fill(out, /*refine_peak=*/false);
  if (peak_f > out.peak_force) {
    out.peak_force = peak_f;
    out.peak_time = peak_t;
  }
  out.contact_loss_intervals = tracker.take();
  return out;
}

}  // namespace modalcpp
