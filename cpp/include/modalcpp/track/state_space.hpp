#pragma once
// Track models seen from the contact point, all as linear state-space systems
//   s' = A s + B f,   x_r = C s,
// with f the contact force pushing the rail DOWN (N) and x_r the rail displacement at
// the contact point (m, positive down). The receptance is C (i w I - A)^-1 B.
#include <Eigen/Core>
#include <string>

namespace modalcpp {

/// A track's state-space realisation x' = A x + B f, rail displacement C x (m) under the force f (N).
struct TrackStateSpace {
  Eigen::MatrixXd A;
  Eigen::VectorXd B;
  Eigen::RowVectorXd C;
  /// The number of states.
  Eigen::Index size() const { return A.rows(); }
  /// Complex point receptance C (i w I - A)^-1 B (m/N) at frequencies f_hz (Hz, >= 0), by
  /// a complex LU per frequency; convention e^{+i w t} (a spring k gives 1/k).
  Eigen::VectorXcd receptance(const Eigen::VectorXd& f_hz) const;
};

class ModalTrack;

/// The base of the track models: a linear system seen from the contact point (m/N).
class Track {
 public:
  /// Virtual destructor.
  virtual ~Track() = default;
  /// The state-space realisation seen from the contact point.
  virtual TrackStateSpace state_space() const = 0;
  /// A one-line description.
  virtual std::string describe() const = 0;
  /// Non-null for a track whose contact point moves across its mode shapes (ModalTrack);
  /// ImpactModel then moves the contact point with the wheel instead of using the
  /// time-invariant state_space().
  virtual const ModalTrack* as_modal() const { return nullptr; }

  /// Complex point receptance (m/N) at frequencies f_hz (Hz, >= 0), by a complex LU of
  /// (i w I - A) per frequency. Convention e^{+i w t}: a spring k gives 1/k. At 0 Hz a
  /// track without static stiffness (singular A) gives a non-finite value. ModalTrack
  /// overrides it (its modal sum plus the residual flexibility at the excitation origin).
  virtual Eigen::VectorXcd receptance(const Eigen::VectorXd& f_hz) const;
  /// Static compliance x_r / f (m/N) = -C A^-1 B. SolverError if A is singular (a track
  /// without static stiffness, e.g. an EquivalentTrack with a0 = 0).
  double static_compliance() const;
  /// Equilibrium state under a constant force `load` (N): s0 = -A^-1 B load.
  Eigen::VectorXd static_state(double load) const;
};

}  // namespace modalcpp
