// ImpactModel with a moving modal track (DiscreteSupportTrack::modal_track): quiet start,
// the moving kernels against a stationary state-space track, Jacobian, RK4 against
// CVODE, the sleeper-passing force line at V / d, threads, bad input.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <iostream>
#include <thread>

#include "modalcpp/accuracy.hpp"
#include "modalcpp/contact.hpp"
#include "modalcpp/excitation.hpp"
#include "modalcpp/impact/impact_model.hpp"
#include "modalcpp/track.hpp"
#include "modalcpp/wheel.hpp"
#include "test_helpers.hpp"

namespace modalcpp {
namespace {

// A short track (20 bays, 12 m) and its modes up to 3 kHz: small and fast.
const ModalTrack& short_modal_track() {
  static const ModalTrack mt =
      DiscreteSupportTrack(RailProperties::uic60(), SupportProperties::medium_pads(), 20, 12)
          .modal_track(3000.0);
  return mt;
}

// The same without the residual flexibility: what the time-invariant state-space view
// (state_space_at, modes only) represents.
const ModalTrack& short_modal_track_band_only() {
  static const ModalTrack mt =
      DiscreteSupportTrack(RailProperties::uic60(), SupportProperties::medium_pads(), 20, 12)
          .modal_track(3000.0, 3.3, false);
  return mt;
}

// The state-space view of a modal track at a fixed rail position, as a time-invariant
// Track (as_modal() == nullptr): what the moving model must reduce to when V -> 0.
class FixedTrack : public Track {
 public:
  FixedTrack(const ModalTrack& mt, double x) : ss_(mt.state_space_at(x)) {}
  TrackStateSpace state_space() const override { return ss_; }
  std::string describe() const override { return "fixed"; }

 private:
  TrackStateSpace ss_;
};

TEST(MovingContact, QuietStartIsAnEquilibriumAtTimeZero) {
  const ModalTrack& mt = short_modal_track();
  const ImpactModel m(ModalWheel::representative(), mt, HertzContact(), Excitation(), 1e5,
                      30.0, 0.0);
  EXPECT_NE(m.modal_track(), nullptr);
  EXPECT_EQ(m.track_state_count(), 2 * mt.mode_count());
  const Eigen::VectorXd x0 = m.initial_state();
  Eigen::VectorXd ds(m.state_size());
  Excitation::Cursor c = m.excitation().make_cursor();
  m.rhs(0.0, x0, ds, c);
  EXPECT_LT(ds.cwiseAbs().maxCoeff(), 1e-9 * 1e5 * mt.shapes_at(mt.excitation_origin()).cwiseAbs().maxCoeff());
  EXPECT_NEAR(m.compression(0.0, x0), m.static_compression(), 1e-12 * m.static_compression());
  const double x_r = m.rail_displacement(x0);
  EXPECT_NEAR(x_r, mt.shapes_at(mt.excitation_origin()).dot(
                       mt.static_state_at(mt.excitation_origin(), 1e5).head(mt.mode_count())),
              1e-15);
  EXPECT_GT(x_r, 5e-4);  // about 1 mm under 100 kN
}

TEST(MovingContact, SlowContactPointEqualsStationaryTrack) {
  const ModalTrack& mt = short_modal_track_band_only();
  const double V = 1e-6, f0 = 700.0;  // contact point moves 10 nm in 10 ms
  const Excitation exc = Excitation::harmonic(2e-5, V / f0);
  const ImpactModel moving(ModalWheel::representative(), mt, HertzContact(), exc, 1e5, V, 0.0);
  const FixedTrack fixed_track(mt, mt.excitation_origin());
  const ImpactModel fixed(ModalWheel::representative(), fixed_track, HertzContact(), exc, 1e5, V,
                          0.0);
  EXPECT_EQ(fixed.modal_track(), nullptr);
  Rk4Options o;
  o.dt = 2e-6;
  const ImpactResult a = moving.simulate_rk4(0.01, o), b = fixed.simulate_rk4(0.01, o);
  ASSERT_EQ(a.time.size(), b.time.size());
  const double swing = b.contact_force.maxCoeff() - b.contact_force.minCoeff();
  EXPECT_GT(swing, 1e4);  // the excitation does something
  EXPECT_LT((a.contact_force - b.contact_force).cwiseAbs().maxCoeff(), 1e-7 * swing);
  EXPECT_LT((a.rail_displacement - b.rail_displacement).cwiseAbs().maxCoeff(),
            1e-7 * b.rail_displacement.cwiseAbs().maxCoeff());
}

TEST(MovingContact, JacobianMatchesFiniteDifferences) {
  const DiscreteSupportTrack tr(RailProperties::uic60(), SupportProperties::medium_pads(), 8, 6);
  const ModalTrack mt = tr.modal_track(2000.0);
  const ImpactModel m(ModalWheel::representative(), mt, HertzContact(),
                      Excitation::dipped_joint(0.02, 0.5, 1.0), 1e5, 30.0, 0.0);
  Eigen::VectorXd s = m.initial_state();
  // Perturb away from equilibrium (still in contact) at a time between nodes.
  const Eigen::Index n = m.state_size();
  for (Eigen::Index i = 0; i < n; ++i) s[i] *= 1.0 + 1e-3 * std::sin(1.7 * i);
  const double t = 0.00123;
  ASSERT_GT(m.compression(t, s), 0.0);
  const Eigen::MatrixXd J = m.jacobian(t, s);
  Eigen::MatrixXd Jfd(n, n);
  Excitation::Cursor c = m.excitation().make_cursor();
  Eigen::VectorXd fp(n), fm(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    const double h = std::max(1e-7 * std::abs(s[j]), 1e-11);  // modal coordinates ~1e-6..1e-3
    Eigen::VectorXd sp = s, sm = s;
    sp[j] += h;
    sm[j] -= h;
    m.rhs(t, sp, fp, c);
    m.rhs(t, sm, fm, c);
    Jfd.col(j) = (fp - fm) / (2 * h);
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    const double scale = std::max(J.row(i).cwiseAbs().maxCoeff(), 1.0);
    Eigen::Index jw;
    const double worst = (J.row(i) - Jfd.row(i)).cwiseAbs().maxCoeff(&jw);
    EXPECT_LT(worst, 1e-5 * scale) << "row " << i << " col " << jw << ": " << J(i, jw)
                                   << " vs finite differences " << Jfd(i, jw);
  }
}

TEST(MovingContact, Rk4AndCvodeAgreeOnADippedJoint) {
  const ModalTrack& mt = short_modal_track();
  const ImpactModel m(ModalWheel::representative(), mt, HertzContact(),
                      Excitation::dipped_joint(0.02, 0.5, 0.6), 1e5, 120.0 / 3.6, 0.0);
  Rk4Options ro;
  ro.dt = 1e-6;
  ro.output_dt = 1e-5;
  CvodeOptions co;
  co.rtol = 1e-9;
  co.output_dt = 1e-5;
  const ImpactResult a = m.simulate_rk4(0.03, ro), b = m.simulate_cvode(0.03, co);
  ASSERT_EQ(a.time.size(), b.time.size());
  const double rel_peak = std::abs(a.peak_force - b.peak_force) / b.peak_force;
  const double rel_hist = (a.contact_force - b.contact_force).cwiseAbs().maxCoeff() / b.peak_force;
  std::cout << "dipped joint on the moving modal track: RK4 peak " << a.peak_force
            << " N at " << a.peak_time << " s, CVODE " << b.peak_force << " N at "
            << b.peak_time << " s; peak rel " << rel_peak << ", history max rel " << rel_hist
            << "; CVODE steps " << b.stats.steps << ", stops " << b.stats.breakpoint_stops << "\n";
  EXPECT_GT(a.peak_force, 1.5e5);
  EXPECT_LT(rel_peak, 1e-5);
  EXPECT_LT(rel_hist, 1e-5);
  // Node crossings (0.05 m elements at 33.3 m/s: one every 1.5 ms) are where RK4 splits
  // its steps, but CVODE steps across them (the shapes are C1 there): it stops only at
  // the excitation's kinks in the run, here the bottom of the dip.
  EXPECT_GE(m.breakpoint_times(0.03).size(), 19u);
  const std::vector<double> kinks = m.excitation().breakpoints(0.0, 0.03 * 120.0 / 3.6);
  EXPECT_EQ(b.stats.breakpoint_stops, static_cast<long>(kinks.size()));
  EXPECT_EQ(b.stats.breakpoint_stops, 1);
}

// The structured Newton solver (Sherman-Morrison on block diagonal + rank one) against
// CVODE's dense LU: the same Newton systems, so the runs agree to the tolerance.
TEST(MovingContact, StructuredNewtonSolverMatchesDenseLu) {
  const ModalTrack& mt = short_modal_track();
  const ImpactModel m(ModalWheel::representative(), mt, HertzContact(),
                      Excitation::dipped_joint(0.02, 0.5, 0.3), 1e5, 120.0 / 3.6, 0.0);
  for (CvodeVariant v : {CvodeVariant::bdf, CvodeVariant::adams}) {
    CvodeOptions co;
    co.variant = v;
    co.rtol = 1e-8;
    co.output_dt = 1e-5;
    CvodeOptions dense = co;
    dense.structured_linear_solver = false;
    const ImpactResult a = m.simulate_cvode(0.02, co), b = m.simulate_cvode(0.02, dense);
    ASSERT_EQ(a.time.size(), b.time.size());
    std::cout << "structured vs dense LU: peak " << a.peak_force << " / " << b.peak_force
              << " N, wall " << a.stats.wall_time << " / " << b.stats.wall_time << " s\n";
    EXPECT_LT(std::abs(a.peak_force - b.peak_force), 1e-6 * b.peak_force);
    EXPECT_LT((a.contact_force - b.contact_force).cwiseAbs().maxCoeff(), 1e-6 * b.peak_force);
  }
}

// The force line at the sleeper-passing frequency V / d on level rail (bins of 1 / 0.12 s
// = 8.33 Hz: V / d = 50 Hz and 66.7 Hz lie on bins), absent on the continuous
// (equivalent) track.
double line_at(const ImpactResult& r, double f, double* f_peak) {
  const Spectrum s = r.spectrum(SpectrumWindow::hann);
  Eigen::Index best = 0;
  for (Eigen::Index i = 1; i < s.frequency.size(); ++i)
    if (s.frequency[i] > 20.0 && s.frequency[i] < 1000.0 &&
        (best == 0 || s.amplitude[i] > s.amplitude[best]))
      best = i;
  *f_peak = s.frequency[best];
  Eigen::Index near = 0;
  for (Eigen::Index i = 1; i < s.frequency.size(); ++i)
    if (std::abs(s.frequency[i] - f) < std::abs(s.frequency[near] - f)) near = i;
  return s.amplitude[near];
}

TEST(MovingContact, LevelRailForceOscillatesAtSleeperPassingFrequency) {
  const ModalTrack& mt = short_modal_track();
  Rk4Options o;
  o.dt = 1e-5;
  o.output_dt = 1e-5;
  for (double V : {30.0, 40.0}) {
    const ImpactModel m(ModalWheel::representative(), mt, HertzContact(), Excitation(), 1e5, V,
                        0.0);
    const ImpactResult r = m.simulate_rk4(0.12, o);
    double f_peak = 0.0;
    const double a = line_at(r, V / 0.6, &f_peak);
    std::cout << "level rail, V = " << V << " m/s: V/d = " << V / 0.6
              << " Hz, strongest line " << f_peak << " Hz, amplitude at V/d " << a
              << " N, force range " << r.contact_force.minCoeff() << " - "
              << r.contact_force.maxCoeff() << " N\n";
    const double bin = 1.0 / (r.time[r.time.size() - 1] - r.time[0] + 1e-5);
    EXPECT_NEAR(f_peak, V / 0.6, 0.5 * bin);
    EXPECT_GT(a, 500.0);
  }
  // The same wheel on the continuous equivalent track: no line (quiet start exact).
  const ImpactModel c(ModalWheel::representative(), TwoLayerTrack::uic60_medium(), HertzContact(),
                      Excitation(), 1e5, 30.0, 0.0);
  const ImpactResult r = c.simulate_rk4(0.12, o);
  double f_peak = 0.0;
  EXPECT_LT(line_at(r, 50.0, &f_peak), 1e-3);
  EXPECT_LT((r.contact_force.array() - 1e5).abs().maxCoeff(), 1e-4);
}

TEST(MovingContact, TwoModelsInTwoThreads) {
  const ModalTrack& mt = short_modal_track();
  const ImpactModel a(ModalWheel::representative(), mt, HertzContact(),
                      Excitation::dipped_joint(0.02, 0.5, 0.3), 1e5, 30.0, 0.0);
  const ImpactModel b = a;  // shares the immutable track
  Rk4Options o;
  o.dt = 2e-6;
  ImpactResult ra, rb;
  std::thread ta([&] { ra = a.simulate_rk4(0.01, o); });
  std::thread tb([&] { rb = b.simulate_rk4(0.01, o); });
  ta.join();
  tb.join();
  EXPECT_EQ(ra.peak_force, rb.peak_force);
  EXPECT_EQ((ra.contact_force - rb.contact_force).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(ra.peak_force, a.simulate_rk4(0.01, o).peak_force);
}

TEST(MovingContact, FingerprintSeesTheModalTrack) {
  const ModalTrack& mt = short_modal_track();
  ModalTrack other = mt;
  other.set_excitation_origin(mt.excitation_origin() + 0.3);
  const ImpactModel a(ModalWheel::representative(), mt, HertzContact(), Excitation(), 1e5, 30.0);
  const ImpactModel b(ModalWheel::representative(), other, HertzContact(), Excitation(), 1e5, 30.0);
  EXPECT_NE(accuracy::model_fingerprint(a), accuracy::model_fingerprint(b));
}

TEST(MovingContact, ContactPathMustStayOnTheRail) {
  const ModalTrack& mt = short_modal_track();  // 12 m, origin 3.3 m, margin 1.8 m
  const ImpactModel m(ModalWheel::representative(), mt, HertzContact(), Excitation(), 1e5, 30.0);
  EXPECT_INVALID(m.simulate_rk4(0.5), "t_end");  // 15 m
  EXPECT_INVALID(m.simulate_cvode(0.5), "t_end");
  const ImpactModel back(ModalWheel::representative(), mt, HertzContact(), Excitation(), 1e5,
                         30.0, -2.0);
  EXPECT_INVALID(back.simulate_rk4(0.01), "start");
  EXPECT_INVALID(ImpactModel(ModalWheel::representative(), mt, HertzContact(), Excitation(), 1e5,
                             30.0, 20.0),
                 "start");  // off the rail altogether: at construction
}

// Issue 24: a 10-bay track (6 m, end margins of 1.8 m) used to put its default origin
// at 1.5 m, inside the margin, so that its own default start could not run. Its origin is
// now mid-span of bay 3 (2.1 m) and the run goes; a track too short for its margins
// (6 bays: 3.6 m = 2 x 1.8 m) is refused at construction, naming track.
TEST(MovingContact, AShortTrackRunsFromItsDefaultStart) {
  const ModalTrack mt =
      DiscreteSupportTrack(RailProperties::uic60(), SupportProperties::medium_pads(), 10, 6)
          .modal_track(2000.0);
  EXPECT_DOUBLE_EQ(mt.excitation_origin(), 2.1);
  const ImpactModel m(ModalWheel::representative(), mt, HertzContact(),
                      Excitation::dipped_joint(0.02, 0.2, 0.3), 1e5, 30.0);
  Rk4Options o;
  o.dt = 2e-6;
  const ImpactResult r = m.simulate_rk4(0.02, o);  // 0.6 m: from 2.1 to 2.7 m
  EXPECT_GT(r.peak_force, 1e5);
  const ModalTrack too_short =
      DiscreteSupportTrack(RailProperties::uic60(), SupportProperties::medium_pads(), 6, 6)
          .modal_track(2000.0);
  EXPECT_INVALID(ImpactModel(ModalWheel::representative(), too_short, HertzContact(),
                             Excitation(), 1e5, 30.0),
                 "track");
}

// A step beyond the RK4 stability limit (the wheel's 4950 Hz mode stiffened by the
// contact: omega dt = 3.11 > 2 sqrt 2 at dt = 1e-4 s) is refused, naming dt and the limit,
// instead of running into a diverged answer.
TEST(MovingContact, StepBeyondTheStabilityLimitIsRefused) {
  const ModalTrack& mt = short_modal_track();
  const ImpactModel m(ModalWheel::representative(), mt, HertzContact(), Excitation(), 1e5, 30.0);
  const Rk4StabilityLimit& lim = m.rk4_stability_limit();
  EXPECT_LT(lim.dt, 1e-4);
  EXPECT_GT(lim.wheel_participation, 0.5);
  Rk4Options o;
  o.dt = 1e-4;
  EXPECT_INVALID(m.simulate_rk4(0.2, o), "dt");
  o.dt = 0.98 * lim.dt;
  const ImpactResult r = m.simulate_rk4(0.2, o);
  EXPECT_LT((r.contact_force.array() - 1e5).abs().maxCoeff(), 0.2e5);  // level rail: near W
}

}  // namespace
}  // namespace modalcpp
