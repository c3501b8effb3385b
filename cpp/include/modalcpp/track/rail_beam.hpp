#pragma once
// Point receptance of an infinite rail on a continuous two-layer support (rail on pads
// over a distributed sleeper mass on ballast), Euler-Bernoulli or Timoshenko beam.
#include <Eigen/Core>

namespace modalcpp {

enum class BeamTheory { euler_bernoulli, timoshenko };

/// A rail's section and material: E, G (Pa), density (kg/m^3), area (m^2), I (m^4), kappa, loss factor.
struct RailProperties {
  double youngs_modulus;     // Pa
  double shear_modulus;      // Pa
  double density;            // kg/m^3
  double area;               // m^2
  double second_moment;      // m^4
  double shear_coefficient;  // -
  double loss_factor;        // -
  /// UIC60 (60E1, EN 13674-1) steel rail: E 2.1e11, G 0.81e11, 7850, 7.69e-3, 3.055e-5,
  /// 0.4, 0.01 (values of the kind used in D.J. Thompson, Railway Noise and Vibration,
  /// Elsevier 2009, ch. 3).
  static RailProperties uic60();
  /// Mass per length (kg/m).
  double mass_per_length() const { return density * area; }
  /// InvalidArgument ("rail.<member>: ...") unless all are > 0 (loss_factor >= 0), finite.
  /// (The receptance functions take any such values, for limit studies; DiscreteSupportTrack
  /// checks the physical ranges of validity, see its constructor.)
  void validate() const;
};

/// Discrete support values (per rail seat) smeared over the sleeper spacing.
struct SupportProperties {
  double pad_stiffness;      // N/m per rail seat
  double pad_loss_factor;    // -
  double sleeper_mass;       // kg per rail seat (half sleeper)
  double ballast_stiffness;  // N/m per rail seat
  double ballast_loss_factor;// -
  double sleeper_spacing;    // m
  /// 350 MN/m, 0.25, 162 kg, 50 MN/m, 1.0, 0.6 m: typical values for ballasted track
  /// with medium pads of the kind used in ISVR studies (D.J. Thompson, Railway Noise and
  /// Vibration, Elsevier 2009, ch. 3; T.X. Wu, D.J. Thompson, J. Sound Vib. 267 (2003)
  /// 485-496), not the paper's own (not published).
  static SupportProperties medium_pads();
  /// InvalidArgument ("support.<member>: ...") unless stiffnesses, mass and spacing are > 0
  /// and loss factors >= 0, all finite. (DiscreteSupportTrack checks the ranges.)
  void validate() const;
};

/// Complex point receptance (m/N) at f_hz (Hz, > 0).
/// The support is continuous: the per-seat values divided by the sleeper spacing, pad and
/// ballast with hysteretic damping k (1 + i eta); the rail has complex moduli E (1 + i eta),
/// G (1 + i eta). Convention e^{+i w t} (receptance of a spring k: 1/k, of a mass: -1/(m w^2)).
///   Euler-Bernoulli: EI k^4 = m w^2 - s(w), alpha = -(1 + i) / (4 EI k^3), k the root of
///     arg in (-pi/2, 0] (waves e^{-i k |x|} and e^{-k |x|} both decay or radiate away).
///   Timoshenko (shear kappa G A, rotary inertia rho I, no rotational support stiffness):
///     wave exponents lambda (w ~ e^{lambda |x|}, Re lambda <= 0) from
///     kGA EI mu^2 + (kGA rho I w^2 + q EI) mu + q (rho I w^2 - kGA) = 0,  mu = lambda^2,
///     q = m w^2 - s(w); alpha = (lambda1 lambda2 - q / kGA) / (2 q (lambda1 + lambda2)).
Eigen::VectorXcd infinite_rail_receptance(const RailProperties& rail,
                                          const SupportProperties& support,
                                          const Eigen::VectorXd& f_hz,
                                          BeamTheory theory = BeamTheory::euler_bernoulli);

/// Added: the dynamic stiffness per unit length (N/m^2) of the continuous two-layer support
///   s(w) = k_p' (k_b' - m_s' w^2) / (k_p' + k_b' - m_s' w^2),
/// k_p' = pad_stiffness (1 + i eta_p) / spacing, k_b' likewise, m_s' = sleeper_mass / spacing.
Eigen::VectorXcd support_stiffness_per_length(const SupportProperties& support,
                                              const Eigen::VectorXd& f_hz);

/// Added: point receptance of an infinite rail on any continuous support, given its complex
/// stiffness per unit length at each frequency (N/m^2; zeros give the free infinite beam).
Eigen::VectorXcd infinite_beam_receptance(const RailProperties& rail,
                                          const Eigen::VectorXd& f_hz,
                                          const Eigen::VectorXcd& support_stiffness,
                                          BeamTheory theory = BeamTheory::euler_bernoulli);

}  // namespace modalcpp
