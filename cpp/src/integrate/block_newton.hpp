#pragma once
// The Newton matrix of CVODE for a modal wheel on a fixed-point track (lumped, two-layer,
// equivalent: any TrackStateSpace), solved by its structure (internal).
//
// The Jacobian is J = J0 + k b c^T: J0 block diagonal (one 2x2 block [[0, 1], [-w^2,
// -2 zeta w]] per wheel mode and the track's A), k the contact stiffness df/d delta at
// the current state, c = d delta / ds = [phi, 0, -C] and b = d s' / d f = [0, -phi, B]
// (ImpactModel::jacobian_given_stiffness). The Newton matrix I - gamma J = D + u c^T
// with D = I - gamma J0 and u = -gamma k b is solved by Sherman-Morrison: O(n_wheel +
// n_track^3) per setup and per solve, no n x n matrix at all. CVODE drives it as a direct
// solver whose "matrix" is the contact stiffness of its saved Jacobian
// (cvode_contact_matrix.hpp), so it keeps its usual Jacobian reuse and one Newton
// iteration per step.
#include <Eigen/Core>
#include <Eigen/LU>

#include "modalcpp/track/state_space.hpp"

namespace modalcpp::detail {

class BlockNewton {
 public:
  // phi: the wheel's contact shapes; omega2, two_zeta_omega per wheel mode.
  BlockNewton(const Eigen::VectorXd& phi, const Eigen::VectorXd& omega2,
              const Eigen::VectorXd& two_zeta_omega, const TrackStateSpace& track);

  // Factor I - gamma J for the contact stiffness k >= 0. false: singular (a zero or
  // non-finite pivot or Sherman-Morrison denominator).
  bool setup(double gamma, double k);
  // x = (I - gamma J)^-1 r for the last successful setup (x may alias r).
  void solve(const double* r, double* x);

  Eigen::Index size() const { return n_; }

 private:
  bool prepare(double gamma);
  Eigen::Index nw_, nt_, n_;
  Eigen::VectorXd phi_, w2_, cw_;
  Eigen::MatrixXd A_;
  Eigen::VectorXd B_, C_;
  // For gamma_:
  double gamma_ = -1.0;
  bool ok_ = false;
  Eigen::VectorXd i11_, i12_, i21_, i22_;  // per wheel mode, the inverse 2x2 block
  Eigen::PartialPivLU<Eigen::MatrixXd> track_lu_;
  Eigen::VectorXd zhat_;  // D^-1 (-gamma b): z = k zhat
  double czhat_ = 0.0;    // c^T zhat
  double k_ = 0.0, denom_ = 1.0;  // of the last setup: k and 1 + c^T z
  Eigen::VectorXd y_, rt_;
};

}  // namespace modalcpp::detail
