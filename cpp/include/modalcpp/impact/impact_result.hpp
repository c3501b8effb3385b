#pragma once
// What a wheel/rail impact simulation returns. Units: s, N, m.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "modalcpp/integrate/solver_stats.hpp"

namespace modalcpp {


enum class SpectrumWindow { none, hann };

/// A single-sided amplitude spectrum: frequency (Hz) and amplitude (N).
struct Spectrum {
  Eigen::VectorXd frequency;  // Hz, 0 .. Nyquist
  Eigen::VectorXd amplitude;  // N: single-sided amplitude spectrum of the force
};

/// Time histories of one run of one wheel (s, N, m; displacements positive down).
struct ImpactResult {
  Eigen::VectorXd time;                 // s
  Eigen::VectorXd contact_force;        // N (>= 0)
  Eigen::VectorXd wheel_displacement;   // m, contact point, positive down
  Eigen::VectorXd rail_displacement;    // m, contact point, positive down
  Eigen::VectorXd excitation;           // m, r at the wheel position at each time
  Eigen::Array<bool, Eigen::Dynamic, 1> in_contact;
  // Largest contact force and its time. RK4: the largest recorded sample refined by the
  // parabola through it and its two neighbours (when it is an interior, strict local
  // maximum in contact). CVODE: the largest of the recorded samples and of the force at
  // the located extrema of delta (roots of d delta/dt, exact to CVODE's accuracy).
  double peak_force = 0.0;              // N
  double peak_time = 0.0;               // s
  // [t_loss, t_regain] (s) of each contact loss; t_regain = end time if not regained
  // (t_loss = 0 if the run starts out of contact). RK4: sign changes of delta between
  // consecutive steps located by linear interpolation; CVODE: roots of delta.
  std::vector<std::pair<double, double>> contact_loss_intervals;
  SolverStats stats;
  // Estimated error of this run: max over the output grid of |F - F_true| divided by
  // peak_force. Set only by runs to an accuracy target
  // (modalcpp::accuracy::simulate_to_accuracy, accuracy/target.hpp); empty otherwise.
  std::optional<double> error_estimate;

  /// Amplitude spectrum of the force (requires a uniform time grid: use output_dt).
  /// The mean (static load) is removed before windowing. Single-sided amplitude: a
  /// sinusoid of amplitude A at a bin frequency k / (N dt) gives A at that bin. Hann is
  /// the periodic (DFT-even) window, amplitude-corrected (divided by its mean). Sizes
  /// N/2 + 1, frequencies k / (N dt). Any length N >= 2 (radix-2 or Bluestein FFT).
  Spectrum spectrum(SpectrumWindow window = SpectrumWindow::hann) const;

  /// The contact force low-passed at cutoff_hz (Hz) without phase shift (N, one value per
  /// time sample): a 2nd-order Butterworth low-pass (bilinear transform with the cut-off
  /// prewarped, so |H(cutoff_hz)| = 1/sqrt(2)) run forward and then backward, which makes
  /// the zero-phase filter of gain |H|^2 (-6 dB at the cut-off, 4th-order roll-off).
  /// Edges as in scipy.signal.filtfilt(b, a, x) with its defaults: the force is extended
  /// by 9 samples at each end by odd reflection about its end values, and each pass starts
  /// from the filter's steady state for the first sample it sees (lfilter_zi), so a
  /// constant force passes unchanged. Requires a uniform time grid (simulate with
  /// output_dt), at least 10 samples and 0 < cutoff_hz < the Nyquist frequency
  /// 1 / (2 dt); InvalidArgument naming time or cutoff_hz otherwise.
  Eigen::VectorXd low_pass_force(double cutoff_hz) const;
  /// The largest value of low_pass_force(cutoff_hz) (N): with cutoff_hz = 100 a P2-type
  /// force, the low-frequency peak that loads the track below the rail.
  double low_pass_peak(double cutoff_hz) const;
};

}  // namespace modalcpp
