// CVODE's Newton matrix for fixed-point tracks by block elimination and Sherman-Morrison
// (see block_newton.hpp).
#include "integrate/block_newton.hpp"

#include <cmath>

namespace modalcpp::detail {

BlockNewton::BlockNewton(const Eigen::VectorXd& phi, const Eigen::VectorXd& omega2,
                         const Eigen::VectorXd& two_zeta_omega, const TrackStateSpace& track)
    : nw_(phi.size()),
      nt_(track.size()),
      n_(2 * nw_ + nt_),
      phi_(phi),
      w2_(omega2),
      cw_(two_zeta_omega),
      A_(track.A),
      B_(track.B),
      C_(track.C.transpose()),
      i11_(nw_),
      i12_(nw_),
      i21_(nw_),
      i22_(nw_),
      track_lu_(nt_),
      zhat_(n_),
      y_(n_),
      rt_(nt_) {}

bool BlockNewton::prepare(double gamma) {
  if (gamma == gamma_) return ok_;
  gamma_ = gamma;
  ok_ = false;
  const Eigen::Index nw = nw_, nt = nt_;
  for (Eigen::Index i = 0; i < nw; ++i) {
    // D block [[1, -g], [g w2, 1 + g c]] on (y_i, v_i).
    const double det = 1.0 + gamma * cw_[i] + gamma * gamma * w2_[i];
    if (!(std::abs(det) > 0.0) || !std::isfinite(det)) return false;
    i11_[i] = (1.0 + gamma * cw_[i]) / det;
    i12_[i] = gamma / det;
    i21_[i] = -gamma * w2_[i] / det;
    i22_[i] = 1.0 / det;
    // -gamma b has only the velocity entry gamma phi_i on the wheel.
    const double u = gamma * phi_[i];
    zhat_[i] = i12_[i] * u;
    zhat_[nw + i] = i22_[i] * u;
  }
  if (nt > 0) {
    track_lu_.compute(Eigen::MatrixXd::Identity(nt, nt) - gamma * A_);
    const auto& d = track_lu_.matrixLU().diagonal();
    for (Eigen::Index i = 0; i < nt; ++i)
      if (!(std::abs(d[i]) > 0.0) || !std::isfinite(d[i])) return false;
    zhat_.tail(nt) = track_lu_.solve(-gamma * B_);
  }
  czhat_ = phi_.dot(zhat_.head(nw)) - C_.dot(zhat_.tail(nt));
  ok_ = zhat_.allFinite() && std::isfinite(czhat_);
  return ok_;
}

bool BlockNewton::setup(double gamma, double k) {
  if (!prepare(gamma)) return false;
  const double denom = 1.0 + k * czhat_;
  if (!(std::abs(denom) > 0.0) || !std::isfinite(denom) || !std::isfinite(k)) return false;
  k_ = k;
  denom_ = denom;
  return true;
}

void BlockNewton::solve(const double* r, double* x) {
  const Eigen::Index nw = nw_, nt = nt_;
  // y = D^-1 r (r is read completely before x is written).
  for (Eigen::Index i = 0; i < nw; ++i) {
    const double a = r[i], v = r[nw + i];
    y_[i] = i11_[i] * a + i12_[i] * v;
    y_[nw + i] = i21_[i] * a + i22_[i] * v;
  }
  if (nt > 0) {
    for (Eigen::Index i = 0; i < nt; ++i) rt_[i] = r[2 * nw + i];
    y_.tail(nt) = track_lu_.solve(rt_);
  }
  // x = y - z (c^T y) / (1 + c^T z), z = k zhat.
  const double cy = phi_.dot(y_.head(nw)) - C_.dot(y_.tail(nt));
  const double s = k_ * cy / denom_;
  for (Eigen::Index i = 0; i < n_; ++i) x[i] = y_[i] - zhat_[i] * s;
}

}  // namespace modalcpp::detail
