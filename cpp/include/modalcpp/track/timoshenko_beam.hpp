#pragma once
// The 2-node Timoshenko beam element with interdependent interpolation (IIE; Friedman &
// Kosmatka 1993, Reddy 1997): exact stiffness, consistent mass (translation + rotary
// inertia) and the displacement shape functions used to interpolate a rail's mode shapes
// at a moving contact point.
//
// DOFs of an element of length L (m): [w1, theta1, w2, theta2]. w is the transverse
// displacement (m, positive DOWN, the library's sign convention), x runs along the beam
// (m) and theta (rad) is the rotation of the cross-section, signed so that theta = dw/dx
// for an Euler-Bernoulli beam (shear strain gamma = dw/dx - theta).
// Shear parameter Phi = 12 E I / (kappa G A L^2) (-); Phi = 0 gives the cubic Hermite
// Euler-Bernoulli element.
#include <Eigen/Core>

namespace modalcpp {

/// A Timoshenko beam section: E, G (Pa), density (kg/m^3), area (m^2), I (m^4), kappa.
struct TimoshenkoSection {
  double youngs_modulus;     // E, Pa
  double shear_modulus;      // G, Pa
  double density;            // rho, kg/m^3
  double area;               // A, m^2
  double second_moment;      // I, m^4
  double shear_coefficient;  // kappa, -
};

/// Phi = 12 E I / (kappa G A L^2) for element length L (m, > 0).
double timoshenko_shear_parameter(const TimoshenkoSection& section, double length);

using Matrix4d = Eigen::Matrix<double, 4, 4>;
using Vector4d = Eigen::Matrix<double, 4, 1>;

/// Exact stiffness (N/m, N, N m in the w/theta blocks):
///   E I / ((1 + Phi) L^3) [[12, 6L, -12, 6L], [6L, (4 + Phi) L^2, -6L, (2 - Phi) L^2],
///                          [-12, -6L, 12, -6L], [6L, (2 - Phi) L^2, -6L, (4 + Phi) L^2]].
Matrix4d timoshenko_stiffness(const TimoshenkoSection& section, double length);
/// Consistent mass (kg, kg m, kg m^2): int rho A N_w^T N_w dx + int rho I N_t^T N_t dx with
/// the IIE shape functions, by 4-point Gauss-Legendre quadrature (exact for these
/// degree-6 polynomials).
Matrix4d timoshenko_mass(const TimoshenkoSection& section, double length);

/// Displacement shape functions N_w(xi) (xi = x / L in [0, 1]; w(x) = N_w . [w1, t1, w2, t2])
/// and their slopes dN_w/dx (1/m), for element length L (m) and shear parameter Phi:
///   N1 = (2 xi^3 - 3 xi^2 - Phi xi + 1 + Phi) / (1 + Phi)
///   N2 = L (xi^3 - (2 + Phi/2) xi^2 + (1 + Phi/2) xi) / (1 + Phi)
///   N3 = (-2 xi^3 + 3 xi^2 + Phi xi) / (1 + Phi)
///   N4 = L (xi^3 - (1 - Phi/2) xi^2 - (Phi/2) xi) / (1 + Phi)
/// Inline: the moving-contact kernels call them at every right-hand side evaluation.
inline void timoshenko_displacement_shapes(double xi, double length, double phi, double* n,
                                           double* dn_dx) {
  const double c = 1.0 / (1.0 + phi);
  const double xi2 = xi * xi, xi3 = xi2 * xi;
  n[0] = c * (2.0 * xi3 - 3.0 * xi2 - phi * xi + 1.0 + phi);
  n[1] = c * length * (xi3 - (2.0 + 0.5 * phi) * xi2 + (1.0 + 0.5 * phi) * xi);
  n[2] = c * (-2.0 * xi3 + 3.0 * xi2 + phi * xi);
  n[3] = c * length * (xi3 - (1.0 - 0.5 * phi) * xi2 - 0.5 * phi * xi);
  if (dn_dx) {
    const double il = 1.0 / length;
    dn_dx[0] = c * il * (6.0 * xi2 - 6.0 * xi - phi);
    dn_dx[1] = c * (3.0 * xi2 - (4.0 + phi) * xi + 1.0 + 0.5 * phi);
    dn_dx[2] = c * il * (-6.0 * xi2 + 6.0 * xi + phi);
    dn_dx[3] = c * (3.0 * xi2 - (2.0 - phi) * xi - 0.5 * phi);
  }
}
/// Rotation shape functions N_t(xi) (theta(x) = N_t . [w1, t1, w2, t2], 1/m and -):
///   N_t1 = 6 (xi^2 - xi) / ((1 + Phi) L),  N_t2 = (3 xi^2 - (4 + Phi) xi + 1 + Phi) / (1 + Phi)
///   N_t3 = -N_t1,                          N_t4 = (3 xi^2 - (2 - Phi) xi) / (1 + Phi).
Vector4d timoshenko_rotation_shapes(double xi, double length, double phi);
/// Displacement shape functions N_w(xi) of a Timoshenko element (dimensionless and m).
Vector4d timoshenko_displacement_shapes(double xi, double length, double phi);

/// Natural frequency (rad/s) of the bending branch of a simply supported Timoshenko beam
/// mode with wavenumber k (rad/m, > 0; k = n pi / span): the lower root omega^2 of
///   rho A rho I omega^4 - [rho A (E I k^2 + kGA) + rho I kGA k^2] omega^2 + kGA E I k^4 = 0.
double timoshenko_simply_supported_omega(const TimoshenkoSection& section, double wavenumber);

}  // namespace modalcpp
