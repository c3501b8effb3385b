// HertzContact: the Hertz law with loss of contact (paper Eq. 29).
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <limits>

#include "modalcpp/contact/hertz_contact.hpp"
#include "test_helpers.hpp"

namespace {

using modalcpp::HertzContact;

TEST(HertzContact, ReferenceValuesAt100kN) {
  const HertzContact c;  // 9.41e10 N/m^1.5
  EXPECT_DOUBLE_EQ(c.c_h(), 9.41e10);
  EXPECT_NEAR(c.static_compression(1e5), 0.104e-3, 0.0005e-3);  // reference: 0.104 mm
  EXPECT_NEAR(c.linear_stiffness(1e5), 1.44e9, 0.005e9);         // reference: 1.44e9 N/m
}

TEST(HertzContact, ConsistentForceStiffnessAndStatics) {
  const HertzContact c(1.0e11);
  for (double W : {1e3, 5e4, 1e5, 3e5}) {
    const double d = c.static_compression(W);
    EXPECT_NEAR(c.force(d), W, 1e-12 * W);
    EXPECT_NEAR(c.stiffness(d), c.linear_stiffness(W), 1e-12 * c.linear_stiffness(W));
    const double h = 1e-6 * d;
    const double fd = (c.force(d + h) - c.force(d - h)) / (2.0 * h);
    EXPECT_NEAR(fd, c.stiffness(d), 1e-6 * c.stiffness(d));
  }
  EXPECT_EQ(c.force(-1e-5), 0.0);
  EXPECT_EQ(c.force(0.0), 0.0);
  EXPECT_EQ(c.stiffness(-1e-5), 0.0);
  EXPECT_EQ(c.static_compression(0.0), 0.0);
  EXPECT_EQ(c.linear_stiffness(0.0), 0.0);
}

TEST(HertzContact, BadInputsThrow) {
  EXPECT_INVALID(HertzContact(0.0), "c_h");
  EXPECT_INVALID(HertzContact(-9.41e10), "c_h");
  EXPECT_INVALID(HertzContact(std::nan("")), "c_h");
  EXPECT_INVALID(HertzContact(std::numeric_limits<double>::infinity()), "c_h");
  const HertzContact c;
  EXPECT_INVALID(c.static_compression(-1.0), "load");
  EXPECT_INVALID(c.linear_stiffness(std::nan("")), "load");
}

TEST(HertzContact, NotANumberStaysNotANumber) {
  // A diverged state (NaN compression) must not read as a loss of contact (force 0).
  const HertzContact c;
  EXPECT_TRUE(std::isnan(c.force(std::nan(""))));
  EXPECT_TRUE(std::isnan(c.stiffness(std::nan(""))));
  EXPECT_EQ(c.force(-std::numeric_limits<double>::infinity()), 0.0);
  EXPECT_EQ(c.force(std::numeric_limits<double>::infinity()),
            std::numeric_limits<double>::infinity());
}

TEST(HertzContact, VectorOverloadsAreElementWise) {
  const HertzContact c;
  Eigen::VectorXd d(5);
  d << -1e-4, 0.0, 1e-5, 1.04e-4, std::nan("");
  const Eigen::VectorXd f = c.force(d), k = c.stiffness(d);
  ASSERT_EQ(f.size(), 5);
  for (Eigen::Index i = 0; i < 4; ++i) {
    EXPECT_EQ(f[i], c.force(d[i]));
    EXPECT_EQ(k[i], c.stiffness(d[i]));
  }
  EXPECT_TRUE(std::isnan(f[4]) && std::isnan(k[4]));
  EXPECT_EQ(c.force(Eigen::VectorXd()).size(), 0);
}


}  // namespace

namespace modalcpp {
namespace {

// The series solve against plain bisection on f - c_h (u - c f)^1.5 (monotone in f on
// [0, u / c]), written without the Newton solver's variable change.
double series_by_bisection(double c_h, double u, double c) {
  double lo = 0.0, hi = u / c;
  for (int i = 0; i < 200; ++i) {
    const double f = 0.5 * (lo + hi);
    const double d = u - c * f;
    const double g = f - (d > 0.0 ? c_h * d * std::sqrt(d) : 0.0);
    (g > 0.0 ? hi : lo) = f;
  }
  return 0.5 * (lo + hi);
}

TEST(HertzSeries, MatchesBisectionOverWideRanges) {
  const HertzContact h(9.41e10);
  for (double c : {1e-13, 1e-11, 1e-10, 1e-9, 1e-7}) {
    for (double u : {1e-9, 1e-7, 1e-5, 1e-4, 3e-4, 1e-2}) {
      double delta = -1.0;
      const double f = h.series_force(u, c, &delta);
      const double ref = series_by_bisection(h.c_h(), u, c);
      EXPECT_NEAR(f, ref, 1e-13 * ref + 1e-300) << "u " << u << " c " << c;
      EXPECT_NEAR(delta, u - c * f, 1e-14 * u);
      EXPECT_NEAR(f, h.force(delta), 1e-13 * f);
    }
  }
}

TEST(HertzSeries, NoFlexibilityIsTheHertzLawBitForBit) {
  const HertzContact h;
  for (double u : {-1e-4, 0.0, 1e-7, 1.04e-4, 2e-3}) {
    double delta = 0.0;
    EXPECT_EQ(h.series_force(u, 0.0, &delta), h.force(u));
    EXPECT_EQ(delta, u);
    EXPECT_EQ(h.series_stiffness(u, 0.0), h.stiffness(u));
  }
}

TEST(HertzSeries, LossOfContactAndNaN) {
  const HertzContact h;
  double delta = 1.0;
  EXPECT_EQ(h.series_force(-1e-5, 1e-10, &delta), 0.0);
  EXPECT_EQ(delta, -1e-5);
  EXPECT_EQ(h.series_force(0.0, 1e-10), 0.0);
  EXPECT_TRUE(std::isnan(h.series_force(std::nan(""), 1e-10)));
}

TEST(HertzSeries, TangentIsKOverOnePlusKcAndMatchesFiniteDifferences) {
  const HertzContact h;
  const double c = 1e-10;
  for (double u : {2e-5, 1.2e-4, 5e-4}) {
    double delta;
    h.series_force(u, c, &delta);
    const double k = h.series_stiffness(delta, c);
    EXPECT_NEAR(k, h.stiffness(delta) / (1.0 + h.stiffness(delta) * c), 1e-15 * k);
    const double e = 1e-6 * u;
    const double fd = (h.series_force(u + e, c) - h.series_force(u - e, c)) / (2.0 * e);
    EXPECT_NEAR(fd, k, 1e-7 * k);
  }
}

}  // namespace
}  // namespace modalcpp
