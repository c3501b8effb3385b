#pragma once
/// \file
/// Fractional-octave bands (IEC 61260-1:2014, base 10), the A-weighting (IEC 61672-1:2013)
/// and band levels of sampled signals and of line spectra.
#include <Eigen/Core>

namespace modalcpp::acoustics {

/// A set of contiguous fractional-octave bands.
/// IEC 61260-1:2014, 5.2-5.4, base-10 system: the exact mid-band frequency of band n is
/// f_m = 1000 * 10^(n / 10) Hz for one-third octaves (10^(3 n / 10) for octaves), the
/// edges are f_m * 10^(-+1 / 20) (one-third) and f_m * 10^(-+3 / 20) (octave). The nominal
/// mid-band frequencies (Annex E) are labels only (1250 for 1258.9 Hz).
struct Bands {
  Eigen::VectorXi index;    ///< n of each band (0: the 1 kHz band)
  Eigen::VectorXd centre;   ///< exact mid-band frequencies (Hz; or 1/m for wavenumbers)
  Eigen::VectorXd lower;    ///< lower edges (same unit)
  Eigen::VectorXd upper;    ///< upper edges (same unit)
  Eigen::VectorXd nominal;  ///< nominal labels (same unit)
  int fraction = 3;         ///< 3: one-third octaves, 1: octaves
  /// The number of bands.
  Eigen::Index size() const { return centre.size(); }
};

/// The nominal label (IEC 61260-1 Annex E: 1, 1.25, 1.6, 2, 2.5, 3.15, 4, 5, 6.3, 8 times a
/// power of ten) of the one-third-octave band n, in units of 1000 (Hz for frequencies).
double nominal_third_octave(int n);

/// The one-third-octave bands whose nominal labels lie in [f_min_hz, f_max_hz] (Hz, 0 <
/// f_min_hz <= f_max_hz; a label is matched to its band by n = round(10 log10(f / 1000))).
/// InvalidArgument naming f_min_hz or f_max_hz otherwise.
Bands third_octave_bands(double f_min_hz, double f_max_hz);
/// The octave bands (n a multiple of 3 in one-third-octave numbering: 31.5, 63, 125, ...,
/// 16000 Hz) whose nominal labels lie in [f_min_hz, f_max_hz] (Hz).
Bands octave_bands(double f_min_hz, double f_max_hz);
/// Bands of a given set of band centres (any unit, > 0, distinct, any order; returned in
/// increasing order): the edges are the geometric means of neighbouring centres and
/// the outer edges 2^(+-1/6) times the outer centres. This is the rule of
/// roughness_profile (excitation/roughness.hpp), for bands given by their centres.
Bands bands_from_centres(const Eigen::VectorXd& centres);

/// The A-weighting A(f) in dB (IEC 61672-1:2013, 5.5 and Annex E, the closed form
/// A(f) = 20 log10(f4^2 f^4 / ((f^2 + f1^2) sqrt(f^2 + f2^2) sqrt(f^2 + f3^2) (f^2 + f4^2)))
/// - A1000, with f1 = 20.598997 Hz, f2 = 107.65265 Hz, f3 = 737.86223 Hz,
/// f4 = 12194.217 Hz and A1000 = -2.000 dB, the value that normalises A(1 kHz) to 0).
/// f_hz > 0 (InvalidArgument otherwise); evaluated in the log domain, finite for every
/// positive f.
Eigen::VectorXd a_weighting_db(const Eigen::VectorXd& f_hz);

/// Mean squares per band of a line spectrum: sum of `power` (e.g. mean square per
/// spectral line, unit^2) over the lines f_hz in [lower, upper) of each band.
/// f_hz and power of equal size, finite; power >= 0.
Eigen::VectorXd band_sum(const Eigen::VectorXd& f_hz, const Eigen::VectorXd& power,
                         const Bands& bands);

/// Band energies of a sampled signal x (uniform, sampling rate fs_hz, Hz; fs below) under the
/// rectangular window: the mean is removed, X_k = sum_n x_n e^{-2 pi i k n / N}, and the
/// line k (f_k = k fs / N, 0 < k <= N/2) carries the mean square 2 |X_k|^2 / N^2 (|X|^2 /
/// N^2 at k = N/2 for even N), so that the mean squares of all lines sum to the variance
/// of x (Parseval, exact to round-off). Returns the mean square per band (unit^2).
/// Each band must lie within [fs / N, fs / 2] (at least one period of its lower edge in
/// the record, upper edge at most Nyquist): InvalidArgument naming `bands` otherwise, with
/// the band and the limits. N >= 2, fs_hz > 0, x finite.
Eigen::VectorXd band_mean_squares(const Eigen::VectorXd& x, double fs_hz, const Bands& bands);

/// The line spectrum of band_mean_squares: frequencies k fs / N (Hz, k = 1 .. N/2) and
/// the mean square per line (unit^2), mean removed, rectangular window.
struct LineSpectrum {
  Eigen::VectorXd frequency;    ///< Hz
  Eigen::VectorXd mean_square;  ///< unit^2 per line
};
/// The one-sided mean-square line spectrum of samples x at the sampling rate fs_hz (Hz).
LineSpectrum line_spectrum(const Eigen::VectorXd& x, double fs_hz);

/// 10 log10(mean_square / reference^2) (dB re `reference`); -inf for a zero band.
Eigen::VectorXd levels_db(const Eigen::VectorXd& mean_square, double reference);

}  // namespace modalcpp::acoustics
