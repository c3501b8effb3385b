// CVODE's fast paths against their references, with BDF and Adams, through contact losses
// and breakpoints, every step and on a grid:
//  * CvodeOptions::library_vector_ops: modalcpp's serial vector kernels give the run of
//    the SUNDIALS library's serial vector bit for bit;
//  * CvodeOptions::eigen_dense_lu (Eigen's LU for the dense Newton matrix) and
//    structured_linear_solver (block elimination and Sherman-Morrison, no n x n matrix)
//    give runs as accurate as SUNDIALS' dense solver (the solves differ in round-off).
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

void expect_identical(const ImpactResult& a, const ImpactResult& b) {
  ASSERT_EQ(a.time.size(), b.time.size());
  for (Eigen::Index i = 0; i < a.time.size(); ++i) {
    ASSERT_EQ(a.time[i], b.time[i]) << i;
    ASSERT_EQ(a.contact_force[i], b.contact_force[i]) << i;
    ASSERT_EQ(a.wheel_displacement[i], b.wheel_displacement[i]) << i;
    ASSERT_EQ(a.rail_displacement[i], b.rail_displacement[i]) << i;
  }
  EXPECT_EQ(a.peak_force, b.peak_force);
  EXPECT_EQ(a.peak_time, b.peak_time);
  EXPECT_EQ(a.contact_loss_intervals, b.contact_loss_intervals);
  EXPECT_EQ(a.stats.steps, b.stats.steps);
  EXPECT_EQ(a.stats.rhs_evaluations, b.stats.rhs_evaluations);
  EXPECT_EQ(a.stats.jacobian_evaluations, b.stats.jacobian_evaluations);
  EXPECT_EQ(a.stats.error_test_failures, b.stats.error_test_failures);
  EXPECT_EQ(a.stats.root_events, b.stats.root_events);
}

struct Case {
  double angle;
  JointShape shape;
  CvodeVariant variant;
  double rtol;
  bool grid;
};
// The 40 mrad straight dip loses contact (roots); both have breakpoints.
const Case kCases[] = {{0.02, JointShape::parabolic, CvodeVariant::bdf, 1e-6, false},
                       {0.02, JointShape::parabolic, CvodeVariant::adams, 1e-8, true},
                       {0.04, JointShape::straight, CvodeVariant::bdf, 1e-8, true},
                       {0.04, JointShape::straight, CvodeVariant::adams, 1e-5, false}};

ImpactModel model(const Case& c) {
  const TwoLayerTrack track(39.8, 5.81e8, 7.35e4, 362, 1.72e8, 2.33e5);
  return ImpactModel(ModalWheel::representative(), track, HertzContact(),
                     Excitation::dipped_joint(c.angle, 0.5, 0.51235, c.shape), 1e5,
                     120.0 / 3.6);
}

CvodeOptions options(const Case& c) {
  CvodeOptions o;
  o.variant = c.variant;
  o.rtol = c.rtol;
  if (c.grid) o.output_dt = 1e-5;
  return o;
}

TEST(CvodeFastPaths, TheLibraryVectorKernelsGiveTheSundialsRunBitForBit) {
  for (const Case& c : kCases) {
    const ImpactModel m = model(c);
    CvodeOptions o = options(c);
    o.library_vector_ops = false;
    const ImpactResult reference = m.simulate_cvode(0.03, o);
    o.library_vector_ops = true;
    const ImpactResult fast = m.simulate_cvode(0.03, o);
    SCOPED_TRACE(c.angle);
    ASSERT_GT(reference.stats.steps, 100);
    if (c.shape == JointShape::straight) {
      EXPECT_GT(reference.stats.root_events, 0);
    }
    expect_identical(fast, reference);
  }
}

// The reference: SUNDIALS' dense solver. `fast` switches one fast path on.
void expect_the_accuracy_of_the_sundials_dense_solver(const char* what,
                                                      void (*fast)(CvodeOptions&)) {
  for (const Case& c : kCases) {
    const ImpactModel m = model(c);
    CvodeOptions o = options(c);
    o.structured_linear_solver = false;
    o.eigen_dense_lu = false;
    o.output_dt = 1e-5;  // a common grid
    // An independent reference: RK4 at 1/4 of its default step (error ~ 4e-9 of the peak).
    Rk4Options fine;
    fine.dt = 2.5e-7;
    fine.output_dt = 1e-5;
    const ImpactResult truth = m.simulate_rk4(0.03, fine);
    const ImpactResult reference = m.simulate_cvode(0.03, o);
    fast(o);
    const ImpactResult eigen = m.simulate_cvode(0.03, o);
    SCOPED_TRACE(c.angle);
    ASSERT_EQ(eigen.time.size(), truth.time.size());
    ASSERT_EQ(reference.time.size(), truth.time.size());
    const double peak = truth.peak_force;
    auto error = [&](const ImpactResult& r) {
      return (r.contact_force - truth.contact_force).cwiseAbs().maxCoeff() / peak;
    };
    // The two Newton solvers differ in round-off, so the runs differ by step-size
    // decisions, not in quality: the Eigen run meets the accuracy documented for CVODE's
    // default tolerances (history <= 30 rtol, docs/accuracy.md) wherever SUNDIALS' run
    // does, and its peak is as close.
    std::printf("[ info ] %s %s rtol %g: history error / rtol: SUNDIALS LU %.2f, fast %.2f; "
                "steps %ld, %ld\n",
                what, c.variant == CvodeVariant::bdf ? "bdf" : "adams", c.rtol,
                error(reference) / c.rtol, error(eigen) / c.rtol, reference.stats.steps,
                eigen.stats.steps);
    if (error(reference) <= 30.0 * c.rtol) {
      EXPECT_LE(error(eigen), 30.0 * c.rtol);
    }
    EXPECT_LE(std::abs(eigen.peak_force - peak),
              std::max(3.0 * std::abs(reference.peak_force - peak), 10.0 * c.rtol * peak));
    EXPECT_EQ(eigen.contact_loss_intervals.size(), reference.contact_loss_intervals.size());
    // The step counts agree within 20 % where CVODE runs above 1e-8. Below, near the
    // default atol's noise floor (Adams at rtol 1e-8 on this 30 ms run gets 3.3e-9 from
    // the run-length rule), the step-size sequences of the two round-off-different
    // solvers diverge: measured 12 833 against 20 830 steps, at 5.0 and 4.4 x rtol of
    // history error (the accuracy checks above still hold there).
    if (reference.stats.cvode_rtol >= 1e-8) {
      const double steps_ratio =
          static_cast<double>(eigen.stats.steps) / static_cast<double>(reference.stats.steps);
      EXPECT_NEAR(steps_ratio, 1.0, 0.2);
    }
  }
}

TEST(CvodeFastPaths, EigenLuMeetsTheAccuracyOfTheSundialsDenseSolver) {
  expect_the_accuracy_of_the_sundials_dense_solver(
      "eigen lu", [](CvodeOptions& o) { o.eigen_dense_lu = true; });
}

TEST(CvodeFastPaths, TheStructuredSolverMeetsTheAccuracyOfTheSundialsDenseSolver) {
  expect_the_accuracy_of_the_sundials_dense_solver(
      "structured", [](CvodeOptions& o) { o.structured_linear_solver = true; });
}

}  // namespace
}  // namespace modalcpp
