// ImpactResult::spectrum (own radix-2 / Bluestein FFT) and the shared recorder helpers.
#include "modalcpp/impact/impact_result.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <iomanip>
#include <sstream>
#include <vector>

#include "impact/integrator_common.hpp"
#include "modalcpp/core/validation.hpp"

namespace modalcpp {

namespace {

constexpr double kPi = 3.141592653589793238462643383279502884;
using cplx = std::complex<double>;

// In-place iterative radix-2 FFT (forward, e^{-i...}); a.size() a power of two.
void fft_pow2(std::vector<cplx>& a, bool inverse) {
  const std::size_t n = a.size();
  for (std::size_t i = 1, j = 0; i < n; ++i) {
    std::size_t bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap(a[i], a[j]);
  }
  for (std::size_t len = 2; len <= n; len <<= 1) {
    const double ang = (inverse ? 2.0 : -2.0) * kPi / static_cast<double>(len);
    const std::size_t half = len / 2;
    // Twiddles computed directly (no recurrence) for accuracy.
    std::vector<cplx> w(half);
    for (std::size_t k = 0; k < half; ++k)
      w[k] = cplx(std::cos(ang * static_cast<double>(k)), std::sin(ang * static_cast<double>(k)));
    for (std::size_t i = 0; i < n; i += len) {
      for (std::size_t k = 0; k < half; ++k) {
        const cplx u = a[i + k];
        const cplx v = a[i + k + half] * w[k];
        a[i + k] = u + v;
        a[i + k + half] = u - v;
      }
    }
  }
  if (inverse) {
    for (auto& x : a) x /= static_cast<double>(n);
  }
}

// DFT X_k = sum_n x_n e^{-2 pi i k n / N} for any N (Bluestein when N is not 2^m).
std::vector<cplx> dft(const std::vector<double>& x) {
  const std::size_t n = x.size();
  std::size_t m = 1;
  while (m < n) m <<= 1;
  if (m == n) {
    std::vector<cplx> a(x.begin(), x.end());
    fft_pow2(a, false);
    return a;
  }
  // Chirp w_k = e^{-i pi k^2 / N}, k^2 taken modulo 2N to keep the angle small.
  std::vector<cplx> chirp(n);
  for (std::size_t k = 0; k < n; ++k) {
    const unsigned long long k2 =
        (static_cast<unsigned long long>(k) * k) % (2ULL * static_cast<unsigned long long>(n));
    const double ang = kPi * static_cast<double>(k2) / static_cast<double>(n);
    chirp[k] = cplx(std::cos(ang), -std::sin(ang));
  }
  std::size_t l = 1;
  while (l < 2 * n - 1) l <<= 1;
  std::vector<cplx> a(l, 0.0), b(l, 0.0);
  for (std::size_t k = 0; k < n; ++k) a[k] = x[k] * chirp[k];
  b[0] = std::conj(chirp[0]);
  for (std::size_t k = 1; k < n; ++k) b[k] = b[l - k] = std::conj(chirp[k]);
  fft_pow2(a, false);
  fft_pow2(b, false);
  for (std::size_t k = 0; k < l; ++k) a[k] *= b[k];
  fft_pow2(a, true);
  std::vector<cplx> out(n);
  for (std::size_t k = 0; k < n; ++k) out[k] = a[k] * chirp[k];
  return out;
}

}  // namespace

Spectrum ImpactResult::spectrum(SpectrumWindow window) const {
  const Eigen::Index n = time.size();
  if (n < 2) check::fail("time", "needs at least 2 samples for a spectrum");
  check::size("contact_force", contact_force.size(), n, "one per time sample");
  check::finite("time", time);
  check::finite("contact_force", contact_force);
  const double dt = (time[n - 1] - time[0]) / static_cast<double>(n - 1);
  if (!(dt > 0.0)) check::fail("time", "must be increasing for a spectrum");
  for (Eigen::Index i = 1; i < n; ++i) {
    const double h = time[i] - time[i - 1];
    if (std::abs(h - dt) > 1e-6 * dt) {
      std::ostringstream s;
      s << "is not a uniform grid (step " << h << " s at index " << i << " vs mean " << dt
        << " s); the spectrum needs uniform samples: simulate with output_dt";
      check::fail("time", s.str());
    }
  }
  const double mean = contact_force.mean();
  std::vector<double> w(static_cast<std::size_t>(n), 1.0);
  if (window == SpectrumWindow::hann) {
    for (Eigen::Index i = 0; i < n; ++i)
      w[i] = 0.5 * (1.0 - std::cos(2.0 * kPi * static_cast<double>(i) / static_cast<double>(n)));
  }
  double wsum = 0.0;
  for (double v : w) wsum += v;
  std::vector<double> x(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) x[i] = (contact_force[i] - mean) * w[i];
  const std::vector<cplx> X = dft(x);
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
