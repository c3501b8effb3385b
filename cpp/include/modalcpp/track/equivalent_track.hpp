#pragma once
// The paper's equivalent track as a general rational receptance, realised as a balanced
// state-space system (modalcpp/track/state_space.hpp has the conventions).
#include <Eigen/Core>
#include <string>

#include "modalcpp/track/state_space.hpp"

namespace modalcpp {

/// The general rational receptance of the paper's fourth-order equivalent track:
///   sum_k a_k x^(k) = sum_k b_k f^(k),  deg b < deg a,  a_top != 0,
/// realised as a balanced (well-scaled) state-space system.
/// a = [a0 .. an] (n >= 1, a_n != 0), b = [b0 .. bm]; the degree of b is that of its last
/// non-zero entry and must be < n (b not all zero). Realisation: frequency scaling
/// s = w0 p with w0 = |a_j / a_n|^(1/(n-j)) (j the lowest non-zero a_j; j = 0 for a track
/// with static stiffness), controllable companion form in p, Parlett-Reinsch (gebal-like)
/// diagonal balancing of A, then a scalar state scaling so that max |C_i| = 1. The n
/// states are not physical: only x_r = C s is, and each state has the magnitude of a
/// displacement (m), B carries the compliance.
/// Validity: a and b finite, a realisation that is finite and stable (every pole with
/// Re s <= 1e-8 times the largest |pole|: a passive track; poles on the axis, such as a
/// free mass, are allowed); InvalidArgument naming a otherwise.
class EquivalentTrack : public Track {
 public:
  /// The rational form sum a_k x^(k) = sum b_k f^(k) (a in N/m s^k, b in s^k).
  EquivalentTrack(const Eigen::VectorXd& a, const Eigen::VectorXd& b);
  /// Its balanced state-space realisation.
  TrackStateSpace state_space() const override;
  /// A one-line description.
  std::string describe() const override;
  /// Displacement coefficients a_0..a_n (N/m s^k).
  const Eigen::VectorXd& a() const { return a_; }
  /// Force coefficients b_0..b_m (s^k).
  const Eigen::VectorXd& b() const { return b_; }

 private:
  Eigen::VectorXd a_, b_;
  TrackStateSpace ss_;
};

}  // namespace modalcpp
