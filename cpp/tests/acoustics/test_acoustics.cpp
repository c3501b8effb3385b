// The acoustics module: bands, A-weighting, band mean squares (Parseval), roughness
// levels, standard tables, contact filters, radiation limits, the linear model and the
// equivalent roughness of a harmonic roughness (the hybrid round trip, coarse).
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>

#include "modalcpp/acoustics.hpp"
#include "modalcpp/excitation/excitation.hpp"
#include "modalcpp/excitation/roughness.hpp"
#include "modalcpp/impact/impact_model.hpp"
#include "modalcpp/track/two_layer_track.hpp"
#include "test_helpers.hpp"

namespace {
namespace ac = modalcpp::acoustics;
using Eigen::VectorXd;
using modalcpp_test::kPi;
using modalcpp_test::kTwoPi;

TEST(AcousticsBands, ExactBaseTenMidBandsAndLabels) {
  const ac::Bands b = ac::third_octave_bands(20.0, 20000.0);
  ASSERT_EQ(b.size(), 31);
  for (Eigen::Index k = 0; k < b.size(); ++k) {
    EXPECT_DOUBLE_EQ(b.centre[k], 1000.0 * std::pow(10.0, b.index[k] / 10.0));
    EXPECT_NEAR(b.upper[k] / b.centre[k], std::pow(10.0, 0.05), 1e-15);
  }
  EXPECT_DOUBLE_EQ(ac::nominal_third_octave(1), 1.25);
  EXPECT_DOUBLE_EQ(ac::nominal_third_octave(-15), 0.0315);
  EXPECT_INVALID(ac::third_octave_bands(100.0, 50.0), "f_max_hz");
  EXPECT_INVALID(ac::third_octave_bands(-1.0, 50.0), "f_min_hz");
}

TEST(AcousticsBands, AWeightingIsZeroAtOneKilohertz) {
  VectorXd f(3);
  f << 1000.0, 100.0, 10000.0;
  const VectorXd a = ac::a_weighting_db(f);
  EXPECT_NEAR(a[0], 0.0, 2e-3);
  EXPECT_NEAR(a[1], -19.1, 0.05);   // IEC 61672-1 Table 3
  EXPECT_NEAR(a[2], -2.5, 0.05);
}

TEST(AcousticsBands, SineLevelAndParseval) {
  const double fs = 48000.0;
  const Eigen::Index n = 48000;
  VectorXd x(n);
  for (Eigen::Index i = 0; i < n; ++i) x[i] = 2.0 * std::sin(kTwoPi * 1000.0 * i / fs);
  const ac::Bands b = ac::third_octave_bands(1000.0, 1000.0);
  const VectorXd ms = ac::band_mean_squares(x, fs, b);
  EXPECT_NEAR(10.0 * std::log10(ms[0]), 20.0 * std::log10(2.0 / std::sqrt(2.0)), 1e-9);
  const ac::LineSpectrum s = ac::line_spectrum(x, fs);
  const double var = (x.array() - x.mean()).square().mean();
  EXPECT_NEAR(s.mean_square.sum(), var, 1e-10 * var);
  EXPECT_INVALID(ac::band_mean_squares(x.head(10), fs, b), "bands");
}

TEST(AcousticsRoughness, ProfileLevelsComeBack) {
  VectorXd lam(3), lev(3);
  lam << 0.1, 0.05, 0.02;
  lev << 3.0, -1.0, -6.0;
  const auto p = modalcpp::roughness_profile(lam, lev, 2.0, 1e-3, 5);
  const ac::RoughnessSpectrum r = ac::roughness_levels(p.x, p.z, lam);
  ASSERT_EQ(r.level_db.size(), 3);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(r.level_db[k], lev[k], 1e-6);
  VectorXd bad = p.x;
  bad[5] += 3e-4;
  EXPECT_INVALID(ac::roughness_levels(bad, p.z, lam), "x");
}

TEST(AcousticsData, TablesAndTheirRanges) {
  const ac::WavelengthTable iso = ac::iso3095_limit();
  ASSERT_EQ(iso.level_db.size(), 22);
  EXPECT_DOUBLE_EQ(iso.level_db[0], 17.1);
  EXPECT_NEAR(iso.wavelength[21], 3.15e-3, 1e-15);
  EXPECT_EQ(ac::cnossos_rail_roughness('M').level_db.size(), 35);
  EXPECT_EQ(ac::cnossos_wheel_roughness("disc").level_db.size(), 32);
  EXPECT_DOUBLE_EQ(ac::cnossos_contact_filter(0.92, 50e3).level_db[34], -29.7);
  EXPECT_NEAR(ac::cnossos_impact_roughness(10.0).level_db[0], 32.0, 1e-12);
  EXPECT_INVALID(ac::cnossos_rail_roughness('Q'), "roughness_class");
  EXPECT_INVALID(ac::cnossos_contact_filter(0.8, 50e3), "load");
}

TEST(AcousticsContact, HertzPatchAndFilters) {
  const modalcpp::HertzPatch p = modalcpp::hertz_patch(0.46, 0.30, 1e5);
  EXPECT_NEAR(p.c_h / 9.41e10, 1.0, 5e-3);
  EXPECT_GT(p.a, p.b);  // longer along the rail (the wheel's curvature is the smaller)
  EXPECT_INVALID(modalcpp::hertz_patch(0.46, -0.3, 1e5), "rail_radius");
  VectorXd lam(2);
  lam << 10.0, 2.0 * p.a;  // ka -> 0 and the first null of sin(ka)/ka
  const VectorXd ft = ac::contact_filter_narrowband_db(lam, p.a, ac::ContactFilterModel::ford_thompson);
  const double ka = kTwoPi / lam[0] * p.a;  // small: the series of sinc^2 and (2 J1 / x)^2
  EXPECT_NEAR(ft[0], 10.0 * std::log10(1.0 - ka * ka / 3.0), 1e-9);
  EXPECT_LT(ft[1], -200.0);
  const VectorXd rm = ac::contact_filter_narrowband_db(lam, p.a, ac::ContactFilterModel::remington);
  EXPECT_NEAR(rm[0], 10.0 * std::log10(1.0 - ka * ka / 4.0), 1e-9);
}

TEST(AcousticsRadiation, Limits) {
  VectorXd kr(2);
  kr << 1e-3, 3000.0;
  const VectorXd s0 = ac::cylinder_radiation_efficiency(kr, 0);
  const VectorXd s1 = ac::cylinder_radiation_efficiency(kr, 1);
  EXPECT_NEAR(s0[0] / (kPi * 1e-3 / 2), 1.0, 2e-3);
  EXPECT_NEAR(s1[0] / (kPi * 1e-9 / 2), 1.0, 2e-3);
  EXPECT_NEAR(s0[1], 1.0, 1e-3);
  EXPECT_NEAR(s1[1], 1.0, 1e-3);
  EXPECT_INVALID(ac::cylinder_radiation_efficiency(kr, -1), "n");
}

TEST(AcousticsNoise, LinearModelAndRoundTrip) {
  const double v = 100.0 / 3.6, lam = 0.05;
  modalcpp::ImpactModel model(modalcpp::ModalWheel::representative(),
                              modalcpp::TwoLayerTrack::uic60_medium(), modalcpp::HertzContact(),
                              modalcpp::Excitation::harmonic(1e-6, lam), 1e5, v);
  VectorXd f(1);
  f << v / lam;
  const ac::LinearResponse lin = ac::linear_response(model, f);
  EXPECT_NEAR(std::abs(lin.total[0] - lin.wheel[0] - lin.rail[0] - lin.contact[0]), 0.0,
              1e-20);
  modalcpp::Rk4Options o;
  o.dt = 5e-6;
  o.output_dt = 5e-6;
  const double start = 0.12, t_end = start + 110 * lam / v;
  const modalcpp::ImpactResult res = model.simulate_rk4(t_end, o);
  ac::ImpactSpectrumOptions so;
  so.start_time = start;
  const ac::RoughnessSpectrum eq = ac::equivalent_roughness(model, res, so);
  Eigen::Index k = 0;
  for (Eigen::Index j = 0; j < eq.wavelength.size(); ++j)
    if (std::abs(std::log(eq.wavelength[j] / lam)) < std::abs(std::log(eq.wavelength[k] / lam)))
      k = j;
  EXPECT_NEAR(eq.level_db[k], 20.0 * std::log10(1.0 / std::sqrt(2.0)), 0.5);
}

}  // namespace
