// roughness_profile: band levels measured by a direct DFT, determinism, input checks.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "../test_helpers.hpp"
#include "modalcpp/excitation/roughness.hpp"

namespace modalcpp {
namespace {

using modalcpp_test::kTwoPi;

// 20 log10(r.m.s. / 1 um) of z over one period (samples 0 .. n-1) in [lo, hi) 1/m, from
// the DFT coefficients X_j = sum z_i e^{-2 pi i j i / n} (rms^2 = sum 2 |X_j|^2 / n^2).
double band_level(const Eigen::VectorXd& z, double length, double lo, double hi) {
  const Eigen::Index n = z.size() - 1;
  double power = 0.0;
  for (Eigen::Index j = 1; 2 * j < n; ++j) {
    const double f = static_cast<double>(j) / length;
    if (f < lo || f >= hi) continue;
    std::complex<double> X = 0.0;
    for (Eigen::Index i = 0; i < n; ++i)
      X += z[i] * std::polar(1.0, -kTwoPi * static_cast<double>(j * i % n) / static_cast<double>(n));
    power += 2.0 * std::norm(X) / (static_cast<double>(n) * static_cast<double>(n));
  }
  return 10.0 * std::log10(power / 1e-12);
}

TEST(Roughness, BandLevelsMatchTheTargetAndTheSeedFixesTheProfile) {
  Eigen::VectorXd lambda(4), levels(4);
  lambda << 0.1, 0.1 * std::pow(2.0, -1.0 / 3), 0.1 * std::pow(2.0, -2.0 / 3), 0.05;
  levels << 6.0, 2.0, -3.0, -10.0;
  const double length = 2.0, dx = 1e-3;
  const RoughnessProfile p = roughness_profile(lambda, levels, length, dx, 42);
  ASSERT_EQ(p.x.size(), 2001);
  EXPECT_EQ(p.x[0], 0.0);
  EXPECT_EQ(p.x[2000], 2.0);
  EXPECT_NEAR(p.z[2000], p.z[0], 1e-12 * p.z.cwiseAbs().maxCoeff());  // periodic
  const double sixth = std::pow(2.0, 1.0 / 6.0);
  for (int k = 0; k < 4; ++k) {
    const double fc = 1.0 / lambda[k];
    EXPECT_NEAR(band_level(p.z, length, fc / sixth, fc * sixth), levels[k], 1e-6) << k;
  }
  EXPECT_EQ(roughness_profile(lambda, levels, length, dx, 42).z, p.z);
  EXPECT_NE(roughness_profile(lambda, levels, length, dx, 43).z, p.z);
}

TEST(Roughness, RefusesBadInput) {
  const Eigen::VectorXd l = modalcpp_test::vec({0.1, 0.05});
  const Eigen::VectorXd db = modalcpp_test::vec({0.0, 0.0});
  EXPECT_INVALID(roughness_profile(l, modalcpp_test::vec({0.0}), 1.0, 1e-3, 1), "levels_db");
  EXPECT_INVALID(roughness_profile(modalcpp_test::vec({0.1, -0.05}), db, 1.0, 1e-3, 1),
                 "wavelengths");
  EXPECT_INVALID(roughness_profile(modalcpp_test::vec({0.1, 0.1}), db, 1.0, 1e-3, 1),
                 "wavelengths");
  EXPECT_INVALID(roughness_profile(l, db, 0.99, 0.03, 1), "wavelengths");  // beyond Nyquist
  EXPECT_INVALID(roughness_profile(l, db, 1.0, 3e-4, 1), "dx");           // not whole
  EXPECT_INVALID(roughness_profile(l, db, -1.0, 1e-3, 1), "length");
  EXPECT_INVALID(roughness_profile(Eigen::VectorXd(), Eigen::VectorXd(), 1.0, 1e-3, 1),
                 "wavelengths");
}

}  // namespace
}  // namespace modalcpp
