// ImpactResult::spectrum (through core/fft.hpp), the uniform-grid check and the shared
// recorder helpers.
#include "modalcpp/impact/impact_result.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <iomanip>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "core/fft.hpp"
#include "impact/integrator_common.hpp"
#include "impact/uniform_grid.hpp"
#include "modalcpp/core/validation.hpp"
#include "modalcpp/core/constants.hpp"

namespace modalcpp {

namespace {
using cplx = std::complex<double>;

}  // namespace

Spectrum ImpactResult::spectrum(SpectrumWindow window) const {
  const Eigen::Index n = time.size();
  if (n < 2) check::fail("time", "needs at least 2 samples for a spectrum");
  check::size("contact_force", contact_force.size(), n, "one per time sample");
  check::finite("contact_force", contact_force);
  const double dt = detail::uniform_step(time, "the spectrum");
  const double mean = contact_force.mean();
  std::vector<double> w(static_cast<std::size_t>(n), 1.0);
  if (window == SpectrumWindow::hann) {
    for (Eigen::Index i = 0; i < n; ++i)
      w[i] = 0.5 * (1.0 - std::cos(2.0 * kPi * static_cast<double>(i) / static_cast<double>(n)));
  }
  double wsum = 0.0;
  for (double v : w) wsum += v;
  std::vector<cplx> x(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) x[i] = (contact_force[i] - mean) * w[i];
  const std::vector<cplx> X = detail::dft(std::move(x));
  const Eigen::Index nh = n / 2 + 1;
  Spectrum sp;
  sp.frequency.resize(nh);
  sp.amplitude.resize(nh);
  for (Eigen::Index k = 0; k < nh; ++k) {
    sp.frequency[k] = static_cast<double>(k) / (static_cast<double>(n) * dt);
    const bool single = (k == 0) || (n % 2 == 0 && k == n / 2);
    sp.amplitude[k] = (single ? 1.0 : 2.0) * std::abs(X[k]) / wsum;
  }
  return sp;
}

namespace detail {

double uniform_step(const Eigen::VectorXd& time, const char* purpose) {
  const Eigen::Index n = time.size();
  check::finite("time", time);
  const double dt = n > 1 ? (time[n - 1] - time[0]) / static_cast<double>(n - 1) : 0.0;
  if (!(dt > 0.0)) check::fail("time", std::string("must be increasing for ") + purpose);
  for (Eigen::Index i = 1; i < n; ++i) {
    const double h = time[i] - time[i - 1];
    if (std::abs(h - dt) > 1e-6 * dt) {
      std::ostringstream s;
      s << "is not a uniform grid (step " << h << " s at index " << i << " vs mean " << dt
        << " s); " << purpose << " needs uniform samples: simulate with output_dt";
      check::fail("time", s.str());
    }
  }
  return dt;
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

void Recorder::fill(ImpactResult& out, bool refine_peak) const {
  const Eigen::Index n = static_cast<Eigen::Index>(t_.size());
  out.time = Eigen::Map<const Eigen::VectorXd>(t_.data(), n);
  out.contact_force = Eigen::Map<const Eigen::VectorXd>(f_.data(), n);
  out.wheel_displacement = Eigen::Map<const Eigen::VectorXd>(xw_.data(), n);
  out.rail_displacement = Eigen::Map<const Eigen::VectorXd>(xr_.data(), n);
  out.excitation = Eigen::Map<const Eigen::VectorXd>(r_.data(), n);
  out.in_contact.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) out.in_contact[i] = delta_[i] > 0.0;
  out.peak_force = 0.0;
  out.peak_time = n > 0 ? t_[0] : 0.0;
  if (n == 0) return;
  Eigen::Index imax = 0;
  for (Eigen::Index i = 1; i < n; ++i)
    if (f_[i] > f_[imax]) imax = i;
  out.peak_force = f_[imax];
  out.peak_time = t_[imax];
  if (refine_peak && imax > 0 && imax + 1 < n && f_[imax - 1] > 0.0 && f_[imax + 1] > 0.0) {
    parabola_peak(t_[imax - 1], f_[imax - 1], t_[imax], f_[imax], t_[imax + 1], f_[imax + 1],
                  out.peak_time, out.peak_force);
  }
}

void check_output_size(double samples, bool every_step, double t_end) {
  const double bytes = samples * kBytesPerSample;
  if (bytes <= kMaxOutputBytes) return;
  const double min_odt = t_end * kBytesPerSample / kMaxOutputBytes;
  std::ostringstream s;
  s << std::setprecision(3);
  if (every_step) s << "not set, so every step is recorded: ";
  s << "the run would record " << samples << " samples x " << kBytesPerSample
    << " bytes = " << bytes << " bytes, beyond the " << kMaxOutputBytes
    << "-byte (2 GB) bound on recorded output; set output_dt >= " << min_odt
    << " s or shorten t_end";
  check::fail("output_dt", s.str());
}

}  // namespace detail

}  // namespace modalcpp
