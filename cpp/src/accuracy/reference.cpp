// accuracy references: model fingerprint, self-checked CVODE / RK4 reference runs,
// wrapping a user's result, and the argument checks shared by the studies.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "accuracy/internal.hpp"
#include "modalcpp/accuracy.hpp"
#include "modalcpp/core/errors.hpp"
#include "modalcpp/core/validation.hpp"

namespace modalcpp::accuracy {

namespace {

// 64-bit FNV-1a.
class Fnv1a {
 public:
  void bytes(const void* p, std::size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) {
      h_ ^= c[i];
      h_ *= 1099511628211ULL;
    }
  }
  void integer(long long v) { bytes(&v, sizeof v); }
  void real(double v) {
    if (v == 0.0) v = 0.0;  // -0 and +0 alike
    if (std::isnan(v)) v = std::numeric_limits<double>::quiet_NaN();
    std::uint64_t u = 0;
    std::memcpy(&u, &v, sizeof u);
    bytes(&u, sizeof u);
  }
  void matrix(const Eigen::Ref<const Eigen::MatrixXd>& m) {
    integer(static_cast<long long>(m.rows()));
    integer(static_cast<long long>(m.cols()));
    for (Eigen::Index j = 0; j < m.cols(); ++j)
      for (Eigen::Index i = 0; i < m.rows(); ++i) real(m(i, j));
  }
  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 14695981039346656037ULL;
};

std::string hex(std::uint64_t v) {
  std::ostringstream s;
  s << "0x" << std::hex << std::setw(16) << std::setfill('0') << v;
  return s.str();
}

const char* ic_name(InitialCondition ic) {
  switch (ic) {
    case InitialCondition::paper_transform: return "paper_transform";
    case InitialCondition::rigid_only: return "rigid_only";
    case InitialCondition::zero_modal: break;
  }
  return "zero_modal";
}

// Output grid k * output_dt <= t_end, exactly as simulate_cvode builds it.
Eigen::VectorXd grid_times(double t_end, double odt) {
  const long n_out = static_cast<long>(std::floor(t_end / odt * (1.0 + 1e-12) + 1e-9));
  Eigen::VectorXd t(n_out + 1);
  for (long k = 0; k <= n_out; ++k) {
    const double tk = static_cast<double>(k) * odt;
    t[k] = std::abs(tk - t_end) <= 1e-9 * odt ? t_end : tk;
  }
  return t;
}

// Covers [0, t_end] up to one of its own sample intervals at the end.
void check_span(const std::string& who, const Eigen::VectorXd& t, double t_end) {
  const Eigen::Index n = t.size();
  double max_h = 0.0;
  for (Eigen::Index i = 1; i < n; ++i) max_h = std::max(max_h, t[i] - t[i - 1]);
  const double tol = 1e-12 * t_end;
  if (std::abs(t[0]) > tol || t[n - 1] > t_end + tol || t[n - 1] < t_end - max_h - tol) {
    std::ostringstream s;
    s << "covers [" << t[0] << ", " << t[n - 1] << "] s but the study window is [0, " << t_end
      << "] s; compute it over the same window (same t_end)";
    check::fail(who, s.str());
  }
}

[[noreturn]] void rethrow_reference(const SolverError& e, const std::string& what) {
  throw SolverError("reference (" + what + ") failed: " + e.what() +
                        "; choose another reference (ReferenceOptions: method, rtol, dt)",
                    e.flag(), e.time());
}

ImpactResult on_grid(const ImpactResult& every, const Eigen::VectorXd& grid, const char* what) {
  std::optional<ImpactResult> r = detail::restrict_to_times(every, grid);
  if (!r) {
    throw std::logic_error(std::string("modalcpp::accuracy: the ") + what +
                           " run does not sample the output grid (internal error)");
  }
  return std::move(*r);
}

bool is_multiple(double odt, double dt) {
  const double q = odt / dt;
  const double m = std::round(q);
  return m >= 1.0 && std::abs(q - m) <= 1e-13 * q;
}

// The reference's result, its self-estimated error (against the check run) and its cost.
void finish_reference(ReferenceRun& ref, ImpactResult main_run, const ImpactResult& check_run,
                      std::string description) {
  ref.result = std::move(main_run);
  ref.description = std::move(description);
  const Comparison c = compare(ref.result, check_run);
  ref.estimated_peak_force_error = c.peak_force_relative;
  ref.estimated_max_force_error = c.force.max_rel;
  ref.rhs_evaluations = ref.result.stats.rhs_evaluations + check_run.stats.rhs_evaluations;
  ref.wall_time = ref.result.stats.wall_time + check_run.stats.wall_time;
}

}  // namespace

std::uint64_t model_fingerprint(const ImpactModel& model) {
  Fnv1a h;
  h.bytes("modalcpp.ImpactModel.v1", 23);
  const ModalWheel& w = model.wheel();
  h.matrix(w.omega());
  h.matrix(w.contact_shapes());
  h.matrix(w.damping());
  if (!w.load_at_contact()) h.matrix(w.load_shapes());  // older fingerprints unchanged
  const TrackStateSpace& tr = model.track();
  h.matrix(tr.A);
  h.matrix(tr.B);
  h.matrix(tr.C);
  if (const ModalTrack* mt = model.modal_track()) {  // older fingerprints unchanged
    h.bytes("modal_track", 11);
    h.matrix(mt->omega());
    h.matrix(mt->damping());
    h.matrix(mt->rail_shapes());
    h.real(mt->element_length());
    h.real(mt->shear_parameter());
    h.real(mt->excitation_origin());
    h.real(mt->end_margin());
    if (const auto& rail = mt->rail()) {  // the element-interior corrections (issue 25)
      h.bytes("rail", 4);
      for (double v : {rail->youngs_modulus, rail->shear_modulus, rail->density, rail->area,
                       rail->second_moment, rail->shear_coefficient})
        h.real(v);
    }
  }
  h.real(model.contact().c_h());
  h.real(model.load());
  h.real(model.speed());
  h.real(model.start());
  const Excitation& ex = model.excitation();
  h.integer(ex.is_level() ? 1 : 0);
  if (!ex.is_level()) {
    const std::vector<double> bps = ex.breakpoints();
    h.integer(static_cast<long long>(bps.size()));
    for (double x : bps) h.real(x);
    auto sample = [&](double x) {
      h.real(ex.r(x));
      h.real(ex.slope(x));
    };
    for (int k = 0; k < 64; ++k) sample(model.start() - 1.0 + 4.0 * k / 63.0);
    // At most 256 breakpoints (evenly strided) are probed on either side.
    const std::size_t stride = std::max<std::size_t>(1, bps.size() / 256);
    for (std::size_t i = 0; i < bps.size(); i += stride) {
      sample(bps[i] - 1e-4);
      sample(bps[i] + 1e-4);
    }
  }
  return h.value();
}

namespace detail {

ReferenceRun make_reference(const ImpactModel& model, double t_end, double output_dt,
                            const ReferenceOptions& options, InitialCondition ic,
                            double auto_rk4_dt) {
  check::positive("t_end", t_end);
  check::positive("output_dt", output_dt);
  if (output_dt > t_end * (1.0 + 1e-12)) {
    std::ostringstream s;
    s << "must be <= t_end (" << t_end << " s), got " << output_dt << " s";
    check::fail("output_dt", s.str());
  }
  const Eigen::VectorXd grid = grid_times(t_end, output_dt);
  ReferenceRun ref;
  ref.model_fingerprint = model_fingerprint(model);
  ref.t_end = t_end;
  ref.initial_condition = ic;

  if (options.method == ReferenceMethod::cvode_bdf) {
    check::finite("reference.rtol", options.rtol);
    if (!(options.rtol >= 1e-14 && options.rtol < 1e-1)) {
      check::fail("reference.rtol", "must be in [1e-14, 1e-1), got " + fmt(options.rtol));
    }
    check::finite("reference.check_factor", options.check_factor);
    const double check_rtol = options.rtol * options.check_factor;
    if (!(options.check_factor > 1.0) || !(check_rtol < 1.0)) {
      check::fail("reference.check_factor",
                  "must be > 1 with rtol * check_factor < 1 (the check run's rtol), got " +
                      fmt(options.check_factor));
    }
    if (!std::isfinite(options.atol_scale) || !(options.atol_scale > 0.0)) {
      check::fail("reference.atol_scale", "must be positive and finite, got " +
                                              fmt(options.atol_scale));
    }
    if (options.max_num_steps < 1) {
      check::fail("reference.max_num_steps",
                  "must be >= 1, got " + std::to_string(options.max_num_steps));
    }
    CvodeOptions o;
    o.variant = CvodeVariant::bdf;
    o.output_dt = output_dt;
    o.max_num_steps = options.max_num_steps;
    o.initial_condition = ic;
    const std::string atol_note =
        options.atol_scale != 1.0 ? " atol=default*" + fmt(options.atol_scale) : "";
    const std::string what = "cvode-bdf rtol=" + fmt(options.rtol) + atol_note;
    const std::string what_check = "cvode-bdf rtol=" + fmt(check_rtol) + atol_note;
    ImpactResult main_run, check_run;
    const bool scaled = options.atol_scale != 1.0;
    try {
      o.rtol = options.rtol;
      if (scaled) o.atol = model.default_atol(o.rtol) * options.atol_scale;
      main_run = model.simulate_cvode(t_end, o);
    } catch (const SolverError& e) {
      rethrow_reference(e, what);
    }
    try {
      o.rtol = check_rtol;
      if (scaled) o.atol = model.default_atol(o.rtol) * options.atol_scale;
      check_run = model.simulate_cvode(t_end, o);
    } catch (const SolverError& e) {
      rethrow_reference(e, what_check + ", the check run");
    }
    finish_reference(ref, std::move(main_run), check_run,
                     what + " (checked at rtol=" + fmt(check_rtol) + ")");
    return ref;
  }

  // RK4 at dt, checked at 2 dt; both must land on the output grid.
  double dt = options.dt;
  if (dt == 0.0) {
    check::positive("auto_rk4_dt", auto_rk4_dt);
    // An even number of steps per output interval, so that 2 dt divides it too.
    const double m = std::max(1.0, std::ceil(output_dt / (2.0 * auto_rk4_dt) * (1.0 - 1e-12)));
    dt = output_dt / (2.0 * m);
  } else {
    check::positive("reference.dt", dt);
    if (!is_multiple(output_dt, 2.0 * dt)) {
      std::ostringstream s;
      s << "the output grid (output_dt = " << output_dt
        << " s) must be an integer multiple of 2 dt (the check run), got dt = " << dt
        << " s (output_dt / dt = " << output_dt / dt << ")";
      check::fail("reference.dt", s.str());
    }
  }
  if (2.0 * dt > t_end) {
    std::ostringstream s;
    s << "2 dt (the check run's step) must be <= t_end (" << t_end << " s), got dt = " << dt
      << " s";
    check::fail("reference.dt", s.str());
  }
  Rk4Options o;
  o.split_at_breakpoints = true;
  // The stage-by-stage textbook form: independent of the fast factored path the study
  // runs use, and with less round-off accumulation over the many small steps.
  o.factored_step = false;
  o.initial_condition = ic;
  const std::string what = "rk4 dt=" + fmt(dt) + " s";
  ImpactResult main_run, check_run;
  try {
    o.dt = dt;
    main_run = on_grid(model.simulate_rk4(t_end, o), grid, "reference");
    o.dt = 2.0 * dt;
    check_run = on_grid(model.simulate_rk4(t_end, o), grid, "reference check");
  } catch (const SolverError& e) {
    rethrow_reference(e, what);
  }
  if (!all_finite(main_run) || !all_finite(check_run)) {
    throw SolverError("reference (" + what +
                          ") diverged (non-finite state): RK4 is unstable at this step; "
                          "choose a smaller ReferenceOptions::dt",
                      "non-finite", t_end);
  }
  finish_reference(ref, std::move(main_run), check_run,
                   what + " (checked at dt=" + fmt(2.0 * dt) + " s)");
  return ref;
}

void check_reference(const ReferenceRun& reference, const ImpactModel& model, double t_end,
                     InitialCondition ic) {
  const std::uint64_t fp = model_fingerprint(model);
  if (reference.model_fingerprint != fp) {
    check::fail("reference",
                "computed from a different model (fingerprint " +
                    hex(reference.model_fingerprint) + ", this model's is " + hex(fp) +
                    "); compute it from this model with make_reference or as_reference");
  }
  if (!(std::abs(reference.t_end - t_end) <= 1e-12 * t_end)) {
    std::ostringstream s;
    s << "computed up to t_end = " << reference.t_end << " s but the study runs to " << t_end
      << " s; use the same t_end";
    check::fail("reference", s.str());
  }
  if (reference.initial_condition != ic) {
    check::fail("reference", std::string("computed with initial condition ") +
                                 ic_name(reference.initial_condition) +
                                 " but the study's runs use " + ic_name(ic) +
                                 "; use the same initial condition");
  }
  check_result("reference", reference.result);
  check_span("reference", reference.result.time, t_end);
}

void check_dts(const std::vector<double>& dts, double t_end) {
  if (dts.empty()) {
    check::fail("dts", "is empty; pass RK4 steps in s, coarsest first, e.g. {8e-6, 4e-6, 2e-6, 1e-6}");
  }
  for (std::size_t i = 0; i < dts.size(); ++i) {
    const double dt = dts[i];
    std::ostringstream s;
    if (!std::isfinite(dt) || !(dt > 0.0)) {
      s << "dts[" << i << "] = " << dt << " must be positive and finite";
      check::fail("dts", s.str());
    }
    if (dt > t_end) {
      s << "dts[" << i << "] = " << dt << " s exceeds t_end = " << t_end << " s";
      check::fail("dts", s.str());
    }
    if (i > 0 && !(dt < dts[i - 1])) {
      s << "must be strictly decreasing (coarsest first); dts[" << i << "] = " << dt
        << " s is not below dts[" << i - 1 << "] = " << dts[i - 1] << " s";
      check::fail("dts", s.str());
    }
  }
}

std::vector<double> checked_rtols(std::vector<double> rtols, bool allow_empty) {
  if (rtols.empty() && !allow_empty) {
    check::fail("rtols",
                "is empty; pass CVODE relative tolerances, e.g. {1e-5, 1e-6, 1e-7, 1e-8}");
  }
  for (std::size_t i = 0; i < rtols.size(); ++i) {
    if (!(rtols[i] >= 1e-14 && rtols[i] < 1e-1)) {
      std::ostringstream s;
      s << "rtols[" << i << "] = " << rtols[i] << " is outside [1e-14, 1e-1)";
      check::fail("rtols", s.str());
    }
  }
  std::sort(rtols.begin(), rtols.end(), [](double a, double b) { return a > b; });
  for (std::size_t i = 1; i < rtols.size(); ++i) {
    if (rtols[i] == rtols[i - 1]) check::fail("rtols", "contains " + fmt(rtols[i]) + " twice");
  }
  return rtols;
}

void check_output_dt(const std::string& name, double output_dt, const std::vector<double>& dts,
                     double t_end, bool defaulted) {
  check::positive(name, output_dt);
  if (output_dt > t_end * (1.0 + 1e-12)) {
    std::ostringstream s;
    s << "must be <= t_end (" << t_end << " s), got " << output_dt << " s";
    check::fail(name, s.str());
  }
  for (std::size_t i = 0; i < dts.size(); ++i) {
    if (is_multiple(output_dt, dts[i])) continue;
    std::ostringstream s;
    if (defaulted) {
      s << "the common output grid (output_dt = the coarsest dt = " << output_dt
        << " s) must be an integer multiple of every dt, but output_dt / dts[" << i
        << "] = " << std::setprecision(15) << output_dt / dts[i]
        << "; choose dts that divide the coarsest one (e.g. successive halvings) or set "
           "options.output_dt";
      check::fail("dts", s.str());
    }
    s << "must be an integer multiple (to 1e-13) of every dt (RK4 is compared at its step "
         "times), but output_dt / dts["
      << i << "] = " << std::setprecision(15) << output_dt / dts[i];
    check::fail(name, s.str());
  }
}

}  // namespace detail

ReferenceRun make_reference(const ImpactModel& model, double t_end, double output_dt,
                            const ReferenceOptions& options, InitialCondition initial_condition) {
  return detail::make_reference(model, t_end, output_dt, options, initial_condition,
                                detail::kReferenceRk4Dt);
}

ReferenceRun as_reference(const ImpactModel& model, double t_end, ImpactResult result,
                          InitialCondition initial_condition, std::string description) {
  check::positive("t_end", t_end);
  detail::check_result("result", result);
  check_span("result", result.time, t_end);
  ReferenceRun ref;
  ref.model_fingerprint = model_fingerprint(model);
  ref.t_end = t_end;
  ref.initial_condition = initial_condition;
  ref.description = std::move(description);
  ref.rhs_evaluations = result.stats.rhs_evaluations;
  ref.wall_time = result.stats.wall_time;
  ref.result = std::move(result);
  return ref;
}

}  // namespace modalcpp::accuracy
