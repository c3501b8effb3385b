// The integrators drive a model they were not written for, through ContactSystem alone:
// a free mass m striking a Hertz spring f = c_h delta^1.5 at speed v0 (no gravity, no
// damping). Hertz's impact theory (Johnson, Contact Mechanics, CUP 1985, sec. 11.4) gives
// the largest compression from the energy, m v0^2 / 2 = (2/5) c_h d_max^2.5, and the
// contact time t_c = 2 (d_max / v0) integral_0^1 dx / sqrt(1 - x^2.5)
//                  = 2 (d_max / v0) (2/5) Gamma(2/5) Gamma(1/2) / Gamma(9/10)
// (= 2.9432 d_max / v0); the mass leaves with -v0. Also: the bounds of issue 24 on
// systems that go non-finite, and a chattering contact held by max_num_steps.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include "modalcpp/core/constants.hpp"
#include "modalcpp/core/errors.hpp"
#include "modalcpp/integrate.hpp"
#include "test_helpers.hpp"

namespace modalcpp {
namespace {

constexpr double kM = 300.0, kV0 = 0.5, kCh = 9.41e10, kGap = 1e-4;  // kg, m/s, N/m^1.5, m

// State [delta, d delta / dt]; it starts kGap away from the spring, closing at v0.
// `blow_up_after` > 0: from that time on the right-hand side returns inf (a diverging model).
class HertzImpact final : public ContactSystem {
 public:
  explicit HertzImpact(double blow_up_after = 0.0, bool infinite_atol = false)
      : blow_up_(blow_up_after), infinite_atol_(infinite_atol) {
    Eigen::MatrixXd J(2, 2);
    J << 0.0, 1.0, -1.0e6, 0.0;  // linearised about a typical compression: sets the limit
    limit_ = modalcpp::rk4_stability_limit(J, 2);
  }
  Eigen::Index state_size() const override { return 2; }
  Eigen::Index contact_count() const override { return 1; }
  ContactInfo contact_info(Eigen::Index) const override { return {HertzContact(kCh), 1e5}; }
  std::vector<double> rk4_split_times(double) const override { return {}; }
  std::vector<double> cvode_stop_times(double) const override { return {}; }
  const Rk4StabilityLimit& rk4_stability_limit() const override { return limit_; }
  Eigen::VectorXd default_atol(double rtol) const override {
    Eigen::VectorXd a(2);
    a << 1e-3 * rtol * 1e-4, 1e-3 * rtol * kV0;
    if (infinite_atol_) a[1] = std::numeric_limits<double>::infinity();
    return a;
  }
  bool has_compression_rates() const override { return true; }
  std::unique_ptr<Run> start_run() const override { return std::make_unique<R>(*this); }

 private:
  class R final : public Run {
   public:
    explicit R(const HertzImpact& sys) : sys_(sys) {}
    void rhs(double t, const double* s, double* ds, double* compressions) override {
      ds[0] = s[1];
      ds[1] = -law_.force(s[0]) / kM;
      if (sys_.blow_up_ > 0.0 && t > sys_.blow_up_) ds[0] = ds[1] = std::numeric_limits<double>::infinity();
      if (compressions) compressions[0] = s[0];
    }
    ContactSample sample(Eigen::Index, double, const double* s) override {
      return {s[0], 0.0, 0.0, s[0], law_.force(s[0])};
    }
    double compression(Eigen::Index, double, const double* s) override { return s[0]; }
    double compression_rate(Eigen::Index, double, const double* s) override { return s[1]; }
    void jacobian(double, const double* s, double* jac, Eigen::Index ld) override {
      jac[0] = 0.0;
      jac[1] = -law_.stiffness(s[0]) / kM;
      jac[ld] = 1.0;
      jac[ld + 1] = 0.0;
    }

   private:
    const HertzImpact& sys_;
    HertzContact law_{kCh};
  };
  double blow_up_;
  bool infinite_atol_;
  Rk4StabilityLimit limit_;
};

Eigen::VectorXd start() {
  Eigen::VectorXd x0(2);
  x0 << -kGap, kV0;
  return x0;
}

double d_max() { return std::pow(5.0 * kM * kV0 * kV0 / (4.0 * kCh), 0.4); }
double contact_time() {
  return 2.0 * d_max() / kV0 * 0.4 * std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9);
}

TEST(ContactSystem, CvodeGivesHertzImpactTimeAndPeakForce) {
  const HertzImpact sys;
  CvodeSettings o;
  o.rtol = 1e-10;
  o.atol = Eigen::Vector2d(1e-16, 1e-12);
  const double t0 = kGap / kV0, t_end = t0 + 2.0 * contact_time();
  const Trajectory tr = integrate_cvode(sys, t_end, start(), o);
  ASSERT_EQ(tr.contact_loss_intervals.size(), 1u);
  const auto& loss = tr.contact_loss_intervals[0];
  ASSERT_EQ(loss.size(), 2u);  // out of contact until t0, and again after t0 + t_c
  EXPECT_EQ(loss[0].first, 0.0);
  EXPECT_NEAR(loss[0].second, t0, 1e-9 * t0);
  EXPECT_NEAR(loss[1].first - loss[0].second, contact_time(), 1e-7 * contact_time());
  EXPECT_EQ(loss[1].second, t_end);
  // The peak is located by the root of d delta / dt: f_max = c_h d_max^1.5 at mid-contact.
  const double f_max = kCh * std::pow(d_max(), 1.5);
  EXPECT_NEAR(tr.peak_force[0], f_max, 1e-8 * f_max);
  EXPECT_NEAR(tr.peak_time[0], t0 + 0.5 * contact_time(), 1e-7 * contact_time());
  EXPECT_EQ(tr.stats.root_events, 2);
  EXPECT_GE(tr.stats.force_extrema, 1);
  EXPECT_EQ(tr.stats.method, "cvode-bdf");
}

TEST(ContactSystem, Rk4ConvergesToTheSameContactTimeAtFourthOrder) {
  const HertzImpact sys;
  const double t0 = kGap / kV0, t_end = t0 + 1.5 * contact_time();
  double err[2];
  for (int i = 0; i < 2; ++i) {
    Rk4Settings o;
    o.dt = contact_time() / (200.0 * (i + 1));
    o.check_stability = false;
    const Trajectory tr = integrate_rk4(sys, t_end, start(), o);
    // The peak force from the samples' parabola against the closed form.
    err[i] = std::abs(tr.peak_force[0] / (kCh * std::pow(d_max(), 1.5)) - 1.0);
    ASSERT_EQ(tr.contact_loss_intervals[0].size(), 2u);
    EXPECT_NEAR(tr.contact_loss_intervals[0][1].first - tr.contact_loss_intervals[0][0].second,
                contact_time(), 2e-3 * contact_time());
    EXPECT_EQ(tr.stats.steps, static_cast<long>(std::ceil(t_end / o.dt - 1e-9)));
  }
  EXPECT_LT(err[1], 1e-5);
  EXPECT_LT(err[1], err[0]);  // the peak converges with the step
}

TEST(ContactSystem, BothMethodsAndEveryRecordingAgree) {
  const HertzImpact sys;
  const double t0 = kGap / kV0, t_end = t0 + 1.5 * contact_time();
  Rk4Settings r;
  r.dt = contact_time() / 4000.0;
  r.output_dt = 4.0 * r.dt;
  r.check_stability = false;
  CvodeSettings c;
  c.rtol = 1e-10;
  c.atol = Eigen::Vector2d(1e-16, 1e-12);
  c.output_dt = r.output_dt;
  const Trajectory a = integrate_rk4(sys, t_end, start(), r);
  const Trajectory b = integrate_cvode(sys, t_end, start(), c);
  ASSERT_EQ(a.time.size(), b.time.size());
  EXPECT_LT((a.contact_force - b.contact_force).cwiseAbs().maxCoeff(), 1e-6 * a.peak_force[0]);
  c.structured_linear_solver = false;  // declared dense anyway: the same run
  c.eigen_dense_lu = false;
  const Trajectory d = integrate_cvode(sys, t_end, start(), c);
  EXPECT_LT((d.contact_force - b.contact_force).cwiseAbs().maxCoeff(), 1e-9 * a.peak_force[0]);
}

// Issue 24, reproducer 2: non-finite tolerances let the state leave double precision, and
// CVODE's root search never ends on a NaN root function. Now: a clear error, in time.
TEST(ContactSystem, NonFiniteDefaultToleranceIsRefusedNamingAtol) {
  const HertzImpact sys(0.0, /*infinite_atol=*/true);
  EXPECT_INVALID(integrate_cvode(sys, 1e-3, start(), CvodeSettings{}), "atol");
}

TEST(ContactSystem, ADivergingStateStopsCvodeWithAClearErrorInsteadOfSpinning) {
  const HertzImpact sys(/*blow_up_after=*/kGap / kV0 + 0.3 * contact_time());
  CvodeSettings o;
  o.rtol = 1e-6;
  o.atol = Eigen::Vector2d(1e300, 1e300);  // finite, positive, useless: no error control
  const auto t0 = std::chrono::steady_clock::now();
  try {
    integrate_cvode(sys, 1.0, start(), o);
    FAIL() << "no error";
  } catch (const SolverError& e) {
    const std::string what = e.what();
    EXPECT_FALSE(e.flag().empty()) << what;
    EXPECT_NE(what.find("CVODE (cvode-bdf)"), std::string::npos) << what;
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(s, 10.0);
}

// A contact that chatters: a fast oscillator x'' = -w^2 x (w = 2e5 rad/s) whose
// compression x + 0.5 crosses zero twice a period; each root is a CVODE return (and a
// restart), and max_num_steps bounds them between two outputs.
constexpr double kW = 2e5;

class Chatter final : public ContactSystem {
 public:
  Chatter() { limit_.dt = 1.0; }
  Eigen::Index state_size() const override { return 2; }
  Eigen::Index contact_count() const override { return 1; }
  ContactInfo contact_info(Eigen::Index) const override { return {HertzContact(), 1e5}; }
  std::vector<double> rk4_split_times(double) const override { return {}; }
  std::vector<double> cvode_stop_times(double) const override { return {}; }
  const Rk4StabilityLimit& rk4_stability_limit() const override { return limit_; }
  Eigen::VectorXd default_atol(double) const override { return Eigen::Vector2d(1e-9, 1e-4); }
  std::unique_ptr<Run> start_run() const override { return std::make_unique<R>(); }

 private:
  class R final : public Run {
   public:
    void rhs(double t, const double* s, double* ds, double* c) override {
      ds[0] = s[1];
      ds[1] = -kW * kW * s[0];
      if (c) c[0] = compression(0, t, s);
    }
    ContactSample sample(Eigen::Index, double t, const double* s) override {
      const double d = compression(0, t, s);
      return {0.0, 0.0, 0.0, d, d > 0.0 ? 1.0 : 0.0};
    }
    double compression(Eigen::Index, double, const double* s) override { return s[0] + 0.5; }
    void jacobian(double, const double*, double* jac, Eigen::Index ld) override {
      jac[0] = 0.0;
      jac[1] = -kW * kW;
      jac[ld] = 1.0;
      jac[ld + 1] = 0.0;
    }
  };
  Rk4StabilityLimit limit_;
};

TEST(ContactSystem, MaxNumStepsBoundsTheRootReturnsOfAChatteringContact) {
  const Chatter sys;
  CvodeSettings o;
  o.rtol = 1e-6;
  o.output_dt = 1.0;  // one output interval holding ~1.3e5 roots
  o.max_num_steps = 500;
  try {
    integrate_cvode(sys, 1.0, Eigen::Vector2d(1.0, 0.0), o);
    FAIL() << "no error";
  } catch (const SolverError& e) {
    EXPECT_EQ(e.flag(), "CV_TOO_MUCH_WORK") << e.what();
    EXPECT_NE(std::string(e.what()).find("root returns"), std::string::npos) << e.what();
  }
  o.max_num_steps = 100000;  // enough: every root is located
  o.output_dt = 1e-3;
  const Trajectory tr = integrate_cvode(sys, 2e-3, Eigen::Vector2d(1.0, 0.0), o);
  // cos(w t) + 0.5 crosses zero twice per period 2 pi / w: 2e-3 w / pi = 127.3 roots.
  EXPECT_NEAR(static_cast<double>(tr.stats.root_events), 2e-3 * kW / kPi, 1.0);
}

TEST(ContactSystem, TheInterruptStopsAChatteringContact) {
  const Chatter sys;
  CvodeSettings o;
  o.rtol = 1e-6;
  o.output_dt = 1.0;
  o.max_num_steps = 10000000;
  int polls = 0;
  o.interrupt = [&] { return ++polls >= 3; };
  o.interrupt_period = 0.0;
  EXPECT_THROW(integrate_cvode(sys, 1.0, Eigen::Vector2d(1.0, 0.0), o), Interrupted);
  EXPECT_EQ(polls, 3);
}

}  // namespace
}  // namespace modalcpp
