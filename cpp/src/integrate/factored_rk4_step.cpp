// The factored RK4 step of a time-invariant track (factored_rk4_step.hpp): its set-up
// from the stage recursion.
#include "integrate/factored_rk4_step.hpp"

namespace modalcpp::detail {

namespace {

// The stage recursion of one diagonal block of L (a wheel mode's 2x2 block or the track's
// block) on the affine forms x_i = M_i s + g_i + sum_j N_ij f_j:
//   k_i = L x_i + u - v f_i,  x_1 = s,  x_i = s + a_i k_{i-1},  s_new = s + sum_i b_i k_i,
// with the block's parts of u, v and of the output row c. Writes the block's P, U, R
// (coefficients of f_j in s_new) and W (column i: M_i^T c) and adds its parts of gamma_i =
// c . g_i and beta_ij = c . N_ij (j < i). L is block diagonal and the contact couples the
// blocks only through the scalar f, so the blocks are independent: the set-up is
// O(wheel modes + track states^3) instead of O(n^2) with n x n forms.
template <int B>
void block_recursion(const Eigen::Matrix<double, B, B>& L, const Eigen::Matrix<double, B, 1>& u,
                     const Eigen::Matrix<double, B, 1>& v, const Eigen::Matrix<double, B, 1>& c,
                     double h, Eigen::Matrix<double, B, B>& P, Eigen::Matrix<double, B, 1>& U,
                     Eigen::Matrix<double, B, 4>& R, Eigen::Matrix<double, B, 4>& W,
                     double* gamma, double (*beta)[4]) {
  using Mat = Eigen::Matrix<double, B, B>;
  using Vec = Eigen::Matrix<double, B, 1>;
  using Mat4 = Eigen::Matrix<double, B, 4>;
  const Eigen::Index b = L.rows();
  const double a[4] = {0.0, 0.5 * h, 0.5 * h, h};
  const double w[4] = {h / 6.0, h / 3.0, h / 3.0, h / 6.0};
  const Mat I = Mat::Identity(b, b);
  Mat M = I, MK(b, b);
  Vec g = Vec::Zero(b), gk(b);
  Mat4 N = Mat4::Zero(b, 4), NK = Mat4::Zero(b, 4);
  P = I;
  U = Vec::Zero(b);
  R = Mat4::Zero(b, 4);
  W.resize(b, 4);
  for (int i = 0; i < 4; ++i) {
    if (i > 0) {
      M = I + a[i] * MK;
      g = a[i] * gk;
      N = a[i] * NK;  // columns j < i (the others are zero)
    }
    W.col(i) = M.transpose() * c;
    gamma[i] += c.dot(g);
    for (int j = 0; j < i; ++j) beta[i][j] += c.dot(N.col(j));
    MK.noalias() = L * M;
    gk.noalias() = L * g;
    gk += u;
    NK.noalias() = L * N;
    NK.col(i) = -v;
    P += w[i] * MK;
    U += w[i] * gk;
    R += w[i] * NK;
  }
}

}  // namespace

FactoredRk4Step::FactoredRk4Step(const Eigen::VectorXd& phi, const Eigen::VectorXd& omega2,
                                 const Eigen::VectorXd& two_zeta_omega,
                                 const TrackStateSpace& track, double load,
                                 const Eigen::VectorXd& load_offset, const HertzContact& contact,
                                 double h, double series_c, double series_offset)
    : nw_(phi.size()),
      nt_(track.size()),
      n_(2 * nw_ + nt_),
      contact_(contact),
      series_(series_c != 0.0 || series_offset != 0.0),
      series_c_(series_c),
      series_offset_(series_offset) {
  const Eigen::Index nw = nw_, nt = nt_, n = n_;
  pd_.resize(static_cast<std::size_t>(2 * nw));
  po_.resize(static_cast<std::size_t>(2 * nw));
  u_.resize(static_cast<std::size_t>(n));
  r_.resize(static_cast<std::size_t>(4 * n));
  w_.resize(static_cast<std::size_t>(4 * n));
  next_.resize(static_cast<std::size_t>(n));
  bool finite = true;

  // Wheel mode i: [[0, 1], [-w^2, -2 zeta w]] on (y_i, v_i), input u = (0, phi_i W +
  // offset_i), v = (0, phi_i), output c = (phi_i, 0).
  for (Eigen::Index i = 0; i < nw; ++i) {
    Eigen::Matrix2d L;
    L << 0.0, 1.0, -omega2[i], -two_zeta_omega[i];
    const Eigen::Vector2d u(0.0, phi[i] * load + load_offset[i]), v(0.0, phi[i]),
        c(phi[i], 0.0);
    Eigen::Matrix2d P;
    Eigen::Vector2d U;
    Eigen::Matrix<double, 2, 4> R, W;
    block_recursion<2>(L, u, v, c, h, P, U, R, W, gamma_, beta_);
    pd_[i] = P(0, 0);
    po_[i] = P(0, 1);
    pd_[nw + i] = P(1, 1);
    po_[nw + i] = P(1, 0);
    u_[i] = U[0];
    u_[nw + i] = U[1];
    for (int j = 0; j < 4; ++j) {
      r_[j * n + i] = R(0, j);
      r_[j * n + nw + i] = R(1, j);
      w_[j * n + i] = W(0, j);
      w_[j * n + nw + i] = W(1, j);
    }
    finite = finite && P.allFinite() && U.allFinite() && R.allFinite() && W.allFinite();
  }

  // The track block: A, input v = -B, output c = -C^T.
  ptt_.resize(static_cast<std::size_t>(nt * nt));
  if (nt > 0) {
    const Eigen::VectorXd u = Eigen::VectorXd::Zero(nt), v = -track.B,
                          c = -track.C.transpose();
    Eigen::MatrixXd P;
    Eigen::VectorXd U;
    Eigen::Matrix<double, Eigen::Dynamic, 4> R, W;
    block_recursion<Eigen::Dynamic>(track.A, u, v, c, h, P, U, R, W, gamma_, beta_);
    const Eigen::Index o = 2 * nw;
    for (Eigen::Index k = 0; k < nt; ++k)
      for (Eigen::Index j = 0; j < nt; ++j) ptt_[j * nt + k] = P(j, k);
    for (Eigen::Index k = 0; k < nt; ++k) {
      u_[o + k] = U[k];
      for (int j = 0; j < 4; ++j) {
        r_[j * n + o + k] = R(k, j);
        w_[j * n + o + k] = W(k, j);
      }
    }
    finite = finite && P.allFinite() && U.allFinite() && R.allFinite() && W.allFinite();
  }
  structured_ = finite;
}

}  // namespace modalcpp::detail
