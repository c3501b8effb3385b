#pragma once
/// \file
/// The contact filter: the attenuation of short-wavelength roughness by its averaging over
/// the Hertz contact patch, for roughness fully correlated across the rail head.
#include <Eigen/Core>

#include "modalcpp/contact/hertz_patch.hpp"

namespace modalcpp::acoustics {

/// Which averaging of the roughness over the patch.
enum class ContactFilterModel {
  /// The area average over the elliptical patch of semi-axis a along the rail:
  /// H(k) = (1 / (pi a b)) int e^{i k x} dA = 2 J1(k a) / (k a), k = 2 pi / lambda.
  /// For a circular patch this is Remington's filter for roughness fully correlated
  /// across the contact (P. J. Remington, J. Acoust. Soc. Am. 81 (1987) 1805-1823); the
  /// ellipse gives the same function of a (each lateral strip is a shorter chord).
  remington,
  /// The linearised (small-roughness, quasi-static) response of the 2-D distributed
  /// point-reacting spring model of R. A. J. Ford and D. J. Thompson, "Simplified contact
  /// filters in wheel/rail noise prediction", J. Sound Vib. 293 (2006) 807-818: a line of
  /// independent springs along the centre line of the patch. With the contact length 2a
  /// fixed to first order (the spring force vanishes at the edges), the force responds to
  /// the mean of the roughness over the contact length:
  /// H(k) = sin(k a) / (k a). (Derived here from the model; the paper evaluates the model
  /// numerically, and finds it within 3 dB of a Boussinesq solution in one-third-octave
  /// bands.)
  ford_thompson,
};

/// |H(2 pi / lambda)|^2 in dB at the wavelengths (m, > 0) for the patch semi-axis a (m,
/// along the rail, > 0). A narrowband value: it has nulls.
Eigen::VectorXd contact_filter_narrowband_db(const Eigen::VectorXd& wavelengths, double a,
                                             ContactFilterModel model);

/// The band value: 10 log10 of the mean of |H(k)|^2 over the wavenumbers of each
/// one-third-octave wavelength band (a roughness spectrum flat in wavenumber within the
/// band), for the bands of centre wavelengths `wavelengths` (m) with the edges of
/// bands_from_centres (geometric means, 2^(+-1/6) outside). 256-point Gauss-Legendre in k
/// per band.
Eigen::VectorXd contact_filter_band_db(const Eigen::VectorXd& wavelengths, double a,
                                       ContactFilterModel model);

}  // namespace modalcpp::acoustics
