// Vehicle (modalcpp/vehicle/vehicle.hpp): the three layouts, their checks, the static
// loads from gravity and the geometry, and the published parameter set.
#include "modalcpp/vehicle/vehicle.hpp"

#include <sstream>

#include "modalcpp/core/validation.hpp"

namespace modalcpp {

VehicleParameters VehicleParameters::manchester_benchmark() {
  // Iwnicki (1998), per rail (see the header).
  VehicleParameters p;
  p.body_mass = 32000.0 / 2.0;
  p.body_pitch_inertia = 1.97e6 / 2.0;
  p.bogie_mass = 2615.0 / 2.0;
  p.bogie_pitch_inertia = 1476.0 / 2.0;
  p.primary_stiffness = 1.2e6;
  p.primary_damping = 4.0e3;
  p.secondary_stiffness = 4.3e5;
  p.secondary_damping = 2.0e4;
  p.bogie_semi_spacing = 9.5;
  p.axle_semi_spacing = 1.28;
  return p;
}

namespace {

void check_wheels(const std::vector<ModalWheel>& wheels, std::size_t n, const char* what) {
  if (wheels.size() != n)
    check::size("wheels", static_cast<Eigen::Index>(wheels.size()), static_cast<Eigen::Index>(n),
                what);
}

// The mass (kg) behind a wheel's load point: 1 / sum of its rigid modes' load shapes^2.
double wheel_mass(const ModalWheel& w) {
  double inv = 0.0;
  const auto rigid = w.is_rigid();
  for (Eigen::Index i = 0; i < w.mode_count(); ++i)
    if (rigid[i]) inv += w.load_shapes()[i] * w.load_shapes()[i];
  if (!(inv > 0.0))
    check::fail("wheels", "each wheel needs a rigid mode that moves its load point (the hub), "
                          "which carries the primary suspension force");
  return 1.0 / inv;
}

void check_primary(const VehicleParameters& p) {
  check::positive("bogie_mass", p.bogie_mass);
  check::positive("primary_stiffness", p.primary_stiffness);
  check::non_negative("primary_damping", p.primary_damping);
}

void check_secondary(const VehicleParameters& p) {
  check::positive("body_mass", p.body_mass);
  check::positive("secondary_stiffness", p.secondary_stiffness);
  check::non_negative("secondary_damping", p.secondary_damping);
}

}  // namespace

Vehicle Vehicle::full(std::vector<ModalWheel> wheels, const VehicleParameters& p) {
  check_wheels(wheels, 4, "four wheels for a full vehicle (leading first)");
  check_primary(p);
  check_secondary(p);
  check::positive("body_pitch_inertia", p.body_pitch_inertia);
  check::positive("bogie_pitch_inertia", p.bogie_pitch_inertia);
  check::positive("bogie_semi_spacing", p.bogie_semi_spacing);
  check::positive("axle_semi_spacing", p.axle_semi_spacing);
  if (!(p.axle_semi_spacing < p.bogie_semi_spacing)) {
    std::ostringstream m;
    m << "must be smaller than bogie_semi_spacing (" << p.bogie_semi_spacing << " m), got "
      << p.axle_semi_spacing << " m: the two bogies' wheels would overlap";
    check::fail("axle_semi_spacing", m.str());
  }
  Vehicle v;
  v.kind_ = Kind::full;
  v.p_ = p;
  v.wheels_ = std::move(wheels);
  const double lc = p.bogie_semi_spacing, lt = p.axle_semi_spacing;
  const double pos[4] = {lc + lt, lc - lt, -lc + lt, -lc - lt};
  for (double x : pos) v.offsets_.push_back(x - pos[0]);
  v.mass_.resize(6);
  v.mass_ << p.body_mass, p.body_pitch_inertia, p.bogie_mass, p.bogie_pitch_inertia,
      p.bogie_mass, p.bogie_pitch_inertia;
  v.dof_names_ = {"body bounce", "body pitch", "bogie 0 bounce", "bogie 0 pitch",
                  "bogie 1 bounce", "bogie 1 pitch"};
  v.A_ = Eigen::MatrixXd::Zero(4, 6);
  for (int k = 0; k < 4; ++k) {
    const int j = k / 2;
    v.A_(k, 2 + 2 * j) = 1.0;
    v.A_(k, 3 + 2 * j) = (k % 2 == 0) ? lt : -lt;
  }
  v.B_ = Eigen::MatrixXd::Zero(2, 6);
  for (int j = 0; j < 2; ++j) {
    v.B_(j, 0) = 1.0;
    v.B_(j, 1) = j == 0 ? lc : -lc;
    v.B_(j, 2 + 2 * j) = -1.0;
  }
  v.S0_ = Eigen::VectorXd::Constant(2, 0.5 * p.body_mass * kGravity);
  v.P0_ = Eigen::VectorXd::Constant(4, 0.5 * (v.S0_[0] + p.bogie_mass * kGravity));
  v.finish();
  return v;
}

Vehicle Vehicle::bogie(std::vector<ModalWheel> wheels, const VehicleParameters& p,
                       double body_load) {
  check_wheels(wheels, 2, "two wheels for a bogie (leading first)");
  check_primary(p);
  check::positive("bogie_pitch_inertia", p.bogie_pitch_inertia);
  check::positive("axle_semi_spacing", p.axle_semi_spacing);
  check::non_negative("body_load", body_load);
  Vehicle v;
  v.kind_ = Kind::bogie;
  v.p_ = p;
  v.body_load_ = body_load;
  v.wheels_ = std::move(wheels);
  v.offsets_ = {0.0, -2.0 * p.axle_semi_spacing};
  v.mass_.resize(2);
  v.mass_ << p.bogie_mass, p.bogie_pitch_inertia;
  v.dof_names_ = {"bogie bounce", "bogie pitch"};
  v.A_.resize(2, 2);
  v.A_ << 1.0, p.axle_semi_spacing, 1.0, -p.axle_semi_spacing;
  v.B_ = Eigen::MatrixXd::Zero(0, 2);
  v.S0_ = Eigen::VectorXd::Zero(0);
  v.P0_ = Eigen::VectorXd::Constant(2, 0.5 * (body_load + p.bogie_mass * kGravity));
  v.finish();
  return v;
}

Vehicle Vehicle::quarter(ModalWheel wheel, double bogie_mass, double body_mass,
                         double primary_stiffness, double primary_damping,
                         double secondary_stiffness, double secondary_damping) {
  VehicleParameters p;
  p.bogie_mass = bogie_mass;
  p.body_mass = body_mass;
  p.primary_stiffness = primary_stiffness;
  p.primary_damping = primary_damping;
  p.secondary_stiffness = secondary_stiffness;
  p.secondary_damping = secondary_damping;
  check_primary(p);
  check_secondary(p);
  Vehicle v;
  v.kind_ = Kind::quarter;
  v.p_ = p;
  v.wheels_ = {std::move(wheel)};
  v.offsets_ = {0.0};
  v.mass_.resize(2);
  v.mass_ << body_mass, bogie_mass;
  v.dof_names_ = {"body bounce", "bogie bounce"};
  v.A_.resize(1, 2);
  v.A_ << 0.0, 1.0;
  v.B_.resize(1, 2);
  v.B_ << 1.0, -1.0;
  v.S0_ = Eigen::VectorXd::Constant(1, body_mass * kGravity);
  v.P0_ = Eigen::VectorXd::Constant(1, (body_mass + bogie_mass) * kGravity);
  v.finish();
  return v;
}

Vehicle Vehicle::quarter_of(ModalWheel wheel, const VehicleParameters& p) {
  return quarter(std::move(wheel), p.bogie_mass / 2.0, p.body_mass / 4.0, p.primary_stiffness,
                 p.primary_damping, p.secondary_stiffness / 2.0, p.secondary_damping / 2.0);
}

void Vehicle::finish() {
  const Eigen::Index n = wheel_count();
  wheel_mass_.resize(n);
  for (Eigen::Index k = 0; k < n; ++k) wheel_mass_[k] = wheel_mass(wheels_[static_cast<std::size_t>(k)]);
  W0_ = P0_ + kGravity * wheel_mass_;
}

double Vehicle::weight() const {
  double m = wheel_mass_.sum();
  switch (kind_) {
    case Kind::full: m += p_.body_mass + 2.0 * p_.bogie_mass; break;
    case Kind::bogie: m += p_.bogie_mass; break;
    case Kind::quarter: m += p_.body_mass + p_.bogie_mass; break;
  }
  return m * kGravity + (kind_ == Kind::bogie ? body_load_ : 0.0);
}

Eigen::MatrixXd Vehicle::stiffness() const {
  return p_.primary_stiffness * A_.transpose() * A_ +
         p_.secondary_stiffness * B_.transpose() * B_;
}

Eigen::MatrixXd Vehicle::damping() const {
  return p_.primary_damping * A_.transpose() * A_ + p_.secondary_damping * B_.transpose() * B_;
}

std::string Vehicle::describe() const {
  std::ostringstream s;
  switch (kind_) {
    case Kind::full: s << "Vehicle.full: body " << p_.body_mass << " kg, two bogies "; break;
    case Kind::bogie: s << "Vehicle.bogie: body load " << body_load_ << " N on one bogie "; break;
    case Kind::quarter: s << "Vehicle.quarter: body share " << p_.body_mass << " kg, bogie share "; break;
  }
  s << p_.bogie_mass << " kg, " << wheel_count() << " wheel(s); static wheel loads";
  for (Eigen::Index k = 0; k < W0_.size(); ++k) s << (k ? ", " : " ") << W0_[k];
  s << " N";
  return s.str();
}

}  // namespace modalcpp
