// Tests of TwoLayerTrack::fit and the stored TwoLayerTrack::uic60_medium().
#include <gtest/gtest.h>

#include "test_helpers.hpp"

#include <cmath>
#include <cstdio>
#include <complex>
#include <string>
#include <vector>

#include "modalcpp/core/errors.hpp"
#include "modalcpp/track.hpp"
#include "modalcpp/track/rail_beam.hpp"

namespace {

using modalcpp_test::logspace;
using modalcpp_test::kTwoPi;

using namespace modalcpp;
using cd = std::complex<double>;


Eigen::Matrix<double, 6, 1> params(const TwoLayerTrack& t) {
  Eigen::Matrix<double, 6, 1> p;
  p << t.rail_mass, t.pad_stiffness, t.pad_damping, t.sleeper_mass, t.ballast_stiffness,
      t.ballast_damping;
  return p;
}

double max_rel_diff(const TwoLayerTrack& a, const TwoLayerTrack& b) {
  return ((params(a) - params(b)).array() / params(b).array()).abs().maxCoeff();
}

// All six parameters with 10 significant digits (to paste into uic60_medium()).
std::string full(const TwoLayerTrack& t) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%.10g, %.10g, %.10g, %.10g, %.10g, %.10g", t.rail_mass,
                t.pad_stiffness, t.pad_damping, t.sleeper_mass, t.ballast_stiffness,
                t.ballast_damping);
  return buf;
}

// The band and target of uic60_medium(): 200 log-spaced points, 20-2000 Hz, EB beam.
Eigen::VectorXd band() { return logspace(20.0, 2000.0, 200); }
Eigen::VectorXcd beam_target(const Eigen::VectorXd& f) {
  return infinite_rail_receptance(RailProperties::uic60(), SupportProperties::medium_pads(), f,
                                  BeamTheory::euler_bernoulli);
}

// rms / max of 20 log10 |h / target| and rms wrapped phase difference.
struct Err { double rms_db, max_db, rms_phase; };
Err errors(const Eigen::VectorXcd& h, const Eigen::VectorXcd& target) {
  double s = 0.0, m = 0.0, p = 0.0;
  for (Eigen::Index i = 0; i < h.size(); ++i) {
    const double d = 20.0 * std::log10(std::abs(h[i] / target[i]));
    const double ph = std::arg(h[i] / target[i]);
    s += d * d;
    m = std::max(m, std::abs(d));
    p += ph * ph;
  }
  const double n = static_cast<double>(h.size());
  return {std::sqrt(s / n), m, std::sqrt(p / n)};
}

TEST(TrackFit, RecoversSyntheticTwoLayerTracks) {
  // Exact two-layer targets of different character, fitted from the default guess.
  const TwoLayerTrack tracks[] = {
      TwoLayerTrack(40.0, 6.0e8, 8.0e4, 350.0, 1.6e8, 2.4e5),   // like the UIC60 fit
      TwoLayerTrack(30.0, 1.2e9, 2.0e4, 150.0, 8.0e7, 5.0e4),   // stiff pads, light damping
      TwoLayerTrack(60.0, 1.2e8, 3.0e4, 250.0, 2.5e8, 1.5e5)};  // soft pads
  const Eigen::VectorXd f = logspace(20.0, 2000.0, 120);
  for (const TwoLayerTrack& t : tracks) {
    const TwoLayerTrack::FitResult r = TwoLayerTrack::fit(f, t.receptance(f));
    EXPECT_LT(max_rel_diff(r.track, t), 1e-6) << t.describe() << " -> " << r.track.describe();
    EXPECT_LT(r.rms_error_db, 1e-6);
    EXPECT_LT(r.max_error_db, 1e-6);
    EXPECT_LT(r.rms_phase_error, 1e-7);
    EXPECT_GT(r.iterations, 0);
  }
}

TEST(TrackFit, ReportedErrorsMatchTheFittedTrack) {
  const Eigen::VectorXd f = band();
  const Eigen::VectorXcd target = beam_target(f);
  const TwoLayerTrack::FitResult r = TwoLayerTrack::fit(f, target);
  const Err e = errors(r.track.receptance(f), target);
  EXPECT_NEAR(r.rms_error_db, e.rms_db, 1e-9);
  EXPECT_NEAR(r.max_error_db, e.max_db, 1e-9);
  EXPECT_NEAR(r.rms_phase_error, e.rms_phase, 1e-9);
}

TEST(TrackFit, StoredUic60MediumReproducesBeamAndRefitAgrees) {
  const Eigen::VectorXd f = band();
  const Eigen::VectorXcd target = beam_target(f);
  const TwoLayerTrack stored = TwoLayerTrack::uic60_medium();
  const Err e = errors(stored.receptance(f), target);
  EXPECT_LT(e.rms_db, 2.0);
  EXPECT_LT(e.max_db, 5.0);
  // Refit from the default starting points: same optimum as the stored constants.
  const TwoLayerTrack::FitResult r = TwoLayerTrack::fit(f, target);
  EXPECT_LT(max_rel_diff(r.track, stored), 1e-6) << "refit: " << full(r.track);
  EXPECT_NEAR(r.rms_error_db, e.rms_db, 1e-6);
  EXPECT_LT(r.rms_error_db, 2.0);
  // ... and from an earlier (magnitude-weighted) fit's values as the starting guess.
  const TwoLayerTrack reference(39.8, 5.81e8, 7.35e4, 362.0, 1.72e8, 2.33e5);
  const TwoLayerTrack::FitResult r2 = TwoLayerTrack::fit(f, target, reference);
  EXPECT_LT(max_rel_diff(r2.track, stored), 1e-6) << "refit: " << full(r2.track);
  // The optimum of this objective (ln-magnitude and phase, equal weights) is at least as
  // good as that earlier fit's parameters for the same objective.
  const Err er = errors(reference.receptance(f), target);
  const double nepers = 20.0 / std::log(10.0);
  const double cost_fit = std::pow(r.rms_error_db / nepers, 2) + std::pow(r.rms_phase_error, 2);
  const double cost_ref = std::pow(er.rms_db / nepers, 2) + std::pow(er.rms_phase, 2);
  EXPECT_LE(cost_fit, cost_ref);
}

TEST(TrackFit, StoredUic60MediumPhysicalFeatures) {
  // Static stiffness of the same order as the beam's 112 MN/m (the fit band starts at
  // 20 Hz, so the statics are not fitted exactly) and masses of plausible size.
  const TwoLayerTrack t = TwoLayerTrack::uic60_medium();
  const double k_static = 1.0 / t.static_compliance();
  EXPECT_GT(k_static, 0.9 * 112e6);
  EXPECT_LT(k_static, 1.3 * 112e6);
  EXPECT_GT(t.rail_mass, 20.0);
  EXPECT_LT(t.rail_mass, 60.0);
  EXPECT_GT(t.sleeper_mass, 162.0);
  // Its own magnitude peaks lie in the region of the beam's (76.7 Hz and 553 Hz). The fit
  // does not target the peaks; measured: 63.5 Hz and 611 Hz. Bounds of 25 % guard the
  // character of the model (a whole-track and a rail-on-pad resonance), not its accuracy.
  const Eigen::VectorXd f = logspace(20.0, 2000.0, 4000);
  const Eigen::VectorXcd h = t.receptance(f);
  std::vector<double> peaks;
  for (int i = 1; i + 1 < f.size(); ++i) {
    if (std::abs(h[i]) > std::abs(h[i - 1]) && std::abs(h[i]) >= std::abs(h[i + 1])) peaks.push_back(f[i]);
  }
  ASSERT_EQ(peaks.size(), 2u);
  EXPECT_NEAR(peaks[0], 76.7, 0.25 * 76.7);
  EXPECT_NEAR(peaks[1], 553.0, 0.25 * 553.0);
}

TEST(TrackFit, BadInputsThrow) {
  const Eigen::VectorXd f = logspace(20.0, 2000.0, 10);
  const Eigen::VectorXcd h = TwoLayerTrack::uic60_medium().receptance(f);
  EXPECT_INVALID(TwoLayerTrack::fit(f.head(5), h.head(5)), "f_hz");  // fewer than 6 points
  EXPECT_INVALID(TwoLayerTrack::fit(f, h.head(9)), "receptance");
  Eigen::VectorXd fz = f;
  fz[3] = 0.0;
  EXPECT_INVALID(TwoLayerTrack::fit(fz, h), "f_hz");
  fz[3] = -20.0;
  EXPECT_INVALID(TwoLayerTrack::fit(fz, h), "f_hz");
  fz[3] = std::nan("");
  EXPECT_INVALID(TwoLayerTrack::fit(fz, h), "f_hz");
  Eigen::VectorXcd hb = h;
  hb[2] = cd(std::nan(""), 0.0);
  EXPECT_INVALID(TwoLayerTrack::fit(f, hb), "receptance");
  hb[2] = 0.0;
  EXPECT_INVALID(TwoLayerTrack::fit(f, hb), "receptance");
  const TwoLayerTrack undamped(40.0, 6e8, 0.0, 350.0, 1.6e8, 2e5);
  EXPECT_INVALID(TwoLayerTrack::fit(f, h, undamped), "initial_guess.pad_damping");
}

}  // namespace
