// The IIE Timoshenko beam element: shape functions, stiffness against its strain-energy
// integral, the Euler-Bernoulli limit, and convergence of a simply supported beam to the
// closed-form Timoshenko frequencies.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "modalcpp/modal/modes.hpp"
#include "modalcpp/track/timoshenko_beam.hpp"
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
