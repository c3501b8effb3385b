#pragma once
// VehicleModel: a Vehicle (vehicle.hpp) on a moving modal track, each wheel at its own
// position x_k(t) = excitation_origin + start + offsets[k] + V t with its own Hertz
// contact and excitation, the wheels coupled through the rail's modes and through the
// vehicle above them.
//
// The wheels and the rail are a MultiWheelModel (modalcpp/impact/multi_wheel_model.hpp)
// loaded by the static wheel loads W_k; the vehicle adds the dynamic part of each primary
// force at the wheel's load point,
//   y_k'' = [MultiWheelModel's right-hand side] + psi_k (P_k - P_k0),
//   P_k - P_k0 = k_p (a_k . u - (psi_k . y_k - h_k)) + c_p (a_k . u' - psi_k . y_k'),
// (h_k the hub's static displacement, psi_k the load shapes, a_k the bogie point above the
// wheel), and the vehicle's own equations M u'' = -sum_j (S_j - S_j0) b_j - sum_k
// (P_k - P_k0) a_k (vehicle.hpp). State: [MultiWheelModel's state, u, u'] (u the
// vehicle's DOFs from the static equilibrium). With residual flexibilities the wheel's
// quasi-static load term W r_cl stays at the static load (the dynamic part of P_k acts
// through the modes in the band; P_k varies by a few per cent at most where the residual
// term matters).
//
// Quiet start: the MultiWheelModel's static state under W_k (the paper's P^T M
// transform for each wheel), h_k from it, u = u' = 0: on a level rail an exact
// equilibrium of the whole system.
//
// Integrators: a ContactSystem with one contact per wheel; RK4 as for MultiWheelModel,
// its stability limit that of the whole linearised system (suspension modes included);
// CVODE with the dense Jacobian (a dense LU Newton solve: the suspensions couple the
// wheels' oscillators outside the oscillators structure). The integrators record the
// model's own outputs (ContactSystem::output_count): each primary force P_k, each
// secondary force S_j (N, compression positive), the vehicle's displacements u and
// accelerations u''.
#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "modalcpp/impact/multi_wheel_model.hpp"
#include "modalcpp/vehicle/vehicle.hpp"

namespace modalcpp {

/// A VehicleModel run: the wheels' MultiWheelResult plus the vehicle's histories (rows
/// per wheel, per secondary, per DOF; the time axis last).
struct VehicleResult : MultiWheelResult {
  ContactMatrix primary_force;       ///< N, P_k (compression positive), wheels x samples
  ContactMatrix secondary_force;     ///< N, S_j, secondaries x samples (0 rows: bogie alone)
  ContactMatrix vehicle_displacement;  ///< m or rad, u from the static equilibrium, DOFs x samples
  ContactMatrix vehicle_acceleration;  ///< m/s^2 or rad/s^2, DOFs x samples
  std::vector<std::string> dof_names;  ///< Vehicle::dof_names()
  /// Per wheel: the smallest contact force (N).
  Eigen::VectorXd min_force() const;
  VehicleResult() = default;
  VehicleResult(Trajectory&& trajectory, const Vehicle& vehicle);
};

class VehicleModel : public ContactSystem {
 public:
  /// vehicle on a moving modal track (InvalidArgument naming track otherwise); one
  /// excitation per wheel or one shared; speed > 0 (m/s); start (m) the leading wheel's
  /// excitation coordinate at t = 0 (the others behind it by Vehicle::offsets()).
  VehicleModel(Vehicle vehicle, const Track& track, HertzContact contact,
               std::vector<Excitation> excitations, double speed, double start = 0.0);

  const Vehicle& vehicle() const { return vehicle_; }
  /// The wheels and the rail, loaded by the static wheel loads.
  const MultiWheelModel& wheels_on_track() const { return mw_; }
  Eigen::Index wheel_count() const { return vehicle_.wheel_count(); }
  Eigen::Index state_size() const override { return n_; }
  /// First state of the vehicle's DOFs u (then u').
  Eigen::Index vehicle_offset() const { return nw_states_; }

  Eigen::VectorXd initial_state(InitialCondition ic = InitialCondition::paper_transform) const;
  Eigen::VectorXd initial_state(InitialCondition ic,
                                const std::optional<Eigen::VectorXd>& given) const;
  /// ds = f(t, s) (work: scratch, cursors: one per wheel or null, compressions: n_wheels
  /// or null).
  void rhs(double t, const double* s, double* ds, std::vector<double>& work,
           std::vector<Excitation::Cursor>* cursors, double* compressions) const;
  Eigen::VectorXd rhs(double t, const Eigen::Ref<const Eigen::VectorXd>& s) const;
  /// The vehicle's part of ds at s, added to a ds whose wheel-and-rail part
  /// MultiWheelModel::rhs wrote: the primary forces into the wheels' velocity rows, the
  /// vehicle's rows written.
  void add_vehicle_terms(const double* s, double* ds) const;
  /// The vehicle's part added to a Jacobian whose wheel-and-rail block is written (the
  /// rest zeroed here).
  void add_vehicle_jacobian(double* jac, Eigen::Index ld) const;
  Eigen::MatrixXd jacobian(double t, const Eigen::Ref<const Eigen::VectorXd>& s) const;
  /// Contact forces (N) and primary forces P_k (N) at (t, s).
  Eigen::VectorXd contact_forces(double t, const Eigen::Ref<const Eigen::VectorXd>& s) const;
  Eigen::VectorXd primary_forces(const Eigen::Ref<const Eigen::VectorXd>& s) const;
  /// The outputs recorded with every sample: [P_k, S_j, u, u''] at (t, s).
  void outputs(const double* s, double* out) const;

  VehicleResult simulate_rk4(double t_end, const Rk4Options& options = {}) const;
  VehicleResult simulate_cvode(double t_end, const CvodeOptions& options = {}) const;

  // ContactSystem.
  Eigen::Index contact_count() const override { return wheel_count(); }
  ContactInfo contact_info(Eigen::Index k) const override { return mw_.contact_info(k); }
  void check_run(double t_end) const override { mw_.check_run(t_end); }
  std::vector<double> rk4_split_times(double t_end) const override {
    return mw_.rk4_split_times(t_end);
  }
  std::vector<double> cvode_stop_times(double t_end) const override {
    return mw_.cvode_stop_times(t_end);
  }
  /// The RK4 limit of the whole system (wheels, rail, suspensions) linearised about its
  /// quiet start (computed once).
  const Rk4StabilityLimit& rk4_stability_limit() const override;
  /// The wheels' and rail's as MultiWheelModel's; the vehicle's DOFs rtol x their static
  /// suspension deflection scale (P_k0 / k_p), velocities that over the slowest period.
  Eigen::VectorXd default_atol(double rtol) const override;
  std::unique_ptr<ContactSystem::Run> start_run() const override;
  Eigen::Index output_count() const override;

  /// The vehicle's DOFs' contribution: the dynamic primary force of wheel k at s (N).
  double primary_dynamic(Eigen::Index k, const double* s) const;

 private:
  Vehicle vehicle_;
  MultiWheelModel mw_;
  Eigen::Index nw_states_ = 0, nv_ = 0, n_ = 0;
  std::vector<Eigen::Index> wheel_first_;  // first state of wheel k
  Eigen::VectorXd hub0_;                   // h_k: static hub displacements (m)
  struct StabilityCache;
  std::shared_ptr<StabilityCache> stability_;
};

}  // namespace modalcpp
