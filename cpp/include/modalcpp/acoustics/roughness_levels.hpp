#pragma once
/// \file
/// Roughness levels in one-third-octave wavelength bands (EN 15610:2009, 3.6 and 8: the
/// band r.m.s. roughness as a level in dB re 1 um), the convention of roughness_profile.
#include <Eigen/Core>

namespace modalcpp::acoustics {

/// A roughness (or equivalent-roughness) spectrum in wavelength bands, ordered from the
/// longest wavelength to the shortest.
struct RoughnessSpectrum {
  Eigen::VectorXd wavelength;          ///< band centres (m): 1 / centre wavenumber
  Eigen::VectorXd nominal_wavelength;  ///< nominal labels (m), e.g. 0.08 for 79.4 mm
  Eigen::VectorXd shortest;            ///< shortest wavelength of each band (m)
  Eigen::VectorXd longest;             ///< longest wavelength of each band (m)
  Eigen::VectorXd level_db;            ///< dB re 1 um (20 log10 of the band r.m.s. / 1e-6 m)
};

/// Band levels of a sampled profile z(x) (x uniform within 1e-9 relative, m; z in m,
/// positive up or down alike). The record is the N samples with spacing dx, length
/// L = N dx, taken as one period (rectangular window): the mean is removed and the line
/// at wavenumber j / L carries the mean square 2 |Z_j|^2 / N^2 (band_mean_squares), so
/// that a profile from roughness_profile returns its levels exactly. A last sample equal
/// to the first (the closing sample roughness_profile writes at x = L) is dropped.
/// Bands: by default every IEC 61260-1 one-third-octave wavenumber band (centres
/// 10^(n/10) 1/m, edges 10^(+-1/20) times) that lies inside [1 / L, 1 / (2 dx)] and is at
/// least 1 / L wide (so it holds a line j / L); or the
/// bands of the given centre wavelengths (m), with roughness_profile's edges (geometric
/// means of neighbouring centre wavenumbers, 2^(+-1/6) outside), which must lie inside
/// the same range. InvalidArgument naming x (not uniform, fewer than 4 samples), z (size,
/// non-finite) or wavelengths (a band beyond the Nyquist wavenumber or longer than the
/// record).
RoughnessSpectrum roughness_levels(const Eigen::VectorXd& x, const Eigen::VectorXd& z,
                                   const Eigen::VectorXd& wavelengths = Eigen::VectorXd());

/// The uniform spacing of x (m or s), or InvalidArgument naming `name` when x is not
/// uniform within rtol (relative to the mean step) or has fewer than `min_size` samples.
double uniform_step(const Eigen::VectorXd& x, const char* name, Eigen::Index min_size = 2,
                    double rtol = 1e-6);

}  // namespace modalcpp::acoustics
