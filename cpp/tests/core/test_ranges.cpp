// The ranges of validity of the physical parameters (issue 24): every constructor and
// factory refuses a value just outside its documented range, naming the parameter, its
// value and the range, and accepts the documented bounds themselves. The bounds here are
// the documentation's numbers written out again (not the constants of core/ranges.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "modalcpp/acoustics/bands.hpp"
#include "modalcpp/acoustics/radiation.hpp"
#include "modalcpp/contact/hertz_contact.hpp"
#include "modalcpp/contact/hertz_patch.hpp"
#include "modalcpp/core/validation.hpp"
#include "modalcpp/excitation/excitation.hpp"
#include "modalcpp/impact/impact_model.hpp"
#include "modalcpp/track/discrete_support_track.hpp"
#include "modalcpp/track/equivalent_track.hpp"
#include "modalcpp/track/lumped_track.hpp"
#include "modalcpp/track/modal_track.hpp"
#include "modalcpp/track/two_layer_track.hpp"
#include "modalcpp/wheel/modal_wheel.hpp"
#include "test_helpers.hpp"

using namespace modalcpp;
using modalcpp_test::invalid_argument_message;

namespace {

Eigen::VectorXd vec(std::initializer_list<double> v) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (const double a : v) out[i++] = a;
  return out;
}

// Just outside a bound (one part in 1e9 beyond it, or 1e-12 beyond 0).
double above(double hi) { return hi + (hi == 0.0 ? 1e-12 : std::fabs(hi) * 1e-9); }
double below(double lo) { return lo - (lo == 0.0 ? 1e-12 : std::fabs(lo) * 1e-9); }

// The message names the parameter first, then the range and the value.
template <class F>
void expect_range_error(F&& f, const std::string& name, const std::string& range) {
  const std::string msg = invalid_argument_message(f);
  EXPECT_EQ(msg.rfind(name + ":", 0), 0u) << msg;
  EXPECT_NE(msg.find(range), std::string::npos) << msg << "\n  should state " << range;
  EXPECT_NE(msg.find("got"), std::string::npos) << msg;
}

ModalWheel wheel_of_mass(double mass) {
  return ModalWheel(mass, vec({1000.0}), vec({100.0}), vec({1e-3}));
}

}  // namespace

TEST(Ranges, MessageNamesTheParameterTheRangeAndTheValue) {
  const std::string msg = invalid_argument_message([] { wheel_of_mass(5e-324); });
  EXPECT_EQ(msg, "mass: must be in [1, 100000] kg (a wheel's rigid-body mass), got 4.94066e-324 kg")
      << msg;
  // A value that prints like the bound at 6 digits is printed in full.
  const std::string near = invalid_argument_message([] { wheel_of_mass(above(1e5)); });
  EXPECT_NE(near.find("got 100000.0001"), std::string::npos) << near;
  // NaN and infinity: "must be finite".
  EXPECT_NE(invalid_argument_message([] { wheel_of_mass(std::nan("")); }).find("finite"),
            std::string::npos);
}

TEST(Ranges, ModalWheel) {
  EXPECT_NO_THROW(wheel_of_mass(1.0));
  EXPECT_NO_THROW(wheel_of_mass(1e5));
  expect_range_error([] { wheel_of_mass(below(1.0)); }, "mass", "[1, 100000] kg");
  expect_range_error([] { wheel_of_mass(above(1e5)); }, "mass", "[1, 100000] kg");
  const auto f = [](double hz, double mm, double z) {
    return ModalWheel(600.0, vec({hz}), vec({mm}), vec({z}));
  };
  EXPECT_NO_THROW(f(1.0, 1e-2, 0.0));
  EXPECT_NO_THROW(f(1e5, 1e12, 1.0));
  expect_range_error([&] { f(below(1.0), 100.0, 0.0); }, "frequencies_hz", "[1, 100000] Hz");
  expect_range_error([&] { f(above(1e5), 100.0, 0.0); }, "frequencies_hz", "[1, 100000] Hz");
  expect_range_error([&] { f(1e3, below(1e-2), 0.0); }, "modal_masses", "[0.01, 1e+12] kg");
  expect_range_error([&] { f(1e3, above(1e12), 0.0); }, "modal_masses", "[0.01, 1e+12] kg");
  expect_range_error([&] { f(1e3, 100.0, above(1.0)); }, "damping", "[0, 1]");
}

TEST(Ranges, ModalWheelFromModes) {
  const double phi0 = 1.0 / std::sqrt(600.0);
  EXPECT_NO_THROW(ModalWheel::from_modes(vec({0.0, kTwoPi}), vec({phi0, 10.0}), vec({0, 1})));
  expect_range_error(
      [&] { ModalWheel::from_modes(vec({0.0, 1e-3}), vec({phi0, 0.1}), vec({0, 0})); },
      "omega", "rad/s");
  EXPECT_NE(invalid_argument_message([&] {
              ModalWheel::from_modes(vec({0.0, 1e-3}), vec({phi0, 0.1}), vec({0, 0}));
            }).find("set rigid-body modes to exactly 0"),
            std::string::npos);
  expect_range_error([&] {
    ModalWheel::from_modes(vec({0.0, kTwoPi * 1e3}), vec({phi0, above(10.0)}), vec({0, 0}));
  }, "contact_shapes", "[-10, 10] m/sqrt(kg)");
  // The rigid modes carry the mass: phi_r = 1 (1 kg) is the bound, 1.001 (0.998 kg) is not.
  EXPECT_NO_THROW(ModalWheel::from_modes(vec({0.0}), vec({1.0}), vec({0.0})));
  EXPECT_INVALID(ModalWheel::from_modes(vec({0.0}), vec({1.001}), vec({0.0})), "contact_shapes");
  EXPECT_INVALID(ModalWheel::from_modes(vec({0.0}), vec({1e-3}), vec({0.0})), "contact_shapes");
  EXPECT_INVALID(ModalWheel::from_modes(vec({0.0, kTwoPi * 1e3}), vec({phi0, 0.1}), vec({0, 2})),
                 "damping");
  EXPECT_INVALID(ModalWheel::from_modes(vec({0.0, kTwoPi * 1e3}), vec({phi0, 0.1}), vec({0, 0}),
                                        vec({phi0, -11.0})),
                 "load_shapes");
  const ModalWheel w = ModalWheel::representative();
  EXPECT_NO_THROW(w.with_residual_flexibility(1e-6, -1e-6));
  expect_range_error([&] { w.with_residual_flexibility(-1e-9, 0.0); }, "contact", "must be");
  expect_range_error([&] { w.with_residual_flexibility(above(1e-6), 0.0); }, "contact",
                     "[0, 1e-06] m/N");
  expect_range_error([&] { w.with_residual_flexibility(1e-10, below(-1e-6)); }, "load",
                     "[-1e-06, 1e-06] m/N");
}

TEST(Ranges, HertzContact) {
  EXPECT_NO_THROW(HertzContact(1e8));
  EXPECT_NO_THROW(HertzContact(1e13));
  expect_range_error([] { HertzContact(below(1e8)); }, "c_h", "[1e+08, 1e+13] N/m^1.5");
  expect_range_error([] { HertzContact(above(1e13)); }, "c_h", "[1e+08, 1e+13] N/m^1.5");
}

TEST(Ranges, LumpedAndTwoLayerTracks) {
  EXPECT_NO_THROW(LumpedTrack(1.0, 1e5, 0.0));
  EXPECT_NO_THROW(LumpedTrack(1e5, 1e12, 1e8));
  expect_range_error([] { LumpedTrack(below(1.0), 1e8, 1e4); }, "mass", "[1, 100000] kg");
  expect_range_error([] { LumpedTrack(100.0, above(1e12), 1e4); }, "stiffness",
                     "[100000, 1e+12] N/m");
  expect_range_error([] { LumpedTrack(100.0, 1e8, above(1e8)); }, "damping",
                     "[0, 1e+08] N s/m");
  // The sleeper mass of 1e-300 kg: refused by the track, naming sleeper_mass.
  expect_range_error([] { TwoLayerTrack(40, 5e8, 7e4, 1e-300, 1.7e8, 2e5); }, "sleeper_mass",
                     "[1, 100000] kg");
  expect_range_error([] { TwoLayerTrack(above(1e5), 5e8, 7e4, 360, 1.7e8, 2e5); }, "rail_mass",
                     "kg");
  expect_range_error([] { TwoLayerTrack(40, below(1e5), 7e4, 360, 1.7e8, 2e5); },
                     "pad_stiffness", "N/m");
  expect_range_error([] { TwoLayerTrack(40, 5e8, 7e4, 360, 1.7e8, above(1e8)); },
                     "ballast_damping", "N s/m");
  // The members are public: state_space() checks them again.
  TwoLayerTrack t = TwoLayerTrack::uic60_medium();
  t.pad_stiffness = 1e13;
  EXPECT_INVALID(t.state_space(), "pad_stiffness");
}

TEST(Ranges, EquivalentTrackMustBeStableAndFinite) {
  // x'' m + c x' + k x = f: stable for c, k > 0; a negative damping gives poles in the
  // right half-plane.
  EXPECT_NO_THROW(EquivalentTrack(vec({1.5e8, 5.51e4, 245.0}), vec({1.0})));
  EXPECT_NO_THROW(EquivalentTrack(vec({0.0, 0.0, 80.0}), vec({1.0})));  // a free mass
  const std::string msg = invalid_argument_message(
      [] { EquivalentTrack(vec({1.5e8, -5.51e4, 245.0}), vec({1.0})); });
  EXPECT_EQ(msg.rfind("a:", 0), 0u) << msg;
  EXPECT_NE(msg.find("unstable"), std::string::npos) << msg;
  EXPECT_INVALID(EquivalentTrack(vec({-1.5e8, 5.51e4, 245.0}), vec({1.0})), "a");
  EXPECT_INVALID(EquivalentTrack(vec({1e-300, 1e300}), vec({1.0})), "a");
  // Found by the fuzz suite: a subnormal a0 gave an infinite companion entry, on which the
  // diagonal balancing looped forever. Refused before balancing now.
  EXPECT_INVALID(EquivalentTrack(vec({-5e-324, 1.0, 0.014848359748869945}), vec({1.0})), "a");
}

TEST(Ranges, DiscreteSupportTrackRailAndSupport) {
  const RailProperties r0 = RailProperties::uic60();
  const SupportProperties s0 = SupportProperties::medium_pads();
  const auto track = [](const RailProperties& r, const SupportProperties& s) {
    return DiscreteSupportTrack(r, s, 4, 1);
  };
  EXPECT_NO_THROW(track(r0, s0));
  RailProperties r = r0;
  r.youngs_modulus = above(1e12);
  expect_range_error([&] { track(r, s0); }, "rail.youngs_modulus", "[1e+09, 1e+12] Pa");
  r = r0;
  r.density = below(500.0);
  EXPECT_INVALID(track(r, s0), "rail.density");
  r = r0;
  r.shear_coefficient = above(1.0);
  EXPECT_INVALID(track(r, s0), "rail.shear_coefficient");
  r = r0;
  r.second_moment = below(1e-8);
  EXPECT_INVALID(track(r, s0), "rail.second_moment");
  SupportProperties s = s0;
  s.sleeper_spacing = above(5.0);
  EXPECT_INVALID(track(r0, s), "support.sleeper_spacing");
  s = s0;
  s.sleeper_mass = 1e-300;
  expect_range_error([&] { track(r0, s); }, "support.sleeper_mass", "[1, 10000] kg");
  s = s0;
  s.pad_loss_factor = above(2.0);
  EXPECT_INVALID(track(r0, s), "support.pad_loss_factor");
  // The receptance functions keep taking any positive values (limit studies).
  r = r0;
  r.youngs_modulus *= 1e4;
  EXPECT_NO_THROW(r.validate());
}

TEST(Ranges, ModalTrack) {
  const Eigen::MatrixXd shapes = Eigen::MatrixXd::Constant(8, 1, 0.01);
  EXPECT_NO_THROW(ModalTrack(vec({kTwoPi * 100.0}), vec({0.01}), shapes, 0.1, 0.0, 0.1));
  expect_range_error(
      [&] { ModalTrack(vec({kTwoPi * 2e5}), vec({0.01}), shapes, 0.1, 0.0, 0.1); }, "omega",
      "rad/s");
  EXPECT_INVALID(ModalTrack(vec({kTwoPi * 100.0}), vec({1.5}), shapes, 0.1, 0.0, 0.1), "damping");
  EXPECT_INVALID(ModalTrack(vec({kTwoPi * 100.0}), vec({0.01}), shapes * 1e6, 0.1, 0.0, 0.1),
                 "rail_shapes");
  EXPECT_INVALID(ModalTrack(vec({kTwoPi * 100.0}), vec({0.01}), shapes, 20.0, 0.0, 0.1),
                 "element_length");
}

TEST(Ranges, ImpactModelLoadSpeedAndStart) {
  const ModalWheel w = ModalWheel::representative();
  const TwoLayerTrack t = TwoLayerTrack::uic60_medium();
  EXPECT_NO_THROW(ImpactModel(w, t, HertzContact(), Excitation(), 1.0, 1e-9, -1e6));
  EXPECT_NO_THROW(ImpactModel(w, t, HertzContact(), Excitation(), 1e6, 200.0, 1e6));
  expect_range_error([&] { ImpactModel(w, t, HertzContact(), Excitation(), above(1e6)); },
                     "load", "[1, 1e+06] N");
  // The speed of 1e6 m/s.
  expect_range_error([&] { ImpactModel(w, t, HertzContact(), Excitation(), 1e5, 1e6); },
                     "speed", "(0, 200] m/s");
  EXPECT_INVALID(ImpactModel(w, t, HertzContact(), Excitation(), 1e5, 0.0), "speed");
  expect_range_error(
      [&] { ImpactModel(w, t, HertzContact(), Excitation(), 1e5, 30.0, above(1e6)); }, "start",
      "[-1e+06, 1e+06] m");
}

// A Track of the caller's own whose state space is broken: the error names `track`.
namespace {
class BrokenTrack : public Track {
 public:
  TrackStateSpace state_space() const override {
    TrackStateSpace ss;
    ss.A = Eigen::MatrixXd::Constant(2, 2, std::numeric_limits<double>::quiet_NaN());
    ss.B = Eigen::VectorXd::Ones(2);
    ss.C = Eigen::RowVectorXd::Ones(2);
    return ss;
  }
  std::string describe() const override { return "broken"; }
};
}  // namespace

TEST(Ranges, ErrorsNameTheArgumentNotAnInternalName) {
  EXPECT_INVALID(ImpactModel(ModalWheel::representative(), BrokenTrack(), HertzContact(),
                             Excitation()),
                 "track");
  EXPECT_INVALID(wheel_of_mass(5e-324), "mass");  // was "J: contains NaN" at run time
}

TEST(Ranges, DefaultsLieInsideTheRanges) {
  EXPECT_NO_THROW(ImpactModel(ModalWheel::representative(), TwoLayerTrack::uic60_medium(),
                              HertzContact(), Excitation::dipped_joint(0.02, 0.5, 0.6)));
  EXPECT_NO_THROW(DiscreteSupportTrack(RailProperties::uic60(), SupportProperties::medium_pads(),
                                       8, 2));
  EXPECT_NO_THROW(Excitation::step_joint(1e-3, 0.1));
  EXPECT_NO_THROW(Excitation::gap_joint(0.02, 0.1));
  EXPECT_NO_THROW(Excitation::wheel_flat(0.05, 0.1));
}

TEST(Ranges, ModalWheelFromModalMassesInRadPerSecond) {
  // The omega spelling of the constructor: the same range in rad/s, named omega.
  EXPECT_NO_THROW(ModalWheel::from_modal_masses(600.0, vec({kTwoPi}), vec({100.0}), vec({0.0})));
  expect_range_error(
      [] { ModalWheel::from_modal_masses(600.0, vec({1.0}), vec({100.0}), vec({0.0})); },
      "omega", "rad/s");
  expect_range_error(
      [] { ModalWheel::from_modal_masses(1e-300, vec({kTwoPi}), vec({100.0}), vec({0.0})); },
      "mass", "[1, 100000] kg");
}

TEST(Ranges, HertzPatch) {
  EXPECT_NO_THROW(hertz_patch(0.46, 0.3, 1e5, 2.1e11, 0.3,
                              std::numeric_limits<double>::infinity()));
  const double inf = std::numeric_limits<double>::infinity();
  expect_range_error([&] { hertz_patch(1e300, 0.3, 1e5, 2.1e11, 0.3, inf); }, "wheel_radius",
                     "[0.05, 2] m");
  expect_range_error([&] { hertz_patch(0.46, 1e-300, 1e5, 2.1e11, 0.3, inf); }, "rail_radius",
                     "[0.01, 100] m");
  expect_range_error([&] { hertz_patch(0.46, 0.3, 1e300, 2.1e11, 0.3, inf); }, "load",
                     "[1, 1e+06] N");
  EXPECT_INVALID(hertz_patch(0.46, 0.3, 1e5, 2.1e11, 0.3, 0.0), "wheel_transverse_radius");
}

TEST(Ranges, AcousticsLimitsInsteadOfNaN) {
  // A-weighting's asymptote above f4: 20 log10(f4^2 / f^2) + 2 (it was NaN at 1e300 Hz).
  const double f4 = 12194.217;
  const Eigen::VectorXd a = acoustics::a_weighting_db(vec({1e300}));
  EXPECT_NEAR(a[0], 20.0 * (2.0 * std::log10(f4) - 600.0) + 2.0, 1e-6);
  // The cylinder's efficiency -> 0 as kr -> 0 (it was NaN at 1e-300), -> 1 for kr >> n.
  const Eigen::VectorXd s = acoustics::cylinder_radiation_efficiency(vec({1e-300, 1e4}), 3);
  EXPECT_EQ(s[0], 0.0);
  EXPECT_NEAR(s[1], 1.0, 1e-6);
  expect_range_error([] { acoustics::cylinder_radiation_efficiency(vec({1e7}), 1); }, "kr",
                     "(0, 1e+06]");
}
