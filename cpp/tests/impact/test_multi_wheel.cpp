// MultiWheelModel: several wheels on one moving modal track (RK4). The quiet start under
// all the loads, one wheel against ImpactModel (the same equations, stage-by-stage RK4),
// wheels far apart against single wheels, bad input.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "modalcpp/contact.hpp"
#include "modalcpp/excitation.hpp"
#include "modalcpp/impact.hpp"
#include "modalcpp/track.hpp"
#include "modalcpp/wheel.hpp"
#include "test_helpers.hpp"

namespace modalcpp {
namespace {

const ModalTrack& track40() {  // 40 bays (24 m), 2 kHz band, origin 17.1 m
  static const ModalTrack mt =
      DiscreteSupportTrack(RailProperties::uic60(), SupportProperties::medium_pads(), 40, 8)
          .modal_track(2000.0, 17.1);
  return mt;
}

TEST(MultiWheel, QuietStartUnderAllLoadsIsAnEquilibrium) {
  const MultiWheelModel m({ModalWheel::representative(), ModalWheel::representative()},
                          track40(), HertzContact(), {Excitation()}, {1e5, 0.7e5}, {0.0, -2.5},
                          30.0);
  EXPECT_EQ(m.wheel_count(), 2);
  const Eigen::VectorXd s0 = m.initial_state();
  const Eigen::VectorXd f = m.contact_forces(0.0, s0);
  EXPECT_NEAR(f[0], 1e5, 1e-7);
  EXPECT_NEAR(f[1], 0.7e5, 1e-7);
  EXPECT_LT(m.rhs(0.0, s0).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(MultiWheel, OneWheelIsTheImpactModel) {
  const Excitation e = Excitation::dipped_joint(0.02, 0.5, 0.4);
  const MultiWheelModel m({ModalWheel::representative()}, track40(), HertzContact(), {e}, {1e5},
                          {0.0}, 120.0 / 3.6);
  const ImpactModel single(ModalWheel::representative(), track40(), HertzContact(), e, 1e5,
                           120.0 / 3.6);
  Rk4Options o;
  o.dt = 1e-6;
  o.output_dt = 1e-5;
  const MultiWheelResult a = m.simulate_rk4(0.02, o);
  const ImpactResult b = single.simulate_rk4(0.02, o);
  ASSERT_EQ(a.wheel_count(), 1);
  ASSERT_EQ(a.time.size(), b.time.size());
  EXPECT_LT((a.wheel(0).contact_force - b.contact_force).cwiseAbs().maxCoeff(),
            1e-9 * b.peak_force);
  EXPECT_NEAR(a.peak_force[0], b.peak_force, 1e-9 * b.peak_force);
  EXPECT_GT(b.peak_force, 1.5e5);
}

TEST(MultiWheel, BadInput) {
  const ModalWheel w = ModalWheel::representative();
  EXPECT_INVALID(MultiWheelModel({w, w}, TwoLayerTrack::uic60_medium(), HertzContact(),
                                 {Excitation()}, {1e5, 1e5}, {0.0, -2.5}, 30.0),
                 "track");
  EXPECT_INVALID(MultiWheelModel({w, w}, track40(), HertzContact(), {Excitation()}, {1e5},
                                 {0.0, -2.5}, 30.0),
                 "load");
  EXPECT_INVALID(MultiWheelModel({w, w}, track40(), HertzContact(), {Excitation()},
                                 {1e5, 1e5}, {1.0, -2.5}, 30.0),
                 "offsets");
  EXPECT_INVALID(MultiWheelModel({w, w}, track40(), HertzContact(), {Excitation()},
                                 {1e5, 1e5}, {0.0, -30.0}, 30.0),
                 "offsets");
  const MultiWheelModel m({w, w}, track40(), HertzContact(), {Excitation()}, {1e5, 1e5},
                          {0.0, -2.5}, 30.0);
  EXPECT_INVALID(m.simulate_rk4(1.0), "t_end");
}

}  // namespace
}  // namespace modalcpp

namespace modalcpp {
namespace {

// CVODE (Woodbury rank-2 Newton solve) against RK4 on two wheels 2.5 m apart over a joint.
TEST(MultiWheel, CvodeAgreesWithRk4) {
  const Excitation e = Excitation::dipped_joint(0.02, 0.5, 0.4);
  const MultiWheelModel m({ModalWheel::representative(), ModalWheel::representative()},
                          track40(), HertzContact(), {e}, {1e5, 0.9e5}, {0.0, -2.5},
                          120.0 / 3.6, 0.0);
  Rk4Options o;
  o.dt = 1e-6;
  o.output_dt = 1e-5;
  CvodeOptions c;
  c.rtol = 1e-9;
  c.output_dt = 1e-5;
  const MultiWheelResult a = m.simulate_rk4(0.015, o), b = m.simulate_cvode(0.015, c);
  ASSERT_EQ(b.wheel_count(), 2);
  ASSERT_EQ(a.time.size(), b.time.size());
  for (Eigen::Index k = 0; k < 2; ++k) {
    EXPECT_LT((a.contact_force.row(k) - b.contact_force.row(k)).cwiseAbs().maxCoeff(),
              1e-5 * a.peak_force[k]);
  }
  EXPECT_GT(b.stats.breakpoint_stops, 0);
  // Every internal step recorded (no output_dt) is the same integration: the samples at
  // the output times agree with the run on the grid to its tolerance.
  CvodeOptions every = c;
  every.output_dt.reset();
  const MultiWheelResult ev = m.simulate_cvode(0.015, every);
  EXPECT_GT(ev.time.size(), b.time.size());
  EXPECT_NEAR(ev.peak_force[1], b.peak_force[1], 1e-5 * b.peak_force[1]);
}

}  // namespace
}  // namespace modalcpp
