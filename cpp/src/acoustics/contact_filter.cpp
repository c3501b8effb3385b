// Contact filters (see contact_filter.hpp).
#include "modalcpp/acoustics/contact_filter.hpp"

#include <cmath>
#include <vector>

#include "modalcpp/acoustics/bands.hpp"
#include "modalcpp/core/constants.hpp"
#include "modalcpp/core/validation.hpp"

namespace modalcpp::acoustics {

namespace {
double gain2(double ka, ContactFilterModel model) {
  if (ka < 1e-8) return 1.0;
  const double h = model == ContactFilterModel::remington ? 2.0 * std::cyl_bessel_j(1.0, ka) / ka
                                                          : std::sin(ka) / ka;
  return h * h;
}

// Gauss-Legendre nodes and weights on [-1, 1] (Newton on P_n).
void gauss_legendre(int n, std::vector<double>& x, std::vector<double>& w) {
  x.resize(static_cast<std::size_t>(n));
  w.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    double z = std::cos(kPi * (i + 0.75) / (n + 0.5)), pp = 0.0;
    for (int it = 0; it < 100; ++it) {
      double p1 = 1.0, p2 = 0.0;
      for (int j = 1; j <= n; ++j) {
        const double p3 = p2;
        p2 = p1;
        p1 = ((2.0 * j - 1.0) * z * p2 - (j - 1.0) * p3) / j;
      }
      pp = n * (z * p1 - p2) / (z * z - 1.0);
      const double dz = p1 / pp;
      z -= dz;
      if (std::abs(dz) < 1e-15) break;
    }
    x[static_cast<std::size_t>(i)] = z;
    w[static_cast<std::size_t>(i)] = 2.0 / ((1.0 - z * z) * pp * pp);
  }
}

void check_args(const Eigen::VectorXd& wavelengths, double a) {
  check::positive("a", a);
  check::finite("wavelengths", wavelengths);
  for (Eigen::Index i = 0; i < wavelengths.size(); ++i)
    if (!(wavelengths[i] > 0.0)) check::fail("wavelengths", "must be positive (m)");
}
}  // namespace

Eigen::VectorXd contact_filter_narrowband_db(const Eigen::VectorXd& wavelengths, double a,
                                             ContactFilterModel model) {
  check_args(wavelengths, a);
  Eigen::VectorXd out(wavelengths.size());
  for (Eigen::Index i = 0; i < wavelengths.size(); ++i)
    out[i] = 10.0 * std::log10(gain2(kTwoPi / wavelengths[i] * a, model));
  return out;
}

Eigen::VectorXd contact_filter_band_db(const Eigen::VectorXd& wavelengths, double a,
                                       ContactFilterModel model) {
  check_args(wavelengths, a);
  const Bands b = bands_from_centres((1.0 / wavelengths.array()).matrix());  // wavenumber 1/m
  std::vector<double> gx, gw;
  gauss_legendre(256, gx, gw);
  Eigen::VectorXd out(wavelengths.size());
  for (Eigen::Index i = 0; i < wavelengths.size(); ++i) {
    // band of this wavelength (bands are sorted by wavenumber)
    const double kc = 1.0 / wavelengths[i];
    Eigen::Index j = 0;
    for (; j < b.size(); ++j)
      if (std::abs(b.centre[j] - kc) <= 1e-12 * kc) break;
    const double lo = b.lower[j], hi = b.upper[j];
    double sum = 0.0;
    for (std::size_t q = 0; q < gx.size(); ++q) {
      const double nu = 0.5 * (lo + hi) + 0.5 * (hi - lo) * gx[q];  // 1/m
      sum += 0.5 * gw[q] * gain2(kTwoPi * nu * a, model);
    }
    out[i] = 10.0 * std::log10(sum);
  }
  return out;
}

}  // namespace modalcpp::acoustics
