// accuracy::compare (metrics of one ImpactResult against another) and the grid helpers
// shared by the accuracy studies.
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "accuracy/internal.hpp"
#include "modalcpp/accuracy.hpp"
#include "modalcpp/core/validation.hpp"
#include "modalcpp/core/constants.hpp"

namespace modalcpp::accuracy {

namespace {


double relative(double abs_value, double scale) {
  if (abs_value == 0.0) return 0.0;
  return scale > 0.0 ? abs_value / scale : kInf;
}

void check_series(const std::string& who, const char* what, const Eigen::VectorXd& v,
                  const Eigen::VectorXd& t) {
  if (v.size() != t.size()) {
    std::ostringstream s;
    s << what << " has " << v.size() << " samples but time has " << t.size()
      << "; pass a result as returned by simulate_rk4 / simulate_cvode";
    check::fail(who, s.str());
  }
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i])) {
      std::ostringstream s;
      s << what << " is not finite at index " << i << " (t = " << t[i]
        << " s); the run diverged (unstable step?) and cannot be compared";
      check::fail(who, s.str());
    }
  }
}

void check_result_impl(const std::string& who, const ImpactResult& r) {
  const Eigen::VectorXd& t = r.time;
  if (t.size() == 0) check::fail(who, "has no samples (time is empty)");
  for (Eigen::Index i = 0; i < t.size(); ++i) {
    if (!std::isfinite(t[i])) {
      std::ostringstream s;
      s << "time is not finite at index " << i;
      check::fail(who, s.str());
    }
    if (i > 0 && !(t[i] > t[i - 1])) {
      std::ostringstream s;
      s << "time must be strictly increasing; time[" << i << "] = " << t[i] << " s <= time["
        << i - 1 << "] = " << t[i - 1] << " s";
      check::fail(who, s.str());
    }
  }
  check_series(who, "contact_force", r.contact_force, t);
  check_series(who, "wheel_displacement", r.wheel_displacement, t);
  check_series(who, "rail_displacement", r.rail_displacement, t);
  if (!std::isfinite(r.peak_force) || !std::isfinite(r.peak_time)) {
    check::fail(who, "peak_force / peak_time is not finite");
  }
}

// Accumulates |b - a| of one quantity.
struct Accumulator {
  double max_abs = 0.0;
  double sum_sq = 0.0;
  void add(double d) {
    const double a = std::abs(d);
    if (a > max_abs) max_abs = a;
    sum_sq += d * d;
  }
  SeriesDifference finish(Eigen::Index n, double scale) const {
    SeriesDifference out;
    out.max_abs = max_abs;
    out.rms_abs = n > 0 ? std::sqrt(sum_sq / static_cast<double>(n)) : 0.0;
    out.scale = scale;
    out.max_rel = relative(out.max_abs, scale);
    out.rms_rel = relative(out.rms_abs, scale);
    return out;
  }
};

}  // namespace

namespace detail {

void check_result(const std::string& who, const ImpactResult& r) { check_result_impl(who, r); }

double time_tolerance(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  double scale = 0.0;
  if (a.size() > 0) scale = std::max(scale, std::max(std::abs(a[0]), std::abs(a[a.size() - 1])));
  if (b.size() > 0) scale = std::max(scale, std::max(std::abs(b[0]), std::abs(b[b.size() - 1])));
  return 1e-12 * scale;
}

std::optional<ImpactResult> restrict_to_times(const ImpactResult& fine,
                                              const Eigen::VectorXd& times) {
  const Eigen::Index n = fine.time.size();
  const Eigen::Index m = times.size();
  const double tol = time_tolerance(fine.time, times);
  std::vector<Eigen::Index> pick;
  pick.reserve(static_cast<std::size_t>(m));
  Eigen::Index j = 0;
  for (Eigen::Index k = 0; k < m; ++k) {
    const double t = times[k];
    while (j < n && fine.time[j] < t - tol) ++j;
    if (j == n || std::abs(fine.time[j] - t) > tol) return std::nullopt;
    pick.push_back(j);
  }
  ImpactResult out;
  out.time = times;
  auto take = [&](const Eigen::VectorXd& v) {
    Eigen::VectorXd w;
    if (v.size() != n) return w;
    w.resize(m);
    for (Eigen::Index k = 0; k < m; ++k) w[k] = v[pick[static_cast<std::size_t>(k)]];
    return w;
  };
  out.contact_force = take(fine.contact_force);
  out.wheel_displacement = take(fine.wheel_displacement);
  out.rail_displacement = take(fine.rail_displacement);
  out.excitation = take(fine.excitation);
  if (fine.in_contact.size() == n) {
    out.in_contact.resize(m);
    for (Eigen::Index k = 0; k < m; ++k)
      out.in_contact[k] = fine.in_contact[pick[static_cast<std::size_t>(k)]];
  }
  out.peak_force = fine.peak_force;
  out.peak_time = fine.peak_time;
  out.contact_loss_intervals = fine.contact_loss_intervals;
  out.stats = fine.stats;
  return out;
}

bool all_finite(const ImpactResult& r) {
  return r.time.allFinite() && r.contact_force.allFinite() && r.wheel_displacement.allFinite() &&
         r.rail_displacement.allFinite() && std::isfinite(r.peak_force) &&
         std::isfinite(r.peak_time);
}

Comparison against_reference(const ReferenceRun& reference, const ImpactResult& run) {
  if (std::optional<ImpactResult> on_grid = restrict_to_times(run, reference.result.time)) {
    return compare(reference.result, *on_grid);
  }
  return compare(reference.result, run);
}

std::optional<double> uniform_spacing(const Eigen::VectorXd& times) {
  const Eigen::Index n = times.size();
  if (n < 2) return std::nullopt;
  const double h = (times[n - 1] - times[0]) / static_cast<double>(n - 1);
  if (!(h > 0.0) || std::abs(times[0]) > 1e-9 * h) return std::nullopt;
  for (Eigen::Index k = 0; k < n; ++k) {
    if (std::abs(times[k] - static_cast<double>(k) * h) > 1e-9 * h) return std::nullopt;
  }
  return h;
}

double divide_grid(double target_dt, double output_dt) {
  const double m = std::max(1.0, std::ceil(output_dt / target_dt * (1.0 - 1e-12)));
  return output_dt / m;
}

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(3);
  s << v;
  return s.str();
}

}  // namespace detail

Comparison compare(const ImpactResult& a, const ImpactResult& b) {
  check_result_impl("a", a);
  check_result_impl("b", b);
  const Eigen::VectorXd& ta = a.time;
  const Eigen::VectorXd& tb = b.time;
  const Eigen::Index na = ta.size();
  const Eigen::Index nb = tb.size();
  const double tol = detail::time_tolerance(ta, tb);

  bool same_grid = na == nb;
  for (Eigen::Index i = 0; same_grid && i < na; ++i) same_grid = std::abs(ta[i] - tb[i]) <= tol;

  Comparison c;
  Accumulator df, dw, dr;
  if (same_grid) {
    for (Eigen::Index i = 0; i < na; ++i) {
      df.add(b.contact_force[i] - a.contact_force[i]);
      dw.add(b.wheel_displacement[i] - a.wheel_displacement[i]);
      dr.add(b.rail_displacement[i] - a.rail_displacement[i]);
    }
    c.samples = na;
    c.t_first = ta[0];
    c.t_last = ta[na - 1];
  } else {
    const double lo = std::max(ta[0], tb[0]);
    const double hi = std::min(ta[na - 1], tb[nb - 1]);
    Eigen::Index first = 0;
    while (first < na && ta[first] < lo - tol) ++first;
    Eigen::Index last = first;  // one past the last compared sample
    while (last < na && ta[last] <= hi + tol) ++last;
    if (hi < lo - tol || last == first) {
      std::ostringstream s;
      s << "time spans do not overlap: a covers [" << ta[0] << ", " << ta[na - 1]
        << "] s, b covers [" << tb[0] << ", " << tb[nb - 1]
        << "] s, and no sample of a lies in b's span; compare results of the same run window";
      check::fail("b", s.str());
    }
    double max_h = 0.0;
    for (Eigen::Index j = 1; j < nb; ++j) max_h = std::max(max_h, tb[j] - tb[j - 1]);
    Eigen::Index j = 0;  // b interval [tb[j], tb[j+1]] containing t
    for (Eigen::Index i = first; i < last; ++i) {
      const double t = std::min(std::max(ta[i], tb[0]), tb[nb - 1]);
      while (j + 2 < nb && tb[j + 1] < t) ++j;
      double fb, wb, rb;
      if (nb == 1) {
        fb = b.contact_force[0];
        wb = b.wheel_displacement[0];
        rb = b.rail_displacement[0];
      } else {
        const double w = (t - tb[j]) / (tb[j + 1] - tb[j]);
        // (1 - w) a + w b: exact at either node (w = 0 or 1).
        auto lerp = [&](const Eigen::VectorXd& v) { return (1.0 - w) * v[j] + w * v[j + 1]; };
        fb = lerp(b.contact_force);
        wb = lerp(b.wheel_displacement);
        rb = lerp(b.rail_displacement);
      }
      df.add(fb - a.contact_force[i]);
      dw.add(wb - a.wheel_displacement[i]);
      dr.add(rb - a.rail_displacement[i]);
    }
    c.samples = last - first;
    c.t_first = ta[first];
    c.t_last = ta[last - 1];
    c.interpolated = true;
    std::ostringstream s;
    s << "b (" << nb << " samples) was interpolated linearly onto a's " << c.samples
      << " sample times in [" << c.t_first << ", " << c.t_last << "] s";
    if (c.samples < na) s << "; " << na - c.samples << " of a's samples outside b's span were not compared";
    s << "; the grids differ, so the differences include an interpolation error of order "
         "h^2 |f''| / 8 (b's largest spacing h = "
      << max_h << " s)";
    c.note = s.str();
  }

  double force_scale = std::abs(a.peak_force);
  if (!(force_scale > 0.0)) force_scale = a.contact_force.cwiseAbs().maxCoeff();
  c.force = df.finish(c.samples, force_scale);
  c.wheel_displacement = dw.finish(c.samples, a.wheel_displacement.cwiseAbs().maxCoeff());
  c.rail_displacement = dr.finish(c.samples, a.rail_displacement.cwiseAbs().maxCoeff());

  c.peak_force_a = a.peak_force;
  c.peak_force_b = b.peak_force;
  c.peak_force_difference = b.peak_force - a.peak_force;
  c.peak_force_relative = relative(std::abs(c.peak_force_difference), std::abs(a.peak_force));
  c.peak_time_difference = b.peak_time - a.peak_time;

  const auto& la = a.contact_loss_intervals;
  const auto& lb = b.contact_loss_intervals;
  c.contact_losses_a = static_cast<long>(la.size());
  c.contact_losses_b = static_cast<long>(lb.size());
  c.contact_losses_mismatch = la.size() != lb.size();
  if (c.contact_losses_mismatch) {
    c.contact_loss_time_difference = kNaN;
  } else {
    double d = 0.0;
    for (std::size_t k = 0; k < la.size(); ++k) {
      d = std::max(d, std::abs(lb[k].first - la[k].first));
      d = std::max(d, std::abs(lb[k].second - la[k].second));
    }
    c.contact_loss_time_difference = d;
  }
  return c;
}

}  // namespace modalcpp::accuracy
