// Sound power of rail and wheel from line spectra of the contact force (see
// wheel_rail_noise.hpp).
#include <cmath>
#include <sstream>
#include <vector>

#include "acoustics/internal.hpp"
#include "modalcpp/acoustics/wheel_rail_noise.hpp"
#include "modalcpp/core/constants.hpp"
#include "modalcpp/core/ranges.hpp"
#include "modalcpp/core/validation.hpp"
#include "modalcpp/track/decay_rate.hpp"

namespace modalcpp::acoustics {

namespace {
using cd = std::complex<double>;

double total_dba(const Eigen::VectorXd& w, const Bands& b) {
  const Eigen::VectorXd a = a_weighting_db(b.nominal);
  double sum = 0.0;
  for (Eigen::Index k = 0; k < w.size(); ++k) sum += w[k] * std::pow(10.0, a[k] / 10.0);
  return 10.0 * std::log10(sum / 1e-12);
}

// Band index of each line (-1 outside every band).
std::vector<Eigen::Index> band_of(const Eigen::VectorXd& f, const Bands& b) {
  std::vector<Eigen::Index> out(static_cast<std::size_t>(f.size()), -1);
  for (Eigen::Index i = 0; i < f.size(); ++i)
    for (Eigen::Index k = 0; k < b.size(); ++k)
      if (f[i] >= b.lower[k] && f[i] < b.upper[k]) {
        out[static_cast<std::size_t>(i)] = k;
        break;
      }
  return out;
}

// Lines (Hz) and force mean squares (N^2 per line) -> band sound powers.
SoundPower power_from_force_lines(const ImpactModel& model, const Eigen::VectorXd& f_all,
                                  const Eigen::VectorXd& force_ms_all, const Bands& bands,
                                  const RadiationOptions& rad) {
  // only the lines inside the bands radiate into them
  const std::vector<Eigen::Index> band_all = band_of(f_all, bands);
  std::vector<Eigen::Index> in;
  for (Eigen::Index i = 0; i < f_all.size(); ++i)
    if (band_all[static_cast<std::size_t>(i)] >= 0) in.push_back(i);
  Eigen::VectorXd f(static_cast<Eigen::Index>(in.size())), force_ms(f.size());
  std::vector<Eigen::Index> band(in.size());
  for (std::size_t j = 0; j < in.size(); ++j) {
    f[static_cast<Eigen::Index>(j)] = f_all[in[j]];
    force_ms[static_cast<Eigen::Index>(j)] = force_ms_all[in[j]];
    band[j] = band_all[static_cast<std::size_t>(in[j])];
  }
  check::in_range("rail_perimeter", rad.rail_perimeter, ranges::radiator_size);
  check::in_range("wheel_radius", rad.wheel_radius, ranges::wheel_radius);
  check::in_range("tyre_width", rad.tyre_width, ranges::radiator_size);
  check::in_range("air.density", rad.air.density, ranges::air_density);
  check::in_range("air.speed_of_sound", rad.air.speed_of_sound, ranges::speed_of_sound);
  const ModalWheel& wheel = model.wheel();
  const Eigen::Index nm = wheel.mode_count();
  const auto rigid = wheel.is_rigid();
  Eigen::VectorXi nd(nm);
  {
    Eigen::Index flex = 0;
    for (Eigen::Index m = 0; m < nm; ++m) {
      if (rigid[m]) {
        nd[m] = 1;
        continue;
      }
      if (rad.nodal_diameters.size() == 0) {
        nd[m] = static_cast<int>(flex + 2);
      } else {
        if (flex >= rad.nodal_diameters.size())
          check::fail("nodal_diameters", "needs one entry per flexible wheel mode");
        nd[m] = rad.nodal_diameters[flex];
        if (nd[m] < 0) check::fail("nodal_diameters", "must be >= 0");
      }
      ++flex;
    }
    if (rad.nodal_diameters.size() != 0 && flex != rad.nodal_diameters.size())
      check::fail("nodal_diameters", "needs exactly one entry per flexible wheel mode");
  }
  const bool band_tdr = rad.decay_rate_db_per_m.size() != 0;
  if (band_tdr) {
    check::size("decay_rate_db_per_m", rad.decay_rate_db_per_m.size(), bands.size(),
                "one per frequency band");
    for (Eigen::Index k = 0; k < bands.size(); ++k)
      if (!(rad.decay_rate_db_per_m[k] > 0.0))
        check::fail("decay_rate_db_per_m", "must be positive (dB/m)");
  }
  const LinearResponse lin = linear_response(model, f);
  const Eigen::VectorXd tdr =
      band_tdr ? Eigen::VectorXd() : continuous_rail_decay_rate(rad.rail, rad.support, f, rad.theory);
  const Eigen::VectorXd sig_r = rail_radiation_ratio(f, rad.rail_perimeter, rad.air);
  const double rc = rad.air.density * rad.air.speed_of_sound;
  const double s_wheel = kTwoPi * rad.wheel_radius * rad.tyre_width;
  const Eigen::VectorXd kr = (f * (kTwoPi * rad.wheel_radius / rad.air.speed_of_sound));
  Eigen::MatrixXd sig_w(f.size(), nm);
  for (Eigen::Index m = 0; m < nm; ++m)
    sig_w.col(m) = cylinder_radiation_efficiency(kr, nd[m]);
  SoundPower out;
  out.bands = bands;
  out.rail = Eigen::VectorXd::Zero(bands.size());
  out.wheel = Eigen::VectorXd::Zero(bands.size());
  Eigen::VectorXd fms = Eigen::VectorXd::Zero(bands.size()), vms = fms;
  for (Eigen::Index i = 0; i < f.size(); ++i) {
    const Eigen::Index k = band[static_cast<std::size_t>(i)];
    if (k < 0) continue;
    const double w = kTwoPi * f[i];
    const double v_r2 = std::norm(cd(0.0, w) * lin.rail[i]) * force_ms[i];
    const double dr = band_tdr ? rad.decay_rate_db_per_m[k] : tdr[i];
    out.rail[k] += rc * sig_r[i] * rad.rail_perimeter * v_r2 * (20.0 / std::log(10.0)) / dr;
    double ww = 0.0;
    for (Eigen::Index m = 0; m < nm; ++m)
      ww += sig_w(i, m) * 0.5 * std::norm(cd(0.0, w) * lin.wheel_modes(i, m)) * force_ms[i];
    out.wheel[k] += rc * s_wheel * ww;
    fms[k] += force_ms[i];
    vms[k] += v_r2;
  }
  out.rail_db = (10.0 * (out.rail.array() / 1e-12).log10()).matrix();
  out.wheel_db = (10.0 * (out.wheel.array() / 1e-12).log10()).matrix();
  out.total_db = (10.0 * ((out.rail + out.wheel).array() / 1e-12).log10()).matrix();
  out.force_db = (10.0 * fms.array().log10()).matrix();
  out.rail_velocity_db = (10.0 * (vms.array() / 1e-18).log10()).matrix();
  out.rail_total_dba = total_dba(out.rail, bands);
  out.wheel_total_dba = total_dba(out.wheel, bands);
  out.total_dba = total_dba(out.rail + out.wheel, bands);
  return out;
}
}  // namespace

SoundPower rolling_noise(const ImpactModel& model, const Eigen::VectorXd& wavelengths,
                         const Eigen::VectorXd& levels_db, const Bands& bands,
                         const RadiationOptions& radiation, const ContactFilterModel* filter,
                         double filter_a) {
  check::size("levels_db", levels_db.size(), wavelengths.size(), "one per wavelength");
  check::finite("levels_db", levels_db);
  check::finite("wavelengths", wavelengths);
  for (Eigen::Index i = 0; i < wavelengths.size(); ++i)
    if (!(wavelengths[i] > 0.0)) check::fail("wavelengths", "must be positive (m)");
  if (filter != nullptr) check::positive("filter_a", filter_a);
  if (bands.size() == 0) check::fail("bands", "is empty");
  // roughness bands in wavenumber: density flat within each band
  const Bands rb = bands_from_centres((1.0 / wavelengths.array()).matrix());
  Eigen::VectorXd density(rb.size());  // m^2 per (1/m)
  for (Eigen::Index k = 0; k < rb.size(); ++k) {
    Eigen::Index src = 0;  // the level of this band centre
    for (; src < wavelengths.size(); ++src)
      if (std::abs(1.0 / wavelengths[src] - rb.centre[k]) <= 1e-12 * rb.centre[k]) break;
    density[k] = 1e-12 * std::pow(10.0, levels_db[src] / 10.0) / (rb.upper[k] - rb.lower[k]);
  }
  const double v = model.speed();
  constexpr int kLines = 64;
  Eigen::VectorXd f(bands.size() * kLines), force_ms(bands.size() * kLines);
  for (Eigen::Index k = 0; k < bands.size(); ++k) {
    const double r = std::log(bands.upper[k] / bands.lower[k]) / kLines;
    for (int j = 0; j < kLines; ++j) {
      const double fa = bands.lower[k] * std::exp(r * j), fb = bands.lower[k] * std::exp(r * (j + 1));
      f[k * kLines + j] = std::sqrt(fa * fb);
      force_ms[k * kLines + j] = fb - fa;  // df, the density and |F/r|^2 below
    }
  }
  const LinearResponse lin = linear_response(model, f);
  for (Eigen::Index i = 0; i < f.size(); ++i) {
    const double nu = f[i] / v;
    double s = 0.0;
    for (Eigen::Index k = 0; k < rb.size(); ++k)
      if (nu >= rb.lower[k] && nu < rb.upper[k]) {
        s = density[k];
        break;
      }
    double h2 = 1.0;
    if (filter != nullptr) {
      Eigen::VectorXd lam(1);
      lam[0] = 1.0 / nu;
      h2 = std::pow(10.0, contact_filter_narrowband_db(lam, filter_a, *filter)[0] / 10.0);
    }
    force_ms[i] *= std::norm(lin.force[i]) * s / v * h2;
  }
  return power_from_force_lines(model, f, force_ms, bands, radiation);
}

SoundPower impact_noise(const ImpactModel& model, const ImpactResult& result, const Bands& bands,
                        const RadiationOptions& radiation, const ImpactSpectrumOptions& options) {
  double dt = 0.0, record = 0.0;
  const LineSpectrum s = impact_force_lines(model, result, options, dt, record);
  const double df = 1.0 / record, nyq = 0.5 / dt;
  for (Eigen::Index k = 0; k < bands.size(); ++k) {
    if (bands.upper[k] > nyq * (1.0 + 1e-12) || bands.lower[k] < df * (1.0 - 1e-12)) {
      std::ostringstream str;
      str << "the band of " << bands.nominal[k] << " Hz (" << bands.lower[k] << " to "
          << bands.upper[k] << " Hz) is outside the result's range [1 / T, 1 / (2 dt)] = ["
          << df << ", " << nyq << "] Hz; simulate longer or with a smaller output_dt, or "
          << "choose other bands";
      check::fail("bands", str.str());
    }
  }
  return power_from_force_lines(model, s.frequency, s.mean_square, bands, radiation);
}

}  // namespace modalcpp::acoustics
