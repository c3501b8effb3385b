#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>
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

// ---------------------------------------------------------------- uniform-grid recurrence
namespace {
// The closed form in long double, with the magnitudes the result is made of: y = y0 c + b s,
// scale = |y0| C + |b| S, where C, S bound |c|, |s| (the envelope e^{-at}, e^{-at} / wd for
// an under-damped mode; c, s themselves otherwise, which are positive for t >= 0).
struct Truth {
  long double value, scale;
};
Truth truth(long double w, long double zeta, long double y0, long double b, long double t) {
  const long double a = zeta * w, q = w * w - a * a;
  long double c, s, C, S;
  if (w == 0.0L) {
    c = 1.0L, s = t;
    C = c, S = s;
  } else if (zeta < 1.0L) {
    const long double wd = std::sqrt(q), e = std::exp(-a * t);
    c = e * std::cos(wd * t), s = e * std::sin(wd * t) / wd;
    C = e, S = e / wd;
  } else if (zeta == 1.0L) {
    c = std::exp(-a * t), s = t * c;
    C = c, S = s;
  } else {
    const long double ws = std::sqrt(-q);
    c = 0.5L * (std::exp((ws - a) * t) + std::exp(-(ws + a) * t));
    s = 0.5L * (std::exp((ws - a) * t) - std::exp(-(ws + a) * t)) / ws;
    C = c, S = s;
  }
  return {y0 * c + b * s, std::abs(y0) * C + std::abs(b) * S};
}
}  // namespace

TEST(ModalResponse, UniformGridRecurrenceMatchesClosedFormOnLongGrids) {
  // 10^5 + 1 samples (1563 re-anchored stretches), t from 2.5 s; every regime.
  const Eigen::Index nt = 100001;
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(nt, 2.5, 12.5);
  // The same times out of order: not a uniform grid, so the closed form at every sample.
  std::vector<Eigen::Index> perm(static_cast<std::size_t>(nt));
  for (Eigen::Index k = 0; k < nt; ++k) perm[static_cast<std::size_t>(k)] = (k * 7919) % nt;
  Eigen::VectorXd ts(nt);
  for (Eigen::Index k = 0; k < nt; ++k) ts[k] = t[perm[static_cast<std::size_t>(k)]];
  // undamped, under-damped, critically, over-damped, rigid (undamped and "damped").
  const double w[] = {100.0, 100.0, 1.0, 1.0, 0.0, 0.0};
  const double z[] = {0.0, 0.02, 1.0, 3.0, 0.0, 0.5};
  Eigen::VectorXd om(6), ze(6), y0(6), v0(6);
  for (int j = 0; j < 6; ++j) om[j] = w[j], ze[j] = z[j], y0[j] = 0.4 - 0.1 * j, v0[j] = -1.3 + 0.2 * j;
  const History rec = modal_free_response(om, ze, y0, v0, t);
  const History cf = modal_free_response(om, ze, y0, v0, ts);
  for (int j = 0; j < 6; ++j) {
    const long double a = static_cast<long double>(z[j]) * w[j];
    const long double by = v0[j] + a * y0[j];                      // y = y0 c + by s
    const long double bv = -(a * v0[j] + static_cast<long double>(w[j]) * w[j] * y0[j]);  // v = v0 c + bv s
    double worst_rec = 0.0, worst_cf = 0.0;
    bool differs = false;
    for (Eigen::Index i = 0; i < nt; ++i) {
      const Eigen::Index k = perm[static_cast<std::size_t>(i)];
      const Truth ty = truth(w[j], z[j], y0[j], by, t[k]);
      const Truth tv = truth(w[j], z[j], v0[j], bv, t[k]);
      auto rel = [](double got, const Truth& tr) {
        return static_cast<double>(std::abs(got - tr.value) / tr.scale);
      };
      worst_rec = std::max({worst_rec, rel(rec.displacement(j, k), ty), rel(rec.velocity(j, k), tv)});
      worst_cf = std::max({worst_cf, rel(cf.displacement(j, i), ty), rel(cf.velocity(j, i), tv)});
      differs = differs || rec.displacement(j, k) != cf.displacement(j, i);
    }
    EXPECT_LT(worst_rec, 1e-12) << "mode " << j << " (recurrence)";
    EXPECT_LT(worst_cf, 1e-12) << "mode " << j << " (closed form)";
    // The uniform grid really took the other path (rigid modes aside, bitwise different).
    if (w[j] > 0.0) EXPECT_TRUE(differs) << "mode " << j;
  }
}

TEST(ModalResponse, RecurrenceReanchorsEveryStretch) {
  // At the anchors (every kFreeResponseAnchor-th sample) the uniform-grid result is the
  // closed form itself, bit for bit: the value at a single time.
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(1000, 0.0, 50.0);
  Eigen::VectorXd om(2), ze(2), y0(2), v0(2);
  om << 7.0, 0.3;
  ze << 0.01, 2.0;
  y0 << 1.0, -0.5;
  v0 << 0.2, 3.0;
  const History rec = modal_free_response(om, ze, y0, v0, t);
  for (Eigen::Index k = 0; k < t.size(); k += kFreeResponseAnchor) {
    const History one = modal_free_response(om, ze, y0, v0, t.segment(k, 1));
    EXPECT_EQ(rec.displacement.col(k), one.displacement.col(0)) << "sample " << k;
    EXPECT_EQ(rec.velocity.col(k), one.velocity.col(0)) << "sample " << k;
  }
}

TEST(ModalResponse, SuperpositionProductAgreesWithEigen) {
  // detail::product (BLAS dgemm when built with LAPACK) against Eigen's product.
  std::srand(3);
  const Eigen::Index n = 37, m = 9;
  const Eigen::MatrixXd a = Eigen::MatrixXd::Random(n, n);
  const Eigen::MatrixXd M = a * a.transpose() + n * Eigen::MatrixXd::Identity(n, n);
  const Eigen::MatrixXd b = Eigen::MatrixXd::Random(n, n);
  const Eigen::MatrixXd K = b * b.transpose();
  const Modes modes = solve_modes(M, K, ModeSelection{m, {}, 1e-10});
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(301, 0.0, 3.0);
  const Eigen::VectorXd x0 = Eigen::VectorXd::Random(n), v0 = Eigen::VectorXd::Random(n);
  const Eigen::VectorXd zeta = Eigen::VectorXd::Constant(m, 0.03);
  const History phys = free_response(modes, t, x0, v0, zeta);
  const History modal = modal_free_response(modes.omega(), zeta, to_modal(modes, x0),
                                            to_modal(modes, v0), t);
  const Eigen::MatrixXd xd = modes.shapes() * modal.displacement;
  const Eigen::MatrixXd xv = modes.shapes() * modal.velocity;
  EXPECT_LT((phys.displacement - xd).cwiseAbs().maxCoeff(), 1e-14 * xd.cwiseAbs().maxCoeff());
  EXPECT_LT((phys.velocity - xv).cwiseAbs().maxCoeff(), 1e-14 * xv.cwiseAbs().maxCoeff());
  EXPECT_EQ(modes.to_physical(modal.displacement), phys.displacement);
  // The transposed product of the forced response: P^T F.
  const Eigen::MatrixXd F = Eigen::MatrixXd::Random(n, t.size());
  const History forced = forced_response(modes, t, F, x0, v0, zeta, TransformMethod::mass,
                                         Output::displacement);
  const History modal_forced = modal_forced_response(
      modes.omega(), zeta, to_modal(modes, x0), to_modal(modes, v0), t,
      Eigen::MatrixXd(modes.shapes().transpose() * F));
  const Eigen::MatrixXd xf = modes.shapes() * modal_forced.displacement;
  EXPECT_LT((forced.displacement - xf).cwiseAbs().maxCoeff(), 1e-13 * xf.cwiseAbs().maxCoeff());
  EXPECT_EQ(forced.velocity.size(), 0);
}
