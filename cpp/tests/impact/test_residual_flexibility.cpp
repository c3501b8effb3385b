// ImpactModel with a residual flexibility in series with the Hertz spring (wheel r_cc,
// r_cl; moving modal track c_r(x)): the series equation per right-hand side, the quiet
// start, the Jacobian, RK4 (factored and stage by stage) against CVODE, the stability
// limit, and residual_flexibility off giving today's model.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <iostream>

#include "modalcpp/contact.hpp"
#include "modalcpp/excitation.hpp"
#include "modalcpp/impact/impact_model.hpp"
#include "modalcpp/track.hpp"
#include "modalcpp/wheel.hpp"
#include "test_helpers.hpp"

namespace modalcpp {
namespace {

// The representative wheel with a residual flexibility of the size the FE disc wheel
// has (about 1e-10 m/N at the contact; a different load value exercises the offset).
ModalWheel residual_wheel() {
  return ModalWheel::representative().with_residual_flexibility(1.0e-10, 0.4e-10);
}

const ModalTrack& short_track_with_residual() {
  static const ModalTrack mt =
      DiscreteSupportTrack(RailProperties::uic60(), SupportProperties::medium_pads(), 20, 12)
          .modal_track(3000.0);
  return mt;
}

// The series equation by bisection on delta: delta + c c_h delta^1.5 = u.
double delta_by_bisection(double c_h, double u, double c) {
  double lo = 0.0, hi = u;
  for (int i = 0; i < 200; ++i) {
    const double d = 0.5 * (lo + hi);
    (d + c * c_h * d * std::sqrt(d) > u ? hi : lo) = d;
  }
  return 0.5 * (lo + hi);
}

TEST(ResidualFlexibility, CompressionSolvesTheSeriesEquation) {
  const ModalTrack& mt = short_track_with_residual();
  ASSERT_TRUE(mt.has_residual_flexibility());
  const ModalWheel w = residual_wheel();
  // A small harmonic excitation (20 um): the perturbed quiet state stays in contact.
  const ImpactModel m(w, mt, HertzContact(), Excitation::harmonic(2e-5, 0.5), 1e5, 30.0, 0.0);
  ASSERT_TRUE(m.has_residual_flexibility());
  Eigen::VectorXd s = m.initial_state();
  for (Eigen::Index i = 0; i < s.size(); ++i) s[i] *= 1.0 + 1e-5 * std::sin(0.7 * i);
  for (double t : {0.0, 0.00123, 0.011}) {
    const double x = m.contact_position(t);
    const double c = w.residual_flexibility() + mt.residual_at(x);
    EXPECT_DOUBLE_EQ(m.series_flexibility(t), c);
    // The free compression by hand: phi . y + W r_cl - x_r - r.
    Excitation::Cursor cur = m.excitation().make_cursor();
    double slope;
    const double r = m.excitation_raw(t, cur, slope);
    const double u = m.wheel_displacement(s) + 1e5 * w.load_residual_flexibility() -
                     m.rail_displacement(s, t) - r;
    ASSERT_GT(u, 0.0);
    const double delta = m.compression(t, s);
    EXPECT_NEAR(delta, delta_by_bisection(9.41e10, u, c), 1e-13 * u);
    // The recorded contact point: displacements with their residual parts, delta between.
    const ImpactModel::ContactPoint p = m.contact_point_raw(t, s.data(), cur);
    EXPECT_NEAR(p.compression, delta, 1e-15 * u);
    EXPECT_NEAR(p.force, 9.41e10 * delta * std::sqrt(delta), 1e-12 * p.force);
    EXPECT_NEAR(p.wheel_displacement - p.rail_displacement - p.excitation, delta, 1e-12 * u);
    EXPECT_NEAR(p.rail_displacement, m.rail_displacement(s, t) + mt.residual_at(x) * p.force,
                1e-12 * p.rail_displacement);
  }
}

TEST(ResidualFlexibility, QuietStartIsExactOnLevelRail) {
  const double W = 1e5;
  const ModalWheel w = residual_wheel();
  // Time-invariant track: factored RK4, stage-by-stage RK4 and CVODE.
  const ImpactModel m(w, TwoLayerTrack::uic60_medium(), HertzContact(), Excitation(), W, 30.0);
  const Eigen::VectorXd x0 = m.initial_state();
  EXPECT_NEAR(m.compression(0.0, x0), m.static_compression(), 1e-12 * m.static_compression());
  Rk4Options o;
  o.dt = 2e-6;
  for (bool factored : {true, false}) {
    o.factored_step = factored;
    const ImpactResult r = m.simulate_rk4(0.01, o);
    EXPECT_LT((r.contact_force.array() - W).abs().maxCoeff(), 1e-9 * W) << factored;
  }
  CvodeOptions co;
  co.output_dt = 1e-4;
  const ImpactResult rc = m.simulate_cvode(0.01, co);
  EXPECT_LT((rc.contact_force.array() - W).abs().maxCoeff(), 1e-9 * W);
  // Moving modal track with its own residual: an equilibrium at t = 0 (the rail at its
  // FE static deflection, the wheel's contact point W (r_cl - r_cc) above phi . y).
  const ModalTrack& mt = short_track_with_residual();
  const ImpactModel mm(w, mt, HertzContact(), Excitation(), W, 30.0);
  const Eigen::VectorXd s0 = mm.initial_state();
  Eigen::VectorXd ds(mm.state_size());
  Excitation::Cursor c = mm.excitation().make_cursor();
  mm.rhs(0.0, s0, ds, c);
  EXPECT_LT(ds.cwiseAbs().maxCoeff(), 1e-9 * W * mt.shapes_at(mt.excitation_origin()).cwiseAbs().maxCoeff());
  EXPECT_NEAR(mm.compression(0.0, s0), mm.static_compression(), 1e-12 * mm.static_compression());
  const ImpactModel::ContactPoint p = mm.contact_point_raw(0.0, s0.data(), c);
  EXPECT_NEAR(p.rail_displacement,
              DiscreteSupportTrack(RailProperties::uic60(), SupportProperties::medium_pads(), 20, 12)
                  .static_flexibility(mt.excitation_origin()) * W,
              1e-9 * p.rail_displacement);
}

TEST(ResidualFlexibility, JacobianUsesTheSeriesTangent) {
  const ImpactModel m(residual_wheel(), TwoLayerTrack::uic60_medium(), HertzContact(),
                      Excitation::harmonic(2e-5, 0.5), 1e5, 30.0, 0.0);
  Eigen::VectorXd s = m.initial_state();
  const Eigen::Index n = m.state_size();
  for (Eigen::Index i = 0; i < n; ++i) s[i] *= 1.0 + 1e-5 * std::sin(1.3 * i);
  const double t = 0.004;
  ASSERT_GT(m.compression(t, s), 0.0);
  const Eigen::MatrixXd J = m.jacobian(t, s);
  Excitation::Cursor c = m.excitation().make_cursor();
  Eigen::VectorXd fp(n), fm(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    const double h = std::max(1e-7 * std::abs(s[j]), 1e-12);
    Eigen::VectorXd sp = s, sm = s;
    sp[j] += h;
    sm[j] -= h;
    m.rhs(t, sp, fp, c);
    m.rhs(t, sm, fm, c);
    const Eigen::VectorXd col = (fp - fm) / (2 * h);
    for (Eigen::Index i = 0; i < n; ++i) {
      const double scale = std::max(J.row(i).cwiseAbs().maxCoeff(), 1.0);
      EXPECT_LT(std::abs(J(i, j) - col[i]), 1e-5 * scale) << i << ", " << j;
    }
  }
  // The contact stiffness is k_H / (1 + k_H c), below the Hertz tangent.
  const double delta = m.compression(t, s);
  const double kh = m.contact().stiffness(delta);
  const double ks = m.contact_stiffness_raw(t, s.data(), c);
  EXPECT_NEAR(ks, kh / (1.0 + kh * m.series_flexibility(t)), 1e-14 * kh);
  EXPECT_LT(ks, kh);
}

TEST(ResidualFlexibility, Rk4FactoredStageByStageAndCvodeAgreeOnADippedJoint) {
  const ImpactModel m(residual_wheel(), TwoLayerTrack::uic60_medium(), HertzContact(),
                      Excitation::dipped_joint(0.02, 0.5, 0.3), 1e5, 120.0 / 3.6, 0.0);
  Rk4Options ro;
  ro.dt = 1e-6;
  ro.output_dt = 1e-5;
  Rk4Options stage = ro;
  stage.factored_step = false;
  CvodeOptions co;
  co.rtol = 1e-9;
  co.output_dt = 1e-5;
  const ImpactResult a = m.simulate_rk4(0.02, ro), b = m.simulate_rk4(0.02, stage),
                     c = m.simulate_cvode(0.02, co);
  ASSERT_EQ(a.time.size(), c.time.size());
  EXPECT_LT((a.contact_force - b.contact_force).cwiseAbs().maxCoeff(), 1e-9 * a.peak_force);
  EXPECT_LT(std::abs(a.peak_force - c.peak_force), 1e-5 * c.peak_force);
  EXPECT_LT((a.contact_force - c.contact_force).cwiseAbs().maxCoeff(), 1e-5 * c.peak_force);
  // The series flexibility softens the contact: a lower peak than without it.
  const ImpactModel plain(ModalWheel::representative(), TwoLayerTrack::uic60_medium(),
                          HertzContact(), Excitation::dipped_joint(0.02, 0.5, 0.3), 1e5,
                          120.0 / 3.6, 0.0);
  const ImpactResult p = plain.simulate_rk4(0.02, ro);
  std::cout << "dipped joint, two-layer track: peak " << p.peak_force << " N without, "
            << a.peak_force << " N with r_cc = 1e-10 m/N (CVODE " << c.peak_force << ")\n";
  EXPECT_LT(a.peak_force, p.peak_force);
  // Moving modal track with residual: RK4 against CVODE (structured Newton solver).
  const ImpactModel mm(residual_wheel(), short_track_with_residual(), HertzContact(),
                       Excitation::dipped_joint(0.02, 0.5, 0.6), 1e5, 120.0 / 3.6, 0.0);
  const ImpactResult ma = mm.simulate_rk4(0.03, ro), mc = mm.simulate_cvode(0.03, co);
  ASSERT_EQ(ma.time.size(), mc.time.size());
  EXPECT_LT(std::abs(ma.peak_force - mc.peak_force), 1e-5 * mc.peak_force);
  EXPECT_LT((ma.contact_force - mc.contact_force).cwiseAbs().maxCoeff(), 1e-5 * mc.peak_force);
}

TEST(ResidualFlexibility, StabilityLimitUsesTheSeriesStiffness) {
  const ImpactModel with(residual_wheel(), TwoLayerTrack::uic60_medium(), HertzContact(),
                         Excitation(), 1e5, 30.0);
  const ImpactModel without(ModalWheel::representative(), TwoLayerTrack::uic60_medium(),
                            HertzContact(), Excitation(), 1e5, 30.0);
  // A softer contact spring: the limit does not shrink; it equals the limit of the
  // Jacobian with the series tangent at the quiet start.
  EXPECT_GE(with.rk4_stability_limit().dt, without.rk4_stability_limit().dt);
  const Eigen::MatrixXd J = with.jacobian(0.0, with.initial_state());
  const Rk4StabilityLimit ref = rk4_stability_limit(J, 2 * with.wheel_mode_count());
  EXPECT_NEAR(with.rk4_stability_limit().dt, ref.dt, 1e-9 * ref.dt);
}

TEST(ResidualFlexibility, ZeroResidualIsTheModelWithout) {
  const ModalWheel w0 = ModalWheel::representative().with_residual_flexibility(0.0, 0.0);
  EXPECT_FALSE(w0.has_residual_flexibility());
  const ImpactModel a(w0, TwoLayerTrack::uic60_medium(), HertzContact(),
                      Excitation::dipped_joint(0.02, 0.5, 0.3), 1e5, 30.0);
  const ImpactModel b(ModalWheel::representative(), TwoLayerTrack::uic60_medium(),
                      HertzContact(), Excitation::dipped_joint(0.02, 0.5, 0.3), 1e5, 30.0);
  EXPECT_FALSE(a.has_residual_flexibility());
  Rk4Options o;
  o.dt = 2e-6;
  const ImpactResult ra = a.simulate_rk4(0.01, o), rb = b.simulate_rk4(0.01, o);
  EXPECT_EQ((ra.contact_force - rb.contact_force).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_INVALID(ModalWheel::representative().with_residual_flexibility(-1e-10, 0.0), "contact");
  EXPECT_INVALID(ModalWheel::representative().with_residual_flexibility(1e-10, NAN), "load");
}

}  // namespace
}  // namespace modalcpp
