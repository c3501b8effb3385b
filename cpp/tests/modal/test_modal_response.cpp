#include <gtest/gtest.h>

#include <cmath>
#include <unsupported/Eigen/MatrixFunctions>

#include "modalcpp/core/examples.hpp"
#include "modalcpp/modal/response.hpp"

using namespace modalcpp;

namespace {
// Independent reference: exp(t A) of the 2x2 first-order system.
Eigen::Vector2d expm_response(double w, double zeta, double y0, double v0, double t) {
  Eigen::Matrix2d A;
  A << 0, 1, -w * w, -2 * zeta * w;
  return (A * t).exp() * Eigen::Vector2d(y0, v0);
}
}  // namespace

TEST(ModalResponse, FreeResponseMatchesMatrixExponentialInEveryRegime) {
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(101, 0.0, 10.0);
  // undamped, under, near-critical (both sides), critical, over, strongly over, rigid.
  const double zetas[] = {0.0, 0.05, 0.999999, 1.0, 1.000001, 1.5, 20.0};
  for (double zeta : zetas) {
    for (double w : {0.0, 0.7, 3.0}) {
      Eigen::VectorXd om(1), ze(1), y0(1), v0(1);
      om << w;
      ze << zeta;
      y0 << 0.4;
      v0 << -1.3;
      const History h = modal_free_response(om, ze, y0, v0, t);
      for (Eigen::Index k = 0; k < t.size(); ++k) {
        const Eigen::Vector2d ref = expm_response(w, zeta, 0.4, -1.3, t[k]);
        EXPECT_NEAR(h.displacement(0, k), ref[0], 1e-10 * (1 + std::abs(ref[0])))
            << "zeta " << zeta << " w " << w << " t " << t[k];
        EXPECT_NEAR(h.velocity(0, k), ref[1], 1e-10 * (1 + std::abs(ref[1])))
            << "zeta " << zeta << " w " << w << " t " << t[k];
      }
    }
  }
}

TEST(ModalResponse, OverdampedLongTimesStayFinite) {
  Eigen::VectorXd om(1), ze(1), y0(1), v0(1), t(1);
  om << 100.0;
  ze << 50.0;
  y0 << 1.0;
  v0 << 0.0;
  t << 100.0;  // cosh(omega* t) alone would overflow
  const History h = modal_free_response(om, ze, y0, v0, t);
  // Two real roots s1,2 = -a +- ws; y = [(v0 - s2 y0) e^{s1 t} - (v0 - s1 y0) e^{s2 t}] / (s1 - s2).
  const double a = 5000.0, ws = 100.0 * std::sqrt(2499.0);
  const double s1 = -a + ws, s2 = -a - ws;
  const double expected = (0.0 - s2 * 1.0) * std::exp(s1 * 100.0) / (s1 - s2);
  EXPECT_TRUE(std::isfinite(h.displacement(0, 0)));
  EXPECT_NEAR(h.displacement(0, 0), expected, 1e-9 * expected);
}

TEST(ModalResponse, ForcedResponseClosedForms) {
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(201, 0.0, 4.0);
  Eigen::VectorXd om(2), ze(2), zero = Eigen::VectorXd::Zero(2);
  om << 2.0, 0.0;  // undamped flexible mode, rigid mode
  ze << 0.0, 0.0;
  Eigen::MatrixXd f(2, t.size());
  f.row(0).setConstant(3.0);  // step force
  f.row(1) = 0.5 * t.transpose();  // ramp on the rigid mode
  const History h = modal_forced_response(om, ze, zero, zero, t, f);
  for (Eigen::Index k = 0; k < t.size(); ++k) {
    EXPECT_NEAR(h.displacement(0, k), 3.0 / 4.0 * (1 - std::cos(2.0 * t[k])), 1e-12);
    EXPECT_NEAR(h.displacement(1, k), 0.5 * std::pow(t[k], 3) / 6.0, 1e-11);
    EXPECT_NEAR(h.velocity(1, k), 0.5 * t[k] * t[k] / 2.0, 1e-11);
  }
}

TEST(ModalResponse, ForcedWithZeroForceEqualsFreeOnNonUniformGrid) {
  Eigen::VectorXd t(6);
  t << 0.0, 0.1, 0.35, 0.4, 1.7, 3.0;
  Eigen::VectorXd om(3), ze(3), y0(3), v0(3);
  om << 0.0, 1.5, 9.0;
  ze << 0.0, 0.1, 2.0;
  y0 << 1.0, -0.5, 0.2;
  v0 << 0.3, 0.7, -1.0;
  const History free = modal_free_response(om, ze, y0, v0, t);
  const History forced = modal_forced_response(om, ze, y0, v0, t, Eigen::MatrixXd::Zero(3, 6));
  EXPECT_LT((free.displacement - forced.displacement).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((free.velocity - forced.velocity).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(ModalResponse, PhysicalResponseWithAllModesIsExact) {
  auto [M, K] = examples::three_dof();
  const Modes modes = solve_modes(M, K);
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(50, 0.0, 20.0);
  const Eigen::Vector3d x0(0.0, 0.0, 0.0), v0(1.0, 1.0, 0.0);
  const History h = free_response(modes, t, x0, v0, Eigen::VectorXd::Zero(3));
  // Reference: exp(t A) of the physical first-order system.
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(6, 6);
  A.topRightCorner(3, 3).setIdentity();
  A.bottomLeftCorner(3, 3) = -M.inverse() * K;
  Eigen::VectorXd z0(6);
  z0 << x0, v0;
  for (Eigen::Index k = 0; k < t.size(); ++k) {
    const Eigen::VectorXd z = (A * t[k]).exp() * z0;
    EXPECT_LT((h.displacement.col(k) - z.head(3)).norm(), 1e-10);
    EXPECT_LT((h.velocity.col(k) - z.tail(3)).norm(), 1e-10);
  }
}

TEST(ModalResponse, BadInputs) {
  Eigen::VectorXd om(1), ze(1), y(1), t(2);
  om << 1.0;
  ze << -0.1;
  y << 0.0;
  t << 0.0, 1.0;
  EXPECT_THROW(modal_free_response(om, ze, y, y, t), InvalidArgument);
  ze << 0.1;
  t << 0.0, NAN;
  EXPECT_THROW(modal_free_response(om, ze, y, y, t), InvalidArgument);
  t << 1.0, 0.5;
  EXPECT_THROW(modal_forced_response(om, ze, y, y, t, Eigen::MatrixXd::Zero(1, 2)),
               InvalidArgument);
}
