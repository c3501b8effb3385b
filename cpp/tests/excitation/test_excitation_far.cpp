// Features far from the origin (issue 24): joints and flats are built around 0 and
// evaluated relative to their position, so that at the largest allowed position (1e6 m)
// they have the shape they have at 0; beyond it they are refused (the StepJoint at 1e16 m
// that used to crash, a wheel radius of 1e300 m that gave r = -inf).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "modalcpp/excitation/excitation.hpp"
#include "modalcpp/impact/impact_model.hpp"
#include "modalcpp/track/two_layer_track.hpp"
#include "modalcpp/wheel/modal_wheel.hpp"
#include "test_helpers.hpp"

using namespace modalcpp;

namespace {

using Factory = std::function<Excitation(double position)>;

struct Feature {
  std::string name;
  Factory make;
  double half_width;  // m, the extent to compare on each side of the position
};

std::vector<Feature> features() {
  return {
      {"parabolic dip", [](double p) { return Excitation::dipped_joint(0.02, 0.5, p); }, 1.0},
      {"straight dip",
       [](double p) { return Excitation::dipped_joint(0.03, 0.3, p, JointShape::straight); }, 0.6},
      {"step up", [](double p) { return Excitation::step_joint(2e-3, p); }, 0.1},
      {"step down", [](double p) { return Excitation::step_joint(-2e-3, p); }, 0.1},
      {"gap", [](double p) { return Excitation::gap_joint(0.03, p); }, 0.1},
      {"new flat", [](double p) { return Excitation::wheel_flat(0.05, p); }, 0.1},
      {"rounded flat", [](double p) { return Excitation::wheel_flat(0.05, p, true); }, 0.1},
      {"repeating flat",
       [](double p) { return Excitation::wheel_flat(0.05, p, false, 0.46, true); }, 3.0},
      {"joint + roughness",
       [](double p) {
         return Excitation::dipped_joint(0.02, 0.5, p) + Excitation::step_joint(1e-3, p);
       },
       1.0},
  };
}

// Offsets u that are exact multiples of 2^-20 m (~1 um): p + u is then representable for
// |p| <= 1e6 (its spacing there is 2^-33 m), so r(p + u) and r(0 + u) see the same u.
std::vector<double> offsets(double half_width) {
  std::vector<double> u;
  const double step = std::ldexp(1.0, -20);
  const long n = static_cast<long>(half_width / step);
  for (long k = -n; k <= n; k += 97) u.push_back(static_cast<double>(k) * step);
  return u;
}

}  // namespace

TEST(ExcitationFar, EveryFeatureKeepsItsShapeAtTheLargestAllowedPosition) {
  // Tolerance: 1e-15 m in r (the local evaluation is the same arithmetic; in fact equal),
  // 1e-10 m for the breakpoints (p + b rounds to the spacing 1.2e-10 m of doubles at 1e6).
  for (const Feature& f : features()) {
    const Excitation at0 = f.make(0.0);
    const std::vector<double> b0 = at0.breakpoints();
    for (const double p : {1e6, -1e6, 123456.789}) {
      const Excitation far = f.make(p);
      double worst = 0.0, worst_slope = 0.0;
      for (const double u : offsets(f.half_width)) {
        if (p == 123456.789) continue;  // p + u not exact there: compared below
        worst = std::max(worst, std::fabs(far.r(p + u) - at0.r(u)));
        worst_slope = std::max(worst_slope, std::fabs(far.slope(p + u) - at0.slope(u)));
      }
      EXPECT_LE(worst, 1e-15) << f.name << " at " << p;
      EXPECT_LE(worst_slope, 1e-12) << f.name << " at " << p;
      const std::vector<double> bp = far.breakpoints();
      ASSERT_EQ(bp.size(), b0.size()) << f.name << " at " << p;
      for (std::size_t i = 0; i < bp.size(); ++i)
        EXPECT_NEAR(bp[i] - p, b0[i], 1e-10) << f.name << " at " << p;
      // The deepest point (the peak of r): the same depth.
      double peak0 = 0.0, peak = 0.0;
      for (const double u : offsets(f.half_width)) {
        peak0 = std::max(peak0, std::fabs(at0.r(u)));
        peak = std::max(peak, std::fabs(far.r(p + u)));
      }
      EXPECT_NEAR(peak, peak0, 1e-9 * peak0 + 1e-15) << f.name << " at " << p;
    }
  }
}

TEST(ExcitationFar, TheDipsPeakNoLongerDecaysWithPosition) {
  // The issue: the peak of DippedJoint(0.02, 0.5, p).r(p) was 0.002477 at 1e8, 0.0 at 5e15.
  const double peak0 = Excitation::dipped_joint(0.02, 0.5, 0.0).r(0.0);
  EXPECT_GT(peak0, 2.4e-3);
  for (const double p : {1.0, 1e3, 1e5, 1e6}) {
    EXPECT_NEAR(Excitation::dipped_joint(0.02, 0.5, p).r(p), peak0, 1e-15) << p;
  }
}

TEST(ExcitationFar, PositionsBeyondTheRangeAreRefused) {
  const double beyond = 1e6 * (1.0 + 1e-9);
  EXPECT_INVALID(Excitation::step_joint(1e-3, 1e16), "position");  // segfaulted
  EXPECT_INVALID(Excitation::dipped_joint(0.02, 0.5, 1e16), "position");
  EXPECT_INVALID(Excitation::gap_joint(0.02, 1e16), "position");
  EXPECT_INVALID(Excitation::wheel_flat(0.05, 1e16, true), "position");
  EXPECT_INVALID(Excitation::dipped_joint(0.02, 0.5, beyond), "position");
  EXPECT_INVALID(Excitation::dipped_joint(0.02, 0.5, -beyond), "position");
  EXPECT_INVALID(Excitation::step_joint(1e-3, 0.1, 1e300), "wheel_radius");  // gave -inf
  Eigen::VectorXd x(2), z(2);
  x << 0.0, 1e16;
  z << 0.0, 0.0;
  EXPECT_INVALID(Excitation::from_rail_profile(x, z, 0.46), "x");
  EXPECT_INVALID(Excitation::from_trajectory(x, z), "x");
  const std::string msg = modalcpp_test::invalid_argument_message(
      [] { Excitation::step_joint(1e-3, 1e16); });
  EXPECT_NE(msg.find("[-1e+06, 1e+06] m"), std::string::npos) << msg;
}

TEST(ExcitationFar, ARunFarFromTheOriginMatchesTheSameRunAtTheOrigin) {
  // x = start + V t rounds to 1.2e-10 m at 1e6 m: r changes by at most slope x that
  // (~1e-12 m against a static compression of 1e-4 m), so the force agrees to ~1e-8.
  const ModalWheel w = ModalWheel::representative();
  const TwoLayerTrack t = TwoLayerTrack::uic60_medium();
  const double p = 1e6 - 64.0;  // a whole number: p + local offsets stay exact
  const ImpactModel near(w, t, HertzContact(), Excitation::dipped_joint(0.02, 0.1, 0.1), 1e5,
                         30.0, 0.0);
  const ImpactModel far(w, t, HertzContact(), Excitation::dipped_joint(0.02, 0.1, p + 0.1), 1e5,
                        30.0, p);
  Rk4Options o;
  o.dt = 2e-6;
  const ImpactResult a = near.simulate_rk4(0.008, o);
  const ImpactResult b = far.simulate_rk4(0.008, o);
  ASSERT_EQ(a.contact_force.size(), b.contact_force.size());
  EXPECT_GT(a.peak_force, 1.2e5);  // the dip's impact is in the run
  EXPECT_NEAR(b.peak_force, a.peak_force, 1e-6 * a.peak_force);
  EXPECT_LT((a.contact_force - b.contact_force).cwiseAbs().maxCoeff(), 1e-6 * a.peak_force);
}
