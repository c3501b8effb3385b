// ImpactResult::low_pass_force / low_pass_peak against the closed-form gain of the
// zero-phase Butterworth filter, |H|^2 = 1 / (1 + (tan(pi f dt) / tan(pi fc dt))^4).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "../test_helpers.hpp"
#include "modalcpp/core/errors.hpp"
#include "modalcpp/impact/impact_result.hpp"

namespace modalcpp {
namespace {

using modalcpp_test::kTwoPi;

constexpr double kDt = 1e-4;  // 10 kHz sampling

ImpactResult sampled(const Eigen::VectorXd& t, const Eigen::VectorXd& f) {
  ImpactResult r;
  r.time = t;
  r.contact_force = f;
  return r;
}

Eigen::VectorXd grid(Eigen::Index n) {
  return Eigen::VectorXd::LinSpaced(n, 0.0, kDt * static_cast<double>(n - 1));
}

double zero_phase_gain(double f, double fc) {
  const double r = std::tan(kTwoPi / 2 * f * kDt) / std::tan(kTwoPi / 2 * fc * kDt);
  return 1.0 / (1.0 + std::pow(r, 4));
}

TEST(ImpactResultLowPass, ConstantPassesUnchanged) {
  const Eigen::VectorXd t = grid(500);
  const Eigen::VectorXd y = sampled(t, Eigen::VectorXd::Constant(500, 1e5)).low_pass_force(100.0);
  ASSERT_EQ(y.size(), 500);
  EXPECT_LT((y.array() - 1e5).abs().maxCoeff(), 1e-7);
}

TEST(ImpactResultLowPass, SinusoidGainIsTheSquaredButterworthMagnitudeWithZeroPhase) {
  const double fc = 100.0;
  const Eigen::Index n = 20000;  // 2 s
  const Eigen::VectorXd t = grid(n);
  for (double f : {20.0, 100.0, 300.0, 1000.0}) {
    const double w = kTwoPi * f;
    const Eigen::VectorXd x = (1e5 + 1e4 * (w * t.array()).sin()).matrix();
    const Eigen::VectorXd y = sampled(t, x).low_pass_force(fc);
    // The middle second (edges hold the start-up of each pass), whole periods.
    const Eigen::Index i0 = 5000, m = 10000;
    const ImpactResult mid = sampled(t.segment(i0, m), y.segment(i0, m));
    const std::complex<double> a = modalcpp_test::fit_harmonic(mid, w, 0.0);
    const double g = zero_phase_gain(f, fc);
    EXPECT_NEAR(a.real() / 1e4, g, 1e-4 * g + 1e-9) << f << " Hz";  // sin: same phase
    EXPECT_NEAR(a.imag() / 1e4, 0.0, 1e-4 * g + 1e-9) << f << " Hz";  // no cos: zero phase
  }
  EXPECT_NEAR(zero_phase_gain(fc, fc), 0.5, 1e-15);  // -6 dB at the cut-off
}

TEST(ImpactResultLowPass, ShortPulseRisesByItsAreaTimesTheImpulseResponsePeak) {
  // For a pulse much shorter than 1 / fc the filtered rise is its area A (N s) times the
  // zero-phase impulse response at 0, h(0) = integral of |H|^2 over all f
  // = 2 fc integral_0^inf dx / (1 + x^4) = pi fc / sqrt(2).
  const double fc = 100.0;
  const Eigen::VectorXd t = grid(3000);
  Eigen::VectorXd f = Eigen::VectorXd::Constant(3000, 1e5);
  for (Eigen::Index i = 1500; i < 1504; ++i) f[i] += 2e5;  // 0.4 ms
  const double area = 2e5 * 4 * kDt;
  const ImpactResult r = sampled(t, f);
  const Eigen::VectorXd y = r.low_pass_force(fc);
  EXPECT_EQ(r.low_pass_peak(fc), y.maxCoeff());
  const double expected = area * kTwoPi / 2 * fc / std::sqrt(2.0);
  EXPECT_NEAR(r.low_pass_peak(fc) - 1e5, expected, 0.03 * expected);
  // A slow pulse (a 10 Hz half sine) passes with its peak.
  Eigen::VectorXd g = Eigen::VectorXd::Constant(3000, 1e5);
  for (Eigen::Index i = 1000; i < 1500; ++i)
    g[i] += 2e5 * std::sin(kTwoPi / 2 * static_cast<double>(i - 1000) / 500.0);
  EXPECT_NEAR(sampled(t, g).low_pass_peak(fc), 3e5, 0.01 * 2e5);
}

TEST(ImpactResultLowPass, RefusesBadInput) {
  const Eigen::VectorXd t = grid(100);
  const Eigen::VectorXd f = Eigen::VectorXd::Constant(100, 1.0);
  EXPECT_INVALID(sampled(t, f).low_pass_force(0.0), "cutoff_hz");
  EXPECT_INVALID(sampled(t, f).low_pass_force(5000.0), "cutoff_hz");  // = Nyquist
  EXPECT_INVALID(sampled(grid(9), Eigen::VectorXd::Ones(9)).low_pass_force(100.0), "time");
  Eigen::VectorXd uneven = t;
  uneven[50] += 0.3 * kDt;
  EXPECT_INVALID(sampled(uneven, f).low_pass_force(100.0), "time");
  EXPECT_INVALID(sampled(t, Eigen::VectorXd::Ones(99)).low_pass_force(100.0), "contact_force");
}

}  // namespace
}  // namespace modalcpp
