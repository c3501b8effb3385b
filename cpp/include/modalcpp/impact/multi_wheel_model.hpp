#pragma once
// Several wheels on one moving modal track (e.g. the wheels of a bogie): each wheel k is a
// ModalWheel with its own load W_k, Hertz contact and excitation r_k, at the rail position
//   x_k(t) = excitation_origin + start + offsets[k] + V t
// (offsets[k] is wheel k's position relative to the first along the direction of travel,
// trailing wheels negative; offsets[0] = 0), and the wheels couple through the rail's
// modes:
//   y_k'' = -2 zeta omega y_k' - omega^2 y_k + phi_k (W_k - f_k) + W_k (psi_k - phi_k),
//   q''   = -2 zeta omega q' - omega^2 q + sum_k phi_r(x_k(t)) f_k,
//   f_k   = contact.force(phi_k . y_k - phi_r(x_k) . q - r_k(start + offsets[k] + V t))
// (with residual flexibilities, the series equation of impact_model.hpp per wheel, each
// wheel's own r_cc, r_cl and the rail's c_r(x_k); the residual cross flexibility between
// two wheels is neglected: the modes above the band act locally).
// State: [y_0, y_0', y_1, y_1', ..., q, q'].
// Quiet start (InitialCondition::paper_transform): the static state under all the loads
// together, q0 = Omega^-2 sum_k phi_r(x_k(0)) W_k, each wheel at its static compression
// on the rail's deflection there (ModalWheel::quiet_start_modal); rigid_only and
// zero_modal as for ImpactModel, wheel by wheel.
// Integrators: the model is a ContactSystem with one contact per wheel
// (modalcpp/integrate/contact_system.hpp), so RK4 and CVODE are those of ImpactModel:
// RK4 stage by stage, split at the element-node crossings of every wheel and at the
// excitation breakpoints each wheel passes; CVODE stopped at the excitation breakpoints,
// at each wheel's contact roots, with the Newton systems solved by a rank-n_wheels
// Woodbury update (structured_linear_solver) or a dense LU.
#include <Eigen/Core>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "modalcpp/contact/hertz_contact.hpp"
#include "modalcpp/excitation/excitation.hpp"
#include "modalcpp/impact/impact_model.hpp"
#include "modalcpp/impact/impact_result.hpp"
#include "modalcpp/integrate/contact_system.hpp"
#include "modalcpp/integrate/trajectory.hpp"
#include "modalcpp/track/modal_track.hpp"
#include "modalcpp/wheel/modal_wheel.hpp"

namespace modalcpp {

/// The result of a run with several wheels: every wheel on one time grid. Histories are
/// (wheels x samples) row-major matrices, row k wheel k's (the shapes of
/// docs/conventions.md: the time axis last).
struct MultiWheelResult {
  Eigen::VectorXd time;               ///< s
  ContactMatrix contact_force;        ///< N (>= 0)
  ContactMatrix wheel_displacement;   ///< m, contact point, positive down
  ContactMatrix rail_displacement;    ///< m, contact point, positive down
  ContactMatrix excitation;           ///< m, r at each wheel's position
  ContactFlags in_contact;
  /// Per wheel: the largest contact force (N) and its time (s), as ImpactResult's.
  Eigen::VectorXd peak_force, peak_time;
  /// Per wheel: [t_loss, t_regain] (s) of each loss of contact, as ImpactResult's.
  std::vector<std::vector<std::pair<double, double>>> contact_loss_intervals;
  SolverStats stats;
  /// Estimated error of this run, max over the wheels of ImpactResult::error_estimate's
  /// measure (set only by runs to an accuracy target; empty otherwise).
  std::optional<double> error_estimate;

  /// An empty result.
  MultiWheelResult() = default;
  /// The integrators' output (moved).
  explicit MultiWheelResult(Trajectory&& trajectory);
  /// One wheel's run as a result of one wheel (a model built with a list of one).
  explicit MultiWheelResult(const ImpactResult& single);
  /// The number of wheels (rows of the histories).
  Eigen::Index wheel_count() const { return contact_force.rows(); }
  /// Wheel k's histories as an ImpactResult (a copy; InvalidArgument naming k if out of
  /// range).
  ImpactResult wheel(Eigen::Index k) const;
};

/// Several modal wheels on a moving modal track, coupled through its modes: loads (N), offsets (m), speed (m/s).
class MultiWheelModel : public ContactSystem {
 public:
  /// wheels, excitations, loads (N), offsets (m, offsets[0] == 0): one per wheel
  /// (excitations may hold a single one, shared by all the wheels); track: a moving modal
  /// track longer than twice its end margin (InvalidArgument naming track otherwise).
  /// Ranges of validity (core/ranges.hpp): loads in [1, 1e6] N, speed in (0, 200] m/s,
  /// |start| and |offsets| <= 1e6 m.
  MultiWheelModel(std::vector<ModalWheel> wheels, const Track& track, HertzContact contact,
                  std::vector<Excitation> excitations, std::vector<double> loads,
                  std::vector<double> offsets, double speed, double start = 0.0);

  /// The number of wheels.
  Eigen::Index wheel_count() const { return static_cast<Eigen::Index>(wheels_.size()); }
  /// The length of the state vector.
  Eigen::Index state_size() const override { return n_; }
  /// Wheel k's contact point on the rail (m) at time t (s).
  double contact_position(Eigen::Index k, double t) const {
    return x0_[static_cast<std::size_t>(k)] + speed_ * t;
  }
  /// The wheels.
  const std::vector<ModalWheel>& wheels() const { return wheels_; }
  /// Each wheel's excitation.
  const std::vector<Excitation>& excitations() const { return excitations_; }
  /// Each wheel's static load (N).
  const std::vector<double>& loads() const { return loads_; }
  /// Each wheel's position relative to the first (m).
  const std::vector<double>& offsets() const { return offsets_; }
  /// The Hertz contact shared by the wheels.
  const HertzContact& contact() const { return contact_; }
  /// The train speed (m/s).
  double speed() const { return speed_; }
  /// The first wheel's rolling distance at t = 0 (m).
  double start() const { return start_; }
  /// The moving modal track.
  const ModalTrack& track() const { return *track_; }

  /// The state at t = 0 (see the file comment), or `given` if set (checked: size
  /// state_size(), finite).
  Eigen::VectorXd initial_state(InitialCondition ic = InitialCondition::paper_transform) const;
  /// The state at t = 0 under all the loads.
  Eigen::VectorXd initial_state(InitialCondition ic,
                                const std::optional<Eigen::VectorXd>& given) const;
  /// ds = f(t, s) (allocation-free apart from the first call's scratch in `work`, size
  /// (wheels + 1) * modes).
  void rhs(double t, const double* s, double* ds, std::vector<double>& work) const;
  /// The same with one cursor per wheel (`cursors`, from excitations()[k].make_cursor();
  /// null: fresh ones) and each wheel's Hertz compression (m) into `compressions` (n_wheels
  /// doubles) when not null.
  void rhs(double t, const double* s, double* ds, std::vector<double>& work,
           std::vector<Excitation::Cursor>* cursors, double* compressions) const;
  /// The right-hand side f(t, s) (t in s).
  Eigen::VectorXd rhs(double t, const Eigen::Ref<const Eigen::VectorXd>& s) const;
  /// Contact forces (N) of every wheel at (t, s).
  Eigen::VectorXd contact_forces(double t, const Eigen::Ref<const Eigen::VectorXd>& s) const;

  /// RK4 and CVODE (modalcpp/integrate/integrators.hpp) from initial_condition or
  /// initial_state; every option as for ImpactModel (factored_step does not apply: the
  /// steps go stage by stage).
  MultiWheelResult simulate_rk4(double t_end, const Rk4Options& options = {}) const;
  /// SUNDIALS CVODE from t = 0 to t_end (s).
  MultiWheelResult simulate_cvode(double t_end, const CvodeOptions& options = {}) const;
  /// Dense Jacobian df/ds (column-major, leading dimension ld, every entry written) at
  /// (t, s); per wheel the contact stiffness (the Hertz or series tangent) into ks
  /// (n_wheels) and the rail shapes at x_k(t) into phis (n_wheels x modes) when not null.
  void jacobian(double t, const double* s, double* jac, Eigen::Index ld, double* ks,
                double* phis) const;
  /// The analytic Jacobian df/ds at time t (s).
  Eigen::MatrixXd jacobian(double t, const Eigen::Ref<const Eigen::VectorXd>& s) const;
  /// Wheel k's Hertz compression (m) at (t, s), and every wheel's.
  double compression(Eigen::Index k, double t, const double* s) const;
  /// Each wheel's Hertz compression (m) at time t (s).
  Eigen::VectorXd compressions(double t, const Eigen::Ref<const Eigen::VectorXd>& s) const;
  /// Each wheel's flexibility in series with its Hertz spring at time t (s): its own r_cc
  /// plus the track's residual at x_k(t) (m/N; 0 without residual flexibilities).
  Eigen::VectorXd series_flexibilities(double t) const;
  /// Split times in (0, t_end): every wheel's excitation breakpoints and element-node
  /// crossings (sorted, as ImpactModel::breakpoint_times).
  std::vector<double> breakpoint_times(double t_end) const;
  /// The RK4 stability limit: the smallest of the single-wheel limits on this track, each
  /// wheel at its own load (ImpactModel::rk4_stability_limit; computed once).
  const Rk4StabilityLimit& rk4_stability_limit() const override;
  /// CVODE's default absolute tolerances: each wheel's states those of its single-wheel
  /// ImpactModel::default_atol, the track's the largest over the wheels.
  Eigen::VectorXd default_atol(double rtol) const override;

  /// ContactSystem (one contact per wheel): stops at the excitation breakpoints only,
  /// no compression rates, Newton structure: oscillators (wheel and track modes).
  Eigen::Index contact_count() const override { return wheel_count(); }
  /// ContactSystem: wheel k's static load (N) and state layout.
  ContactInfo contact_info(Eigen::Index k) const override;
  /// ContactSystem: refuse a run whose contact points leave the rail.
  void check_run(double t_end) const override;
  /// ContactSystem: the times (s) at which RK4 splits its steps.
  std::vector<double> rk4_split_times(double t_end) const override {
    return breakpoint_times(t_end);
  }
  /// ContactSystem: the times (s) at which CVODE stops.
  std::vector<double> cvode_stop_times(double t_end) const override;
  /// ContactSystem: the block structure of the Newton systems.
  NewtonStructure newton_structure() const override;
  /// ContactSystem: a run's scratch state.
  std::unique_ptr<ContactSystem::Run> start_run() const override;

  /// One wheel's contact point quantities (m, N).
  struct Point {
    double wheel, rail, excitation, compression, force;
  };
  /// Wheel k's contact point at (t, s), phi_r the rail's shapes at x_k(t).
  Point contact_point(Eigen::Index k, double t, const double* s, const double* phi_r,
                      Excitation::Cursor& cursor) const;
  /// Wheel k's contact stiffness (the Hertz or the series tangent, N/m) at (t, s).
  double contact_stiffness(Eigen::Index k, double t, const double* s, const double* phi_r,
                           Excitation::Cursor& cursor) const;

 private:
  std::vector<ModalWheel> wheels_;
  std::shared_ptr<const ModalTrack> track_;
  HertzContact contact_;
  std::vector<Excitation> excitations_;
  std::vector<double> loads_, offsets_, x0_;
  double speed_, start_;
  Eigen::Index m_ = 0, n_ = 0;
  std::vector<Eigen::Index> offset_of_;  // first state of wheel k
  Eigen::VectorXd w2_, c_;               // track omega^2, 2 zeta omega
  struct StabilityCache;                 // rk4_stability_limit(), computed once
  std::shared_ptr<StabilityCache> stability_;
};

}  // namespace modalcpp
