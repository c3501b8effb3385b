#pragma once
// The paper's Example 3: a modal wheel on a track through a Hertzian contact, excited
// by the relative displacement r(start + V t) (relative-displacement excitation model).
//
// State vector (size 2 n_w + n_t): [y (n_w wheel modal displacements), ydot (n_w),
// s (n_t track states)]. With x_w = phi . y, x_r = C s, delta = x_w - x_r - r:
//   y'' = -2 zeta omega y' - omega^2 y + phi (W - f_c(delta)),  s' = A s + B f_c(delta).
// Displacements are positive DOWN (shared/reference/wheel-rail.md).
//
// Initial state (InitialCondition::paper_transform, the default): static equilibrium
// under W on the excitation at t = 0 ("quiet start"): f_c = W, delta0 = (W/c_h)^(2/3),
// s0 = track static state under W, x_w0 = C s0 + r(start) + delta0, wheel modal
// displacements y0 = wheel.rigid_displacement_modal(x_w0) (the paper's P^T M X0 of the
// rigid displacement: flexible modes zero), wheel modal velocities
// rigid_displacement_modal(V r'(start)) (the wheel follows the excitation slope), track
// velocities zero. On a level rail this state is an exact equilibrium.
// When the load acts away from the contact point (ModalWheel::load_shapes() != phi, an FE
// wheel loaded at the hub), the wheel is also statically deformed: y0 =
// wheel.quiet_start_modal(x_w0, W), the P^T M transform of the static deformation plus
// the rigid displacement, again an exact equilibrium.
//
// A moving modal track (track.as_modal() != null, e.g. DiscreteSupportTrack::modal_track):
// the model keeps a shared immutable copy; the track states are [q (m), qd (m)] of its m
// modes and the contact point moves along the rail, x_c(t) = excitation_origin() + start
// + V t (rail coordinate, m):
//   q'' = -2 zeta omega q' - omega^2 q + phi(x_c(t)) f_c,  x_r = phi(x_c(t)) . q,
// phi(x) the rail's mode shapes at x (ModalTrack::shapes_at). The quiet start uses the
// static modal state under W at x_c(0) (ModalTrack::static_state_at, the P^T M transform
// of the FE static deflection). track() is then the time-invariant view at the
// excitation origin (state_space_at) and is not what the integrators use.
// Breakpoints include the times the contact point crosses element nodes (the shapes'
// slopes jump there).
//
// Residual flexibility (ModalWheel::has_residual_flexibility(), ModalTrack::
// has_residual_flexibility(); FE-built bodies carry it by default): the static
// flexibility of the modes above the band acts in series with the Hertz spring,
//   u = phi . y + W r_cl - x_r - r  (the free compression, x_r = the track's modal
//       rail displacement),  delta = u - (r_cc + c_r(x_c(t))) f,  f = c_h delta^1.5,
// r_cc, r_cl the wheel's (ModalWheel::residual_flexibility, load_residual_flexibility),
// c_r(x) the track's (ModalTrack::residual_at). Every right-hand side solves this scalar
// equation (HertzContact::series_force: safeguarded Newton, f = 0 for u <= 0), the
// Jacobian uses the series tangent k_H / (1 + k_H c), the RK4 stability limit the
// linearisation with it, and the quiet start includes the residual deflections (the
// rail at x_r + c_r W, the wheel's contact point at phi . y + W (r_cl - r_cc)). Recorded
// wheel and rail displacements are the contact point's, residual parts included, and
// the compression is the Hertz one (delta). Without residual flexibility every formula
// reduces to the one above, bit for bit. Before integrating, [x_c(0), x_c(t_end)] is checked to stay inside
// the rail less the track's end margin (InvalidArgument naming t_end or start).
#include <algorithm>
#include <Eigen/Core>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "modalcpp/contact/hertz_contact.hpp"
#include "modalcpp/excitation/excitation.hpp"
#include "modalcpp/impact/impact_result.hpp"
#include "modalcpp/impact/rk4_stability.hpp"
#include "modalcpp/track/modal_track.hpp"
#include "modalcpp/track/state_space.hpp"
#include "modalcpp/wheel/modal_wheel.hpp"

namespace modalcpp {

enum class CvodeVariant { bdf, adams };

// Recorded output is bounded: a run that would record more than kMaxOutputBytes
// (samples x kBytesPerSample: time, force, wheel and rail displacement, excitation and
// compression, six doubles per sample) is refused before it starts (InvalidArgument
// naming output_dt), or, for CVODE recording every internal step (sample count unknown
// up front), stopped when it gets there (SolverError, flag "OUTPUT_TOO_LARGE").
inline constexpr double kMaxOutputBytes = 2e9;  // 2 GB
inline constexpr double kBytesPerSample = 48.0;

// Interrupting a long run (both integrators): `interrupt`, if set, is called at most
// once every `interrupt_period` seconds of wall time (checked every 256 RK4 steps or
// CVODE right-hand-side evaluations); when it returns true the run stops with
// modalcpp::Interrupted (a SolverError with flag "INTERRUPTED" and the time reached).
// The Python bindings pass one that calls PyErr_CheckSignals, so Ctrl-C stops a run.
struct InterruptOptions {
  std::function<bool()> interrupt;
  double interrupt_period = 0.05;  // s of wall time between polls (0: every check)
};

// paper_transform: the quiet start described above (default).
// zero_modal: all wheel modal displacements and velocities zero (track still at its
//   static state); a deliberately wrong start that shows why the transform matters.
// rigid_only: the paper's simplification for its large FE wheel: only the rigid
//   displacement (flexible modes zero). The same as paper_transform when the load acts
//   at the contact point; with the load at the hub it leaves the static deformation out.
enum class InitialCondition { paper_transform, zero_modal, rigid_only };

struct Rk4Options : InterruptOptions {
  // s, fixed step (0 < dt <= t_end). Step n ends at (n + 1) dt; the last step is
  // shortened to land on t_end exactly.
  double dt = 1e-6;
  // s; default: every step (including the shortened last one, at t_end). Otherwise it
  // must be an integer multiple of dt (within 1e-9 relative; InvalidArgument if not) and
  // samples are taken every output_dt / dt steps, at the step times k output_dt <= t_end
  // (t_end itself only if it lies on that grid), so the grid is exactly uniform.
  std::optional<double> output_dt;
  // A step that would straddle an excitation breakpoint (a kink of r, e.g. the bottom of
  // a dip) is split into two sub-steps meeting at the breakpoint, so RK4 keeps its order
  // there. The output grid is unchanged (sub-step ends are not recorded). false: plain
  // fixed-step RK4 across the kink (as in the paper).
  bool split_at_breakpoints = true;
  // true: regular steps use the factored form of the RK4 step (the same map, evaluated
  // as an affine function of the state and the four stage contact forces; several times
  // faster, equal to round-off). false: every step evaluates the right-hand side stage
  // by stage (the textbook form, kept as the reference). The factored form needs a
  // time-invariant track: with a moving modal track every step is stage by stage
  // (the option is ignored).
  bool factored_step = true;
  InitialCondition initial_condition = InitialCondition::paper_transform;
  // A full initial state (size state_size(), finite) instead of initial_condition, e.g.
  // wheel modal displacements from another transform of an FE static state.
  std::optional<Eigen::VectorXd> initial_state;
  // true: a dt beyond rk4_stability_limit() is refused (InvalidArgument naming dt, the
  // limit and the mode that sets it). false: the run is attempted anyway (to study the
  // instability); the divergence guard below still stops it.
  // Divergence guard (always on): a non-finite compression or state, a contact force
  // beyond kDivergenceLoadFactor times the static load, or a separation beyond
  // kDivergenceLoadFactor times the static compression (wheel modes growing out of
  // contact), stops the run with SolverError (flag "RK4_DIVERGED", "RK4 diverged at t =
  // ... s: ...").
  bool check_stability = true;
};

inline constexpr double kDivergenceLoadFactor = 1000.0;
inline constexpr double kDefaultAtolFactor = 1e-3;  // see ImpactModel::default_atol
// With atol left empty (the defaults), CVODE BDF runs at kBdfDefaultToleranceFactor x
// rtol, with default_atol of that tolerance; Adams runs at rtol. On the seven cases of
// docs/accuracy.md BDF's force-history error at the same tolerances is 2-7 x Adams' (its
// error constants are larger, and the global error of a lightly damped oscillation
// accumulates over the run): 40-63 x rtol at rtol 1e-8 without the factor, <= 12 x with
// it (Adams <= 21 x). The factor never takes CVODE's rtol below kBdfToleranceFloor (nor
// leaves a requested rtol below it changed): there the default absolute tolerances reach
// the error test's noise floor (error-test failures multiply, rtol 1e-9 already takes
// ~10 x the steps of 1e-8). An explicit atol leaves rtol as given.
// SolverStats::cvode_rtol records the rtol CVODE got.
inline constexpr double kBdfDefaultToleranceFactor = 0.25;
inline constexpr double kBdfToleranceFloor = 1e-9;
inline double default_cvode_rtol(double rtol, CvodeVariant variant) {
  if (variant != CvodeVariant::bdf) return rtol;
  return std::max(kBdfDefaultToleranceFactor * rtol, std::min(rtol, kBdfToleranceFloor));
}

struct CvodeOptions : InterruptOptions {
  CvodeVariant variant = CvodeVariant::bdf;
  double rtol = 1e-8;                 // in [1e-14, 1)
  // Absolute tolerance per state (size state_size(), all > 0); empty: derived from the
  // physical scales of each state, see ImpactModel::default_atol.
  std::optional<Eigen::VectorXd> atol;
  // CVODE mxstep: internal steps allowed while advancing to the next output time (with
  // output_dt) or, when recording every step, to the next stop (excitation breakpoint,
  // contact root or t_end). Exceeding it raises SolverError with flag CV_TOO_MUCH_WORK.
  long max_num_steps = 100000;
  // s; default: every internal step (plus breakpoints and located roots). With
  // output_dt the samples are at exact multiples k * output_dt <= t_end.
  std::optional<double> output_dt;
  int max_order = 0;                  // 0: CVODE default (5 BDF, 12 Adams)
  InitialCondition initial_condition = InitialCondition::paper_transform;
  // The Newton matrix I - gamma J is block diagonal (a 2x2 block per wheel mode, and per
  // track mode of a moving modal track, or the fixed-point track's own small block) plus
  // the rank-one contact term, and is solved by block elimination and Sherman-Morrison
  // (true, default) in O(n) per setup and per solve, for every track: CVODE's Jacobian is
  // then a SUNMatrix of the few numbers that define it (the contact stiffness, and for a
  // moving modal track the shapes at the contact point), no n x n matrix.
  // false: a dense LU of I - gamma J (below; kept as the reference).
  bool structured_linear_solver = true;
  // CVODE's vector operations: modalcpp's own serial kernels (true, default; the same
  // floating-point operations in the same order, so the same numbers bit for bit, with
  // less overhead per call) or the SUNDIALS library's serial vector (false; the
  // reference).
  bool library_vector_ops = true;
  // Every other model (a dense Newton matrix): factored by Eigen's partial-pivoting LU
  // (true, default; blocked and vectorised) or by SUNDIALS' dense solver (false; the
  // reference). The two differ in round-off only.
  bool eigen_dense_lu = true;
  // As Rk4Options::initial_state.
  std::optional<Eigen::VectorXd> initial_state;
};

class ImpactModel {
 public:
  /// Ranges of validity (core/ranges.hpp; InvalidArgument naming the argument, its value
  /// and the range): load W in [1, 1e6] N, speed V in (0, 200] m/s, |start| <= 1e6 m.
  /// The parts carry their own ranges (wheel, track, contact, excitation). A moving modal
  /// track must be longer than twice its end margin (InvalidArgument naming track), and
  /// the contact point at t = 0 must lie on its rail (naming start).
  ImpactModel(ModalWheel wheel, const Track& track, HertzContact contact,
              Excitation excitation, double load = 1e5, double speed = 120.0 / 3.6,
              double start = 0.0);

  ImpactResult simulate_rk4(double t_end, const Rk4Options& options = {}) const;
  ImpactResult simulate_cvode(double t_end, const CvodeOptions& options = {}) const;

  // Building blocks (public so that tests and integrator studies can use them).
  Eigen::Index state_size() const;
  Eigen::Index wheel_mode_count() const { return n_w_; }
  Eigen::Index track_state_count() const { return n_t_; }
  Eigen::VectorXd initial_state(InitialCondition ic = InitialCondition::paper_transform) const;
  // `given` if set (checked: size state_size(), finite), else initial_state(ic).
  Eigen::VectorXd initial_state(InitialCondition ic,
                                const std::optional<Eigen::VectorXd>& given) const;
  // The RK4 stability limit of the model linearised about its static state: the
  // eigenvalues of the system matrix of wheel modes, track states (for a moving modal
  // track its modes, with the shapes at the contact point of t = 0) and the linearised
  // Hertz spring k_H = contact.linear_stiffness(load) coupling them (= jacobian(0,
  // initial_state()), the Jacobian at the quiet start), through rk4_stability_limit(J,
  // 2 * wheel_mode_count()). Computed once per model (thread-safe) and shared by copies.
  const Rk4StabilityLimit& rk4_stability_limit() const;
  // Shorthand for initial_state(InitialCondition::zero_modal).
  Eigen::VectorXd initial_state_zero_modal() const;
  // Static contact compression (W / c_h)^(2/3) (m).
  double static_compression() const { return delta0_; }
  // Whether a residual flexibility is in series with the contact (see the file comment),
  // and the series flexibility r_cc + c_r(x_c(t)) (m/N) at time t.
  bool has_residual_flexibility() const { return series_; }
  double residual_flexibility(double t) const;
  // The contact stiffness seen by the state at (t, s): the Hertz tangent, or with a
  // residual flexibility the series tangent k_H / (1 + k_H c) (N/m).
  double contact_stiffness_raw(double t, const double* s, Excitation::Cursor& cursor) const;
  // ds = f(t, s). Allocation-free given `cursor` from excitation().make_cursor().
  void rhs(double t, const Eigen::Ref<const Eigen::VectorXd>& s, Eigen::Ref<Eigen::VectorXd> ds,
           Excitation::Cursor& cursor) const;
  // df/ds (dense, state_size() square): wheel and track blocks plus the rank-one contact
  // term -k(delta) (contact-row outer product), k = 1.5 c_h sqrt(delta) (0 out of contact).
  Eigen::MatrixXd jacobian(double t, const Eigen::Ref<const Eigen::VectorXd>& s) const;
  // The same into a preallocated square matrix (every entry written); no allocation.
  void jacobian(double t, const Eigen::Ref<const Eigen::VectorXd>& s,
                Eigen::Ref<Eigen::MatrixXd> jac, Excitation::Cursor& cursor) const;
  // Contact compression delta(t, s) (m).
  double compression(double t, const Eigen::Ref<const Eigen::VectorXd>& s,
                     Excitation::Cursor& cursor) const;
  double compression(double t, const Eigen::Ref<const Eigen::VectorXd>& s) const;
  // Wheel and rail displacement at the contact point (m, positive down); for a moving
  // modal track the rail displacement is taken at the contact point of time t (s).
  // These are the modal parts (phi . y, C s), without residual deflections.
  double wheel_displacement(const Eigen::Ref<const Eigen::VectorXd>& s) const;
  double rail_displacement(const Eigen::Ref<const Eigen::VectorXd>& s, double t = 0.0) const;
  // Breakpoint times in (0, t_end): excitation breakpoints mapped by x = start + V t
  // and, for a moving modal track, the times x_c(t) crosses an element node (sorted;
  // points closer than 1e-12 t_end to each other or to 0 / t_end dropped).
  std::vector<double> breakpoint_times(double t_end) const;
  // CVODE's default absolute tolerances for relative tolerance rtol:
  // kDefaultAtolFactor x rtol times a physical scale per state (the factor 1e-3 makes the
  // achieved error track rtol: on the default dipped joint the peak-force error is
  // <= 4.2 x rtol and the force history's <= 22 x rtol for rtol 1e-4 ... 1e-8, BDF and
  // Adams, against 3900 x and 11 000 x with the bare scales; see docs/accuracy.md).
  // CVODE integrates the deviation from the initial state, so these apply to it. Wheel mode n: displacement scale max(|y0_n|,
  // delta0/|phi_n|) (an error of that size moves the contact point by delta0), velocity
  // scale that times max(omega_n, omega_H), omega_H = sqrt(k_H sum phi^2) the contact
  // frequency of the wheel. Track state j: max over f in {0, 10, 100, 1000, 5000} Hz
  // of |((i w - A)^-1 B W)_j| (its response to a force of size W), with a floor of
  // 1e-6 times the largest of those scales.
  Eigen::VectorXd default_atol(double rtol) const;

  const ModalWheel& wheel() const { return wheel_; }
  const TrackStateSpace& track() const { return track_; }
  const HertzContact& contact() const { return contact_; }
  const Excitation& excitation() const { return excitation_; }
  double load() const { return load_; }
  double speed() const { return speed_; }
  double start() const { return start_; }
  // The moving modal track (null for a time-invariant track) and the contact point's
  // rail coordinate x_c(t) = excitation_origin() + start + V t (m; for other tracks
  // start + V t).
  const ModalTrack* modal_track() const { return modal_.get(); }
  double contact_position(double t) const { return x_origin_ + speed_ * t; }
  // InvalidArgument naming t_end (or start) if a moving modal track's contact point
  // leaves the rail (less its end margin) during [0, t_end]; no-op otherwise.
  void check_contact_path(double t_end) const;

  // Everything at the contact point for state s at time t.
  struct ContactPoint {
    double wheel_displacement, rail_displacement, excitation, compression, force;
  };
  ContactPoint contact_point_raw(double t, const double* s, Excitation::Cursor& cursor) const;
  ContactPoint contact_point_given_excitation(double t, double r, const double* s) const;
  // Raw kernel used by the integrators: ds = f(t, s), returns delta(t, s). s and ds
  // point to state_size() doubles (they must not overlap). No allocation.
  double rhs_raw(double t, const double* s, double* ds, Excitation::Cursor& cursor) const;
  // The same split in two: r(t) (and its slope dr/dx) once, then the kernel for a given
  // r (RK4 evaluates r twice per step instead of four times).
  double excitation_raw(double t, Excitation::Cursor& cursor, double& slope) const;
  // t (s) places the contact point on a moving modal track (ignored otherwise).
  double rhs_given_excitation(double t, double r, const double* s, double* ds) const;
  // delta at (t, s) and the rate d delta / dt (uses f_c(delta) for the rail velocity).
  double compression_raw(double t, const double* s, Excitation::Cursor& cursor) const;
  double compression_rate_raw(double t, const double* s, Excitation::Cursor& cursor) const;
  // Column-major dense Jacobian with leading dimension ld (>= state_size()). With a
  // moving modal track it allocates one vector (phi(x_c), mode_count() doubles); the
  // right-hand side never allocates.
  void jacobian_raw(double t, const double* s, double* jac, Eigen::Index ld,
                    Excitation::Cursor& cursor) const;
  // The same for a given contact stiffness k (N/m) instead of the one at s.
  void jacobian_given_stiffness(double t, double k, double* jac, Eigen::Index ld) const;

 private:
  ModalWheel wheel_;
  TrackStateSpace track_;
  HertzContact contact_;
  Excitation excitation_;
  double load_, speed_, start_;

  // Precomputed for the right-hand side.
  Eigen::Index n_w_ = 0, n_t_ = 0;
  Eigen::VectorXd phi_, omega2_, two_zeta_omega_;
  Eigen::VectorXd load_offset_;  // W (psi - phi): wheel modal load beyond phi W
  Eigen::VectorXd s0_;    // static track state under W
  Eigen::RowVectorXd CA_; // C A, for d x_r / dt = C A s + C B f
  double CB_ = 0.0;       // C B
  double delta0_ = 0.0;
  bool level_ = true;
  bool series_ = false;          // a residual flexibility in series with the contact
  double wheel_c_ = 0.0;         // wheel r_cc (m/N)
  double wheel_offset_ = 0.0;    // W r_cl (m), added to the free compression
  // The free compression u (m) given phi . y, the modal rail displacement and r, and the
  // force and Hertz compression from it at time t.
  double series_force(double t, double u, double* delta) const;
  std::shared_ptr<const ModalTrack> modal_;  // non-null for a moving modal track
  double x_origin_ = 0.0;                    // x_c(0) (m)
  Eigen::Index m_ = 0;                       // modal track modes (n_t_ = 2 m_)
  Eigen::VectorXd track_w2_, track_c_;       // modal track omega^2, 2 zeta omega
  struct StabilityCache;                     // rk4_stability_limit(), computed once
  std::shared_ptr<StabilityCache> stability_;
};

}  // namespace modalcpp
