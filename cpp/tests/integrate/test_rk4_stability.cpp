// The RK4 stability limit (rk4_stability.hpp, ImpactModel::rk4_stability_limit), the
// refusal of a larger dt, the divergence guard, the interrupt callback and the bound on
// recorded output.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <iostream>
#include <limits>

#include "modalcpp/contact.hpp"
#include "modalcpp/excitation.hpp"
#include "modalcpp/impact/impact_model.hpp"
#include "modalcpp/integrate/rk4_stability.hpp"
#include "modalcpp/track.hpp"
#include "modalcpp/wheel.hpp"
#include "test_helpers.hpp"

namespace modalcpp {
namespace {

using modalcpp_test::kTwoPi;
using cplx = std::complex<double>;

TEST(Rk4Stability, PolynomialIsTheTaylorSeriesOfExpToFourthOrder) {
  for (cplx z : {cplx(0.01, 0.0), cplx(-0.003, 0.02), cplx(0.0, -0.01)}) {
    EXPECT_LT(std::abs(rk4_stability_polynomial(z) - std::exp(z)), 2.0 * std::pow(std::abs(z), 5) / 120.0);
  }
  EXPECT_EQ(rk4_stability_polynomial(cplx(0.0, 0.0)), cplx(1.0, 0.0));
  // |R(i y)|^2 = 1 - y^6/72 + y^8/576: 1 at y = 2 sqrt 2.
  EXPECT_NEAR(std::abs(rk4_stability_polynomial(cplx(0.0, 2.0 * std::sqrt(2.0)))), 1.0, 1e-14);
}

TEST(Rk4Stability, StableStepOnTheAxes) {
  const double w = 3.0e4;
  EXPECT_NEAR(rk4_stable_step(cplx(0.0, w)), 2.0 * std::sqrt(2.0) / w, 1e-15 / w);
  EXPECT_NEAR(rk4_stable_step(cplx(1e-9, -w)), 2.0 * std::sqrt(2.0) / w, 1e-15 / w);
  // Real axis: R(-x) = 1 - x + x^2/2 - x^3/6 + x^4/24 = 1 again at x = 2.785293563405...
  // (the real root of x^3 - 4 x^2 + 12 x - 24 = 0).
  const double a = 1.0e3;
  const double h = rk4_stable_step(cplx(-a, 0.0));
  const double x = h * a;
  EXPECT_NEAR(x, 2.785293563405282, 1e-9);
  EXPECT_NEAR(x * x * x - 4 * x * x + 12 * x - 24, 0.0, 1e-8);
  EXPECT_NEAR(std::real(rk4_stability_polynomial(cplx(-x, 0.0))), 1.0, 1e-9);
  EXPECT_TRUE(std::isinf(rk4_stable_step(cplx(0.0, 0.0))));
  EXPECT_TRUE(std::isinf(rk4_stable_step(cplx(5.0, 0.0))));
  // A damped mode: |R| <= 1 up to the step found, > 1 just beyond.
  const cplx lam(-0.05 * w, w);
  const double hs = rk4_stable_step(lam);
  EXPECT_LE(std::abs(rk4_stability_polynomial(lam * hs)), 1.0 + 1e-12);
  EXPECT_GT(std::abs(rk4_stability_polynomial(lam * hs * (1.0 + 1e-6))), 1.0);
  for (int k = 1; k <= 100; ++k)
    EXPECT_LE(std::abs(rk4_stability_polynomial(lam * (hs * k / 100.0))), 1.0 + 1e-12);
}

TEST(Rk4Stability, LimitOfBlockDiagonalSystemNamesTheFastestMode) {
  // Two undamped oscillators (100 and 1000 rad/s); the fast one in the second block.
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(4, 4);
  J(0, 1) = 1.0;
  J(1, 0) = -1e4;
  J(2, 3) = 1.0;
  J(3, 2) = -1e6;
  const Rk4StabilityLimit lim = rk4_stability_limit(J, 2);
  EXPECT_NEAR(lim.dt, 2.0 * std::sqrt(2.0) / 1000.0, 1e-12);
  EXPECT_NEAR(lim.frequency_hz, 1000.0 / kTwoPi, 1e-9);
  EXPECT_NEAR(lim.wheel_participation, 0.0, 1e-9);
  EXPECT_NE(lim.description.find("track mode"), std::string::npos) << lim.description;
  const Rk4StabilityLimit lim2 = rk4_stability_limit(J, 4);
  EXPECT_NEAR(lim2.wheel_participation, 1.0, 1e-9);
  EXPECT_NE(lim2.description.find("159 Hz wheel mode"), std::string::npos) << lim2.description;
  EXPECT_INVALID(rk4_stability_limit(Eigen::MatrixXd::Zero(2, 3), 1), "J");
}

// A rigid wheel (mass M) on a lumped rail (mass m, spring k_t, undamped) through the
// linearised Hertz spring k_H: a two-degree-of-freedom system in closed form.
TEST(Rk4Stability, ModelLimitMatchesTwoMassClosedForm) {
  const double M = 600.0, m = 150.0, kt = 2e8, W = 1e5;
  const ModalWheel wheel(M, Eigen::VectorXd(0), Eigen::VectorXd(0), Eigen::VectorXd(0));
  const HertzContact contact;
  const ImpactModel model(wheel, LumpedTrack(m, kt, 0.0), contact, Excitation(), W);
  const double kh = contact.linear_stiffness(W);
  const double b = kh * m + (kh + kt) * M, c = kh * kt;
  const double w2 = (b + std::sqrt(b * b - 4.0 * M * m * c)) / (2.0 * M * m);
  const Rk4StabilityLimit& lim = model.rk4_stability_limit();
  EXPECT_NEAR(lim.dt, 2.0 * std::sqrt(2.0) / std::sqrt(w2), 1e-9 * lim.dt);
  EXPECT_NEAR(lim.frequency_hz, std::sqrt(w2) / kTwoPi, 1e-6 * lim.frequency_hz);
  // The fast mode is the light rail bouncing on the contact spring: mostly track.
  EXPECT_LT(lim.wheel_participation, 0.5);
  // The same as the limit of the Jacobian at the quiet start.
  const Rk4StabilityLimit again =
      rk4_stability_limit(model.jacobian(0.0, model.initial_state()), 2);
  EXPECT_NEAR(again.dt, lim.dt, 1e-12 * lim.dt);
}

ImpactModel default_dipped() {
  return ImpactModel(ModalWheel::representative(), TwoLayerTrack::uic60_medium(), HertzContact(),
                     Excitation::dipped_joint(0.02, 0.5, 0.6), 1e5, 120.0 / 3.6, 0.0);
}

TEST(Rk4Stability, DefaultCaseIsSetByTheTopWheelMode) {
  const ImpactModel m = default_dipped();
  const Rk4StabilityLimit& lim = m.rk4_stability_limit();
  std::cout << "default case: RK4 stability limit " << lim.dt << " s set by " << lim.description
            << " (eigenvalue " << lim.eigenvalue << " 1/s)\n";
  // Bounded by the top wheel mode alone (4950 Hz: 2 sqrt 2 / omega = 9.09e-5 s); the
  // contact spring stiffens the coupled system, so the limit is below that.
  EXPECT_LT(lim.dt, 2.0 * std::sqrt(2.0) / (kTwoPi * 4950.0));
  EXPECT_GT(lim.dt, 1e-5);
  EXPECT_GT(lim.wheel_participation, 0.5);
  // The case: dt = 1e-4 s returned 1.8 MN; now refused, naming dt and the limit.
  Rk4Options o;
  o.dt = 1e-4;
  try {
    m.simulate_rk4(0.03, o);
    ADD_FAILURE() << "dt = 1e-4 s was not refused";
  } catch (const InvalidArgument& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind("dt: 0.0001 s exceeds the RK4 stability limit", 0), 0u) << msg;
    EXPECT_NE(msg.find("wheel mode"), std::string::npos) << msg;
    EXPECT_NE(msg.find("method='cvode'"), std::string::npos) << msg;
  }
  // Run anyway: the top wheel mode grows while the wheel is off the rail, and the guard
  // stops it once the wheel is 1000 static compressions (0.1 m) above the rail.
  o.check_stability = false;
  try {
    m.simulate_rk4(0.03, o);
    ADD_FAILURE() << "dt = 1e-4 s did not diverge";
  } catch (const SolverError& e) {
    EXPECT_EQ(e.flag(), "RK4_DIVERGED");
    EXPECT_NE(std::string(e.what()).find("above the rail"), std::string::npos) << e.what();
  }
}

// The limit is tight: on a level rail started slightly off equilibrium, RK4 at 0.99 of
// the limit stays bounded; at 1.01 of it (check bypassed) it grows until the divergence
// guard stops it, and with the check on it is refused.
TEST(Rk4Stability, LimitIsTightJustBelowRunsJustAboveDiverges) {
  const ImpactModel m(ModalWheel::representative(), TwoLayerTrack::uic60_medium(), HertzContact(),
                      Excitation(), 1e5, 120.0 / 3.6, 0.0);
  const double lim = m.rk4_stability_limit().dt;
  Eigen::VectorXd x0 = m.initial_state();
  x0.segment(m.wheel_mode_count(), m.wheel_mode_count()).array() += 1e-4;  // modal velocities
  Rk4Options o;
  o.initial_state = x0;
  o.dt = 0.99 * lim;
  const ImpactResult below = m.simulate_rk4(0.5, o);
  const double dev0 = std::abs(below.contact_force[1] - 1e5);
  const double dev = (below.contact_force.array() - 1e5).abs().maxCoeff();
  std::cout << "dt = 0.99 x limit: max |F - W| = " << dev << " N over 0.5 s\n";
  EXPECT_GT(dev, 0.0);
  EXPECT_LT(dev, 1e4);  // bounded (the perturbation's own response, no growth)
  EXPECT_LT((below.contact_force.tail(1000).array() - 1e5).abs().maxCoeff(),
            2.0 * (below.contact_force.head(1000).array() - 1e5).abs().maxCoeff() + dev0);

  o.dt = 1.01 * lim;
  EXPECT_INVALID(m.simulate_rk4(0.5, o), "dt");
  o.check_stability = false;
  try {
    m.simulate_rk4(0.5, o);
    ADD_FAILURE() << "RK4 at 1.01 x the stability limit did not diverge";
  } catch (const SolverError& e) {
    EXPECT_EQ(e.flag(), "RK4_DIVERGED");
    EXPECT_EQ(std::string(e.what()).rfind("RK4 diverged at t = ", 0), 0u) << e.what();
    EXPECT_GT(e.time(), 0.0);
    EXPECT_LT(e.time(), 0.5);
  }
}

TEST(Rk4Stability, ExplodingInitialStateRaisesSolverError) {
  const ImpactModel m = default_dipped();
  Eigen::VectorXd x0 = m.initial_state();
  x0.head(m.wheel_mode_count()) *= 200.0;  // compression ~0.2 m: ~1e5 x W
  Rk4Options o;
  o.dt = 1e-6;
  o.initial_state = x0;
  try {
    m.simulate_rk4(0.01, o);
    ADD_FAILURE() << "no SolverError";
  } catch (const SolverError& e) {
    EXPECT_EQ(e.flag(), "RK4_DIVERGED");
    EXPECT_NE(std::string(e.what()).find("x the static load"), std::string::npos) << e.what();
  }
}

TEST(Rk4Stability, ModalTrackLimitComesFromTheTrackModesToo) {
  const ModalTrack mt =
      DiscreteSupportTrack(RailProperties::uic60(), SupportProperties::medium_pads(), 8, 6)
          .modal_track(12000.0);
  const ImpactModel m(ModalWheel::representative(), mt, HertzContact(), Excitation(), 1e5, 30.0);
  const Rk4StabilityLimit& lim = m.rk4_stability_limit();
  const double w_top = mt.omega().maxCoeff();
  std::cout << "modal track to 12 kHz (top mode " << w_top / kTwoPi << " Hz): limit " << lim.dt
            << " s set by " << lim.description << "\n";
  EXPECT_GT(w_top / kTwoPi, 4950.0);
  EXPECT_LT(lim.wheel_participation, 0.5);
  EXPECT_NE(lim.description.find("track mode"), std::string::npos) << lim.description;
  // Set by the top track mode: near its frequency, and near the undamped bound 2 sqrt 2 /
  // omega (its damping moves the RK4 boundary slightly into the left half plane).
  EXPECT_NEAR(lim.frequency_hz, w_top / kTwoPi, 0.01 * w_top / kTwoPi);
  EXPECT_NEAR(lim.dt, 2.0 * std::sqrt(2.0) / w_top, 0.02 * lim.dt);
  const Rk4StabilityLimit again = rk4_stability_limit(m.jacobian(0.0, m.initial_state()),
                                                      2 * m.wheel_mode_count());
  EXPECT_NEAR(again.dt, lim.dt, 1e-9 * lim.dt);
}

TEST(Rk4Stability, CopiesShareTheLimit) {
  const ImpactModel a = default_dipped();
  const ImpactModel b = a;
  EXPECT_EQ(&a.rk4_stability_limit(), &b.rk4_stability_limit());
}

TEST(Interrupt, Rk4StopsOnTheKthPoll) {
  const ImpactModel m = default_dipped();
  int polls = 0;
  Rk4Options o;
  o.dt = 1e-6;
  o.interrupt_period = 0.0;  // poll at every check: every 256 steps
  o.interrupt = [&] { return ++polls == 3; };
  try {
    m.simulate_rk4(0.03, o);
    ADD_FAILURE() << "not interrupted";
  } catch (const Interrupted& e) {
    EXPECT_EQ(e.flag(), "INTERRUPTED");
    EXPECT_NEAR(e.time(), 3 * 256 * 1e-6, 1e-12);
  }
  EXPECT_EQ(polls, 3);
  // A callback that never fires leaves the result unchanged.
  o.interrupt = [] { return false; };
  Rk4Options plain;
  plain.dt = 1e-6;
  EXPECT_EQ(m.simulate_rk4(0.01, o).peak_force, m.simulate_rk4(0.01, plain).peak_force);
}

TEST(Interrupt, CvodeStopsOnTheKthPoll) {
  const ImpactModel m = default_dipped();
  int polls = 0;
  CvodeOptions o;
  o.interrupt_period = 0.0;
  o.interrupt = [&] { return ++polls == 4; };
  try {
    m.simulate_cvode(0.03, o);
    ADD_FAILURE() << "not interrupted";
  } catch (const Interrupted& e) {
    EXPECT_EQ(e.flag(), "INTERRUPTED");
    EXPECT_GT(e.time(), 0.0);
    EXPECT_LT(e.time(), 0.03);
  }
  EXPECT_EQ(polls, 4);
}

TEST(OutputBound, HugeOutputIsRefusedUpFront) {
  const ImpactModel m = default_dipped();
  Rk4Options o;
  o.dt = 1e-8;  // 1e10 steps to t_end = 100 s, every one recorded: 480 GB
  try {
    m.simulate_rk4(100.0, o);
    ADD_FAILURE() << "not refused";
  } catch (const InvalidArgument& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind("output_dt: not set", 0), 0u) << msg;
    EXPECT_NE(msg.find("1e+10 samples x 48 bytes = 4.8e+11 bytes"), std::string::npos) << msg;
  }
  o.output_dt = 1e-7;  // 1e9 samples: 48 GB
  EXPECT_INVALID(m.simulate_rk4(100.0, o), "output_dt");
  CvodeOptions c;
  c.output_dt = 1e-9;
  EXPECT_INVALID(m.simulate_cvode(100.0, c), "output_dt");
}

}  // namespace
}  // namespace modalcpp
