// ImpactResult::spectrum (through core/fft.hpp) and the uniform-grid check.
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

}  // namespace detail

}  // namespace modalcpp
