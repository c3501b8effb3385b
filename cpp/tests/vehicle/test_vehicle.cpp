// Vehicle and VehicleModel: static loads from gravity and statics by hand, the quiet start
// as an equilibrium that stays one (RK4, CVODE), the Jacobian against finite
// differences, RK4 against CVODE, the soft-suspension limit against the constant-load
// MultiWheelModel, bad input.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>

#include "modalcpp/contact.hpp"
#include "modalcpp/excitation.hpp"
#include "modalcpp/impact.hpp"
#include "modalcpp/track.hpp"
#include "modalcpp/vehicle.hpp"
#include "modalcpp/wheel.hpp"
#include "test_helpers.hpp"

namespace modalcpp {
namespace {

ModalWheel rigid_wheel(double mass = 906.5) {
  return ModalWheel(mass, Eigen::VectorXd(0), Eigen::VectorXd(0), Eigen::VectorXd(0));
}

// The largest step <= cap below half the model's RK4 limit that divides output_dt.
double step_for(const ContactSystem& m, double cap, double output_dt) {
  const double h = std::min(cap, 0.5 * m.rk4_stability_limit().dt);
  return output_dt / std::ceil(output_dt / h - 1e-9);
}

const ModalTrack& long_track() {  // 45 bays (27 m), 800 Hz band, origin 24.5 m
  static const ModalTrack mt =
      DiscreteSupportTrack(RailProperties::uic60(), SupportProperties::medium_pads(), 45, 4)
          .modal_track(800.0, 24.5);
  return mt;
}

const ModalTrack& short_track() {  // 24 bays (14.4 m), 1.5 kHz band, origin 8.7 m
  static const ModalTrack mt =
      DiscreteSupportTrack(RailProperties::uic60(), SupportProperties::medium_pads(), 24, 6)
          .modal_track(1500.0, 8.7);
  return mt;
}

TEST(Vehicle, StaticLoadsFromGravityAndGeometry) {
  const VehicleParameters p = VehicleParameters::manchester_benchmark();
  const Vehicle v = Vehicle::full({rigid_wheel(), rigid_wheel(), rigid_wheel(), rigid_wheel()}, p);
  // By hand: each bogie carries half the body, each wheel half a bogie plus its own mass.
  const double W = (16000.0 / 4.0 + 1307.5 / 2.0 + 906.5) * 9.81;
  ASSERT_EQ(v.static_wheel_loads().size(), 4);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(v.static_wheel_loads()[k], W, 1e-9 * W);
  EXPECT_NEAR(v.static_wheel_loads().sum(), v.weight(), 1e-9 * v.weight());
  EXPECT_DOUBLE_EQ(v.offsets()[3], -2.0 * (9.5 + 1.28));
  EXPECT_NEAR(v.wheel_masses()[0], 906.5, 1e-9);
  // An FE-like wheel: the mass behind the load point from its rigid mode.
  const Vehicle q = Vehicle::quarter_of(ModalWheel::representative(), p);
  EXPECT_NEAR(q.static_wheel_loads()[0], q.weight(), 1e-9 * q.weight());
  const Vehicle b = Vehicle::bogie({rigid_wheel(), rigid_wheel()}, p, 8000.0 * 9.81);
  EXPECT_NEAR(b.static_wheel_loads()[0], W, 1e-9 * W);
}

TEST(Vehicle, BadInputNamesTheParameter) {
  VehicleParameters p = VehicleParameters::manchester_benchmark();
  const std::vector<ModalWheel> four(4, rigid_wheel());
  auto with = [&](double VehicleParameters::*f, double x) {
    VehicleParameters q = p;
    q.*f = x;
    return q;
  };
  EXPECT_INVALID(Vehicle::full(four, with(&VehicleParameters::body_mass, 0.0)), "body_mass");
  EXPECT_INVALID(Vehicle::full(four, with(&VehicleParameters::bogie_mass, -1.0)), "bogie_mass");
  EXPECT_INVALID(Vehicle::full(four, with(&VehicleParameters::primary_stiffness, 0.0)),
                 "primary_stiffness");
  EXPECT_INVALID(Vehicle::full(four, with(&VehicleParameters::secondary_stiffness, -5.0)),
                 "secondary_stiffness");
  EXPECT_INVALID(Vehicle::full(four, with(&VehicleParameters::body_pitch_inertia, 0.0)),
                 "body_pitch_inertia");
  EXPECT_INVALID(Vehicle::full(four, with(&VehicleParameters::primary_damping, -1.0)),
                 "primary_damping");
  EXPECT_INVALID(Vehicle::full(four, with(&VehicleParameters::axle_semi_spacing, 10.0)),
                 "axle_semi_spacing");
  EXPECT_INVALID(Vehicle::full({rigid_wheel()}, p), "wheels");
  EXPECT_INVALID(Vehicle::bogie({rigid_wheel(), rigid_wheel()}, p, -1.0), "body_load");
  EXPECT_INVALID(Vehicle::quarter(rigid_wheel(), 100.0, 0.0, 1e6, 0.0, 1e5, 0.0), "body_mass");
  // On the track: a vehicle longer than the rail, a start off it, a track without modes.
  const Vehicle v = Vehicle::full(four, p);
  EXPECT_INVALID(VehicleModel(v, short_track(), HertzContact(), {Excitation()}, 30.0), "vehicle");
  EXPECT_INVALID(VehicleModel(Vehicle::bogie({rigid_wheel(), rigid_wheel()}, p, 7e4),
                              short_track(), HertzContact(), {Excitation()}, 30.0, 100.0),
                 "start");
  EXPECT_INVALID(VehicleModel(Vehicle::quarter_of(rigid_wheel(), p), TwoLayerTrack::uic60_medium(),
                              HertzContact(), {Excitation()}, 30.0),
                 "track");
  const std::string m = modalcpp_test::invalid_argument_message(
      [&] { VehicleModel(v, short_track(), HertzContact(), {Excitation()}, 30.0); });
  EXPECT_NE(m.find("wheel 2"), std::string::npos) << m;
}

// The whole vehicle on a level rail: every contact force is the static share of the
// weight at t = 0 and stays so for 1 s. The vehicle is statically determinate, so its
// loads do not depend on the rail's deflection under each wheel; what moves them is
// dynamic: at t = 0 the wheels start to follow the slope of the rail's static deflection
// along the track, a velocity step V dz/dx that excites the suspension modes by about
// sqrt(k m) V dz/dx (measured: 1.5e-7 of the load at 1 mm/s, proportional to V). At
// 1 um/s that is below 1e-9 of the load.
TEST(VehicleModel, StaticsOnALevelRailRk4AndCvode) {
  const VehicleParameters p = VehicleParameters::manchester_benchmark();
  const Vehicle v = Vehicle::full({rigid_wheel(), rigid_wheel(), rigid_wheel(), rigid_wheel()}, p);
  for (const double speed : {1e-6, 1e-3}) {
    const double tol = speed < 1e-5 ? 1e-9 : 1e-6;  // relative to the load
    const VehicleModel m(v, long_track(), HertzContact(), {Excitation()}, speed);
    const Eigen::VectorXd s0 = m.initial_state();
    const Eigen::VectorXd f0 = m.contact_forces(0.0, s0);
    const Eigen::VectorXd W = v.static_wheel_loads();
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(f0[k], W[k], 1e-9 * W[k]);
    EXPECT_LT(m.rhs(0.0, s0).tail(12).cwiseAbs().maxCoeff(), 1e-12);
    Rk4Options o;
    o.output_dt = 1e-2;
    o.dt = step_for(m, 2e-5, *o.output_dt);
    const VehicleResult r = m.simulate_rk4(1.0, o);
    CvodeOptions c;
    c.output_dt = 1e-2;
    const VehicleResult rc = m.simulate_cvode(1.0, c);
    for (const VehicleResult* res : {&r, &rc}) {
      ASSERT_EQ(res->contact_force.rows(), 4);
      ASSERT_EQ(res->primary_force.rows(), 4);
      ASSERT_EQ(res->secondary_force.rows(), 2);
      ASSERT_EQ(res->vehicle_displacement.rows(), 6);
      ASSERT_EQ(res->time.size(), 101);
      for (int k = 0; k < 4; ++k) {
        const double dev = (res->contact_force.row(k).array() - W[k]).abs().maxCoeff();
        EXPECT_LT(dev, tol * W[k]) << res->stats.method << " wheel " << k << " speed " << speed;
        const double P0 = v.static_primary_forces()[k];
        EXPECT_LT((res->primary_force.row(k).array() - P0).abs().maxCoeff(), tol * W[k]);
        std::printf("statics %s V=%g m/s wheel %d: max |f - W| / W = %.2e\n",
                    res->stats.method.c_str(), speed, k, dev / W[k]);
      }
      EXPECT_NEAR(res->secondary_force(0, 0), 8000.0 * 9.81, 1e-6);
    }
  }
}

TEST(VehicleModel, JacobianMatchesFiniteDifferences) {
  const VehicleParameters p = VehicleParameters::manchester_benchmark();
  const Vehicle v = Vehicle::bogie({ModalWheel::representative(), ModalWheel::representative()},
                                   p, 8000.0 * 9.81);
  const VehicleModel m(v, short_track(), HertzContact(), {Excitation::dipped_joint(0.02, 0.5, 0.4)},
                       30.0);
  Eigen::VectorXd s = m.initial_state();
  // A state off the equilibrium: perturb the vehicle and the wheels' rigid modes.
  const Eigen::Index vo = m.vehicle_offset();
  s.segment(vo, 4) << 1e-5, 2e-5, 0.01, -0.02;
  s[0] += 2e-6 * std::sqrt(906.5);
  const double t = 1e-3;
  const Eigen::MatrixXd J = m.jacobian(t, s);
  Eigen::MatrixXd Jfd(s.size(), s.size());
  for (Eigen::Index j = 0; j < s.size(); ++j) {
    const double h = 1e-7 * std::max(1.0, std::abs(s[j]));
    Eigen::VectorXd a = s, b = s;
    a[j] += h;
    b[j] -= h;
    Jfd.col(j) = (m.rhs(t, a) - m.rhs(t, b)) / (2.0 * h);
  }
  EXPECT_LT((J - Jfd).cwiseAbs().maxCoeff(), 1e-5 * J.cwiseAbs().maxCoeff());
  // The vehicle's block in particular (exact in the FD: linear there).
  EXPECT_LT((J.bottomRows(4) - Jfd.bottomRows(4)).cwiseAbs().maxCoeff(),
            1e-6 * J.bottomRows(4).cwiseAbs().maxCoeff());
}

TEST(VehicleModel, BogiePassingAJointRk4AgreesWithCvode) {
  const VehicleParameters p = VehicleParameters::manchester_benchmark();
  const Vehicle v = Vehicle::bogie({ModalWheel::representative(), ModalWheel::representative()},
                                   p, 8000.0 * 9.81);
  const VehicleModel m(v, short_track(), HertzContact(), {Excitation::dipped_joint(0.02, 0.5, 0.4)},
                       120.0 / 3.6, -0.2);
  const Rk4StabilityLimit& lim = m.rk4_stability_limit();
  EXPECT_GT(lim.dt, 0.0);
  Rk4Options o;
  o.output_dt = 1e-5;
  o.dt = step_for(m, 2e-6, *o.output_dt);
  const VehicleResult a = m.simulate_rk4(0.12, o);
  CvodeOptions c;
  c.rtol = 1e-7;
  c.output_dt = 1e-5;
  const VehicleResult b = m.simulate_cvode(0.12, c);
  ASSERT_EQ(a.time.size(), b.time.size());
  std::printf("bogie at 120 km/h: RK4 limit %.3g s (%s), dt %.3g s; peaks %.6g, %.6g N; "
              "max |rk4 - cvode| %.3g, %.3g N\n", lim.dt, lim.description.c_str(), o.dt,
              a.peak_force[0], a.peak_force[1],
              (a.contact_force.row(0) - b.contact_force.row(0)).cwiseAbs().maxCoeff(),
              (a.contact_force.row(1) - b.contact_force.row(1)).cwiseAbs().maxCoeff());
  for (int k = 0; k < 2; ++k) {
    EXPECT_GT(a.peak_force[k], 1.2 * v.static_wheel_loads()[k]);  // the joint is felt
    EXPECT_LT((a.contact_force.row(k) - b.contact_force.row(k)).cwiseAbs().maxCoeff(),
              2e-3 * a.peak_force[k]);
  }
  EXPECT_LT((a.primary_force - b.primary_force).cwiseAbs().maxCoeff(),
            2e-3 * (a.primary_force.cwiseAbs().maxCoeff()));
  // The vehicle moves: the bogie's bounce and the primary forces respond.
  EXPECT_GT(a.vehicle_displacement.row(0).cwiseAbs().maxCoeff(), 1e-7);
  EXPECT_GT((a.primary_force.row(0).array() - v.static_primary_forces()[0]).abs().maxCoeff(), 10.0);
}

// Primary and secondary stiffness (and damping) -> 0 with the static loads kept: the
// contact forces tend to the constant-load model's (MultiWheelModel with the same loads).
TEST(VehicleModel, SoftSuspensionTendsToTheConstantLoadModel) {
  VehicleParameters p = VehicleParameters::manchester_benchmark();
  const Excitation e = Excitation::dipped_joint(0.02, 0.5, 0.4);
  const std::vector<ModalWheel> wheels{ModalWheel::representative(), ModalWheel::representative()};
  Rk4Options o;
  o.output_dt = 1e-5;
  double last = 0.0;
  for (double scale : {1.0, 1e-2, 1e-4}) {
    VehicleParameters q = p;
    q.primary_stiffness *= scale;
    q.primary_damping *= scale;
    const Vehicle v = Vehicle::bogie(wheels, q, 8000.0 * 9.81);
    const VehicleModel m(v, short_track(), HertzContact(), {e}, 120.0 / 3.6, -0.2);
    const MultiWheelModel ref(wheels, short_track(), HertzContact(), {e},
                              {v.static_wheel_loads()[0], v.static_wheel_loads()[1]},
                              v.offsets(), 120.0 / 3.6, -0.2);
    o.dt = step_for(m, 2e-6, *o.output_dt);
    const VehicleResult a = m.simulate_rk4(0.1, o);
    const MultiWheelResult b = ref.simulate_rk4(0.1, o);
    const double dev = (a.contact_force - b.contact_force).cwiseAbs().maxCoeff() / b.peak_force.maxCoeff();
    std::printf("soft bogie: k_p x %g: max |f - f_const| / peak = %.2e\n", scale, dev);
    if (scale == 1.0) {
      EXPECT_GT(dev, 1e-3);  // the real suspension makes a difference
    } else {
      EXPECT_LT(dev, last);  // and the difference shrinks with the stiffness
    }
    last = dev;
  }
  EXPECT_LT(last, 5e-3);
}

// The same limit for a quarter vehicle, primary and secondary together.
TEST(VehicleModel, SoftQuarterVehicleTendsToTheConstantLoadModel) {
  const VehicleParameters p = VehicleParameters::manchester_benchmark();
  const Excitation e = Excitation::dipped_joint(0.02, 0.5, 0.4);
  const ModalWheel w = ModalWheel::representative();
  Rk4Options o;
  o.output_dt = 1e-5;
  std::vector<double> devs;
  for (double scale : {1.0, 1e-3}) {
    const Vehicle v = Vehicle::quarter(w, p.bogie_mass / 2, p.body_mass / 4,
                                       scale * p.primary_stiffness, scale * p.primary_damping,
                                       scale * p.secondary_stiffness / 2,
                                       scale * p.secondary_damping / 2);
    const VehicleModel m(v, short_track(), HertzContact(), {e}, 120.0 / 3.6, -0.2);
    const ImpactModel ref(w, short_track(), HertzContact(), e, v.static_wheel_loads()[0],
                          120.0 / 3.6, -0.2);
    o.dt = step_for(m, 2e-6, *o.output_dt);
    const VehicleResult a = m.simulate_rk4(0.05, o);
    const ImpactResult b = ref.simulate_rk4(0.05, o);
    devs.push_back((a.contact_force.row(0).transpose() - b.contact_force).cwiseAbs().maxCoeff() /
                   b.peak_force);
  }
  std::printf("soft quarter: x1 %.2e, x1e-3 %.2e\n", devs[0], devs[1]);
  EXPECT_GT(devs[0], 1e-3);
  EXPECT_LT(devs[1], 5e-3);
  EXPECT_LT(devs[1], 0.1 * devs[0]);
}

}  // namespace
}  // namespace modalcpp
