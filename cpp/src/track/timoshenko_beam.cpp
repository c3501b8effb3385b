// The IIE Timoshenko beam element (see timoshenko_beam.hpp).
#include "modalcpp/track/timoshenko_beam.hpp"

#include <cmath>

#include "modalcpp/core/validation.hpp"

namespace modalcpp {

namespace {

void check_section(const TimoshenkoSection& s) {
  check::positive("section.youngs_modulus", s.youngs_modulus);
  check::positive("section.shear_modulus", s.shear_modulus);
  check::positive("section.density", s.density);
  check::positive("section.area", s.area);
  check::positive("section.second_moment", s.second_moment);
  check::positive("section.shear_coefficient", s.shear_coefficient);
}

}  // namespace

double timoshenko_shear_parameter(const TimoshenkoSection& section, double length) {
  check_section(section);
  check::positive("length", length);
  return 12.0 * section.youngs_modulus * section.second_moment /
         (section.shear_coefficient * section.shear_modulus * section.area * length * length);
}

Matrix4d timoshenko_stiffness(const TimoshenkoSection& section, double length) {
  const double phi = timoshenko_shear_parameter(section, length);
  const double L = length, L2 = L * L;
  const double c = section.youngs_modulus * section.second_moment / ((1.0 + phi) * L2 * L);
  Matrix4d k;
  k << 12.0, 6.0 * L, -12.0, 6.0 * L,                        //
      6.0 * L, (4.0 + phi) * L2, -6.0 * L, (2.0 - phi) * L2,  //
      -12.0, -6.0 * L, 12.0, -6.0 * L,                        //
      6.0 * L, (2.0 - phi) * L2, -6.0 * L, (4.0 + phi) * L2;
  return c * k;
}

Vector4d timoshenko_displacement_shapes(double xi, double length, double phi) {
  Vector4d n;
  timoshenko_displacement_shapes(xi, length, phi, n.data(), nullptr);
  return n;
}

Vector4d timoshenko_rotation_shapes(double xi, double length, double phi) {
  const double c = 1.0 / (1.0 + phi);
  Vector4d n;
  n[0] = 6.0 * c * (xi * xi - xi) / length;
  n[1] = c * (3.0 * xi * xi - (4.0 + phi) * xi + 1.0 + phi);
  n[2] = -n[0];
  n[3] = c * (3.0 * xi * xi - (2.0 - phi) * xi);
  return n;
}

Matrix4d timoshenko_mass(const TimoshenkoSection& section, double length) {
  const double phi = timoshenko_shear_parameter(section, length);
  const double rho_a = section.density * section.area;
  const double rho_i = section.density * section.second_moment;
  // 4-point Gauss-Legendre on [0, 1].
  const double a = std::sqrt(3.0 / 7.0 - 2.0 / 7.0 * std::sqrt(6.0 / 5.0));
  const double b = std::sqrt(3.0 / 7.0 + 2.0 / 7.0 * std::sqrt(6.0 / 5.0));
  const double wa = (18.0 + std::sqrt(30.0)) / 36.0, wb = (18.0 - std::sqrt(30.0)) / 36.0;
  const double xs[4] = {-b, -a, a, b};
  const double ws[4] = {wb, wa, wa, wb};
  Matrix4d m = Matrix4d::Zero();
  for (int g = 0; g < 4; ++g) {
    const double xi = 0.5 * (xs[g] + 1.0);
    const double w = 0.5 * ws[g] * length;
    const Vector4d nw = timoshenko_displacement_shapes(xi, length, phi);
    const Vector4d nt = timoshenko_rotation_shapes(xi, length, phi);
    m.noalias() += w * (rho_a * nw * nw.transpose() + rho_i * nt * nt.transpose());
  }
  return 0.5 * (m + m.transpose());
}

double timoshenko_simply_supported_omega(const TimoshenkoSection& section, double wavenumber) {
  check_section(section);
  check::positive("wavenumber", wavenumber);
  const double k2 = wavenumber * wavenumber;
  const double ei = section.youngs_modulus * section.second_moment;
  const double kga = section.shear_coefficient * section.shear_modulus * section.area;
  const double rho_a = section.density * section.area;
  const double rho_i = section.density * section.second_moment;
  const double a = rho_a * rho_i;
  const double b = rho_a * (ei * k2 + kga) + rho_i * kga * k2;
  const double c = kga * ei * k2 * k2;
  // Lower root, in the cancellation-free form 2c / (b + sqrt(b^2 - 4ac)).
  const double w2 = 2.0 * c / (b + std::sqrt(b * b - 4.0 * a * c));
  return std::sqrt(w2);
}

}  // namespace modalcpp
