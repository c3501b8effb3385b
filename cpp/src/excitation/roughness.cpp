// roughness_profile: a random-phase sum per one-third-octave band (see roughness.hpp),
// summed by one DFT of the profile's length.
#include "modalcpp/excitation/roughness.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numeric>
#include <random>
#include <sstream>
#include <utility>
#include <vector>

#include "core/fft.hpp"
#include "modalcpp/core/validation.hpp"
#include "modalcpp/core/constants.hpp"

namespace modalcpp {

namespace {
// Adds a cos(2 pi f x + phase) at x = i dx, i = 0 .. n-1, by a rotating phasor (plain
// doubles: std::complex's multiply checks for infinities), re-anchored every 1024
// samples to keep the recurrence error at round-off.
void add_cosine(Eigen::VectorXd& z, double a, double f, double phase, double dx) {
  const Eigen::Index n = z.size();
  const double w = kTwoPi * f * dx, cw = std::cos(w), sw = std::sin(w);
  double* out = z.data();
  for (Eigen::Index i0 = 0; i0 < n; i0 += 1024) {
    const double angle = w * static_cast<double>(i0) + phase;
    double re = a * std::cos(angle), im = a * std::sin(angle);
    const Eigen::Index i1 = std::min<Eigen::Index>(n, i0 + 1024);
    for (Eigen::Index i = i0; i < i1; ++i) {
      out[i] += re;
      const double next = re * cw - im * sw;
      im = re * sw + im * cw;
      re = next;
    }
  }
}

}  // namespace

RoughnessProfile roughness_profile(const Eigen::VectorXd& wavelengths,
                                   const Eigen::VectorXd& levels_db, double length, double dx,
                                   std::uint64_t seed) {
  const Eigen::Index nb = wavelengths.size();
  if (nb == 0) check::fail("wavelengths", "is empty: give at least one band centre");
  check::size("levels_db", levels_db.size(), nb, "one per band in wavelengths");
  check::finite("wavelengths", wavelengths);
  check::finite("levels_db", levels_db);
  check::positive("length", length);
  check::positive("dx", dx);
  const double q = length / dx;
  const double nr = std::round(q);
  if (nr < 2.0 || std::abs(q - nr) > 1e-9 * q) {
    std::ostringstream s;
    s << "must divide length into a whole number (>= 2) of steps: length / dx = " << q;
    check::fail("dx", s.str());
  }
  const auto n = static_cast<Eigen::Index>(nr);  // steps; samples 0 .. n

  // Bands by increasing centre wavenumber, edges at the geometric means.
  std::vector<Eigen::Index> order(static_cast<std::size_t>(nb));
  std::iota(order.begin(), order.end(), Eigen::Index{0});
  for (Eigen::Index k = 0; k < nb; ++k)
    if (!(wavelengths[k] > 0.0)) check::fail("wavelengths", "must be positive");
  std::sort(order.begin(), order.end(),
            [&](Eigen::Index a, Eigen::Index b) { return wavelengths[a] > wavelengths[b]; });
  std::vector<double> centre(static_cast<std::size_t>(nb)), lo(centre.size()), hi(centre.size());
  const double sixth = std::pow(2.0, 1.0 / 6.0);
  for (std::size_t b = 0; b < centre.size(); ++b) centre[b] = 1.0 / wavelengths[order[b]];
  for (std::size_t b = 0; b < centre.size(); ++b) {
    if (b > 0 && !(centre[b] > centre[b - 1]))
      check::fail("wavelengths", "must be distinct (each a band centre)");
    lo[b] = b == 0 ? centre[b] / sixth : std::sqrt(centre[b - 1] * centre[b]);
    hi[b] = b + 1 == centre.size() ? centre[b] * sixth : std::sqrt(centre[b] * centre[b + 1]);
  }
  const double nyquist = 0.5 / dx;
  if (!(hi.back() < nyquist)) {
    std::ostringstream s;
    s << "the band of " << 1.0 / centre.back() << " m reaches " << hi.back()
      << " 1/m, beyond the Nyquist wavenumber 1 / (2 dx) = " << nyquist
      << " 1/m; use dx < " << 0.5 / hi.back() << " m";
    check::fail("wavelengths", s.str());
  }

  std::mt19937_64 rng(seed);
  auto phase = [&rng]() { return kTwoPi * static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  RoughnessProfile out;
  out.x = Eigen::VectorXd::LinSpaced(n + 1, 0.0, length);
  out.z = Eigen::VectorXd::Zero(n + 1);
  // The on-grid components a_j e^{i phi_j} at wavenumbers j / length: z_i = Re sum_j
  // a_j e^{i (2 pi j i / n + phi_j)} = Re DFT(conj(C))_i, one DFT of size n.
  std::vector<std::complex<double>> c(static_cast<std::size_t>(n), 0.0);
  const double df = 1.0 / length;
  for (std::size_t b = 0; b < centre.size(); ++b) {
    const double rms = 1e-6 * std::pow(10.0, levels_db[order[b]] / 20.0);
    // j / length in [lo, hi), j = 1 .. n/2 - 1 (below Nyquist)
    const auto j0 = std::max<Eigen::Index>(1, static_cast<Eigen::Index>(std::ceil(lo[b] / df)));
    Eigen::Index j1 = static_cast<Eigen::Index>(std::ceil(hi[b] / df));  // exclusive
    j1 = std::min<Eigen::Index>(j1, (n + 1) / 2);
    if (j1 > j0) {
      const double a = rms * std::sqrt(2.0 / static_cast<double>(j1 - j0));
      for (Eigen::Index j = j0; j < j1; ++j)
        c[static_cast<std::size_t>(j)] = std::polar(a, -phase());
    } else {
      add_cosine(out.z, rms * std::sqrt(2.0), centre[b], phase(), dx);
    }
  }
  const std::vector<std::complex<double>> zc = detail::dft(std::move(c));
  for (Eigen::Index i = 0; i < n; ++i) out.z[i] += zc[static_cast<std::size_t>(i)].real();
  out.z[n] += zc[0].real();  // periodic
  return out;
}

}  // namespace modalcpp
