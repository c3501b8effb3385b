#pragma once
// Internal to modalcpp: result recording and contact-loss bookkeeping shared by the RK4
// and CVODE integrators of ImpactModel. Not installed, not part of the API.
#include <algorithm>
#include <chrono>
#include <cstddef>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "modalcpp/core/errors.hpp"

#include "modalcpp/impact/impact_model.hpp"
#include "modalcpp/impact/impact_result.hpp"

namespace modalcpp::detail {

// The event times ts (s) of a run to t_end: sorted, strictly inside (0, t_end) by more than
// 1e-12 t_end, and without repeats closer than that.
inline std::vector<double> times_in_run(std::vector<double> ts, double t_end) {
  std::sort(ts.begin(), ts.end());
  std::vector<double> out;
  const double tol = 1e-12 * t_end;
  for (double t : ts) {
    if (!(t > tol && t < t_end - tol)) continue;
    if (!out.empty() && t - out.back() <= tol) continue;
    out.push_back(t);
  }
  return out;
}

// Samples of the contact-point quantities. reserve() up front keeps record()
// allocation-free when the number of samples is known (RK4).
class Recorder {
 public:
  void reserve(std::size_t n) {
    t_.reserve(n);
    f_.reserve(n);
    xw_.reserve(n);
    xr_.reserve(n);
    r_.reserve(n);
    delta_.reserve(n);
  }
  void record(const ImpactModel& model, double t, const double* s, Excitation::Cursor& cursor) {
    record(t, model.contact_point_raw(t, s, cursor));
  }
  void record(double t, const ImpactModel::ContactPoint& p) {
    t_.push_back(t);
    f_.push_back(p.force);
    xw_.push_back(p.wheel_displacement);
    xr_.push_back(p.rail_displacement);
    r_.push_back(p.excitation);
    delta_.push_back(p.compression);
  }
  std::size_t size() const { return t_.size(); }
  const std::vector<double>& time() const { return t_; }
  const std::vector<double>& force() const { return f_; }

  // Moves the samples into `out` (time, contact_force, displacements, excitation,
  // in_contact) and sets the peak from the samples; `refine_peak` fits a parabola
  // through the largest interior sample and its neighbours (all in contact).
  void fill(ImpactResult& out, bool refine_peak) const;

 private:
  std::vector<double> t_, f_, xw_, xr_, r_, delta_;
};

// Contact loss intervals from sign changes of delta (in contact: delta > 0).
class ContactTracker {
 public:
  void start(double t0, double delta0) {
    in_contact_ = delta0 > 0.0;
    t_loss_ = t0;
  }
  bool in_contact() const { return in_contact_; }
  // Return whether the contact state changed.
  bool loss(double t) {
    if (!in_contact_) return false;
    in_contact_ = false;
    t_loss_ = t;
    return true;
  }
  bool regain(double t) {
    if (in_contact_) return false;
    intervals_.emplace_back(t_loss_, t);
    in_contact_ = true;
    return true;
  }
  // One step from (t0, d0) to (t1, d1): a sign change is located by linear
  // interpolation of delta.
  void step(double t0, double d0, double t1, double d1) {
    const bool c1 = d1 > 0.0;
    if (c1 == in_contact_) return;
    double tc = t1;
    if (d0 != d1) tc = t0 + (t1 - t0) * (d0 / (d0 - d1));
    if (!(tc >= t0)) tc = t0;
    if (!(tc <= t1)) tc = t1;
    if (c1) {
      regain(tc);
    } else {
      loss(tc);
    }
  }
  void finish(double t_end) {
    if (!in_contact_) {
      intervals_.emplace_back(t_loss_, t_end);
      in_contact_ = true;  // closed
    }
  }
  std::vector<std::pair<double, double>> take() { return std::move(intervals_); }

 private:
  bool in_contact_ = true;
  double t_loss_ = 0.0;
  std::vector<std::pair<double, double>> intervals_;
};

// The vertex of the parabola through (t0, f0), (t1, f1), (t2, f2) when f1 is a local
// maximum with negative curvature; returns false (and leaves t, f alone) otherwise.
bool parabola_peak(double t0, double f0, double t1, double f1, double t2, double f2,
                   double& t_peak, double& f_peak);

class WallClock {
 public:
  WallClock() : start_(std::chrono::steady_clock::now()) {}
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::chrono::steady_clock::time_point start_;
};

// Polls InterruptOptions::interrupt: tick() once per step (or right-hand-side call) is a
// counter increment; every 256 ticks the wall clock is read, and the callback is called
// when interrupt_period has passed since the last poll. A true return throws
// Interrupted naming `what` and the time reached.
class InterruptPoller {
 public:
  InterruptPoller(const InterruptOptions& o, std::string what)
      : cb_(o.interrupt ? &o.interrupt : nullptr), period_(o.interrupt_period),
        what_(std::move(what)) {}
  bool active() const { return cb_ != nullptr; }
  void tick(double t) {
    if (cb_ == nullptr || (++ticks_ & 255u) != 0) return;
    poll(t);
  }
  long polls() const { return polls_; }

 private:
  void poll(double t) {
    if (clock_.seconds() - last_ < period_) return;
    last_ = clock_.seconds();
    ++polls_;
    if ((*cb_)()) {
      std::ostringstream s;
      s << what_ << " interrupted at t = " << t << " s (the interrupt callback returned true)";
      throw Interrupted(s.str(), t);
    }
  }
  const std::function<bool()>* cb_;
  double period_;
  std::string what_;
  unsigned long ticks_ = 0;
  long polls_ = 0;
  WallClock clock_;
  double last_ = 0.0;
};

// InvalidArgument naming output_dt if `samples` recorded samples exceed kMaxOutputBytes.
// every_step: output_dt is not set and every step would be recorded.
void check_output_size(double samples, bool every_step, double t_end);

}  // namespace modalcpp::detail
