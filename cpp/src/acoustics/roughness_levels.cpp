// Roughness levels in one-third-octave wavelength bands (see roughness_levels.hpp).
#include "modalcpp/acoustics/roughness_levels.hpp"

#include <cmath>
#include <algorithm>
#include <sstream>
#include <vector>

#include "modalcpp/acoustics/bands.hpp"
#include "modalcpp/core/validation.hpp"

namespace modalcpp::acoustics {

double uniform_step(const Eigen::VectorXd& x, const char* name, Eigen::Index min_size,
                    double rtol) {
  check::increasing(name, x, min_size);
  const Eigen::Index n = x.size();
  const double step = (x[n - 1] - x[0]) / static_cast<double>(n - 1);
  for (Eigen::Index i = 1; i < n; ++i) {
    const double d = x[i] - x[i - 1];
    if (std::abs(d - step) > rtol * step) {
      std::ostringstream s;
      s << "must be a uniform grid (a spectrum needs equal steps): step " << i << " is " << d
        << " against the mean step " << step << " (relative difference "
        << std::abs(d - step) / step << " > " << rtol
        << "); resample, or simulate with output_dt for a uniform time grid";
      check::fail(name, s.str());
    }
  }
  return step;
}

RoughnessSpectrum roughness_levels(const Eigen::VectorXd& x, const Eigen::VectorXd& z,
                                   const Eigen::VectorXd& wavelengths) {
  const double dx = uniform_step(x, "x", 4);
  check::size("z", z.size(), x.size(), "one per position in x");
  check::finite("z", z);
  Eigen::Index n = z.size();
  if (z[n - 1] == z[0]) --n;  // the closing sample of a periodic profile
  const double length = static_cast<double>(n) * dx;
  const double k_min = 1.0 / length, k_max = 0.5 / dx;
  Bands bands;
  if (wavelengths.size() == 0) {
    Bands all = third_octave_bands(k_min, k_max);
    // keep the bands inside [1 / L, 1 / (2 dx)]
    std::vector<Eigen::Index> keep;
    for (Eigen::Index k = 0; k < all.size(); ++k)
      if (all.lower[k] >= k_min * (1.0 - 1e-12) && all.upper[k] <= k_max * (1.0 + 1e-12) &&
          all.upper[k] - all.lower[k] >= k_min)  // at least one line j / L in the band
        keep.push_back(k);
    if (keep.empty()) {
      std::ostringstream s;
      s << "no whole one-third-octave band fits between the record length L = " << length
        << " m and twice the step (2 dx = " << 2 * dx << " m)";
      check::fail("x", s.str());
    }
    const auto m = static_cast<Eigen::Index>(keep.size());
    bands.index.resize(m);
    bands.centre.resize(m);
    bands.lower.resize(m);
    bands.upper.resize(m);
    bands.nominal.resize(m);
    for (Eigen::Index j = 0; j < m; ++j) {
      const Eigen::Index k = keep[static_cast<std::size_t>(j)];
      bands.index[j] = all.index[k];
      bands.centre[j] = all.centre[k];
      bands.lower[j] = all.lower[k];
      bands.upper[j] = all.upper[k];
      // the wavelength label: band -n - 60 of the same series, in m
      bands.nominal[j] = 1000.0 * nominal_third_octave(-all.index[k] - 60);
    }
  } else {
    check::finite("wavelengths", wavelengths);
    for (Eigen::Index k = 0; k < wavelengths.size(); ++k)
      if (!(wavelengths[k] > 0.0)) check::fail("wavelengths", "must be positive (m)");
    bands = bands_from_centres((1.0 / wavelengths.array()).matrix());
    for (Eigen::Index k = 0; k < bands.size(); ++k) {
      if (bands.upper[k] > k_max * (1.0 + 1e-12)) {
        std::ostringstream s;
        s << "the band of " << 1.0 / bands.centre[k] << " m reaches the wavenumber "
          << bands.upper[k] << " 1/m, beyond the Nyquist wavenumber 1 / (2 dx) = " << k_max
          << " 1/m; sample the profile finer than dx = " << 0.5 / bands.upper[k] << " m";
        check::fail("wavelengths", s.str());
      }
      if (bands.lower[k] < k_min * (1.0 - 1e-12)) {
        std::ostringstream s;
        s << "the band of " << 1.0 / bands.centre[k] << " m holds wavelengths up to "
          << 1.0 / bands.lower[k] << " m, longer than the record (L = " << length
          << " m); use a longer profile or shorter wavelengths";
        check::fail("wavelengths", s.str());
      }
    }
    bands.nominal = (1.0 / wavelengths.array()).matrix();  // replaced below by wavelengths
    std::sort(bands.nominal.data(), bands.nominal.data() + bands.nominal.size());
    bands.nominal = (1.0 / bands.nominal.array()).matrix();
  }
  const Eigen::VectorXd ms = band_mean_squares(z.head(n), 1.0 / dx, bands);
  const Eigen::Index m = bands.size();
  RoughnessSpectrum out;
  out.wavelength.resize(m);
  out.nominal_wavelength.resize(m);
  out.shortest.resize(m);
  out.longest.resize(m);
  out.level_db.resize(m);
  for (Eigen::Index j = 0; j < m; ++j) {
    const Eigen::Index k = j;  // increasing wavenumber: longest wavelength first
    out.wavelength[j] = 1.0 / bands.centre[k];
    out.nominal_wavelength[j] = bands.nominal[k];
    out.shortest[j] = 1.0 / bands.upper[k];
    out.longest[j] = 1.0 / bands.lower[k];
    out.level_db[j] = 10.0 * std::log10(ms[k] / 1e-12);
  }
  return out;
}

}  // namespace modalcpp::acoustics
