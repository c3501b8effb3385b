#pragma once
// Random rail roughness with a given one-third-octave band spectrum, for Monte Carlo
// studies. Feed the profile to Excitation::from_rail_profile, so that the wheel's contact
// geometry filters the short wavelengths.
#include <Eigen/Core>
#include <cstdint>

namespace modalcpp {

/// A random rail surface: positions x (m) and heights z (m, positive up).
struct RoughnessProfile {
  Eigen::VectorXd x;  // m, 0, dx, ..., length
  Eigen::VectorXd z;  // m, rail surface, positive up; periodic: z(length) = z(0)
};

/// A random rail surface over [0, length] (m) sampled every dx (m; length / dx must be a
/// whole number N, within 1e-9 relative) whose one-third-octave band spectrum is
/// levels_db (dB re 1 um: 20 log10 of the r.m.s. roughness in the band / 1e-6 m, as in
/// EN 15610 and ISO 3095) at the band centre wavelengths `wavelengths` (m, distinct, any
/// order).
///
/// Bands: band k holds the wavenumbers between the geometric means of its centre
/// wavenumber 1/lambda_k and its neighbours' (the outer bands extend 1/6 octave beyond
/// their centre), which for a one-third-octave series are the standard band edges
/// 2^(+-1/6) / lambda_k.
/// Generation: a random-phase sum. Every wavenumber j / length (j = 1 .. N/2 - 1) inside
/// band k carries a cosine of amplitude a_rms,k sqrt(2 / m_k) (m_k such wavenumbers in the
/// band, a_rms,k = 1e-6 10^(L_k / 20) m) and a phase uniform in [0, 2 pi) drawn from a
/// std::mt19937_64 seeded with `seed` (bits to phase without std:: distributions, so the
/// same seed gives the same profile with every standard library). The band's r.m.s. over
/// the length is then exactly a_rms,k. A band too narrow to hold a wavenumber j / length
/// (fewer than about 4 wavelengths in the length) gets one cosine at its centre instead,
/// of r.m.s. a_rms,k (not periodic over the length). The on-grid components are summed
/// by one DFT of size N (radix-2 or Bluestein): O(N log N).
/// InvalidArgument naming wavelengths, levels_db, length, dx when: sizes differ, a value
/// is not finite, wavelengths are not positive and distinct, length or dx not positive,
/// length / dx not whole or below 2, or a band reaches beyond the Nyquist wavenumber
/// 1 / (2 dx).
RoughnessProfile roughness_profile(const Eigen::VectorXd& wavelengths,
                                   const Eigen::VectorXd& levels_db, double length, double dx,
                                   std::uint64_t seed);

}  // namespace modalcpp
