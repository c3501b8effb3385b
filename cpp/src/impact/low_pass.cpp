// ImpactResult::low_pass_force / low_pass_peak: zero-phase (forward-backward) 2nd-order
// Butterworth low-pass of the contact force, with scipy.signal.filtfilt's default edges.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "impact/uniform_grid.hpp"
#include "modalcpp/core/validation.hpp"
#include "modalcpp/impact/impact_result.hpp"
#include "modalcpp/core/constants.hpp"

namespace modalcpp {

namespace {
constexpr Eigen::Index kPad = 9;  // filtfilt's default 3 * max(len(a), len(b))

// y = b0 x + z0, z0 <- b1 x - a1 y + z1, z1 <- b2 x - a2 y (direct form II transposed).
struct Biquad {
  double b0, b1, b2, a1, a2;
  // The steady state for a constant input 1 (scipy.signal.lfilter_zi).
  void steady_state(double& z0, double& z1) const {
    const double c0 = b1 - a1 * b0, c1 = b2 - a2 * b0;
    z0 = (c0 + c1) / (1.0 + a1 + a2);
    z1 = c1 - a2 * z0;
  }
  // Filters x in place, from the steady state scaled by x's first sample.
  void run(std::vector<double>& x) const {
    double z0, z1;
    steady_state(z0, z1);
    z0 *= x.front();
    z1 *= x.front();
    for (double& v : x) {
      const double in = v;
      const double y = b0 * in + z0;
      z0 = b1 * in - a1 * y + z1;
      z1 = b2 * in - a2 * y;
      v = y;
    }
  }
};

// 2nd-order Butterworth low-pass by the bilinear transform, cut-off prewarped:
// K = tan(pi fc dt), H(z) = K^2 (1 + z^-1)^2 / ((1 + sqrt2 K + K^2) + 2 (K^2 - 1) z^-1 +
// (1 - sqrt2 K + K^2) z^-2).
Biquad butterworth2(double cutoff_hz, double dt) {
  const double k = std::tan(kPi * cutoff_hz * dt);
  const double k2 = k * k, r2 = std::sqrt(2.0);
  const double norm = 1.0 / (1.0 + r2 * k + k2);
  const double b0 = k2 * norm;
  return {b0, 2.0 * b0, b0, 2.0 * (k2 - 1.0) * norm, (1.0 - r2 * k + k2) * norm};
}

}  // namespace

Eigen::VectorXd ImpactResult::low_pass_force(double cutoff_hz) const {
  const Eigen::Index n = time.size();
  if (n <= kPad) {
    std::ostringstream s;
    s << "needs at least " << kPad + 1 << " samples for the low-pass filter, got " << n;
    check::fail("time", s.str());
  }
  check::size("contact_force", contact_force.size(), n, "one per time sample");
  check::finite("contact_force", contact_force);
  const double dt = detail::uniform_step(time, "the low-pass filter");
  check::positive("cutoff_hz", cutoff_hz);
  const double nyquist = 0.5 / dt;
  if (!(cutoff_hz < nyquist)) {
    std::ostringstream s;
    s << "must be below the Nyquist frequency 1 / (2 dt) = " << nyquist << " Hz, got "
      << cutoff_hz << " Hz";
    check::fail("cutoff_hz", s.str());
  }
  const Biquad f = butterworth2(cutoff_hz, dt);

  // Odd extension: 2 x_0 - x_{kPad..1}, x, 2 x_{n-1} - x_{n-2..n-1-kPad}.
  std::vector<double> x(static_cast<std::size_t>(n + 2 * kPad));
  const double first = contact_force[0], last = contact_force[n - 1];
  for (Eigen::Index i = 0; i < kPad; ++i) {
    x[static_cast<std::size_t>(i)] = 2.0 * first - contact_force[kPad - i];
    x[static_cast<std::size_t>(kPad + n + i)] = 2.0 * last - contact_force[n - 2 - i];
  }
  for (Eigen::Index i = 0; i < n; ++i) x[static_cast<std::size_t>(kPad + i)] = contact_force[i];

  f.run(x);
  std::reverse(x.begin(), x.end());
  f.run(x);
  std::reverse(x.begin(), x.end());
  return Eigen::Map<const Eigen::VectorXd>(x.data() + kPad, n);
}

double ImpactResult::low_pass_peak(double cutoff_hz) const {
  return low_pass_force(cutoff_hz).maxCoeff();
}

}  // namespace modalcpp
