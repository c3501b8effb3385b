// The factored RK4 step on a moving modal track (cpp/src/impact/factored_modal_rk4_step.*)
// against the stage-by-stage evaluation of the right-hand side (Rk4Options::factored_step
// = false), which is the classical RK4 written out: over many element-node crossings,
// with and without the residual flexibility, through a loss of contact.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "modalcpp/contact.hpp"
#include "modalcpp/excitation.hpp"
#include "modalcpp/impact/impact_model.hpp"
#include "modalcpp/track.hpp"
#include "modalcpp/wheel.hpp"

namespace modalcpp {
namespace {

// 20 bays of 0.6 m (0.05 m elements), modes up to 3 kHz; with or without the residual
// flexibility of the modes above.
const ModalTrack& modal_track(bool residual) {
  static const ModalTrack with =
      DiscreteSupportTrack(RailProperties::uic60(), SupportProperties::medium_pads(), 20, 12)
          .modal_track(3000.0);
  static const ModalTrack without =
      DiscreteSupportTrack(RailProperties::uic60(), SupportProperties::medium_pads(), 20, 12)
          .modal_track(3000.0, 3.3, false);
  return residual ? with : without;
}

struct Comparison {
  double force_dev = 0.0;  // max |f_factored - f_stage| / peak
  double state_dev = 0.0;  // max |x_w|, |x_r| deviation (m)
};

Comparison compare(const ImpactModel& m, double t_end, double dt, const char* label,
                   bool split = true) {
  Rk4Options a;
  a.dt = dt;
  a.split_at_breakpoints = split;
  Rk4Options b = a;
  b.factored_step = false;
  const ImpactResult fa = m.simulate_rk4(t_end, a), fb = m.simulate_rk4(t_end, b);
  EXPECT_EQ(fa.time.size(), fb.time.size()) << label;
  EXPECT_EQ(fa.stats.steps, fb.stats.steps) << label;
  EXPECT_EQ(fa.stats.breakpoint_stops, fb.stats.breakpoint_stops) << label;
  Comparison c;
  if (fa.time.size() != fb.time.size()) return c;
  c.force_dev = (fa.contact_force - fb.contact_force).cwiseAbs().maxCoeff() / fb.peak_force;
  c.state_dev = std::max((fa.wheel_displacement - fb.wheel_displacement).cwiseAbs().maxCoeff(),
                         (fa.rail_displacement - fb.rail_displacement).cwiseAbs().maxCoeff());
  EXPECT_NEAR(fa.peak_force, fb.peak_force, 1e-12 * fb.peak_force) << label;
  // The same contact losses, located to round-off.
  EXPECT_EQ(fa.contact_loss_intervals.size(), fb.contact_loss_intervals.size()) << label;
  const std::size_t nl = std::min(fa.contact_loss_intervals.size(),
                                  fb.contact_loss_intervals.size());
  for (std::size_t i = 0; i < nl; ++i) {
    EXPECT_NEAR(fa.contact_loss_intervals[i].first, fb.contact_loss_intervals[i].first, 1e-12)
        << label;
    EXPECT_NEAR(fa.contact_loss_intervals[i].second, fb.contact_loss_intervals[i].second,
                1e-12)
        << label;
  }
  std::printf("[ info ] %s: %ld steps, %ld split at breakpoints, %zu contact losses; "
              "factored vs stage by stage: max |df| / peak = %.3g, max |dx| = %.3g m; "
              "%.0f vs %.0f ns/step\n",
              label, fa.stats.steps, fa.stats.breakpoint_stops, nl, c.force_dev, c.state_dev,
              1e9 * fa.stats.wall_time / fa.stats.steps,
              1e9 * fb.stats.wall_time / fb.stats.steps);
  return c;
}

TEST(FactoredModalRk4, EqualsTheStageByStageStepAcrossNodeCrossings) {
  // 0.03 s at 33.3 m/s: 1 m of rail, 20 element nodes crossed, over a 20 mrad dip. With
  // start = 0 the crossings fall on the step grid (0.05 m = 1500 steps); start = 0.0123457 m
  // puts them inside steps, which are then split there (stage by stage) and the factored
  // step resumes in the next element.
  for (double start : {0.0, 0.0123457}) {
    for (bool residual : {true, false}) {
      const ImpactModel m(ModalWheel::representative(), modal_track(residual), HertzContact(),
                          Excitation::dipped_joint(0.02, 0.5, 0.6), 1e5, 120.0 / 3.6, start);
      ASSERT_EQ(m.has_residual_flexibility(), residual);
      ASSERT_GE(m.breakpoint_times(0.03).size(), 19u);
      char label[64];
      std::snprintf(label, sizeof label, "dip, start %g, %s", start,
                    residual ? "residual" : "band only");
      const Comparison c = compare(m, 0.03, 1e-6, label);
      EXPECT_LT(c.force_dev, 1e-12) << label;
      EXPECT_LT(c.state_dev, 1e-15) << label;
      // Round-off differs between the two (the factored form sums in another order), so
      // a zero deviation would mean the factored step did not run.
      EXPECT_GT(c.force_dev, 0.0) << label;
    }
  }
}

TEST(FactoredModalRk4, EqualsTheStageByStageStepAcrossUnsplitNodeCrossings) {
  // split_at_breakpoints = false: steps straddle the nodes; the factored step then takes
  // each stage's shapes in its own element, as the stage-by-stage step does.
  const ImpactModel m(ModalWheel::representative(), modal_track(true), HertzContact(),
                      Excitation::dipped_joint(0.02, 0.5, 0.6), 1e5, 120.0 / 3.6, 0.0123457);
  const Comparison c = compare(m, 0.03, 1e-6, "dip, not split", false);
  EXPECT_LT(c.force_dev, 1e-12);
  EXPECT_LT(c.state_dev, 1e-15);
  EXPECT_GT(c.force_dev, 0.0);
}

TEST(FactoredModalRk4, EqualsTheStageByStageStepThroughALossOfContact) {
  // A straight 60 mrad dip at 120 km/h throws the wheel off the rail.
  for (bool residual : {true, false}) {
    const ImpactModel m(ModalWheel::representative(), modal_track(residual), HertzContact(),
                        Excitation::dipped_joint(0.06, 0.5, 0.6, JointShape::straight), 1e5,
                        120.0 / 3.6, 0.0);
    Rk4Options o;
    o.dt = 1e-6;
    ASSERT_FALSE(m.simulate_rk4(0.04, o).contact_loss_intervals.empty());
    const Comparison c =
        compare(m, 0.04, 1e-6, residual ? "loss of contact, residual" : "loss of contact");
    EXPECT_LT(c.force_dev, 1e-12);
    EXPECT_GT(c.force_dev, 0.0);
  }
}

TEST(FactoredModalRk4, EqualsTheStageByStageStepWithALongStepAndAShortLastOne) {
  // dt = 2e-5 s (0.67 mm per step, 75 steps per element), t_end off the grid: the node
  // crossings, the dip's kink and the last step are split or shortened (stage by stage),
  // the rest factored; the shapes cached from the previous step must then be renewed.
  const ImpactModel m(ModalWheel::representative(), modal_track(true), HertzContact(),
                      Excitation::dipped_joint(0.02, 0.5, 0.3), 1e5, 120.0 / 3.6, 0.0123457);
  const Comparison c = compare(m, 0.0201234, 2e-5, "dt 2e-5");
  EXPECT_LT(c.force_dev, 1e-12);
  EXPECT_GT(c.force_dev, 0.0);
}

}  // namespace
}  // namespace modalcpp
