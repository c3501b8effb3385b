#pragma once
// Internal to modalcpp: result recording, contact-loss bookkeeping, wall clock and
// interrupt polls shared by the RK4 and CVODE integrators (rk4_driver.cpp,
// cvode_driver.cpp). Not installed, not part of the API.
#include <Eigen/Core>
#include <chrono>
#include <cstddef>
#include <functional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "modalcpp/core/errors.hpp"
#include "modalcpp/integrate/contact_system.hpp"
#include "modalcpp/integrate/settings.hpp"
#include "modalcpp/integrate/trajectory.hpp"

namespace modalcpp::detail {

// The event times ts (s) of a run to t_end: sorted, strictly inside (0, t_end) by more than
// 1e-12 t_end, and without repeats closer than that.
std::vector<double> times_in_run(std::vector<double> ts, double t_end);

// Samples of every contact's quantities on one time axis. reserve() up front keeps
// record() allocation-free when the number of samples is known (RK4).
class Recorder {
 public:
  explicit Recorder(Eigen::Index contacts) : c_(static_cast<std::size_t>(contacts)) {}
  void reserve(std::size_t n);
  // One sample: time t and samples[k] for each contact k.
  void record(double t, const ContactSample* samples) {
    t_.push_back(t);
    for (std::size_t k = 0; k < c_.size(); ++k) {
      Columns& c = c_[k];
      const ContactSample& p = samples[k];
      c.f.push_back(p.force);
      c.xw.push_back(p.wheel_displacement);
      c.xr.push_back(p.rail_displacement);
      c.r.push_back(p.excitation);
      c.delta.push_back(p.compression);
    }
  }
  std::size_t size() const { return t_.size(); }
  double last_time() const { return t_.back(); }

  // Copies the samples into `out` (time, forces, displacements, excitation, in_contact)
  // and sets each contact's peak from its samples; `refine_peak` fits a parabola through
  // the largest interior sample and its neighbours (all in contact).
  void fill(Trajectory& out, bool refine_peak) const;

 private:
  struct Columns {
    std::vector<double> f, xw, xr, r, delta;
  };
  std::vector<double> t_;
  std::vector<Columns> c_;
};

// Contact loss intervals of one contact from sign changes of delta (in contact: delta > 0).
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
  void poll(double t);
  const std::function<bool()>* cb_;
  double period_;
  std::string what_;
  unsigned long ticks_ = 0;
  long polls_ = 0;
  WallClock clock_;
  double last_ = 0.0;
};

// InvalidArgument naming output_dt if `samples` recorded samples of `contacts` contacts
// exceed kMaxOutputBytes. every_step: output_dt is not set and every step would be
// recorded.
void check_output_size(double samples, bool every_step, double t_end, Eigen::Index contacts = 1);

}  // namespace modalcpp::detail
