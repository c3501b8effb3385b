#pragma once
// Track models seen from the contact point, all as linear state-space systems
//   s' = A s + B f,   x_r = C s,
// with f the contact force pushing the rail DOWN (N) and x_r the rail displacement at
// the contact point (m, positive down). The receptance is C (i w I - A)^-1 B.
#include <Eigen/Core>
#include <string>

namespace modalcpp {

struct TrackStateSpace {
  Eigen::MatrixXd A;
  Eigen::VectorXd B;
  Eigen::RowVectorXd C;
  Eigen::Index size() const { return A.rows(); }
};

class ModalTrack;

class Track {
 public:
  virtual ~Track() = default;
  virtual TrackStateSpace state_space() const = 0;
  virtual std::string describe() const = 0;
  // Non-null for a track whose contact point moves across its mode shapes (ModalTrack);
  // ImpactModel then moves the contact point with the wheel instead of using the
  // time-invariant state_space().
  virtual const ModalTrack* as_modal() const { return nullptr; }

  // Complex point receptance (m/N) at frequencies f_hz (Hz, >= 0), by a complex LU of
  // (i w I - A) per frequency. Convention e^{+i w t}: a spring k gives 1/k. At 0 Hz a
  // track without static stiffness (singular A) gives a non-finite value.
  Eigen::VectorXcd receptance(const Eigen::VectorXd& f_hz) const;
  // Static compliance x_r / f (m/N) = -C A^-1 B. SolverError if A is singular (a track
  // without static stiffness, e.g. an EquivalentTrack with a0 = 0).
  double static_compliance() const;
  // Equilibrium state under a constant force `load` (N): s0 = -A^-1 B load.
  Eigen::VectorXd static_state(double load) const;
};

// One mass on a spring and a viscous damper to ground. States [x, v].
// mass, stiffness > 0, damping >= 0 (checked on construction and in state_space(), since
// the members are public).
class LumpedTrack : public Track {
 public:
  LumpedTrack(double mass, double stiffness, double damping);
  TrackStateSpace state_space() const override;
  std::string describe() const override;
  double mass, stiffness, damping;  // kg, N/m, N s/m
};

// The general rational receptance of the paper's fourth-order equivalent track:
//   sum_k a_k x^(k) = sum_k b_k f^(k),  deg b < deg a,  a_top != 0,
// realised as a balanced (well-scaled) state-space system.
// a = [a0 .. an] (n >= 1, a_n != 0), b = [b0 .. bm]; the degree of b is that of its last
// non-zero entry and must be < n (b not all zero). Realisation: frequency scaling
// s = w0 p with w0 = |a_j / a_n|^(1/(n-j)) (j the lowest non-zero a_j; j = 0 for a track
// with static stiffness), controllable companion form in p, Parlett-Reinsch (gebal-like)
// diagonal balancing of A, then a scalar state scaling so that max |C_i| = 1. The n
// states are not physical: only x_r = C s is, and each state has the magnitude of a
// displacement (m), B carries the compliance.
class EquivalentTrack : public Track {
 public:
  EquivalentTrack(const Eigen::VectorXd& a, const Eigen::VectorXd& b);
  TrackStateSpace state_space() const override;
  std::string describe() const override;
  const Eigen::VectorXd& a() const { return a_; }
  const Eigen::VectorXd& b() const { return b_; }

 private:
  Eigen::VectorXd a_, b_;
  TrackStateSpace ss_;
};

// Rail mass on a pad over a sleeper mass on ballast (the fourth-order equivalent track).
// States [x_r, v_r, x_s, v_s] (m, m/s, positive down); f pushes the rail down:
//   m_r x_r'' = f - k_p (x_r - x_s) - c_p (v_r - v_s)
//   m_s x_s'' = k_p (x_r - x_s) + c_p (v_r - v_s) - k_b x_s - c_b v_s.
// Masses and stiffnesses > 0, dampings >= 0 (checked on construction, in state_space()
// and in equivalent()). The rational form (equivalent()) is
//   a = [k_p k_b, c_p k_b + c_b k_p, m_r (k_p + k_b) + m_s k_p + c_p c_b,
//        m_r (c_p + c_b) + m_s c_p, m_r m_s],  b = [k_p + k_b, c_p + c_b, m_s].
class TwoLayerTrack : public Track {
 public:
  TwoLayerTrack(double rail_mass, double pad_stiffness, double pad_damping,
                double sleeper_mass, double ballast_stiffness, double ballast_damping);
  TrackStateSpace state_space() const override;
  std::string describe() const override;
  // The same model as the rational form (coefficients in shared/reference/wheel-rail.md).
  EquivalentTrack equivalent() const;

  // Default: the least-squares fit of this model to an infinite UIC60 rail on a
  // continuous two-layer support with medium pads (rail_beam.hpp), 20-2000 Hz.
  // Stored constants (not refitted per call): m_r 37.73 kg, k_p 5.938e8 N/m,
  // c_p 8.709e4 N s/m, m_s 360.1 kg, k_b 1.503e8 N/m, c_b 2.404e5 N s/m;
  // 1.54 dB rms, 4.79 dB worst, 0.276 rad rms phase error (see track_fit.cpp).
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
  static FitResult fit(const Eigen::VectorXd& f_hz, const Eigen::VectorXcd& receptance);
  static FitResult fit(const Eigen::VectorXd& f_hz, const Eigen::VectorXcd& receptance,
                       const TwoLayerTrack& initial_guess);

  double rail_mass, pad_stiffness, pad_damping;              // kg, N/m, N s/m
  double sleeper_mass, ballast_stiffness, ballast_damping;   // kg, N/m, N s/m
};

struct TwoLayerTrack::FitResult {
  TwoLayerTrack track;
  double rms_error_db;    // rms of 20 log10(|fit| / |target|) over the band
  double max_error_db;    // worst |20 log10(|fit| / |target|)|
  double rms_phase_error; // rad
  int iterations;         // LM iterations of the start that gave the result
};

}  // namespace modalcpp
