#pragma once
// ContactSystem: what the integrators of this module (integrators.hpp: RK4 and CVODE)
// drive. ImpactModel (one wheel on any track) and MultiWheelModel (several wheels on one
// moving modal track) implement it; so should the next model (e.g. a vehicle: wheelsets,
// bogie frames and a car body above the wheels), instead of copying an integrator.
//
// For the author of a new model
// -----------------------------
// The model is a first-order ODE s' = f(t, s) in state_size() states with
// contact_count() point contacts (wheel/rail, Hertzian: only C1 where a contact opens or
// closes). The integrators own the time loop and everything generic: the RK4 step grid
// and its splitting, CVODE's set-up, its stops and restarts, the roots of each contact's
// compression (contact loss and regain), the recording of each contact's quantities,
// the peaks and contact-loss intervals, the statistics, the interrupt polls, the step
// and output bounds and the error messages. The model answers the questions below and
// keeps every per-run mutable thing (excitation cursors, scratch vectors, caches) in the
// Run it creates, so that the model itself stays immutable and one model can run in
// several threads at once.
//
//   state_size(), contact_count()         sizes
//   contact_info(k)                       contact k's Hertz law and static load (N): the
//                                         RK4 divergence guard and its messages
//   check_run(t_end)                      InvalidArgument before a run that cannot be
//                                         made (e.g. a contact leaving the rail)
//   rk4_split_times(t_end)                times in (0, t_end) where the right-hand side
//                                         has a kink: RK4 splits its steps there
//   cvode_stop_times(t_end)               the subset where CVODE must stop and restart
//                                         (a kink in t; a C1 node crossing is not one)
//   rk4_stability_limit()                 the largest stable RK4 step of the system
//                                         linearised about its start (once, cached)
//   default_atol(rtol)                    CVODE's absolute tolerance per state, finite
//                                         and positive, from the physical scales
//   has_compression_rates()               true: Run::compression_rate is available and
//                                         CVODE locates each contact's force extrema
//                                         (roots of d delta / dt) for exact peaks
//   newton_structure()                    optional: the block structure of the Jacobian
//                                         (below); default: dense (Run::jacobian only)
//   start_run()                           a new Run (one per integration)
//   output_count()                        optional: how many quantities of its own the
//                                         model records with every sample (default 0;
//                                         Run::outputs, Trajectory::outputs)
//
// and its Run, at a time t (s) and a full state s (state_size() doubles):
//
//   rhs(t, s, ds, compressions)           ds = f(t, s), and each contact's Hertz
//                                         compression delta_k (m, > 0 in contact) when
//                                         `compressions` is not null. No allocation.
//   sample(k, t, s)                       contact k's ContactSample (what is recorded)
//   compression(k, t, s), compression_rate(k, t, s)   delta_k and d delta_k / dt
//   jacobian(t, s, jac, ld)               the dense df/ds, column-major, leading dim ld
//   newton_data(t, s, data)               the time-varying numbers of newton_structure()
//   use_fixed_step(dt), fixed_step(...)   optional: a faster exact form of one RK4 step
//   outputs(t, s, out)                    the model's own output_count() quantities
//                                         (e.g. a vehicle's suspension forces), recorded
//                                         with the contacts' samples
//
// Everything must be deterministic: the same (t, s) gives the same numbers whatever was
// evaluated before (a cache may only return what it would compute). Values must be
// finite; a non-finite compression or rate stops the run with SolverError.
//
// The Newton structure (optional, CVODE's fast path). Many mechanical models are, in
// their modal coordinates, independent damped oscillators coupled only through the
// contact forces: J = J0 + sum_k k_k b_k c_k^T, with J0 block diagonal (a 2x2 block
// [[0, 1], [-omega^2, -2 zeta omega]] per oscillator), k_k the contact stiffness
// df_k / d delta_k, c_k = d delta_k / ds and b_k = d s' / d f_k. CVODE's Newton matrix
// I - gamma J is then solved in O(n p) by Sherman-Morrison (p = 1) or Woodbury, and its
// matrix is only the few numbers of newton_data. A model whose states do not all fall
// into such blocks (a car body coupling several wheelsets through suspensions, say)
// declares Kind::dense, or adds a structure here and a solver in cvode_linear_solver.
// A dense Jacobian is always required (the reference solver, and the fallback).
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "modalcpp/contact/hertz_contact.hpp"
#include "modalcpp/integrate/rk4_stability.hpp"

namespace modalcpp {

/// What is recorded of one contact at one time (m, positive down; N).
struct ContactSample {
  double wheel_displacement = 0.0;  ///< m, the contact point on the wheel
  double rail_displacement = 0.0;   ///< m, the contact point on the rail
  double excitation = 0.0;          ///< m, the relative displacement r at the contact
  double compression = 0.0;         ///< m, the Hertz compression delta (> 0: in contact)
  double force = 0.0;               ///< N, the contact force (>= 0)
};

/// A contact's constant data: its Hertz law and its static load W (N). The RK4
/// divergence guard stops a run beyond kDivergenceLoadFactor x W or a separation of
/// kDivergenceLoadFactor x law.static_compression(W).
struct ContactInfo {
  HertzContact law;
  double load = 0.0;  ///< N
};

/// One damped oscillator of the state: s'[displacement] = s[velocity],
/// s'[velocity] = -omega2 s[displacement] - two_zeta_omega s[velocity] + contact terms.
struct Oscillator {
  Eigen::Index displacement = 0, velocity = 0;  ///< state indices
  double omega2 = 0.0;                           ///< omega^2 (1/s^2)
  double two_zeta_omega = 0.0;                   ///< 2 zeta omega (1/s)
};

/// The Jacobian's structure J = J0 + sum_k k_k b_k c_k^T (see the file comment).
struct NewtonStructure {
  /// How the Newton systems are structured.
  enum class Kind {
    /// No structure: CVODE factors the dense Jacobian (Run::jacobian).
    dense,
    /// Every state belongs to exactly one of `oscillators`; p = contact_count() >= 1.
    /// Contact k: c_k = +contacts[k].shapes on the displacements from
    /// contacts[k].displacement_first, -phi_k on the displacements from
    /// varying_displacement_first; b_k = -contacts[k].shapes on the velocities from
    /// contacts[k].velocity_first, +phi_k on the velocities from varying_velocity_first;
    /// phi_k (varying_count numbers, e.g. a moving track's mode shapes at contact k)
    /// from Run::newton_data.
    oscillators,
    /// One contact; the states are [the displacements of `oscillators`, their velocities
    /// (same order), then a small dense block s_b' = A s_b + B f with output x = C s_b]
    /// (a fixed-point track); c = [shapes, 0, -C], b = [0, -shapes, B].
    oscillators_and_block,
  };
  Kind kind = Kind::dense;
  std::vector<Oscillator> oscillators;
  /// One contact's coupling to the oscillators.
  struct Contact {
    Eigen::Index displacement_first = 0, velocity_first = 0;
    Eigen::VectorXd shapes;  ///< the fixed part of c_k (and -b_k), e.g. a wheel's shapes
  };
  std::vector<Contact> contacts;
  Eigen::Index varying_count = 0;  ///< phi_k's length (0: no varying part)
  Eigen::Index varying_displacement_first = 0, varying_velocity_first = 0;
  Eigen::MatrixXd block_a;  ///< oscillators_and_block: A (1/s)
  Eigen::VectorXd block_b;  ///< B
  Eigen::VectorXd block_c;  ///< C
  /// Doubles of Run::newton_data: p stiffnesses, then p x varying_count shapes.
  Eigen::Index data_size() const {
    const auto p = static_cast<Eigen::Index>(contacts.size());
    return p + p * varying_count;
  }
};

/// A model the integrators drive (see the file comment).
class ContactSystem {
 public:
  class Run;
  /// Virtual destructor.
  virtual ~ContactSystem() = default;

  /// Number of states.
  virtual Eigen::Index state_size() const = 0;
  /// Number of point contacts (>= 1).
  virtual Eigen::Index contact_count() const = 0;
  /// Contact k's Hertz law and static load (N).
  virtual ContactInfo contact_info(Eigen::Index k) const = 0;
  /// InvalidArgument (naming the argument to change) if a run to t_end (s) cannot be
  /// made; no-op by default.
  virtual void check_run(double t_end) const { (void)t_end; }
  /// Sorted times (s) in (0, t_end) at which RK4 splits its steps.
  virtual std::vector<double> rk4_split_times(double t_end) const = 0;
  /// Sorted times (s) in (0, t_end) at which CVODE stops and restarts.
  virtual std::vector<double> cvode_stop_times(double t_end) const = 0;
  /// The RK4 stability limit of the system linearised about its start (computed once).
  virtual const Rk4StabilityLimit& rk4_stability_limit() const = 0;
  /// CVODE's absolute tolerances for relative tolerance rtol (state_size() values).
  virtual Eigen::VectorXd default_atol(double rtol) const = 0;
  /// Whether Run::compression_rate is available (CVODE then locates force extrema).
  virtual bool has_compression_rates() const { return false; }
  /// The Jacobian's structure for CVODE's structured Newton solver (default: dense).
  virtual NewtonStructure newton_structure() const { return {}; }
  /// A new run: the evaluation state of one integration (one thread).
  virtual std::unique_ptr<Run> start_run() const = 0;
  /// Number of the model's own quantities recorded with every sample (Run::outputs into
  /// Trajectory::outputs); default 0.
  virtual Eigen::Index output_count() const { return 0; }
};

/// The per-run evaluation state of a ContactSystem (see the file comment).
class ContactSystem::Run {
 public:
  /// Virtual destructor.
  virtual ~Run() = default;
  /// ds = f(t, s) (s, ds: state_size() doubles, not overlapping); when compressions is
  /// not null, each contact's Hertz compression (m) at (t, s) into it.
  virtual void rhs(double t, const double* s, double* ds, double* compressions) = 0;
  /// Contact k's recorded quantities at (t, s).
  virtual ContactSample sample(Eigen::Index k, double t, const double* s) = 0;
  /// Contact k's Hertz compression delta_k (m) at (t, s).
  virtual double compression(Eigen::Index k, double t, const double* s) = 0;
  /// d delta_k / dt (m/s) along the solution through (t, s); only called when
  /// has_compression_rates().
  virtual double compression_rate(Eigen::Index k, double t, const double* s);
  /// The dense Jacobian df/ds at (t, s), column-major with leading dimension ld (every
  /// entry of the n x n block written).
  virtual void jacobian(double t, const double* s, double* jac, Eigen::Index ld) = 0;
  /// NewtonStructure::data_size() numbers at (t, s): k_0 .. k_{p-1} (N/m), then phi_0,
  /// phi_1, ... (varying_count each). Only called for a structure other than dense.
  virtual void newton_data(double t, const double* s, double* data);
  /// Whether fixed_step is available for steps of length dt (s). Default: no.
  virtual bool use_fixed_step(double dt);
  /// One RK4 step from ta to tb (tb - ta = dt of use_fixed_step within 1e-9 dt): s (the
  /// state at ta) advanced in place, the compressions at (ta, s) into `compressions`.
  /// It must give the classical RK4 step to round-off.
  virtual void fixed_step(double ta, double tb, double* s, double* compressions);
  /// The system's output_count() own quantities at (t, s) into out; only called when
  /// output_count() > 0. No allocation.
  virtual void outputs(double t, const double* s, double* out);
};

}  // namespace modalcpp
