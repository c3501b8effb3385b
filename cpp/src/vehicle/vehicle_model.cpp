// VehicleModel (modalcpp/vehicle/vehicle_model.hpp): the state, right-hand side, Jacobian
// and quiet start. Its integrators' view (Run, tolerances, stability, results) is in
// vehicle_run.cpp.
#include "modalcpp/vehicle/vehicle_model.hpp"

#include <mutex>
#include <sstream>

#include "modalcpp/core/validation.hpp"

namespace modalcpp {

namespace {

std::vector<double> as_vector(const Eigen::VectorXd& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

// The vehicle, after checking that every wheel starts on the rail (InvalidArgument naming
// start when the leading wheel is off it, vehicle when its length puts a trailing one off).
const Vehicle& on_the_rail(const Vehicle& v, const Track& track, double start) {
  const ModalTrack* mt = track.as_modal();
  if (mt == nullptr)
    check::fail("track", "must be a moving modal track (e.g. DiscreteSupportTrack.modal_track()) "
                         "for a vehicle: its wheels couple through the rail's modes");
  check::finite("start", start);
  const double lo = mt->end_margin(), hi = mt->length() - mt->end_margin();
  for (Eigen::Index k = 0; k < v.wheel_count(); ++k) {
    const double x = mt->excitation_origin() + start + v.offsets()[static_cast<std::size_t>(k)];
    if (x >= lo && x <= hi) continue;
    std::ostringstream m;
    m << "puts wheel " << k << " at rail position " << x << " m, off the usable rail [" << lo
      << ", " << hi << "] m";
    if (k == 0) {
      m << "; change start or the track's excitation_origin";
      check::fail("start", m.str());
    }
    m << " (the vehicle is " << -v.offsets().back() << " m long between its end wheels); "
      << "use a longer track, a larger start, or a bogie or quarter vehicle";
    check::fail("vehicle", m.str());
  }
  return v;
}

}  // namespace

// Lazily computed, then immutable; shared by copies of the model.
struct VehicleModel::StabilityCache {
  std::once_flag once;
  Rk4StabilityLimit limit;
};

VehicleModel::VehicleModel(Vehicle vehicle, const Track& track, HertzContact contact,
                           std::vector<Excitation> excitations, double speed, double start)
    : vehicle_(on_the_rail(vehicle, track, start)),
      mw_(vehicle_.wheels(), track, contact, std::move(excitations),
          as_vector(vehicle_.static_wheel_loads()), vehicle_.offsets(), speed, start) {
  nw_states_ = mw_.state_size();
  nv_ = vehicle_.dof_count();
  n_ = nw_states_ + 2 * nv_;
  Eigen::Index o = 0;
  for (const ModalWheel& w : vehicle_.wheels()) {
    wheel_first_.push_back(o);
    o += 2 * w.mode_count();
  }
  const Eigen::VectorXd s0 = mw_.initial_state(InitialCondition::paper_transform);
  hub0_.resize(wheel_count());
  for (Eigen::Index k = 0; k < wheel_count(); ++k) {
    const ModalWheel& w = vehicle_.wheels()[static_cast<std::size_t>(k)];
    hub0_[k] = w.load_shapes().dot(s0.segment(wheel_first_[static_cast<std::size_t>(k)], w.mode_count()));
  }
  stability_ = std::make_shared<StabilityCache>();
}

double VehicleModel::primary_dynamic(Eigen::Index k, const double* s) const {
  const std::size_t kk = static_cast<std::size_t>(k);
  const ModalWheel& w = vehicle_.wheels()[kk];
  const Eigen::Index nm = w.mode_count();
  const double* y = s + wheel_first_[kk];
  const double* yd = y + nm;
  const double* u = s + nw_states_;
  const double* ud = u + nv_;
  const Eigen::VectorXd& psi = w.load_shapes();
  double z = -hub0_[k], zd = 0.0;
  for (Eigen::Index i = 0; i < nm; ++i) {
    z += psi[i] * y[i];
    zd += psi[i] * yd[i];
  }
  const Eigen::MatrixXd& A = vehicle_.primary_points();
  double b = 0.0, bd = 0.0;
  for (Eigen::Index j = 0; j < nv_; ++j) {
    b += A(k, j) * u[j];
    bd += A(k, j) * ud[j];
  }
  const VehicleParameters& p = vehicle_.parameters();
  return p.primary_stiffness * (b - z) + p.primary_damping * (bd - zd);
}

void VehicleModel::rhs(double t, const double* s, double* ds, std::vector<double>& work,
                       std::vector<Excitation::Cursor>* cursors, double* compressions) const {
  mw_.rhs(t, s, ds, work, cursors, compressions);
  add_vehicle_terms(s, ds);
}

void VehicleModel::add_vehicle_terms(const double* s, double* ds) const {
  const double* u = s + nw_states_;
  const double* ud = u + nv_;
  double* du = ds + nw_states_;
  double* dud = du + nv_;
  for (Eigen::Index j = 0; j < nv_; ++j) {
    du[j] = ud[j];
    dud[j] = 0.0;
  }
  const Eigen::MatrixXd& A = vehicle_.primary_points();
  const Eigen::MatrixXd& B = vehicle_.secondary_points();
  const VehicleParameters& p = vehicle_.parameters();
  for (Eigen::Index k = 0; k < wheel_count(); ++k) {
    const double dP = primary_dynamic(k, s);
    const ModalWheel& w = vehicle_.wheels()[static_cast<std::size_t>(k)];
    const Eigen::Index nm = w.mode_count();
    double* dyd = ds + wheel_first_[static_cast<std::size_t>(k)] + nm;
    const Eigen::VectorXd& psi = w.load_shapes();
    for (Eigen::Index i = 0; i < nm; ++i) dyd[i] += psi[i] * dP;
    for (Eigen::Index j = 0; j < nv_; ++j) dud[j] -= A(k, j) * dP;
  }
  for (Eigen::Index r = 0; r < B.rows(); ++r) {
    double d = 0.0, dd = 0.0;
    for (Eigen::Index j = 0; j < nv_; ++j) {
      d += B(r, j) * u[j];
      dd += B(r, j) * ud[j];
    }
    const double dS = p.secondary_stiffness * d + p.secondary_damping * dd;
    for (Eigen::Index j = 0; j < nv_; ++j) dud[j] -= B(r, j) * dS;
  }
  const Eigen::VectorXd& m = vehicle_.dof_masses();
  for (Eigen::Index j = 0; j < nv_; ++j) dud[j] /= m[j];
}

Eigen::VectorXd VehicleModel::rhs(double t, const Eigen::Ref<const Eigen::VectorXd>& s) const {
  check::size("s", s.size(), n_, "state_size()");
  const Eigen::VectorXd sc = s;
  Eigen::VectorXd ds(n_);
  std::vector<double> work;
  rhs(t, sc.data(), ds.data(), work, nullptr, nullptr);
  return ds;
}

void VehicleModel::add_vehicle_jacobian(double* jac, Eigen::Index ld) const {
  auto J = [&](Eigen::Index i, Eigen::Index j) -> double& { return jac[i + j * ld]; };
  const Eigen::Index vo = nw_states_;
  for (Eigen::Index j = 0; j < n_; ++j)
    for (Eigen::Index i = (j < vo ? vo : 0); i < n_; ++i) J(i, j) = 0.0;
  const Eigen::MatrixXd& A = vehicle_.primary_points();
  const VehicleParameters& p = vehicle_.parameters();
  const Eigen::VectorXd& m = vehicle_.dof_masses();
  const double kp = p.primary_stiffness, cp = p.primary_damping;
  for (Eigen::Index j = 0; j < nv_; ++j) J(vo + j, vo + nv_ + j) = 1.0;
  // The suspensions on the vehicle's DOFs: u'' = -M^-1 (K u + C u') + wheel terms.
  const Eigen::MatrixXd K = vehicle_.stiffness(), C = vehicle_.damping();
  for (Eigen::Index r = 0; r < nv_; ++r)
    for (Eigen::Index c = 0; c < nv_; ++c) {
      J(vo + nv_ + r, vo + c) -= K(r, c) / m[r];
      J(vo + nv_ + r, vo + nv_ + c) -= C(r, c) / m[r];
    }
  for (Eigen::Index k = 0; k < wheel_count(); ++k) {
    const ModalWheel& w = vehicle_.wheels()[static_cast<std::size_t>(k)];
    const Eigen::Index nm = w.mode_count(), o = wheel_first_[static_cast<std::size_t>(k)];
    const Eigen::VectorXd& psi = w.load_shapes();
    // dP = kp (a.u - psi.y) + cp (a.u' - psi.y'): into the wheel's rows with psi, the
    // vehicle's with -a / m.
    for (Eigen::Index i = 0; i < nm; ++i) {
      for (Eigen::Index j = 0; j < nm; ++j) {
        J(o + nm + i, o + j) -= kp * psi[i] * psi[j];
        J(o + nm + i, o + nm + j) -= cp * psi[i] * psi[j];
      }
      for (Eigen::Index j = 0; j < nv_; ++j) {
        J(o + nm + i, vo + j) += kp * psi[i] * A(k, j);
        J(o + nm + i, vo + nv_ + j) += cp * psi[i] * A(k, j);
      }
    }
    for (Eigen::Index r = 0; r < nv_; ++r) {
      if (A(k, r) == 0.0) continue;
      for (Eigen::Index j = 0; j < nm; ++j) {
        J(vo + nv_ + r, o + j) += kp * A(k, r) * psi[j] / m[r];
        J(vo + nv_ + r, o + nm + j) += cp * A(k, r) * psi[j] / m[r];
      }
    }
  }
}

Eigen::MatrixXd VehicleModel::jacobian(double t, const Eigen::Ref<const Eigen::VectorXd>& s) const {
  check::size("s", s.size(), n_, "state_size()");
  const Eigen::VectorXd sc = s;
  Eigen::MatrixXd jac(n_, n_);
  mw_.jacobian(t, sc.data(), jac.data(), n_, nullptr, nullptr);
  add_vehicle_jacobian(jac.data(), n_);
  return jac;
}

Eigen::VectorXd VehicleModel::contact_forces(double t,
                                             const Eigen::Ref<const Eigen::VectorXd>& s) const {
  check::size("s", s.size(), n_, "state_size()");
  return mw_.contact_forces(t, s.head(nw_states_));
}

Eigen::VectorXd VehicleModel::primary_forces(const Eigen::Ref<const Eigen::VectorXd>& s) const {
  check::size("s", s.size(), n_, "state_size()");
  const Eigen::VectorXd sc = s;
  Eigen::VectorXd P(wheel_count());
  for (Eigen::Index k = 0; k < wheel_count(); ++k)
    P[k] = vehicle_.static_primary_forces()[k] + primary_dynamic(k, sc.data());
  return P;
}

Eigen::VectorXd VehicleModel::initial_state(InitialCondition ic) const {
  Eigen::VectorXd s = Eigen::VectorXd::Zero(n_);
  s.head(nw_states_) = mw_.initial_state(ic);
  return s;
}

Eigen::VectorXd VehicleModel::initial_state(InitialCondition ic,
                                            const std::optional<Eigen::VectorXd>& given) const {
  if (!given) return initial_state(ic);
  check::size("initial_condition", given->size(), n_, "state_size() of the model");
  check::finite("initial_condition", *given);
  return *given;
}

const Rk4StabilityLimit& VehicleModel::rk4_stability_limit() const {
  StabilityCache& c = *stability_;
  std::call_once(c.once, [&] {
    const Eigen::VectorXd x0 = initial_state();
    const Eigen::MatrixXd J = jacobian(0.0, x0);
    // The wheels' states first (the rest: the rail's and the vehicle's).
    c.limit = modalcpp::rk4_stability_limit(J, mw_.state_size() - 2 * mw_.track().mode_count());
  });
  return c.limit;
}

}  // namespace modalcpp
