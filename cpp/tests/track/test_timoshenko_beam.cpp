// The IIE Timoshenko beam element: shape functions, stiffness against its strain-energy
// integral, the Euler-Bernoulli limit, and convergence of a simply supported beam to the
// closed-form Timoshenko frequencies.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "modalcpp/modal/modes.hpp"
#include "modalcpp/track/timoshenko_beam.hpp"
#include "modalcpp/track/timoshenko_interior.hpp"
#include "test_helpers.hpp"
#include "modalcpp/core/constants.hpp"

namespace modalcpp {
namespace {
TimoshenkoSection uic60() { return {2.1e11, 0.81e11, 7850.0, 7.69e-3, 3.055e-5, 0.4}; }

// Simply supported beam of length span in ne elements: w = 0 at both ends (rows and
// columns removed), theta free. Returns the lowest `count` frequencies (rad/s).
Eigen::VectorXd simply_supported(const TimoshenkoSection& s, double span, int ne, int count) {
  const int n = 2 * (ne + 1);
  const double le = span / ne;
  const Matrix4d ke = timoshenko_stiffness(s, le), me = timoshenko_mass(s, le);
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n, n), M = K;
  for (int e = 0; e < ne; ++e) {
    K.block<4, 4>(2 * e, 2 * e) += ke;
    M.block<4, 4>(2 * e, 2 * e) += me;
  }
  std::vector<int> keep;
  for (int i = 0; i < n; ++i)
    if (i != 0 && i != n - 2) keep.push_back(i);
  const int r = static_cast<int>(keep.size());
  Eigen::MatrixXd Kr(r, r), Mr(r, r);
  for (int i = 0; i < r; ++i)
    for (int j = 0; j < r; ++j) {
      Kr(i, j) = K(keep[i], keep[j]);
      Mr(i, j) = M(keep[i], keep[j]);
    }
  ModeSelection sel;
  sel.count = count;
  return solve_modes(Mr, Kr, sel).omega();
}

TEST(TimoshenkoElement, ShapeFunctionsInterpolateNodalValues) {
  const double L = 0.1, phi = 0.37;
  const Vector4d n0 = timoshenko_displacement_shapes(0.0, L, phi);
  const Vector4d n1 = timoshenko_displacement_shapes(1.0, L, phi);
  const Vector4d t0 = timoshenko_rotation_shapes(0.0, L, phi);
  const Vector4d t1 = timoshenko_rotation_shapes(1.0, L, phi);
  EXPECT_NEAR((n0 - Vector4d(1, 0, 0, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((n1 - Vector4d(0, 0, 1, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((t0 - Vector4d(0, 1, 0, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((t1 - Vector4d(0, 0, 0, 1)).norm(), 0.0, 1e-15);
  // Rigid motions: translation w = 1 and rotation w = x, theta = 1 are reproduced.
  for (double xi : {0.1, 0.45, 0.8}) {
    const Vector4d n = timoshenko_displacement_shapes(xi, L, phi);
    const Vector4d t = timoshenko_rotation_shapes(xi, L, phi);
    EXPECT_NEAR(n.dot(Vector4d(1, 0, 1, 0)), 1.0, 1e-14);
    EXPECT_NEAR(n.dot(Vector4d(0, 1, L, 1)), xi * L, 1e-15);
    EXPECT_NEAR(t.dot(Vector4d(0, 1, L, 1)), 1.0, 1e-14);
    EXPECT_NEAR(t.dot(Vector4d(1, 0, 1, 0)), 0.0, 1e-14);
    // Slopes against central differences.
    double nn[4], dn[4], np[4], nm[4];
    timoshenko_displacement_shapes(xi, L, phi, nn, dn);
    const double h = 1e-6;
    timoshenko_displacement_shapes(xi + h, L, phi, np, nullptr);
    timoshenko_displacement_shapes(xi - h, L, phi, nm, nullptr);
    for (int a = 0; a < 4; ++a) {
      EXPECT_NEAR(nn[a], n[a], 1e-16);
      EXPECT_NEAR(dn[a], (np[a] - nm[a]) / (2 * h * L), 1e-7);
    }
  }
}

// The exact stiffness equals the strain energy of the IIE interpolation (bending
// E I theta'^2 plus shear kappa G A (w' - theta)^2), integrated here by 5-point Gauss.
TEST(TimoshenkoElement, StiffnessIsTheStrainEnergyOfTheInterpolation) {
  const TimoshenkoSection s = uic60();
  for (double L : {0.02, 0.1, 0.6}) {
    const double phi = timoshenko_shear_parameter(s, L);
    const double ei = s.youngs_modulus * s.second_moment;
    const double kga = s.shear_coefficient * s.shear_modulus * s.area;
    const double gx[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                          0.9061798459386640};
    const double gw[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                          0.4786286704993665, 0.2369268850561891};
    Matrix4d k = Matrix4d::Zero();
    for (int g = 0; g < 5; ++g) {
      const double xi = 0.5 * (gx[g] + 1.0), w = 0.5 * gw[g] * L, h = 1e-5;
      double n[4], dn[4];
      timoshenko_displacement_shapes(xi, L, phi, n, dn);
      const Vector4d t = timoshenko_rotation_shapes(xi, L, phi);
      const Vector4d dt = (timoshenko_rotation_shapes(xi + h, L, phi) -
                           timoshenko_rotation_shapes(xi - h, L, phi)) / (2 * h * L);
      const Vector4d gamma = Eigen::Map<const Vector4d>(dn) - t;
      k += w * (ei * dt * dt.transpose() + kga * gamma * gamma.transpose());
    }
    const Matrix4d ke = timoshenko_stiffness(s, L);
    EXPECT_LT((k - ke).cwiseAbs().maxCoeff(), 1e-8 * ke.cwiseAbs().maxCoeff()) << "L = " << L;
  }
}

TEST(TimoshenkoElement, ZeroShearParameterGivesTheHermiteElement) {
  TimoshenkoSection s = uic60();
  s.shear_modulus = 1e30;  // Phi ~ 1e-19
  const double L = 0.25, ei = s.youngs_modulus * s.second_moment;
  Matrix4d kh;
  kh << 12, 6 * L, -12, 6 * L, 6 * L, 4 * L * L, -6 * L, 2 * L * L, -12, -6 * L, 12, -6 * L,
      6 * L, 2 * L * L, -6 * L, 4 * L * L;
  kh *= ei / (L * L * L);
  Matrix4d mt, mr;  // translational (rho A L / 420) and rotary (rho I / (30 L)) Hermite masses
  mt << 156, 22 * L, 54, -13 * L, 22 * L, 4 * L * L, 13 * L, -3 * L * L, 54, 13 * L, 156,
      -22 * L, -13 * L, -3 * L * L, -22 * L, 4 * L * L;
  mr << 36, 3 * L, -36, 3 * L, 3 * L, 4 * L * L, -3 * L, -L * L, -36, -3 * L, 36, -3 * L, 3 * L,
      -L * L, -3 * L, 4 * L * L;
  const Matrix4d mh = s.density * s.area * L / 420.0 * mt + s.density * s.second_moment / (30.0 * L) * mr;
  const Matrix4d ke = timoshenko_stiffness(s, L), me = timoshenko_mass(s, L);
  EXPECT_LT((ke - kh).cwiseAbs().maxCoeff(), 1e-13 * kh.cwiseAbs().maxCoeff());
  EXPECT_LT((me - mh).cwiseAbs().maxCoeff(), 1e-14 * mh.cwiseAbs().maxCoeff());
}

// A simply supported UIC60 span of 0.6 m (where shear and rotary inertia lower the first
// frequency by about a quarter against Euler-Bernoulli) converges to the closed form.
TEST(TimoshenkoElement, SimplySupportedBeamConvergesToClosedForm) {
  const TimoshenkoSection s = uic60();
  const double span = 0.6;
  Eigen::VectorXd exact(3);
  for (int n = 1; n <= 3; ++n) exact[n - 1] = timoshenko_simply_supported_omega(s, n * kPi / span);
  // The stiffness is exact, the consistent mass is not: the frequencies converge from
  // above at second order (the error falls by ~4 per halving once resolved).
  double prev = 1.0;
  for (int ne : {8, 16, 32, 64}) {
    const Eigen::VectorXd w = simply_supported(s, span, ne, 3);
    const Eigen::ArrayXd rel = (w - exact).array() / exact.array();
    EXPECT_GT(rel.minCoeff(), 0.0) << ne << " elements";
    const double err = rel.abs().maxCoeff();
    if (ne > 8) {
      EXPECT_LT(err, prev / 3.5) << ne << " elements";
    }
    prev = err;
  }
  EXPECT_LT(prev, 1e-3);
  // Euler-Bernoulli closed form for the same span is clearly higher: the test can tell.
  const double eb = std::pow(kPi / span, 2) * std::sqrt(s.youngs_modulus * s.second_moment /
                                                        (s.density * s.area));
  EXPECT_GT(eb / exact[0], 1.15);
}

// The element-interior flexibility (timoshenko_interior_flexibility) against an
// independent finite-element solve of the same clamped-clamped beam: a different element
// (linear w and theta, one-point shear integration, which converges as h^2), n elements
// with a node at the load, refined n = 128 -> 256 and Richardson-extrapolated. Elements
// of the default rail mesh (12.5 mm, Phi ~ 2000: shear dominates), the old one (50 mm)
// and a slender one (Phi ~ 0.03: bending dominates).
double clamped_linear_fe_flexibility(double L, double ei, double kga, double xi, int n) {
  const double h = L / n;
  const int dofs = 2 * (n + 1);
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(dofs, dofs);
  const Eigen::Vector4d b(-1.0 / h, -0.5, 1.0 / h, -0.5);  // shear strain at mid-element
  Eigen::Matrix4d ke = kga * h * b * b.transpose();
  ke(1, 1) += ei / h;
  ke(3, 3) += ei / h;
  ke(1, 3) -= ei / h;
  ke(3, 1) -= ei / h;
  for (int e = 0; e < n; ++e) K.block<4, 4>(2 * e, 2 * e) += ke;
  const int j = static_cast<int>(std::lround(xi * n));
  const Eigen::MatrixXd Kf = K.block(2, 2, dofs - 4, dofs - 4);  // both ends clamped
  Eigen::VectorXd f = Eigen::VectorXd::Zero(dofs - 4);
  f[2 * j - 2] = 1.0;
  return Kf.ldlt().solve(f)[2 * j - 2];
}

TEST(TimoshenkoElement, InteriorFlexibilityEqualsARefinedFeSolve) {
  const TimoshenkoSection s = uic60();
  const double ei = s.youngs_modulus * s.second_moment;
  const double kga = s.shear_coefficient * s.shear_modulus * s.area;
  for (double L : {0.0125, 0.05, 3.0}) {
    const double phi = timoshenko_shear_parameter(s, L);
    for (double xi : {0.125, 0.25, 0.5, 0.625}) {
      const double g = timoshenko_interior_flexibility(xi, L, phi, ei, nullptr);
      const double a = clamped_linear_fe_flexibility(L, ei, kga, xi, 128);
      const double b = clamped_linear_fe_flexibility(L, ei, kga, xi, 256);
      const double rich = (4.0 * b - a) / 3.0;
      EXPECT_NEAR(rich, g, 1e-9 * g) << "L = " << L << ", xi = " << xi << ", Phi = " << phi;
      // The reference converges to it at second order (so it is not a coincidence).
      EXPECT_GT(std::abs(a - g) / std::abs(b - g), 3.9) << L << ", " << xi;
      EXPECT_LT(std::abs(a - g) / std::abs(b - g), 4.1) << L << ", " << xi;
    }
  }
}

// The interior inertia polynomials D_l (timoshenko_interior_inertia) against the same
// independent solve: the clamped beam of linear elements under the distributed force
// rho A N_l and moment rho I N_t,l (consistent nodal loads by 4-point Gauss), n = 128 and
// 256, Richardson-extrapolated; the elements of the default, the old and a long mesh.
double clamped_linear_fe_distributed(double L, double ei, double kga, int l, double phi,
                                     double rho_a, double rho_i, double xi, int n) {
  const double h = L / n;
  const int dofs = 2 * (n + 1);
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(dofs, dofs);
  Eigen::VectorXd F = Eigen::VectorXd::Zero(dofs);
  const Eigen::Vector4d b(-1.0 / h, -0.5, 1.0 / h, -0.5);
  Eigen::Matrix4d ke = kga * h * b * b.transpose();
  ke(1, 1) += ei / h;
  ke(3, 3) += ei / h;
  ke(1, 3) -= ei / h;
  ke(3, 1) -= ei / h;
  const double gx[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563,
                        0.8611363115940526};
  const double gw[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461,
                        0.3478548451374538};
  for (int e = 0; e < n; ++e) {
    K.block<4, 4>(2 * e, 2 * e) += ke;
    for (int g = 0; g < 4; ++g) {
      const double t = 0.5 * (gx[g] + 1.0), w = 0.5 * gw[g] * h, s = (e + t) * h / L;
      const double q = rho_a * timoshenko_displacement_shapes(s, L, phi)[l];
      const double m = rho_i * timoshenko_rotation_shapes(s, L, phi)[l];
      F[2 * e] += w * (1.0 - t) * q;
      F[2 * e + 2] += w * t * q;
      F[2 * e + 1] += w * (1.0 - t) * m;
      F[2 * e + 3] += w * t * m;
    }
  }
  const int j = static_cast<int>(std::lround(xi * n));
  const Eigen::MatrixXd Kf = K.block(2, 2, dofs - 4, dofs - 4);
  return Kf.ldlt().solve(F.segment(2, dofs - 4))[2 * j - 2];
}

TEST(TimoshenkoElement, InteriorInertiaEqualsARefinedFeSolve) {
  const TimoshenkoSection s = uic60();
  const double ei = s.youngs_modulus * s.second_moment;
  const double kga = s.shear_coefficient * s.shear_modulus * s.area;
  const double rho_a = s.density * s.area, rho_i = s.density * s.second_moment;
  for (double L : {0.0125, 0.05, 0.6}) {
    const double phi = timoshenko_shear_parameter(s, L);
    const TimoshenkoInteriorInertia in = timoshenko_interior_inertia(s, L);
    for (double xi : {0.25, 0.5, 0.875}) {
      double d[4], dd[4];
      in.evaluate(xi, d, dd);
      for (int l = 0; l < 4; ++l) {
        const double a = clamped_linear_fe_distributed(L, ei, kga, l, phi, rho_a, rho_i, xi, 128);
        const double b = clamped_linear_fe_distributed(L, ei, kga, l, phi, rho_a, rho_i, xi, 256);
        EXPECT_NEAR((4.0 * b - a) / 3.0, d[l], 1e-8 * std::abs(d[l]))
            << "L = " << L << ", xi = " << xi << ", l = " << l;
      }
      // The slope against central differences.
      const double h = 1e-6;
      double dp[4], dm[4];
      in.evaluate(xi + h, dp, nullptr);
      in.evaluate(xi - h, dm, nullptr);
      for (int l = 0; l < 4; ++l)
        EXPECT_NEAR(dd[l], (dp[l] - dm[l]) / (2.0 * h * L), 1e-6 * std::abs(dd[l]) + 1e-20);
    }
    // Zero at the nodes; the force DOFs' sum is the uniform translation's load: D_0 + D_2
    // is the clamped element's deflection under rho A (a uniform load, N_0 + N_2 = 1).
    double d0[4], d1[4], dm[4];
    in.evaluate(0.0, d0, nullptr);
    in.evaluate(1.0, d1, nullptr);
    in.evaluate(0.5, dm, nullptr);
    for (int l = 0; l < 4; ++l) {
      EXPECT_NEAR(d0[l], 0.0, 1e-12 * std::abs(dm[0]) * L);
      EXPECT_NEAR(d1[l], 0.0, 1e-12 * std::abs(dm[0]) * L);
    }
    // Uniform load q on a clamped Timoshenko beam: w(L/2) = q L^4 / (384 E I) + q L^2 /
    // (8 kappa G A) (Roark's Table 8.1 with the shear term of the two halves).
    const double uniform = rho_a * L * L * L * L / (384.0 * ei) + rho_a * L * L / (8.0 * kga);
    EXPECT_NEAR(dm[0] + dm[2], uniform, 1e-12 * uniform) << L;
  }
}

// Closed-form limits: Euler-Bernoulli (Phi = 0) a^3 b^3 / (3 E I L^3); symmetry; zero at
// the nodes with the slope of the shear spring 1 / (kappa G A) there; mid-element
// L^3 (1 + 4 Phi) / (192 E I); the slope against central differences.
TEST(TimoshenkoElement, InteriorFlexibilityLimitsAndSymmetry) {
  const TimoshenkoSection s = uic60();
  const double ei = s.youngs_modulus * s.second_moment;
  const double kga = s.shear_coefficient * s.shear_modulus * s.area;
  const double L = 0.8;
  for (double xi : {0.0, 0.1, 0.3, 0.5, 0.77, 1.0}) {
    const double a = xi * L, b = L - a;
    const double eb = a * a * a * b * b * b / (3.0 * ei * L * L * L);
    EXPECT_NEAR(timoshenko_interior_flexibility(xi, L, 0.0, ei, nullptr), eb, 1e-15 * L * L * L / ei);
    EXPECT_NEAR(timoshenko_interior_flexibility(xi, L, 1e-9, ei, nullptr), eb, 1e-9 * L * L * L / ei);
  }
  for (double le : {0.0125, 0.05, 0.6}) {
    const double phi = timoshenko_shear_parameter(s, le);
    EXPECT_EQ(timoshenko_interior_flexibility(0.0, le, phi, ei, nullptr), 0.0);
    EXPECT_EQ(timoshenko_interior_flexibility(1.0, le, phi, ei, nullptr), 0.0);
    const double mid = le * le * le * (1.0 + 4.0 * phi) / (192.0 * ei);
    EXPECT_NEAR(timoshenko_interior_flexibility(0.5, le, phi, ei, nullptr), mid, 1e-14 * mid);
    double d0 = 0.0, d1 = 0.0, dm = 0.0;
    timoshenko_interior_flexibility(0.0, le, phi, ei, &d0);
    timoshenko_interior_flexibility(1.0, le, phi, ei, &d1);
    timoshenko_interior_flexibility(0.5, le, phi, ei, &dm);
    EXPECT_NEAR(d0, 1.0 / kga, 1e-13 / kga);
    EXPECT_NEAR(d1, -1.0 / kga, 1e-13 / kga);
    EXPECT_EQ(dm, 0.0);
    for (double xi : {0.03, 0.21, 0.4, 0.66, 0.9}) {
      double d = 0.0;
      const double g = timoshenko_interior_flexibility(xi, le, phi, ei, &d);
      EXPECT_NEAR(g, timoshenko_interior_flexibility(1.0 - xi, le, phi, ei, nullptr), 1e-14 * g);
      EXPECT_GT(g, 0.0);
      const double h = 1e-6;
      const double fd = (timoshenko_interior_flexibility(xi + h, le, phi, ei, nullptr) -
                         timoshenko_interior_flexibility(xi - h, le, phi, ei, nullptr)) /
                        (2.0 * h * le);
      EXPECT_NEAR(d, fd, 1e-7 * std::abs(g) / le) << le << ", " << xi;
    }
  }
}

// Why it completes the mesh (Tong 1969): with these exact-stiffness elements a point load
// inside an element gives the exact nodal displacements, so the exact deflection under it
// is N^T K^-1 N + g. Checked on a clamped-clamped beam of three elements with the load
// at x = 1.3 L, against the same beam with a node put at the load (exact there, as every
// nodal value of this element is).
TEST(TimoshenkoElement, InteriorFlexibilityCompletesTheElementsPointFlexibility) {
  const TimoshenkoSection s = uic60();
  const double ei = s.youngs_modulus * s.second_moment;
  for (double L : {0.0125, 0.2}) {
    auto clamped = [&](const std::vector<double>& lengths) {
      const int dofs = 2 * (static_cast<int>(lengths.size()) + 1);
      Eigen::MatrixXd K = Eigen::MatrixXd::Zero(dofs, dofs);
      for (std::size_t e = 0; e < lengths.size(); ++e)
        K.block<4, 4>(2 * e, 2 * e) += timoshenko_stiffness(s, lengths[e]);
      return Eigen::MatrixXd(K.block(2, 2, dofs - 4, dofs - 4));
    };
    const double xi = 0.3, phi = timoshenko_shear_parameter(s, L);
    const Eigen::MatrixXd K3 = clamped({L, L, L});
    // The free DOFs (nodes 1 and 2) are exactly the middle element's: its load vector.
    const Eigen::VectorXd f = timoshenko_displacement_shapes(xi, L, phi);
    const double fe = f.dot(K3.ldlt().solve(f));
    const Eigen::MatrixXd K4 = clamped({L, xi * L, (1.0 - xi) * L, L});
    Eigen::VectorXd e = Eigen::VectorXd::Zero(6);
    e[2] = 1.0;  // w at the new node
    const double exact = K4.ldlt().solve(e)[2];
    const double g = timoshenko_interior_flexibility(xi, L, phi, ei, nullptr);
    EXPECT_NEAR(fe + g, exact, 1e-12 * exact) << L;
    EXPECT_GT(g, 1e-3 * exact) << L;  // the correction is not negligible here
  }
}

TEST(TimoshenkoElement, BadInput) {
  TimoshenkoSection s = uic60();
  EXPECT_INVALID(timoshenko_stiffness(s, 0.0), "length");
  EXPECT_INVALID(timoshenko_mass(s, -1.0), "length");
  EXPECT_INVALID(timoshenko_simply_supported_omega(s, 0.0), "wavenumber");
  s.shear_coefficient = 0.0;
  EXPECT_INVALID(timoshenko_stiffness(s, 0.1), "section.shear_coefficient");
  s = uic60();
  s.density = std::nan("");
  EXPECT_INVALID(timoshenko_mass(s, 0.1), "section.density");
}

}  // namespace
}  // namespace modalcpp
