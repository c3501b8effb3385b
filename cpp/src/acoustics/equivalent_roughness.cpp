// The equivalent roughness of an impact (see wheel_rail_noise.hpp).
#include <cmath>
#include <sstream>
#include <vector>

#include "acoustics/internal.hpp"
#include "modalcpp/acoustics/wheel_rail_noise.hpp"
#include "modalcpp/core/validation.hpp"

namespace modalcpp::acoustics {

LineSpectrum impact_force_lines(const ImpactModel& model, const ImpactResult& result,
                                const ImpactSpectrumOptions& options, double& dt,
                                double& record) {
  if (!result.contact_loss_intervals.empty() && !options.accept_loss_of_contact) {
    std::ostringstream s;
    s << "the wheel lost contact (" << result.contact_loss_intervals.size()
      << " interval(s), the first from t = " << result.contact_loss_intervals.front().first
      << " s to " << result.contact_loss_intervals.front().second
      << " s): the linear model (wheel + rail + linearised Hertz spring) does not hold "
         "there, so its equivalent roughness and noise would be wrong; pass "
         "accept_loss_of_contact=True to compute them anyway";
    check::fail("result", s.str());
  }
  check::finite("start_time", options.start_time);
  check::non_negative("per_length", options.per_length);
  const Eigen::VectorXd& t = result.time;
  Eigen::Index i0 = 0;
  while (i0 < t.size() && t[i0] < options.start_time - 1e-12) ++i0;
  if (t.size() - i0 < 8) {
    std::ostringstream s;
    s << "has " << t.size() - i0 << " samples after start_time = " << options.start_time
      << " s; at least 8 are needed";
    check::fail("result", s.str());
  }
  const Eigen::VectorXd ts = t.segment(i0, t.size() - i0);
  dt = uniform_step(ts, "result", 8);
  const Eigen::Index n = ts.size();
  record = static_cast<double>(n) * dt;
  const Eigen::VectorXd f = (result.contact_force.segment(i0, n).array() - model.load()).matrix();
  LineSpectrum s = line_spectrum(f, 1.0 / dt);
  // line_spectrum removes the mean; the mean of F - W only sits at 0 Hz, which no band holds
  if (options.per_length > 0.0)
    s.mean_square *= record / (options.per_length / model.speed());
  return s;
}

RoughnessSpectrum equivalent_roughness(const ImpactModel& model, const ImpactResult& result,
                                       const ImpactSpectrumOptions& options) {
  double dt = 0.0, record = 0.0;
  const LineSpectrum s = impact_force_lines(model, result, options, dt, record);
  const double v = model.speed();
  const LinearResponse lin = linear_response(model, s.frequency);
  // lines in wavenumber f / V, roughness mean square |Y_tot|^2 F_ms
  Eigen::VectorXd nu = s.frequency / v;
  Eigen::VectorXd ms = (lin.total.array().abs2() * s.mean_square.array()).matrix();
  const double k_min = 1.0 / (v * record), k_max = 0.5 / (dt * v);
  Bands all = third_octave_bands(k_min, k_max);
  std::vector<Eigen::Index> keep;
  for (Eigen::Index k = 0; k < all.size(); ++k)
    if (all.lower[k] >= k_min * (1.0 - 1e-12) && all.upper[k] <= k_max * (1.0 + 1e-12) &&
        all.upper[k] - all.lower[k] >= k_min)  // holds a line
      keep.push_back(k);
  if (keep.empty()) {
    std::ostringstream str;
    str << "no whole one-third-octave wavelength band fits the record (" << record
        << " s, step " << dt << " s at " << v << " m/s: wavelengths " << 2 * dt * v << " to "
        << v * record << " m); simulate longer";
    check::fail("result", str.str());
  }
  const Eigen::VectorXd band_ms = band_sum(nu, ms, all);
  RoughnessSpectrum out;
  const auto m = static_cast<Eigen::Index>(keep.size());
  out.wavelength.resize(m);
  out.nominal_wavelength.resize(m);
  out.shortest.resize(m);
  out.longest.resize(m);
  out.level_db.resize(m);
  for (Eigen::Index j = 0; j < m; ++j) {
    const Eigen::Index k = keep[static_cast<std::size_t>(j)];  // longest wavelength first
    out.wavelength[j] = 1.0 / all.centre[k];
    out.nominal_wavelength[j] = 1000.0 * nominal_third_octave(-all.index[k] - 60);
    out.shortest[j] = 1.0 / all.upper[k];
    out.longest[j] = 1.0 / all.lower[k];
    out.level_db[j] = 10.0 * std::log10(band_ms[k] / 1e-12);
  }
  return out;
}

}  // namespace modalcpp::acoustics
