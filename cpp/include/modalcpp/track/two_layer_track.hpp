#pragma once
// Rail mass on a pad over a sleeper mass on ballast, and its fit to a receptance
// (modalcpp/track/state_space.hpp has the conventions).
#include <Eigen/Core>
#include <string>

#include "modalcpp/track/equivalent_track.hpp"
#include "modalcpp/track/state_space.hpp"

namespace modalcpp {

/// Rail mass on a pad over a sleeper mass on ballast (the fourth-order equivalent track).
/// States [x_r, v_r, x_s, v_s] (m, m/s, positive down); f pushes the rail down:
///   m_r x_r'' = f - k_p (x_r - x_s) - c_p (v_r - v_s)
///   m_s x_s'' = k_p (x_r - x_s) + c_p (v_r - v_s) - k_b x_s - c_b v_s.
/// Ranges of validity (core/ranges.hpp; checked on construction, in state_space() and in
/// equivalent()): rail_mass and sleeper_mass in [1, 1e5] kg, pad_stiffness and
/// ballast_stiffness in [1e5, 1e12] N/m, pad_damping and ballast_damping in [0, 1e8] N s/m.
/// fit() raises InvalidArgument naming receptance when its best fit leaves them. The rational form (equivalent()) is
///   a = [k_p k_b, c_p k_b + c_b k_p, m_r (k_p + k_b) + m_s k_p + c_p c_b,
///        m_r (c_p + c_b) + m_s c_p, m_r m_s],  b = [k_p + k_b, c_p + c_b, m_s].
class TwoLayerTrack : public Track {
 public:
  /// Rail mass (kg) on a pad (N/m, N s/m) over a sleeper mass (kg) on ballast (N/m, N s/m).
  TwoLayerTrack(double rail_mass, double pad_stiffness, double pad_damping,
                double sleeper_mass, double ballast_stiffness, double ballast_damping);
  /// Its state-space realisation.
  TrackStateSpace state_space() const override;
  /// A one-line description.
  std::string describe() const override;
  /// The same model as the rational form (coefficients expanded from the two-mass
  /// equations of motion, two_layer_track.cpp).
  EquivalentTrack equivalent() const;

  /// Default: the least-squares fit of this model to an infinite UIC60 rail on a
  /// continuous two-layer support with medium pads (rail_beam.hpp), 20-2000 Hz.
  /// Stored constants (not refitted per call): m_r 37.73 kg, k_p 5.938e8 N/m,
  /// c_p 8.709e4 N s/m, m_s 360.1 kg, k_b 1.503e8 N/m, c_b 2.404e5 N s/m;
  /// 1.54 dB rms, 4.79 dB worst, 0.276 rad rms phase error (see two_layer_fit.cpp).
  static TwoLayerTrack uic60_medium();
  // Least squares on log magnitude and phase of `receptance` (m/N) at f_hz (Hz):
  // residuals ln|H_fit/H| and arg(H_fit/H) (wrapped, rad), equal weights, over the six
  // parameters in log space (so they stay positive), by Levenberg-Marquardt with the
  // analytic Jacobian. Without a guess, nine starts derived from the target (static
  // stiffness from the lowest frequency, rail mass from the mass-like asymptote at the
  // highest, sleeper mass and pad stiffness from the magnitude peaks, three pad/ballast
  // splits x three damping ratios) and the best result is kept. At least 6 frequencies,
  // all > 0; receptance finite and non-zero; a guess must have all six values > 0.
  struct FitResult;
  /// Least-squares fit to a receptance (m/N) at f_hz (Hz) on log magnitude and phase.
  static FitResult fit(const Eigen::VectorXd& f_hz, const Eigen::VectorXcd& receptance);
  /// The fit from an initial guess.
  static FitResult fit(const Eigen::VectorXd& f_hz, const Eigen::VectorXcd& receptance,
                       const TwoLayerTrack& initial_guess);

  double rail_mass, pad_stiffness, pad_damping;              // kg, N/m, N s/m
  double sleeper_mass, ballast_stiffness, ballast_damping;   // kg, N/m, N s/m
};

/// A fit: the track and its errors (dB, rad).
struct TwoLayerTrack::FitResult {
  TwoLayerTrack track;
  double rms_error_db;    // rms of 20 log10(|fit| / |target|) over the band
  double max_error_db;    // worst |20 log10(|fit| / |target|)|
  double rms_phase_error; // rad
  int iterations;         // LM iterations of the start that gave the result
};

}  // namespace modalcpp
