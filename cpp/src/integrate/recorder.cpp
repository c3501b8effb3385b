// The recorder, the peak parabola, the interrupt poll and the output bound shared by the
// integrators (recorder.hpp).
#include "integrate/recorder.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>

#include "modalcpp/core/validation.hpp"

namespace modalcpp::detail {

std::vector<double> times_in_run(std::vector<double> ts, double t_end) {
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

void Recorder::reserve(std::size_t n) {
  t_.reserve(n);
  for (Columns& c : c_) {
    c.f.reserve(n);
    c.xw.reserve(n);
    c.xr.reserve(n);
    c.r.reserve(n);
    c.delta.reserve(n);
  }
}

bool parabola_peak(double t0, double f0, double t1, double f1, double t2, double f2,
                   double& t_peak, double& f_peak) {
  if (!(t0 < t1 && t1 < t2) || !(f1 >= f0 && f1 >= f2)) return false;
  const double d01 = (f1 - f0) / (t1 - t0);
  const double d12 = (f2 - f1) / (t2 - t1);
  const double a = (d12 - d01) / (t2 - t0);  // f ~ f0 + d01 (t - t0) + a (t - t0)(t - t1)
  if (!(a < 0.0)) return false;
  const double tv = 0.5 * (t0 + t1) - d01 / (2.0 * a);
  if (!(tv >= t0 && tv <= t2)) return false;
  const double fv = f0 + d01 * (tv - t0) + a * (tv - t0) * (tv - t1);
  if (!(fv >= f1) || !std::isfinite(fv)) return false;
  t_peak = tv;
  f_peak = fv;
  return true;
}

void Recorder::fill(Trajectory& out, bool refine_peak) const {
  const Eigen::Index n = static_cast<Eigen::Index>(t_.size());
  const Eigen::Index p = static_cast<Eigen::Index>(c_.size());
  out.time = Eigen::Map<const Eigen::VectorXd>(t_.data(), n);
  out.contact_force.resize(p, n);
  out.wheel_displacement.resize(p, n);
  out.rail_displacement.resize(p, n);
  out.excitation.resize(p, n);
  out.in_contact.resize(p, n);
  out.peak_force = Eigen::VectorXd::Zero(p);
  out.peak_time = Eigen::VectorXd::Constant(p, n > 0 ? t_[0] : 0.0);
  for (Eigen::Index k = 0; k < p; ++k) {
    const Columns& c = c_[static_cast<std::size_t>(k)];
    using Row = Eigen::Map<const Eigen::RowVectorXd>;
    out.contact_force.row(k) = Row(c.f.data(), n);
    out.wheel_displacement.row(k) = Row(c.xw.data(), n);
    out.rail_displacement.row(k) = Row(c.xr.data(), n);
    out.excitation.row(k) = Row(c.r.data(), n);
    for (Eigen::Index i = 0; i < n; ++i) out.in_contact(k, i) = c.delta[i] > 0.0;
    if (n == 0) continue;
    const std::vector<double>& f = c.f;
    Eigen::Index imax = 0;
    for (Eigen::Index i = 1; i < n; ++i)
      if (f[i] > f[imax]) imax = i;
    out.peak_force[k] = f[imax];
    out.peak_time[k] = t_[imax];
    if (refine_peak && imax > 0 && imax + 1 < n && f[imax - 1] > 0.0 && f[imax + 1] > 0.0) {
      parabola_peak(t_[imax - 1], f[imax - 1], t_[imax], f[imax], t_[imax + 1], f[imax + 1],
                    out.peak_time[k], out.peak_force[k]);
    }
  }
}

void InterruptPoller::poll(double t) {
  if (clock_.seconds() - last_ < period_) return;
  last_ = clock_.seconds();
  ++polls_;
  if ((*cb_)()) {
    std::ostringstream s;
    s << what_ << " interrupted at t = " << t << " s (the interrupt callback returned true)";
    throw Interrupted(s.str(), t);
  }
}

void check_output_size(double samples, bool every_step, double t_end, Eigen::Index contacts) {
  const double per_sample = kBytesPerSample * static_cast<double>(contacts);
  const double bytes = samples * per_sample;
  if (bytes <= kMaxOutputBytes) return;
  const double min_odt = t_end * per_sample / kMaxOutputBytes;
  std::ostringstream s;
  s << std::setprecision(3);
  if (every_step) s << "not set, so every step is recorded: ";
  s << "the run would record " << samples << " samples x ";
  if (contacts > 1) s << contacts << " contacts x ";
  s << kBytesPerSample << " bytes = " << bytes << " bytes, beyond the " << kMaxOutputBytes
    << "-byte (2 GB) bound on recorded output; set output_dt >= " << min_odt
    << " s or shorten t_end";
  check::fail("output_dt", s.str());
}

}  // namespace modalcpp::detail
