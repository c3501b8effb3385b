// The clamped Timoshenko element's interior inertia polynomials (timoshenko_interior.hpp).
#include "modalcpp/track/timoshenko_interior.hpp"

#include <cmath>

#include "modalcpp/core/validation.hpp"

namespace modalcpp {

namespace {

// Polynomials in xi on [0, 1], coefficients of xi^0..xi^9.
using Poly = std::array<double, 10>;

Poly scaled(const Poly& p, double a) {
  Poly r{};
  for (std::size_t j = 0; j < r.size(); ++j) r[j] = a * p[j];
  return r;
}
Poly plus(const Poly& p, const Poly& q) {
  Poly r{};
  for (std::size_t j = 0; j < r.size(); ++j) r[j] = p[j] + q[j];
  return r;
}
// The integral from 0 to xi (the top coefficient must be free).
Poly integral(const Poly& p) {
  if (p.back() != 0.0) check::fail("timoshenko_interior_inertia", "polynomial degree overflow");
  Poly r{};
  for (std::size_t j = 0; j + 1 < r.size(); ++j) r[j + 1] = p[j] / static_cast<double>(j + 1);
  return r;
}
double at_one(const Poly& p) {
  double s = 0.0;
  for (double c : p) s += c;
  return s;
}

// The clamped element's deflection w(xi) under a force per length q(xi) (N/m) and a moment
// per length m(xi) (N m/m). In xi = x / L: dQ/dxi = -L q, d^2 theta/dxi^2 = L^2 (-Q - m) /
// (E I), dw/dxi = L (theta + Q / (kappa G A)). With Q = C1 - L int q, theta(0) = w(0) = 0:
//   theta = theta_p + C1 theta_1 + C2 xi,   w = w_p + C1 w_1 + C2 w_2,
// and theta(1) = w(1) = 0 fix C1 (the shear force at xi = 0) and C2.
Poly clamped_deflection(const Poly& q, const Poly& m, double L, double ei, double kga) {
  const Poly iq = integral(q);                                            // int_0^xi q
  const Poly theta_p = scaled(integral(integral(plus(scaled(iq, L), scaled(m, -1.0)))),
                              L * L / ei);                                // from L int q - m
  const Poly w_p = scaled(integral(plus(theta_p, scaled(iq, -L / kga))), L);
  Poly theta_1{}, w_1{}, w_2{};
  theta_1[2] = -0.5 * L * L / ei;       // -C1 L^2 / (E I) xi^2 / 2
  w_1[3] = -L * L * L / (6.0 * ei);     // L int (theta_1 + 1 / kGA)
  w_1[1] = L / kga;
  w_2[2] = 0.5 * L;                     // L int xi
  // [theta_1(1)  1      ] [C1]   [-theta_p(1)]
  // [w_1(1)      w_2(1) ] [C2] = [-w_p(1)    ]
  const double a11 = at_one(theta_1), a12 = 1.0, a21 = at_one(w_1), a22 = at_one(w_2);
  const double b1 = -at_one(theta_p), b2 = -at_one(w_p);
  const double det = a11 * a22 - a12 * a21;
  const double c1 = (b1 * a22 - a12 * b2) / det, c2 = (a11 * b2 - a21 * b1) / det;
  return plus(w_p, plus(scaled(w_1, c1), scaled(w_2, c2)));
}

}  // namespace

std::array<std::array<double, 4>, 4> timoshenko_displacement_shape_coefficients(double length,
                                                                                double phi) {
  const double c = 1.0 / (1.0 + phi), L = length;
  return {{{c * (1.0 + phi), -c * phi, -3.0 * c, 2.0 * c},
           {0.0, c * L * (1.0 + 0.5 * phi), -c * L * (2.0 + 0.5 * phi), c * L},
           {0.0, c * phi, 3.0 * c, -2.0 * c},
           {0.0, -0.5 * c * L * phi, -c * L * (1.0 - 0.5 * phi), c * L}}};
}

TimoshenkoInteriorInertia timoshenko_interior_inertia(const TimoshenkoSection& section,
                                                      double length) {
  const double phi = timoshenko_shear_parameter(section, length);  // checks both
  const double L = length;
  const double ei = section.youngs_modulus * section.second_moment;
  const double kga = section.shear_coefficient * section.shear_modulus * section.area;
  const double rho_a = section.density * section.area;
  const double rho_i = section.density * section.second_moment;
  const double c = 1.0 / (1.0 + phi);
  const std::array<std::array<double, 4>, 4> nw = timoshenko_displacement_shape_coefficients(L, phi);
  const double nt[4][4] = {{0.0, -6.0 * c / L, 6.0 * c / L, 0.0},
                           {c * (1.0 + phi), -c * (4.0 + phi), 3.0 * c, 0.0},
                           {0.0, 6.0 * c / L, -6.0 * c / L, 0.0},
                           {0.0, -c * (2.0 - phi), 3.0 * c, 0.0}};
  TimoshenkoInteriorInertia out;
  out.length = L;
  for (int l = 0; l < 4; ++l) {
    Poly q{}, m{};
    for (int j = 0; j < 4; ++j) {
      q[j] = rho_a * nw[l][j];
      m[j] = rho_i * nt[l][j];
    }
    const Poly d = clamped_deflection(q, m, L, ei, kga);
    for (std::size_t j = 8; j < d.size(); ++j)
      if (d[j] != 0.0) check::fail("timoshenko_interior_inertia", "degree above 7");
    for (int j = 0; j < 8; ++j) out.coef[l][j] = d[j];
  }
  return out;
}

}  // namespace modalcpp
