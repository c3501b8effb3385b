// A modal wheel loaded away from the contact point (the axle load at the hub of an FE
// wheel): the modal static deformation, the quiet start it gives and the balance check.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "modalcpp/contact.hpp"
#include "modalcpp/core/examples.hpp"
#include "modalcpp/excitation.hpp"
#include "modalcpp/impact/impact_model.hpp"
#include "modalcpp/modal/modes.hpp"
#include "modalcpp/track.hpp"
#include "modalcpp/wheel.hpp"
#include "test_helpers.hpp"

namespace modalcpp {
namespace {

// A free-free chain of five masses (kg) and springs (N/m), scaled like a wheel: the
// contact at the last mass, the load at the first.
struct ChainWheel {
  Eigen::MatrixXd M, K;
  Modes modes;
  Eigen::Index contact = 4, load = 0;
};

ChainWheel chain_wheel() {
  Eigen::VectorXd m(5), k(4);
  m << 150, 100, 100, 100, 150;
  k << 2e9, 1.5e9, 1.5e9, 2e9;
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(5, 5);
  for (int i = 0; i < 4; ++i) {
    K(i, i) += k[i];
    K(i + 1, i + 1) += k[i];
    K(i, i + 1) -= k[i];
    K(i + 1, i) -= k[i];
  }
  Eigen::MatrixXd M = m.asDiagonal();
  Modes modes = solve_modes(M, K);
  return {M, K, modes};
}

ModalWheel wheel_of(const ChainWheel& c, double zeta = 1e-3) {
  Eigen::VectorXd z = Eigen::VectorXd::Constant(c.modes.count(), zeta);
  return ModalWheel::from_modes(c.modes.omega(), c.modes.shapes().row(c.contact).transpose(), z,
                                c.modes.shapes().row(c.load).transpose());
}

TEST(WheelLoadAtHub, StaticDeformationModalIsPtMOfTheFeStaticDeformation) {
  const ChainWheel c = chain_wheel();
  const double W = 1e5;
  Eigen::VectorXd F = Eigen::VectorXd::Zero(5);
  F[c.load] = W;
  F[c.contact] = -W;  // the contact force pushes the wheel up
  // Independent: minimum-norm solution of K x = F, then M-orthogonalised to the rigid mode.
  Eigen::VectorXd x = c.K.completeOrthogonalDecomposition().solve(F);
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(5);
  x -= ones * (ones.dot(c.M * x) / ones.dot(c.M * ones));
  ASSERT_LT((c.K * x - F).norm(), 1e-9 * F.norm());
  const Eigen::VectorXd expected = c.modes.shapes().transpose() * c.M * x;
  const Eigen::VectorXd got = wheel_of(c).static_deformation_modal(W);
  EXPECT_LT((got - expected).norm(), 1e-9 * expected.norm());
  EXPECT_NEAR(got[0], 0.0, 1e-12 * expected.norm());  // rigid mode: no deformation
}

TEST(WheelLoadAtHub, QuietStartIsAnExactEquilibriumAndRigidOnlyIsNot) {
  const ChainWheel c = chain_wheel();
  const ImpactModel model(wheel_of(c), TwoLayerTrack::uic60_medium(), HertzContact(),
                          Excitation(), 1e5, 30.0);
  Excitation::Cursor cur = model.excitation().make_cursor();
  Eigen::VectorXd ds(model.state_size());
  const Eigen::VectorXd x0 = model.initial_state(InitialCondition::paper_transform);
  model.rhs(0.0, x0, ds, cur);
  const Eigen::Index nw = model.wheel_mode_count();
  const double scale = model.wheel().omega().maxCoeff() * x0.head(nw).cwiseAbs().maxCoeff();
  EXPECT_LT(ds.cwiseAbs().maxCoeff(), 1e-9 * scale);
  EXPECT_NEAR(model.compression(0.0, x0), model.static_compression(), 1e-12);

  const Eigen::VectorXd xr = model.initial_state(InitialCondition::rigid_only);
  model.rhs(0.0, xr, ds, cur);
  EXPECT_GT(ds.segment(nw, nw).cwiseAbs().maxCoeff(), 1e-3 * scale);

  Rk4Options o;
  o.dt = 2e-6;
  const ImpactResult quiet = model.simulate_rk4(0.02, o);
  o.initial_condition = InitialCondition::rigid_only;
  const ImpactResult rigid = model.simulate_rk4(0.02, o);
  const double dq = (quiet.contact_force.array() - 1e5).abs().maxCoeff();
  const double dr = (rigid.contact_force.array() - 1e5).abs().maxCoeff();
  EXPECT_LT(dq, 1e-6 * 1e5);
  EXPECT_GT(dr, 1e-2 * 1e5);
}

TEST(WheelLoadAtHub, FactoredAndStageByStageRk4AgreeWithTheLoadOffset) {
  const ChainWheel c = chain_wheel();
  const ImpactModel model(wheel_of(c), TwoLayerTrack::uic60_medium(), HertzContact(),
                          Excitation::dipped_joint(0.02, 0.5, 0.6), 1e5, 120.0 / 3.6);
  Rk4Options o;
  o.dt = 5e-6;
  o.initial_condition = InitialCondition::rigid_only;  // something happens from t = 0
  const ImpactResult a = model.simulate_rk4(0.04, o);
  o.factored_step = false;
  const ImpactResult b = model.simulate_rk4(0.04, o);
  ASSERT_EQ(a.time.size(), b.time.size());
  EXPECT_LT((a.contact_force - b.contact_force).cwiseAbs().maxCoeff(),
            1e-9 * b.contact_force.maxCoeff());
}

TEST(WheelLoadAtHub, GivenInitialStateIsUsedAndChecked) {
  const ChainWheel c = chain_wheel();
  const ImpactModel model(wheel_of(c), TwoLayerTrack::uic60_medium(), HertzContact(),
                          Excitation(), 1e5, 30.0);
  Rk4Options o;
  o.dt = 2e-6;
  o.initial_state = model.initial_state(InitialCondition::rigid_only);
  const ImpactResult given = model.simulate_rk4(0.005, o);
  o.initial_state.reset();
  o.initial_condition = InitialCondition::rigid_only;
  const ImpactResult named = model.simulate_rk4(0.005, o);
  EXPECT_EQ((given.contact_force - named.contact_force).cwiseAbs().maxCoeff(), 0.0);
  o.initial_state = Eigen::VectorXd::Zero(3);
  EXPECT_INVALID(model.simulate_rk4(0.005, o), "initial_condition");
  CvodeOptions co;
  co.initial_state = Eigen::VectorXd::Constant(model.state_size(), NAN);
  EXPECT_INVALID(model.simulate_cvode(0.005, co), "initial_condition");
}

TEST(WheelLoadAtHub, UnbalancedLoadOnARigidModeIsRefused) {
  const ChainWheel c = chain_wheel();
  Eigen::VectorXd psi = c.modes.shapes().row(c.load).transpose();
  psi[0] *= 1.5;  // the rigid mode would be pushed by W (psi - phi) != 0
  Eigen::VectorXd z = Eigen::VectorXd::Constant(c.modes.count(), 1e-3);
  EXPECT_INVALID(ModalWheel::from_modes(c.modes.omega(),
                                        c.modes.shapes().row(c.contact).transpose(), z, psi),
                 "load_shapes");
  EXPECT_INVALID(ModalWheel::from_modes(c.modes.omega(),
                                        c.modes.shapes().row(c.contact).transpose(), z,
                                        Eigen::VectorXd::Zero(2)),
                 "load_shapes");
}

TEST(WheelLoadAtHub, LoadAtTheContactLeavesThePaperModelUnchanged) {
  const ModalWheel w = ModalWheel::representative();
  EXPECT_TRUE(w.load_at_contact());
  EXPECT_EQ(w.static_deformation_modal(1e5).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((w.quiet_start_modal(1e-4, 1e5) - w.rigid_displacement_modal(1e-4)).norm(), 0.0);
}

}  // namespace
}  // namespace modalcpp
