// CVODE (SUNDIALS >= 6.4; BDF or Adams, Newton iteration with the analytic Jacobian) for
// any ContactSystem (integrators.hpp).
//
// Discontinuities are never stepped across:
//  * the system's stop times (kinks of the excitation): CVodeSetStopTime at each,
//    CVodeReInit there. A moving modal track's element-node crossings (among RK4's
//    split times) are not stops: the cubic shape functions are C1 there, so the
//    right-hand side is C1 in t and CVODE's error control steps across without losing
//    its order (a restart at each crossing cost a first-order start every few mm);
//  * contact loss/regain (the Hertz law is only C1 at delta = 0): one root function
//    g_k = delta_k per contact, CVodeReInit at each root that changes the contact state.
// With compression rates (ContactSystem::has_compression_rates), a second root function
// per contact g_{p+k} = d delta_k / dt locates the extrema of delta_k (force extrema while
// in contact) exactly; they only feed the peak force, the solver is not restarted, and the
// rate at a root of delta_k gives its direction.
// The integrated vector is the deviation e = x - x0 from the initial state (Call::full
// adds x0 back for every system call), so that rtol and atol act on the dynamics and not
// on the large static offsets (rigid wheel displacement, static rail deflection).
// Everything a run needs (the system's Run, buffers, error text, exception) lives in a
// per-call struct given to CVODE as user data: no globals, runs in several threads are
// independent.
//
// Linear solvers (CvodeSettings::structured_linear_solver): the system's NewtonStructure
// solved by OscillatorNewton or BlockNewton (cvode_structured_solver.hpp), CVODE's matrix a
// contact matrix of the few numbers that define J; otherwise a dense SUNMatrix factored by
// Eigen's LU (cvode_dense_lu.hpp) or SUNDIALS' dense solver.
//
// Bounds: CVODE's mxstep (max_num_steps) bounds the steps of one CVode call; the driver
// counts its CVode calls that return a root without an output, a step or a stop in
// between against max_num_steps too (a chattering contact cannot hold it), and when
// recording every step the steps between two stops; the interrupt is polled from the
// right-hand side, the root function and the driver loop. A non-finite compression or
// rate is refused in the root function: CVODE's root search (Illinois) would never end on
// a NaN (its bracket test |t_hi - t_lo| <= tol is then never true).
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_config.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "integrate/cvode_contact_matrix.hpp"
#include "integrate/cvode_dense_lu.hpp"
#include "integrate/cvode_messages.hpp"
#include "integrate/cvode_structured_solver.hpp"
#include "integrate/cvode_vector_ops.hpp"
#include "integrate/recorder.hpp"
#include "integrate/sundials_compat.hpp"
#include "integrate/sundials_handles.hpp"
#include "modalcpp/core/errors.hpp"
#include "modalcpp/core/validation.hpp"
#include "modalcpp/integrate/integrators.hpp"

namespace modalcpp {

namespace {

using detail::sundials::ContextPtr;
using detail::sundials::CvodePtr;
using detail::sundials::MatrixPtr;
using detail::sundials::SolverPtr;
using detail::sundials::VectorPtr;

// Per-call data handed to every CVODE callback.
struct Call {
  ContactSystem::Run* run = nullptr;
  Eigen::Index p = 0;             // contacts
  bool rates = false;             // root functions on d delta_k / dt too
  std::string method;             // "cvode-bdf" / "cvode-adams"
  std::string error_message;      // last error reported by SUNDIALS
  std::exception_ptr exception;
  detail::InterruptPoller* poller = nullptr;
  // CVODE integrates the deviation e = x - x0 from the initial state x0. full(e) is
  // x0 + e, in a buffer of the call (one per caller: the callbacks use `cb`, the main
  // loop `out`).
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

#if SUNDIALS_VERSION_MAJOR >= 7
void error_handler(int /*line*/, const char* func, const char* /*file*/, const char* msg,
                   SUNErrCode code, void* data, SUNContext /*ctx*/) {
  auto* call = static_cast<Call*>(data);
  if (code < 0 && call)
    call->error_message = std::string(func ? func : "") + ": " + (msg ? msg : "");
}
#else
void error_handler(int code, const char* /*module*/, const char* function, char* msg, void* data) {
  auto* call = static_cast<Call*>(data);
  if (code < 0 && call)
    call->error_message = std::string(function ? function : "") + ": " + (msg ? msg : "");
}
#endif

int rhs_fn(sunrealtype t, N_Vector y, N_Vector ydot, void* data) {
  auto* call = static_cast<Call*>(data);
  try {
    call->run->rhs(t, call->full_cb(N_VGetArrayPointer(y)), N_VGetArrayPointer(ydot), nullptr);
    if (call->poller) call->poller->tick(t);  // Interrupted: CVode fails, fail() rethrows
    return 0;
  } catch (...) {
    call->exception = std::current_exception();
    return -1;
  }
}

[[noreturn]] void throw_nonfinite(const Call& call, double t, Eigen::Index k, double value,
                                  const char* what) {
  std::ostringstream s;
  s << "CVODE (" << call.method << ") stopped at t = " << t << " s: the " << what;
  if (call.p > 1) s << " of contact " << k;
  s << " is not finite (" << value << "), the state has left double precision (a tolerance "
    << "or a model parameter far outside its range); check the model inputs and atol";
  throw SolverError(s.str(), "NON_FINITE", t);
}

int root_fn(sunrealtype t, N_Vector y, sunrealtype* g, void* data) {
  auto* call = static_cast<Call*>(data);
  try {
    const double* s = call->full_cb(N_VGetArrayPointer(y));
    // Never return an exact zero: CVODE reports CV_ILL_INPUT ("root found at and very
    // near t") when a component is exactly 0 at a root and just after it, which happens
    // for d delta / dt right after a quiet start. delta == 0 counts as out of contact
    // (force zero), consistently with in_contact = delta > 0. The stand-in 1e-200 is
    // physically nothing but large enough that CVODE's sign test g_lo * g_hi < 0 does
    // not underflow to zero against a neighbouring value of ~1e-20.
    constexpr double kNotZero = 1e-200;
    const Eigen::Index p = call->p;
    for (Eigen::Index k = 0; k < p; ++k) {
      const double d = call->run->compression(k, t, s);
      if (!std::isfinite(d)) throw_nonfinite(*call, t, k, d, "contact compression");
      g[k] = d != 0.0 ? d : -kNotZero;
      if (!call->rates) continue;
      const double rate = call->run->compression_rate(k, t, s);
      if (!std::isfinite(rate)) throw_nonfinite(*call, t, k, rate, "compression rate");
      g[p + k] = rate != 0.0 ? rate : kNotZero;
    }
    if (call->poller) call->poller->tick(t);
    return 0;
  } catch (...) {
    call->exception = std::current_exception();
    return -1;
  }
}

int dense_jac_fn(sunrealtype t, N_Vector y, N_Vector /*fy*/, SUNMatrix J, void* data, N_Vector,
                 N_Vector, N_Vector) {
  auto* call = static_cast<Call*>(data);
  try {
    const double* s = call->full_cb(N_VGetArrayPointer(y));
    call->run->jacobian(t, s, SM_DATA_D(J), SM_ROWS_D(J));
    return 0;
  } catch (...) {
    call->exception = std::current_exception();
    return -1;
  }
}

// The Jacobian of a structured solver: the NewtonStructure's numbers at (t, y).
int newton_jac_fn(sunrealtype t, N_Vector y, N_Vector, SUNMatrix J, void* data, N_Vector,
                  N_Vector, N_Vector) {
  auto* call = static_cast<Call*>(data);
  try {
    const double* s = call->full_cb(N_VGetArrayPointer(y));
    call->run->newton_data(t, s, detail::contact_matrix_data(J).data());
    return 0;
  } catch (...) {
    call->exception = std::current_exception();
    return -1;
  }
}

[[noreturn]] void fail(int flag, void* mem, const Call& call, double t_fallback,
                       long max_num_steps) {
  if (call.exception) std::rethrow_exception(call.exception);
  sunrealtype tcur = t_fallback;
  if (mem == nullptr || CVodeGetCurrentTime(mem, &tcur) != CV_SUCCESS) tcur = t_fallback;
  const std::string name = detail::cvode_flag_name(flag);
  std::ostringstream s;
  s << "CVODE (" << call.method << ") failed with " << name << " at t = " << tcur << " s";
  if (!call.error_message.empty()) s << " (" << call.error_message << ")";
  s << "; " << detail::cvode_advice(flag, max_num_steps);
  throw SolverError(s.str(), name, tcur);
}

void check_setup(int flag, const char* what, const Call& call) {
  if (flag == CV_SUCCESS) return;
  std::ostringstream s;
  s << "CVODE (" << call.method << ") setup failed in " << what << " with "
    << detail::cvode_flag_name(flag);
  if (!call.error_message.empty()) s << " (" << call.error_message << ")";
  throw SolverError(s.str(), detail::cvode_flag_name(flag), 0.0);
}

[[noreturn]] void too_much_work(const Call& call, double t, long max_num_steps,
                                const char* counted) {
  std::ostringstream s;
  s << "CVODE (" << call.method << ") failed with CV_TOO_MUCH_WORK at t = " << t
    << " s (more than max_num_steps " << counted << "); "
    << detail::cvode_advice(CV_TOO_MUCH_WORK, max_num_steps);
  throw SolverError(s.str(), "CV_TOO_MUCH_WORK", t);
}

// The validated settings of a run: the rtol and atol CVODE gets, the output grid.
struct CvodePlan {
  double rtol = 0.0;
  Eigen::VectorXd atol;
  bool every_step = true;
  double odt = 0.0;
  long n_out = 0;
  std::string method;
};

Eigen::VectorXd checked_default_atol(const ContactSystem& system, double rtol) {
  Eigen::VectorXd atol = system.default_atol(rtol);
  check::size("atol", atol.size(), system.state_size(), "state_size() of the model");
  for (Eigen::Index i = 0; i < atol.size(); ++i) {
    if (!(std::isfinite(atol[i]) && atol[i] > 0.0)) {
      std::ostringstream s;
      s << "the default absolute tolerance of state " << i << " is " << atol[i]
        << " (not finite and positive): the model's physical scales overflow or vanish in "
        << "double precision (a parameter far outside its range, e.g. a tiny mass); check "
        << "the model, or pass atol (one finite positive value per state)";
      check::fail("atol", s.str());
    }
  }
  return atol;
}

CvodePlan cvode_plan(const ContactSystem& system, double t_end, const CvodeSettings& o) {
  CvodePlan plan;
  double rtol = o.rtol;  // the rtol CVODE gets (see default_cvode_rtol)
  check::finite("rtol", rtol);
  if (!(rtol >= 1e-14 && rtol < 1.0)) {
    std::ostringstream s;
    s << "must be in [1e-14, 1), got " << rtol;
    check::fail("rtol", s.str());
  }
  const Eigen::Index n = system.state_size();
  if (o.atol) {
    plan.atol = *o.atol;
    check::size("atol", plan.atol.size(), n, "state_size() of the model");
    check::finite("atol", plan.atol);
    for (Eigen::Index i = 0; i < n; ++i) {
      if (!(plan.atol[i] > 0.0)) {
        std::ostringstream s;
        s << "must be positive, got " << plan.atol[i] << " at index " << i;
        check::fail("atol", s.str());
      }
    }
  } else {
    rtol = default_cvode_rtol(rtol, o.variant);
    plan.atol = checked_default_atol(system, rtol);
  }
  plan.rtol = rtol;
  if (o.max_num_steps < 1)
    check::fail("max_num_steps", "must be >= 1, got " + std::to_string(o.max_num_steps));
  const bool adams = o.variant == CvodeVariant::adams;
  const int order_cap = adams ? 12 : 5;
  if (o.max_order < 0 || o.max_order > order_cap) {
    check::fail("max_order", "must be 0 (CVODE default) or 1.." + std::to_string(order_cap) +
                                 (adams ? " for Adams" : " for BDF") + ", got " +
                                 std::to_string(o.max_order));
  }
  plan.every_step = !o.output_dt.has_value();
  if (!plan.every_step) {
    plan.odt = *o.output_dt;
    check::positive("output_dt", plan.odt);
    if (plan.odt > t_end) {
      std::ostringstream s;
      s << "must be <= t_end (" << t_end << " s), got " << plan.odt << " s";
      check::fail("output_dt", s.str());
    }
    plan.n_out = static_cast<long>(std::floor(t_end / plan.odt * (1.0 + 1e-12) + 1e-9));
    detail::check_output_size(static_cast<double>(plan.n_out) + 1.0, false, t_end,
                              system.contact_count());
  }
  plan.method = adams ? "cvode-adams" : "cvode-bdf";
  return plan;
}

// One CVODE integration: its SUNDIALS objects (set up by the constructor) and its loop.
class CvodeRun {
 public:
  CvodeRun(const ContactSystem& system, double t_end, const Eigen::VectorXd& x0,
           const CvodeSettings& o, CvodePlan plan);
  Trajectory run();

 private:
  void set_up_linear_solver();
  void record_step(double t);
  void record_output(double t);
  void handle_root(double t);
  void restart(double t0);
  double out_time(long k) const {
    const double t = static_cast<double>(k) * plan_.odt;
    return std::abs(t - t_end_) <= 1e-9 * plan_.odt ? t_end_ : t;
  }
  const double* state() { return call_.full_out(yd_); }

  const ContactSystem& system_;
  const double t_end_;
  const Eigen::VectorXd x0_;
  const CvodeSettings& o_;
  const CvodePlan plan_;
  const Eigen::Index n_, p_;
  std::unique_ptr<ContactSystem::Run> system_run_;
  detail::InterruptPoller poller_;
  Call call_;
  ContextPtr ctx_;
  VectorPtr y_, abstol_;
  CvodePtr mem_;
  MatrixPtr A_;
  SolverPtr LS_;
  std::unique_ptr<detail::StructuredNewton> newton_;
  double* yd_ = nullptr;
  void* cv_ = nullptr;
  // The loop.
  detail::Recorder rec_;
  std::vector<detail::ContactTracker> trackers_;
  std::vector<ContactSample> samples_;
  std::vector<double> peak_f_, peak_t_;  // from located extrema
  std::vector<double> stops_;
  std::size_t ib_ = 0;
  double seg_end_ = 0.0;
  bool fresh_ = true;             // no step taken since (re)initialisation
  long calls_since_progress_ = 0; // CVode calls since the last output, step or stop
  long steps_since_stop_ = 0;     // every-step mode: steps since the last stop
  SolverStats stats_;
};

CvodeRun::CvodeRun(const ContactSystem& system, double t_end, const Eigen::VectorXd& x0,
                   const CvodeSettings& o, CvodePlan plan)
    : system_(system), t_end_(t_end), x0_(x0), o_(o), plan_(std::move(plan)),
      n_(system.state_size()), p_(system.contact_count()), system_run_(system.start_run()),
      poller_(o, "CVODE (" + plan_.method + ")"), rec_(p_),
      trackers_(static_cast<std::size_t>(p_)), samples_(static_cast<std::size_t>(p_)),
      peak_f_(static_cast<std::size_t>(p_), -1.0), peak_t_(static_cast<std::size_t>(p_), 0.0) {
  call_.run = system_run_.get();
  call_.p = p_;
  call_.rates = system.has_compression_rates();
  call_.method = plan_.method;
  if (poller_.active()) call_.poller = &poller_;
  ctx_.reset(detail::sundials::create_context());
  if (!ctx_) throw SolverError("CVODE: SUNContext_Create failed", "SUNContext_Create", 0.0);
#if SUNDIALS_VERSION_MAJOR >= 7
  SUNContext_ClearErrHandlers(ctx_.get());
  SUNContext_PushErrHandler(ctx_.get(), error_handler, &call_);
#endif
  y_.reset(N_VNew_Serial(static_cast<sunindextype>(n_), ctx_.get()));
  abstol_.reset(N_VNew_Serial(static_cast<sunindextype>(n_), ctx_.get()));
  if (!y_ || !abstol_) throw SolverError("CVODE: N_VNew_Serial failed", "N_VNew_Serial", 0.0);
  if (o.library_vector_ops) detail::use_library_vector_ops(y_.get());  // before CVodeInit
  yd_ = N_VGetArrayPointer(y_.get());
  for (Eigen::Index i = 0; i < n_; ++i) {
    yd_[i] = 0.0;  // the deviation from x0
    N_VGetArrayPointer(abstol_.get())[i] = plan_.atol[i];
  }
  call_.x0 = x0_.data();
  call_.cb.assign(static_cast<std::size_t>(n_), 0.0);
  call_.out.assign(static_cast<std::size_t>(n_), 0.0);

  const bool adams = o.variant == CvodeVariant::adams;
  mem_.reset(CVodeCreate(adams ? CV_ADAMS : CV_BDF, ctx_.get()));
  if (!mem_) throw SolverError("CVODE: CVodeCreate failed", "CVodeCreate", 0.0);
  cv_ = mem_.get();
#if SUNDIALS_VERSION_MAJOR < 7
  check_setup(CVodeSetErrHandlerFn(cv_, error_handler, &call_), "CVodeSetErrHandlerFn", call_);
#endif
  check_setup(CVodeInit(cv_, rhs_fn, 0.0, y_.get()), "CVodeInit", call_);
  check_setup(CVodeSetUserData(cv_, &call_), "CVodeSetUserData", call_);
  check_setup(CVodeSVtolerances(cv_, plan_.rtol, abstol_.get()), "CVodeSVtolerances", call_);
  set_up_linear_solver();
  check_setup(CVodeSetMaxNumSteps(cv_, o.max_num_steps), "CVodeSetMaxNumSteps", call_);
  if (o.max_order > 0) check_setup(CVodeSetMaxOrd(cv_, o.max_order), "CVodeSetMaxOrd", call_);
  const int n_roots = static_cast<int>(call_.rates ? 2 * p_ : p_);
  check_setup(CVodeRootInit(cv_, n_roots, root_fn), "CVodeRootInit", call_);
  stops_ = system.cvode_stop_times(t_end);
  seg_end_ = stops_.empty() ? t_end : stops_[0];
  check_setup(CVodeSetStopTime(cv_, seg_end_), "CVodeSetStopTime", call_);
}

void CvodeRun::set_up_linear_solver() {
  const NewtonStructure structure = o_.structured_linear_solver ? system_.newton_structure()
                                                                : NewtonStructure{};
  if (structure.kind != NewtonStructure::Kind::dense) {
    newton_ = std::make_unique<detail::StructuredNewton>(structure, n_);
    newton_->cvode = cv_;
    A_.reset(detail::make_contact_matrix(ctx_.get(),
                                         static_cast<std::size_t>(structure.data_size())));
    LS_.reset(detail::make_structured_solver(ctx_.get(), newton_.get()));
  } else {
    A_.reset(SUNDenseMatrix(static_cast<sunindextype>(n_), static_cast<sunindextype>(n_),
                            ctx_.get()));
    if (o_.eigen_dense_lu) {
      LS_.reset(detail::make_eigen_dense_solver(ctx_.get(), static_cast<long>(n_)));
    } else if (A_) {
      LS_.reset(SUNLinSol_Dense(y_.get(), A_.get(), ctx_.get()));
    }
  }
  if (!A_) throw SolverError("CVODE: creating the Jacobian matrix failed", "SUNMatNew", 0.0);
  if (!LS_) throw SolverError("CVODE: creating the linear solver failed", "SUNLinSolNew", 0.0);
  check_setup(CVodeSetLinearSolver(cv_, LS_.get(), A_.get()), "CVodeSetLinearSolver", call_);
  check_setup(CVodeSetJacFn(cv_, newton_ ? newton_jac_fn : dense_jac_fn), "CVodeSetJacFn",
              call_);
}

// Every-step mode: a root or stop can coincide with the previous sample (e.g. the
// extremum of delta at a breakpoint); keep the time axis strictly increasing.
void CvodeRun::record_step(double tr) {
  if (rec_.size() > 0 && !(tr > rec_.last_time())) return;
  const std::size_t max_samples =
      static_cast<std::size_t>(kMaxOutputBytes / (kBytesPerSample * static_cast<double>(p_)));
  if (rec_.size() >= max_samples) {
    std::ostringstream s;
    s << "CVODE (" << plan_.method << ") stopped at t = " << tr << " s: recording every "
      << "internal step has reached " << rec_.size() << " samples x " << kBytesPerSample
      << " bytes";
    if (p_ > 1) s << " x " << p_ << " contacts";
    s << ", the " << kMaxOutputBytes << "-byte (2 GB) bound on recorded output; set output_dt";
    throw SolverError(s.str(), "OUTPUT_TOO_LARGE", tr);
  }
  record_output(tr);
}

void CvodeRun::record_output(double t) {
  const double* s = state();
  for (Eigen::Index k = 0; k < p_; ++k)
    samples_[static_cast<std::size_t>(k)] = system_run_->sample(k, t, s);
  rec_.record(t, samples_.data());
}

void CvodeRun::restart(double t0) {
  detail::add_cvode_segment_stats(cv_, stats_);
  const int f = CVodeReInit(cv_, t0, y_.get());
  if (f != CV_SUCCESS) fail(f, cv_, call_, t0, o_.max_num_steps);
  const int g = CVodeSetStopTime(cv_, seg_end_);
  if (g != CV_SUCCESS) fail(g, cv_, call_, t0, o_.max_num_steps);
  fresh_ = true;
  steps_since_stop_ = 0;
}

// A root return at t: force extrema (peaks) and contact losses/regains (restart).
void CvodeRun::handle_root(double t) {
  std::vector<int> found(static_cast<std::size_t>(call_.rates ? 2 * p_ : p_), 0);
  if (CVodeGetRootInfo(cv_, found.data()) != CV_SUCCESS) std::fill(found.begin(), found.end(), 0);
  const double* s = state();
  const bool unflagged = std::all_of(found.begin(), found.end(), [](int f) { return f == 0; });
  if (call_.rates) {
    for (Eigen::Index k = 0; k < p_; ++k) {
      if (found[static_cast<std::size_t>(p_ + k)] == 0) continue;
      ++stats_.force_extrema;
      const double f = system_run_->sample(k, t, s).force;
      const std::size_t kk = static_cast<std::size_t>(k);
      if (f > peak_f_[kk]) {
        peak_f_[kk] = f;
        peak_t_[kk] = t;
      }
    }
  }
  if (plan_.every_step) record_step(t);
  bool changed_any = false;
  for (Eigen::Index k = 0; k < p_; ++k) {
    const std::size_t kk = static_cast<std::size_t>(k);
    // CVODE can return a root without flagging a component (when its sign test
    // underflows); treat that as a root of delta too if delta is ~0 there.
    const double delta0 = system_.contact_info(k).law.static_compression(
        system_.contact_info(k).load);
    if (!(found[kk] != 0 ||
          (unflagged && std::abs(system_run_->compression(k, t, s)) <= 1e-9 * delta0)))
      continue;
    // A root of delta: the solution is only C1 here, so CVODE is restarted. With rates
    // the direction is taken from d delta / dt at the root, not from CVODE's flag: delta
    // is noise (~1e-17 m) within a few ulps of t around the root and the flag can come
    // out reversed there. A root that does not change the contact state (a repeat of the
    // one just handled) is ignored.
    bool changed = false;
    if (call_.rates) {
      const double rate = system_run_->compression_rate(k, t, s);
      changed = rate > 0.0 ? trackers_[kk].regain(t) : rate < 0.0 && trackers_[kk].loss(t);
    } else if (found[kk] != 0) {
      changed = found[kk] > 0 ? trackers_[kk].regain(t) : trackers_[kk].loss(t);
    }
    if (changed) {
      ++stats_.root_events;
      changed_any = true;
    }
  }
  if (changed_any) restart(t);
}

Trajectory CvodeRun::run() {
  Trajectory out;
  stats_.method = plan_.method;
  stats_.cvode_rtol = plan_.rtol;
  if (!plan_.every_step) rec_.reserve(static_cast<std::size_t>(plan_.n_out) + 1);
  const double close_tol = 1e-12 * t_end_;
  double t = 0.0;
  long k = 1;  // next output index
  const detail::WallClock clock;
  {
    const double* s = state();
    for (Eigen::Index c = 0; c < p_; ++c)
      trackers_[static_cast<std::size_t>(c)].start(0.0, system_run_->compression(c, 0.0, s));
  }
  record_output(0.0);
  while (true) {
    const bool outputs_left = !plan_.every_step && k <= plan_.n_out;
    const double tout = outputs_left ? std::min(out_time(k), seg_end_) : seg_end_;
    double tret = t;
    int flag = CV_SUCCESS;
    if (fresh_ && tout - t <= close_tol) {
      tret = tout;  // already there (within 1e-12 t_end): no step needed
      flag = (tout == seg_end_) ? CV_TSTOP_RETURN : CV_SUCCESS;
    } else {
      if (++calls_since_progress_ > o_.max_num_steps)
        too_much_work(call_, t, o_.max_num_steps,
                      "CVODE calls (root returns) since the last output, step or stop");
      flag = CVode(cv_, tout, y_.get(), &tret, plan_.every_step ? CV_ONE_STEP : CV_NORMAL);
      if (flag < 0) fail(flag, cv_, call_, t, o_.max_num_steps);
      fresh_ = false;
      poller_.tick(tret);
    }
    t = tret;

    if (flag == CV_ROOT_RETURN) {
      handle_root(t);
      continue;
    }
    if (flag != CV_ROOT_RETURN) calls_since_progress_ = 0;  // an output, a step or a stop
    if (flag == CV_TSTOP_RETURN || std::abs(t - seg_end_) <= close_tol) {
      t = seg_end_;
      if (plan_.every_step) {
        record_step(t);
      } else if (k <= plan_.n_out && std::abs(out_time(k) - seg_end_) <= close_tol) {
        record_output(out_time(k));
        ++k;
      }
      if (seg_end_ >= t_end_) break;
      ++stats_.breakpoint_stops;
      ++ib_;
      seg_end_ = ib_ < stops_.size() ? stops_[ib_] : t_end_;
      restart(t);
      continue;
    }
    // CV_SUCCESS: an output time (CV_NORMAL) or one internal step (CV_ONE_STEP).
    if (plan_.every_step) {
      record_step(t);
      if (++steps_since_stop_ > o_.max_num_steps)
        too_much_work(call_, t, o_.max_num_steps, "internal steps since the last stop");
    } else if (outputs_left) {
      record_output(out_time(k));
      ++k;
    }
  }
  detail::add_cvode_segment_stats(cv_, stats_);
  for (detail::ContactTracker& tr : trackers_) tr.finish(t_end_);
  stats_.wall_time = clock.seconds();

  rec_.fill(out, /*refine_peak=*/!call_.rates);
  for (Eigen::Index c = 0; c < p_; ++c) {
    const std::size_t kk = static_cast<std::size_t>(c);
    if (peak_f_[kk] > out.peak_force[c]) {
      out.peak_force[c] = peak_f_[kk];
      out.peak_time[c] = peak_t_[kk];
    }
    out.contact_loss_intervals.push_back(trackers_[kk].take());
  }
  out.stats = stats_;
  return out;
}

}  // namespace

Trajectory integrate_cvode(const ContactSystem& system, double t_end, const Eigen::VectorXd& x0,
                           const CvodeSettings& settings) {
  check::positive("t_end", t_end);
  system.check_run(t_end);
  CvodePlan plan = cvode_plan(system, t_end, settings);
  check::size("initial_condition", x0.size(), system.state_size(), "state_size() of the model");
  check::finite("initial_condition", x0);
  CvodeRun run(system, t_end, x0, settings, std::move(plan));
  return run.run();
}

}  // namespace modalcpp
