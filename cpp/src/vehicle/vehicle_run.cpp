// VehicleModel as a ContactSystem (modalcpp/integrate/contact_system.hpp): its Run (the
// MultiWheelModel's run for the contacts, the vehicle's terms added), outputs, tolerances,
// stability limit, simulate_rk4 / simulate_cvode, and VehicleResult.
#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <utility>

#include "modalcpp/core/validation.hpp"
#include "modalcpp/integrate/integrators.hpp"
#include "modalcpp/vehicle/vehicle_model.hpp"

namespace modalcpp {

namespace {

class VehicleRun final : public ContactSystem::Run {
 public:
  explicit VehicleRun(const VehicleModel& m)
      : m_(m), inner_(m.wheels_on_track().start_run()) {}

  void rhs(double t, const double* s, double* ds, double* compressions) override {
    // The wheels and rail by the MultiWheelModel's run (its cursors), then the vehicle.
    inner_->rhs(t, s, ds, compressions);
    add_vehicle(s, ds);
  }
  ContactSample sample(Eigen::Index k, double t, const double* s) override {
    return inner_->sample(k, t, s);
  }
  double compression(Eigen::Index k, double t, const double* s) override {
    return inner_->compression(k, t, s);
  }
  void jacobian(double t, const double* s, double* jac, Eigen::Index ld) override {
    inner_->jacobian(t, s, jac, ld);
    m_.add_vehicle_jacobian(jac, ld);
  }
  void outputs(double, const double* s, double* out) override { m_.outputs(s, out); }

 private:
  void add_vehicle(const double* s, double* ds) { m_.add_vehicle_terms(s, ds); }
  const VehicleModel& m_;
  std::unique_ptr<ContactSystem::Run> inner_;
};

}  // namespace

std::unique_ptr<ContactSystem::Run> VehicleModel::start_run() const {
  return std::make_unique<VehicleRun>(*this);
}

Eigen::Index VehicleModel::output_count() const {
  return wheel_count() + vehicle_.secondary_count() + 2 * nv_;
}

void VehicleModel::outputs(const double* s, double* out) const {
  const Eigen::Index nw = wheel_count(), ns = vehicle_.secondary_count();
  for (Eigen::Index k = 0; k < nw; ++k)
    out[k] = vehicle_.static_primary_forces()[k] + primary_dynamic(k, s);
  const double* u = s + nw_states_;
  const double* ud = u + nv_;
  const Eigen::MatrixXd& B = vehicle_.secondary_points();
  const VehicleParameters& p = vehicle_.parameters();
  for (Eigen::Index r = 0; r < ns; ++r) {
    double d = 0.0, dd = 0.0;
    for (Eigen::Index j = 0; j < nv_; ++j) {
      d += B(r, j) * u[j];
      dd += B(r, j) * ud[j];
    }
    out[nw + r] = vehicle_.static_secondary_forces()[r] + p.secondary_stiffness * d +
                  p.secondary_damping * dd;
  }
  double* ou = out + nw + ns;
  double* oa = ou + nv_;
  for (Eigen::Index j = 0; j < nv_; ++j) ou[j] = u[j];
  // u'' from the vehicle's equations alone (they involve only u, u' and the hubs).
  const Eigen::MatrixXd& A = vehicle_.primary_points();
  for (Eigen::Index j = 0; j < nv_; ++j) oa[j] = 0.0;
  for (Eigen::Index k = 0; k < nw; ++k) {
    const double dP = out[k] - vehicle_.static_primary_forces()[k];
    for (Eigen::Index j = 0; j < nv_; ++j) oa[j] -= A(k, j) * dP;
  }
  for (Eigen::Index r = 0; r < ns; ++r) {
    const double dS = out[nw + r] - vehicle_.static_secondary_forces()[r];
    for (Eigen::Index j = 0; j < nv_; ++j) oa[j] -= B(r, j) * dS;
  }
  for (Eigen::Index j = 0; j < nv_; ++j) oa[j] /= vehicle_.dof_masses()[j];
}

Eigen::VectorXd VehicleModel::default_atol(double rtol) const {
  Eigen::VectorXd atol(n_);
  atol.head(nw_states_) = mw_.default_atol(rtol);
  // The vehicle's displacements: the smallest static Hertz compression (the scale of the
  // excitation the wheels follow) over each DOF's largest lever arm (1 for a bounce);
  // velocities: that over the fastest suspension mode's period.
  double d0 = std::numeric_limits<double>::infinity();
  for (Eigen::Index k = 0; k < wheel_count(); ++k)
    d0 = std::min(d0, mw_.contact().static_compression(vehicle_.static_wheel_loads()[k]));
  const Eigen::MatrixXd K = vehicle_.stiffness();
  const Eigen::VectorXd& m = vehicle_.dof_masses();
  double wmax = 0.0;
  for (Eigen::Index j = 0; j < nv_; ++j) wmax = std::max(wmax, std::sqrt(K(j, j) / m[j]));
  for (Eigen::Index j = 0; j < nv_; ++j) {
    double lever = 0.0;
    for (Eigen::Index k = 0; k < vehicle_.primary_points().rows(); ++k)
      lever = std::max(lever, std::abs(vehicle_.primary_points()(k, j)));
    for (Eigen::Index r = 0; r < vehicle_.secondary_count(); ++r)
      lever = std::max(lever, std::abs(vehicle_.secondary_points()(r, j)));
    const double disp = d0 / std::max(lever, 1e-300);
    atol[nw_states_ + j] = kDefaultAtolFactor * rtol * disp;
    atol[nw_states_ + nv_ + j] = kDefaultAtolFactor * rtol * disp * wmax;
  }
  return atol;
}

VehicleResult VehicleModel::simulate_rk4(double t_end, const Rk4Options& options) const {
  check::positive("t_end", t_end);
  check_run(t_end);
  const Eigen::VectorXd x0 = initial_state(options.initial_condition, options.initial_state);
  return VehicleResult(integrate_rk4(*this, t_end, x0, options), vehicle_);
}

VehicleResult VehicleModel::simulate_cvode(double t_end, const CvodeOptions& options) const {
  check::positive("t_end", t_end);
  check_run(t_end);
  const Eigen::VectorXd x0 = initial_state(options.initial_condition, options.initial_state);
  return VehicleResult(integrate_cvode(*this, t_end, x0, options), vehicle_);
}

// ------------------------------------------------------------------ VehicleResult

VehicleResult::VehicleResult(Trajectory&& tr, const Vehicle& v)
    : MultiWheelResult(Trajectory{}), dof_names(v.dof_names()) {
  const Eigen::Index nw = v.wheel_count(), ns = v.secondary_count(), nv = v.dof_count();
  primary_force = tr.outputs.topRows(nw);
  secondary_force = tr.outputs.middleRows(nw, ns);
  vehicle_displacement = tr.outputs.middleRows(nw + ns, nv);
  vehicle_acceleration = tr.outputs.middleRows(nw + ns + nv, nv);
  static_cast<MultiWheelResult&>(*this) = MultiWheelResult(std::move(tr));
}

Eigen::VectorXd VehicleResult::min_force() const {
  Eigen::VectorXd f(contact_force.rows());
  for (Eigen::Index k = 0; k < contact_force.rows(); ++k)
    f[k] = contact_force.cols() > 0 ? contact_force.row(k).minCoeff() : 0.0;
  return f;
}

}  // namespace modalcpp
