// IEC 61260-1 base-10 bands, the IEC 61672-1 A-weighting and band mean squares by one DFT
// (see acoustics/bands.hpp).
#include "modalcpp/acoustics/bands.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numeric>
#include <sstream>
#include <vector>

#include "core/fft.hpp"
#include "modalcpp/core/validation.hpp"

namespace modalcpp::acoustics {

namespace {
int floor_div(int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

Bands make_bands(int n0, int n1, int step) {
  Bands b;
  b.fraction = step == 1 ? 3 : 1;
  std::vector<int> idx;
  for (int n = n0; n <= n1; ++n)
    if (n % step == 0) idx.push_back(n);
  const auto m = static_cast<Eigen::Index>(idx.size());
  b.index.resize(m);
  b.centre.resize(m);
  b.lower.resize(m);
  b.upper.resize(m);
  b.nominal.resize(m);
  const double half = std::pow(10.0, static_cast<double>(step) / 20.0);
  for (Eigen::Index k = 0; k < m; ++k) {
    const int n = idx[static_cast<std::size_t>(k)];
    b.index[k] = n;
    b.centre[k] = 1000.0 * std::pow(10.0, n / 10.0);
    b.lower[k] = b.centre[k] / half;
    b.upper[k] = b.centre[k] * half;
    b.nominal[k] = 1000.0 * nominal_third_octave(n);
  }
  return b;
}

std::pair<int, int> band_range(double f_min, double f_max) {
  check::positive("f_min_hz", f_min);
  check::positive("f_max_hz", f_max);
  if (f_max < f_min) {
    std::ostringstream s;
    s << "must be >= f_min_hz = " << f_min << " Hz, got " << f_max;
    check::fail("f_max_hz", s.str());
  }
  return {static_cast<int>(std::lround(10.0 * std::log10(f_min / 1000.0))),
          static_cast<int>(std::lround(10.0 * std::log10(f_max / 1000.0)))};
}
}  // namespace

double nominal_third_octave(int n) {
  static const double r10[10] = {1.0, 1.25, 1.6, 2.0, 2.5, 3.15, 4.0, 5.0, 6.3, 8.0};
  const int decade = floor_div(n, 10);
  const int j = n - 10 * decade;
  return r10[j] * std::pow(10.0, decade);
}

Bands third_octave_bands(double f_min, double f_max) {
  const auto [n0, n1] = band_range(f_min, f_max);
  return make_bands(n0, n1, 1);
}

Bands octave_bands(double f_min, double f_max) {
  const auto [n0, n1] = band_range(f_min, f_max);
  Bands b = make_bands(n0, n1, 3);
  if (b.size() == 0) check::fail("f_max_hz", "no octave band between f_min_hz and f_max_hz");
  return b;
}

Bands bands_from_centres(const Eigen::VectorXd& centres) {
  if (centres.size() == 0) check::fail("centres", "is empty: give at least one band centre");
  check::finite("centres", centres);
  std::vector<double> c(centres.data(), centres.data() + centres.size());
  for (double v : c)
    if (!(v > 0.0)) check::fail("centres", "must be positive");
  std::sort(c.begin(), c.end());
  for (std::size_t k = 1; k < c.size(); ++k)
    if (!(c[k] > c[k - 1])) check::fail("centres", "must be distinct (each a band centre)");
  Bands b;
  const auto m = static_cast<Eigen::Index>(c.size());
  b.index = Eigen::VectorXi::Constant(m, 0);
  b.centre = Eigen::Map<Eigen::VectorXd>(c.data(), m);
  b.nominal = b.centre;
  b.lower.resize(m);
  b.upper.resize(m);
  const double sixth = std::pow(2.0, 1.0 / 6.0);
  for (Eigen::Index k = 0; k < m; ++k) {
    b.lower[k] = k == 0 ? b.centre[k] / sixth : std::sqrt(b.centre[k - 1] * b.centre[k]);
    b.upper[k] = k + 1 == m ? b.centre[k] * sixth : std::sqrt(b.centre[k] * b.centre[k + 1]);
    b.index[k] = static_cast<int>(std::lround(10.0 * std::log10(b.centre[k] / 1000.0)));
  }
  return b;
}

Eigen::VectorXd a_weighting_db(const Eigen::VectorXd& f_hz) {
  check::finite("f_hz", f_hz);
  constexpr double f1 = 20.598997, f2 = 107.65265, f3 = 737.86223, f4 = 12194.217;
  Eigen::VectorXd out(f_hz.size());
  for (Eigen::Index i = 0; i < f_hz.size(); ++i) {
    const double f = f_hz[i];
    if (!(f > 0.0)) check::fail("f_hz", "must be positive");
    // R_A = f4^2 f^4 / ((f^2 + f1^2) sqrt(f^2 + f2^2) sqrt(f^2 + f3^2) (f^2 + f4^2)) as a
    // product of ratios in the log domain: f^2 and f^4 would overflow above 1e77 Hz
    // (inf / inf: NaN) and underflow below 1e-77 Hz.
    const double l1 = std::log10(f / std::hypot(f, f1)), l2 = std::log10(f / std::hypot(f, f2));
    const double l3 = std::log10(f / std::hypot(f, f3)), l4 = std::log10(f4 / std::hypot(f, f4));
    out[i] = 20.0 * (2.0 * l1 + l2 + l3 + 2.0 * l4) + 2.0;
  }
  return out;
}

Eigen::VectorXd band_sum(const Eigen::VectorXd& f_hz, const Eigen::VectorXd& power,
                         const Bands& bands) {
  check::size("power", power.size(), f_hz.size(), "one per frequency in f_hz");
  check::finite("f_hz", f_hz);
  check::finite("power", power);
  Eigen::VectorXd out = Eigen::VectorXd::Zero(bands.size());
  for (Eigen::Index i = 0; i < f_hz.size(); ++i) {
    if (power[i] < 0.0) check::fail("power", "must be >= 0 (a mean square per line)");
    for (Eigen::Index k = 0; k < bands.size(); ++k)
      if (f_hz[i] >= bands.lower[k] && f_hz[i] < bands.upper[k]) {
        out[k] += power[i];
        break;
      }
  }
  return out;
}

LineSpectrum line_spectrum(const Eigen::VectorXd& x, double fs) {
  check::positive("fs_hz", fs);
  check::finite("x", x);
  const Eigen::Index n = x.size();
  if (n < 2) check::fail("x", "needs at least 2 samples");
  const double mean = x.mean();
  std::vector<std::complex<double>> c(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) c[static_cast<std::size_t>(i)] = x[i] - mean;
  const auto X = detail::dft(std::move(c));
  const Eigen::Index lines = n / 2;
  LineSpectrum s;
  s.frequency.resize(lines);
  s.mean_square.resize(lines);
  const double nn = static_cast<double>(n) * static_cast<double>(n);
  for (Eigen::Index k = 1; k <= lines; ++k) {
    const double p = std::norm(X[static_cast<std::size_t>(k)]);
    const bool nyquist = (n % 2 == 0) && k == lines;
    s.frequency[k - 1] = static_cast<double>(k) * fs / static_cast<double>(n);
    s.mean_square[k - 1] = (nyquist ? 1.0 : 2.0) * p / nn;
  }
  return s;
}

Eigen::VectorXd band_mean_squares(const Eigen::VectorXd& x, double fs, const Bands& bands) {
  check::positive("fs_hz", fs);
  const Eigen::Index n = x.size();
  if (n < 2) check::fail("x", "needs at least 2 samples");
  const double df = fs / static_cast<double>(n), nyq = 0.5 * fs;
  for (Eigen::Index k = 0; k < bands.size(); ++k) {
    if (bands.upper[k] > nyq * (1.0 + 1e-12)) {
      std::ostringstream s;
      s << "the band of " << bands.nominal[k] << " Hz reaches " << bands.upper[k]
        << " Hz, beyond the Nyquist frequency fs / 2 = " << nyq
        << " Hz; sample faster or choose lower bands";
      check::fail("bands", s.str());
    }
    if (bands.lower[k] < df * (1.0 - 1e-12)) {
      std::ostringstream s;
      s << "the band of " << bands.nominal[k] << " Hz starts at " << bands.lower[k]
        << " Hz, below the record's resolution 1 / T = fs / N = " << df
        << " Hz (fewer than one period in the record); use a longer record or higher bands";
      check::fail("bands", s.str());
    }
  }
  const LineSpectrum s = line_spectrum(x, fs);
  return band_sum(s.frequency, s.mean_square, bands);
}

Eigen::VectorXd levels_db(const Eigen::VectorXd& mean_square, double reference) {
  check::positive("reference", reference);
  return (10.0 * (mean_square.array() / (reference * reference)).log10()).matrix();
}

}  // namespace modalcpp::acoustics
