// Tests of the infinite rail on a continuous two-layer support (rail_beam.hpp).
#include <gtest/gtest.h>

#include "test_helpers.hpp"

#include <Eigen/LU>
#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include "modalcpp/core/errors.hpp"
#include "modalcpp/track/rail_beam.hpp"
#include "modalcpp/core/constants.hpp"

namespace {

using modalcpp_test::vec;
using modalcpp_test::logspace;
using modalcpp_test::kTwoPi;

using namespace modalcpp;
using cd = std::complex<double>;
cd one(const RailProperties& r, double f, cd s, BeamTheory th) {
  Eigen::VectorXcd sv(1);
  sv[0] = s;
  return infinite_beam_receptance(r, vec({f}), sv, th)[0];
}

// ------------------------------------------------------------- independent ODE solution
// Roots of the monic polynomial sum c_k x^k (c_n = 1) by Durand-Kerner iteration.
std::vector<cd> polynomial_roots(const std::vector<cd>& c) {
  const int n = static_cast<int>(c.size()) - 1;
  double scale = 0.0;
  for (int k = 0; k < n; ++k) scale = std::max(scale, std::pow(std::abs(c[k]), 1.0 / (n - k)));
  std::vector<cd> z(n);
  for (int k = 0; k < n; ++k) z[k] = scale * std::pow(cd(0.4, 0.9), k);
  auto p = [&](cd x) {
    cd v = 1.0;
    for (int k = n - 1; k >= 0; --k) v = v * x + c[k];
    return v;
  };
  for (int it = 0; it < 2000; ++it) {
    double change = 0.0;
    for (int i = 0; i < n; ++i) {
      cd den = 1.0;
      for (int j = 0; j < n; ++j) if (j != i) den *= z[i] - z[j];
      const cd dz = p(z[i]) / den;
      z[i] -= dz;
      change = std::max(change, std::abs(dz) / std::abs(z[i]));
    }
    if (change < 1e-15) break;
  }
  return z;
}

// Point receptance from the first-order ODE y' = M y for x > 0 (y = [w, psi, w', psi'] for
// Timoshenko, [w, w', w'', w'''] for Euler-Bernoulli): exponents as the numerically found
// roots of det(lambda I - M) with Re < 0, mode shapes as numerical null vectors, and the
// symmetry conditions at x = 0+ for a unit downward force F:
//   Timoshenko: psi = 0, kGA (w' - psi) = -F/2;  Euler-Bernoulli: w' = 0, EI w''' = F/2.
cd ode_receptance(const RailProperties& r, double f, cd s, BeamTheory th) {
  const cd loss(1.0, r.loss_factor);
  const cd EI = r.youngs_modulus * r.second_moment * loss;
  const cd kGA = r.shear_coefficient * r.shear_modulus * r.area * loss;
  const double w = kTwoPi * f, rhoI = r.density * r.second_moment;
  const cd q = r.mass_per_length() * w * w - s;
  Eigen::Matrix4cd M = Eigen::Matrix4cd::Zero();
  if (th == BeamTheory::timoshenko) {
    M(0, 2) = 1.0;
    M(1, 3) = 1.0;
    M(2, 0) = -q / kGA;  // w'' = psi' - q w / kGA
    M(2, 3) = 1.0;
    M(3, 1) = (kGA - rhoI * w * w) / EI;  // psi'' = -(kGA (w' - psi) + rhoI w^2 psi) / EI
    M(3, 2) = -kGA / EI;
  } else {
    M(0, 1) = 1.0;
    M(1, 2) = 1.0;
    M(2, 3) = 1.0;
    M(3, 0) = q / EI;  // w'''' = q w / EI
  }
  // Characteristic polynomial by Faddeev-LeVerrier.
  std::vector<cd> c(5);
  c[4] = 1.0;
  Eigen::Matrix4cd N = Eigen::Matrix4cd::Zero();
  for (int k = 1; k <= 4; ++k) {
    N = M * N + c[5 - k] * Eigen::Matrix4cd::Identity();
    c[4 - k] = -(M * N).trace() / double(k);
  }
  const std::vector<cd> roots = polynomial_roots(c);
  std::vector<Eigen::Vector4cd> shapes;
  for (const cd& l : roots) {
    if (l.real() >= 0.0) continue;
    // Null vector with y0 = 1: rows 0..2 of (M - l I) on columns 1..3.
    const Eigen::Matrix4cd K = M - l * Eigen::Matrix4cd::Identity();
    const Eigen::Vector3cd rest = K.block<3, 3>(0, 1).partialPivLu().solve(-K.block<3, 1>(0, 0));
    Eigen::Vector4cd y;
    y << 1.0, rest;
    shapes.push_back(y);
  }
  EXPECT_EQ(shapes.size(), 2u);
  if (shapes.size() != 2u) return cd(std::nan(""), 0.0);
  Eigen::Matrix2cd G;
  Eigen::Vector2cd rhs;
  for (int j = 0; j < 2; ++j) {
    const Eigen::Vector4cd& y = shapes[j];
    if (th == BeamTheory::timoshenko) {
      G(0, j) = y[1];
      G(1, j) = kGA * (y[2] - y[1]);
    } else {
      G(0, j) = y[1];
      G(1, j) = EI * y[3];
    }
  }
  rhs << 0.0, (th == BeamTheory::timoshenko ? -0.5 : 0.5);
  const Eigen::Vector2cd amp = G.partialPivLu().solve(rhs);
  return amp[0] * shapes[0][0] + amp[1] * shapes[1][0];
}

// ------------------------------------------------------------------ tests

TEST(RailBeam, Uic60AndMediumPadsValues) {
  const RailProperties r = RailProperties::uic60();
  EXPECT_EQ(r.youngs_modulus, 2.1e11);
  EXPECT_EQ(r.shear_modulus, 0.81e11);
  EXPECT_EQ(r.density, 7850.0);
  EXPECT_EQ(r.area, 7.69e-3);
  EXPECT_EQ(r.second_moment, 3.055e-5);
  EXPECT_EQ(r.shear_coefficient, 0.4);
  EXPECT_EQ(r.loss_factor, 0.01);
  EXPECT_NEAR(r.mass_per_length(), 60.37, 0.01);
  const SupportProperties s = SupportProperties::medium_pads();
  EXPECT_EQ(s.pad_stiffness, 350e6);
  EXPECT_EQ(s.pad_loss_factor, 0.25);
  EXPECT_EQ(s.sleeper_mass, 162.0);
  EXPECT_EQ(s.ballast_stiffness, 50e6);
  EXPECT_EQ(s.ballast_loss_factor, 1.0);
  EXPECT_EQ(s.sleeper_spacing, 0.6);
}

TEST(RailBeam, SupportStiffnessIsPadInSeriesWithSleeperOnBallast) {
  const SupportProperties s = SupportProperties::medium_pads();
  const Eigen::VectorXd f = vec({0.0, 50.0, 88.0, 500.0, 3000.0});
  const Eigen::VectorXcd k = support_stiffness_per_length(s, f);
  for (int i = 0; i < f.size(); ++i) {
    const double w = kTwoPi * f[i];
    const cd kp = cd(350e6, 0.25 * 350e6) / 0.6, kb = cd(50e6, 50e6) / 0.6;
    const cd ref = 1.0 / (1.0 / kp + 1.0 / (kb - 162.0 / 0.6 * w * w));
    EXPECT_LT(std::abs(k[i] - ref), 1e-12 * std::abs(ref)) << f[i];
    EXPECT_GT(k[i].imag(), 0.0) << "passive support must dissipate, f = " << f[i];
  }
}

TEST(RailBeam, EulerBernoulliStaticIsWinklerBeam8EIbeta3) {
  // Lossless rail and support at (nearly) zero frequency: a beam on a Winkler foundation
  // of stiffness K = k_p' k_b' / (k_p' + k_b'), point stiffness 8 EI beta^3,
  // beta^4 = K / (4 EI). For the reference data this is about 112 MN/m.
  RailProperties r = RailProperties::uic60();
  r.loss_factor = 0.0;
  SupportProperties s = SupportProperties::medium_pads();
  s.pad_loss_factor = 0.0;
  s.ballast_loss_factor = 0.0;
  const double kp = 350e6 / 0.6, kb = 50e6 / 0.6, K = kp * kb / (kp + kb);
  const double EI = 2.1e11 * 3.055e-5;
  const double beta = std::pow(K / (4.0 * EI), 0.25);
  const double k_static = 8.0 * EI * beta * beta * beta;
  EXPECT_NEAR(k_static, 112.3e6, 0.1e6);
  const cd h = infinite_rail_receptance(r, s, vec({1e-4}))[0];
  EXPECT_NEAR(1.0 / h.real(), k_static, 1e-8 * k_static);
  EXPECT_LT(std::abs(h.imag()), 1e-9 * h.real());
  // The same with a constant real support stiffness (pure Winkler) and damping: the
  // static value of the complex formula k (1 + i eta) is 8 EI_c beta_c^3 with complex EI_c.
  const cd EIc = EI * cd(1.0, 0.01), Kc = K * cd(1.0, 0.3);
  const cd bc = std::pow(Kc / (4.0 * EIc), 0.25);
  const cd hw = one(RailProperties::uic60(), 1e-4, Kc, BeamTheory::euler_bernoulli);
  EXPECT_LT(std::abs(hw * 8.0 * EIc * bc * bc * bc - 1.0), 1e-8);
}

TEST(RailBeam, EulerBernoulliFreeBeamClosedForm) {
  // Free infinite EB beam, mobility (1 - i) / (4 EI k^3) * w, k^4 = m w^2 / EI (Cremer).
  RailProperties r = RailProperties::uic60();
  r.loss_factor = 0.0;
  const double EI = 2.1e11 * 3.055e-5, m = r.mass_per_length();
  for (double f : {10.0, 300.0, 4000.0}) {
    const double w = kTwoPi * f, k = std::pow(m * w * w / EI, 0.25);
    const cd mobility = cd(0.0, w) * one(r, f, 0.0, BeamTheory::euler_bernoulli);
    const cd ref = cd(1.0, -1.0) * w / (4.0 * EI * k * k * k);
    EXPECT_LT(std::abs(mobility - ref), 1e-12 * std::abs(ref)) << f;
    EXPECT_GT(mobility.real(), 0.0);  // the driving point absorbs power
  }
}

TEST(RailBeam, ClosedFormsMatchIndependentOdeSolution) {
  const RailProperties r = RailProperties::uic60();
  const SupportProperties s = SupportProperties::medium_pads();
  const Eigen::VectorXd f = logspace(5.0, 8000.0, 40);
  const Eigen::VectorXcd ks = support_stiffness_per_length(s, f);
  for (BeamTheory th : {BeamTheory::euler_bernoulli, BeamTheory::timoshenko}) {
    const Eigen::VectorXcd h = infinite_rail_receptance(r, s, f, th);
    for (int i = 0; i < f.size(); ++i) {
      const cd ref = ode_receptance(r, f[i], ks[i], th);
      EXPECT_LT(std::abs(h[i] - ref), 1e-8 * std::abs(ref))
          << (th == BeamTheory::timoshenko ? "Timoshenko " : "EB ") << f[i] << " Hz";
      const cd free = ode_receptance(r, f[i], 0.0, th);
      const cd hfree = one(r, f[i], 0.0, th);
      EXPECT_LT(std::abs(hfree - free), 1e-8 * std::abs(free)) << "free " << f[i];
    }
  }
}

TEST(RailBeam, TimoshenkoTendsToEulerBernoulliForStiffShearAndSmallRotaryInertia) {
  // Shear 1e6 times stiffer and rotary inertia rho I 1e4 times smaller (I / 1e4, E * 1e4:
  // same EI and same mass per length): Timoshenko must reproduce EB over the whole band
  // (remaining shear and rotary terms below ~4e-5 at 5 kHz).
  RailProperties r = RailProperties::uic60();
  r.shear_modulus *= 1e6;
  r.second_moment /= 1e4;
  r.youngs_modulus *= 1e4;
  const SupportProperties s = SupportProperties::medium_pads();
  const Eigen::VectorXd f = logspace(1.0, 5000.0, 60);
  const Eigen::VectorXcd eb = infinite_rail_receptance(r, s, f, BeamTheory::euler_bernoulli);
  const Eigen::VectorXcd ti = infinite_rail_receptance(r, s, f, BeamTheory::timoshenko);
  for (int i = 0; i < f.size(); ++i) EXPECT_LT(std::abs(ti[i] / eb[i] - 1.0), 1e-4) << f[i];
  // With stiff shear but the real rotary inertia the difference grows with frequency
  // (about w^2 at low frequency) and is still small at 20 Hz.
  RailProperties stiff = RailProperties::uic60();
  stiff.shear_modulus *= 1e6;
  const Eigen::VectorXd g = vec({5.0, 20.0, 200.0});
  const Eigen::VectorXcd eb2 = infinite_rail_receptance(stiff, s, g, BeamTheory::euler_bernoulli);
  const Eigen::VectorXcd ti2 = infinite_rail_receptance(stiff, s, g, BeamTheory::timoshenko);
  const double d5 = std::abs(ti2[0] / eb2[0] - 1.0), d20 = std::abs(ti2[1] / eb2[1] - 1.0),
               d200 = std::abs(ti2[2] / eb2[2] - 1.0);
  EXPECT_LT(d5, 1e-5);
  EXPECT_LT(d20, 1e-4);
  EXPECT_GT(d200, d20);
}

TEST(RailBeam, TimoshenkoSofterAtHighFrequency) {
  const RailProperties r = RailProperties::uic60();
  const SupportProperties s = SupportProperties::medium_pads();
  const Eigen::VectorXd f = vec({20.0, 100.0, 2000.0, 3000.0, 5000.0});
  const Eigen::VectorXcd eb = infinite_rail_receptance(r, s, f, BeamTheory::euler_bernoulli);
  const Eigen::VectorXcd ti = infinite_rail_receptance(r, s, f, BeamTheory::timoshenko);
  Eigen::VectorXd ratio(f.size());
  for (int i = 0; i < f.size(); ++i) ratio[i] = std::abs(ti[i]) / std::abs(eb[i]);
  // Low frequency: shear deformation (kappa = 0.4) adds only a few percent of compliance.
  EXPECT_GT(ratio[0], 1.0);
  EXPECT_LT(ratio[0], 1.10);
  EXPECT_LT(ratio[1], 1.10);
  // 2-5 kHz: markedly larger receptance (lower stiffness), growing with frequency.
  EXPECT_GT(ratio[2], 1.2);
  EXPECT_GT(ratio[3], ratio[2]);
  EXPECT_GT(ratio[4], ratio[3]);
  EXPECT_GT(ratio[4], 1.8);
}

TEST(RailBeam, HighFrequencyTendsToFreeBeam) {
  const RailProperties r = RailProperties::uic60();
  const SupportProperties s = SupportProperties::medium_pads();
  const Eigen::VectorXd f = vec({3000.0, 6000.0, 12000.0});
  for (BeamTheory th : {BeamTheory::euler_bernoulli, BeamTheory::timoshenko}) {
    const Eigen::VectorXcd h = infinite_rail_receptance(r, s, f, th);
    const Eigen::VectorXcd h0 = infinite_beam_receptance(r, f, Eigen::VectorXcd::Zero(3), th);
    double prev = 1e9;
    for (int i = 0; i < 3; ++i) {
      const double dev = std::abs(h[i] / h0[i] - 1.0);
      EXPECT_LT(dev, prev) << f[i];
      prev = dev;
    }
    EXPECT_LT(prev, 5e-3);  // within 0.5 % at 12 kHz
  }
  // Free-beam phase: EB tends to -135 deg (mass + damper), Timoshenko to -90 deg (shear
  // beam, damper-like) at high frequency.
  const cd eb = one(r, 12000.0, 0.0, BeamTheory::euler_bernoulli);
  const cd ti = one(r, 12000.0, 0.0, BeamTheory::timoshenko);
  EXPECT_NEAR(std::arg(eb) * 180.0 / kPi, -135.0, 1.0);
  EXPECT_NEAR(std::arg(ti) * 180.0 / kPi, -90.0, 5.0);
}

TEST(RailBeam, EulerBernoulliTargetFeatures) {
  // The fit target: peaks near 77 Hz (8.6e-9 m/N) and about 550 Hz (reference: 556 Hz).
  const Eigen::VectorXd f = logspace(20.0, 2000.0, 4000);
  const Eigen::VectorXcd h =
      infinite_rail_receptance(RailProperties::uic60(), SupportProperties::medium_pads(), f);
  std::vector<int> peaks;
  for (int i = 1; i + 1 < f.size(); ++i) {
    if (std::abs(h[i]) > std::abs(h[i - 1]) && std::abs(h[i]) >= std::abs(h[i + 1])) peaks.push_back(i);
  }
  ASSERT_EQ(peaks.size(), 2u);
  EXPECT_NEAR(f[peaks[0]], 77.0, 1.5);
  EXPECT_NEAR(std::abs(h[peaks[0]]), 8.6e-9, 0.05e-9);
  EXPECT_NEAR(f[peaks[1]], 556.0, 10.0);
  // Receptance: phase in (-180, 0] (passive) everywhere.
  for (int i = 0; i < f.size(); ++i) {
    EXPECT_LT(std::arg(h[i]), 0.0);
    EXPECT_GT(std::arg(h[i]), -kPi);
  }
}

TEST(RailBeam, BadInputsThrow) {
  const RailProperties r = RailProperties::uic60();
  const SupportProperties s = SupportProperties::medium_pads();
  EXPECT_INVALID(infinite_rail_receptance(r, s, vec({10.0, 0.0})), "f_hz");
  EXPECT_INVALID(infinite_rail_receptance(r, s, vec({-10.0})), "f_hz");
  EXPECT_INVALID(infinite_rail_receptance(r, s, vec({std::nan("")})), "f_hz");
  RailProperties bad = r;
  bad.youngs_modulus = 0.0;
  EXPECT_INVALID(infinite_rail_receptance(bad, s, vec({10.0})), "rail.youngs_modulus");
  bad = r;
  bad.shear_modulus = -1.0;
  EXPECT_INVALID(infinite_rail_receptance(bad, s, vec({10.0}), BeamTheory::timoshenko),
                 "rail.shear_modulus");
  bad = r;
  bad.loss_factor = -0.01;
  EXPECT_INVALID(infinite_rail_receptance(bad, s, vec({10.0})), "rail.loss_factor");
  bad = r;
  bad.area = std::nan("");
  EXPECT_INVALID(infinite_rail_receptance(bad, s, vec({10.0})), "rail.area");
  SupportProperties sb = s;
  sb.pad_stiffness = 0.0;
  EXPECT_INVALID(infinite_rail_receptance(r, sb, vec({10.0})), "support.pad_stiffness");
  sb = s;
  sb.sleeper_mass = -162.0;
  EXPECT_INVALID(infinite_rail_receptance(r, sb, vec({10.0})), "support.sleeper_mass");
  sb = s;
  sb.ballast_loss_factor = -1.0;
  EXPECT_INVALID(support_stiffness_per_length(sb, vec({10.0})), "support.ballast_loss_factor");
  sb = s;
  sb.sleeper_spacing = 0.0;
  EXPECT_INVALID(support_stiffness_per_length(sb, vec({10.0})), "support.sleeper_spacing");
  EXPECT_INVALID(infinite_beam_receptance(r, vec({10.0, 20.0}), Eigen::VectorXcd::Zero(1)),
                 "support_stiffness");
  Eigen::VectorXcd nan_s(1);
  nan_s[0] = cd(std::nan(""), 0.0);
  EXPECT_INVALID(infinite_beam_receptance(r, vec({10.0}), nan_s), "support_stiffness");
}

}  // namespace
