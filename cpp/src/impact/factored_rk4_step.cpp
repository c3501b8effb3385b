// The factored RK4 step of a time-invariant track (factored_rk4_step.hpp): its set-up
// from the stage recursion.
#include "impact/factored_rk4_step.hpp"

namespace modalcpp::detail {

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
  Eigen::VectorXd u = Eigen::VectorXd::Zero(n), v = Eigen::VectorXd::Zero(n),
                  c = Eigen::VectorXd::Zero(n);
  for (Eigen::Index i = 0; i < nw; ++i) {
    u[nw + i] = phi[i] * load + load_offset[i];
    v[nw + i] = phi[i];
    c[i] = phi[i];
  }
  v.tail(nt) = -track.B;
  c.tail(nt) = -track.C.transpose();

  // Stage recursion on affine forms x_i = M_i s + g_i + sum_j N_ij f_j, with L the
  // linear part of the state equation: block diagonal (per wheel mode [[0, 1], [-w^2,
  // -2 zeta w]] on (y_i, v_i), the track's A on its states), so every M_i and P is too.
  // apply_L multiplies by L in O(n (1 + nt)) per column instead of a dense O(n^2) (with
  // dense products the set-up was two thirds of a 1 ms run), summing the nonzero terms
  // in the order of the dense product.
  auto apply_L = [&](const Eigen::MatrixXd& X, Eigen::MatrixXd& Y) {
    const Eigen::Index k = X.cols();
    for (Eigen::Index col = 0; col < k; ++col) {
      for (Eigen::Index i = 0; i < nw; ++i) {
        Y(i, col) = X(nw + i, col);
        Y(nw + i, col) = -omega2[i] * X(i, col) + -two_zeta_omega[i] * X(nw + i, col);
      }
      for (Eigen::Index p = 0; p < nt; ++p) {
        double acc = 0.0;
        for (Eigen::Index q = 0; q < nt; ++q) acc += track.A(p, q) * X(2 * nw + q, col);
        Y(2 * nw + p, col) = acc;
      }
    }
  };
  const double a[4] = {0.0, 0.5 * h, 0.5 * h, h};
  const double b[4] = {h / 6.0, h / 3.0, h / 3.0, h / 6.0};
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd M = I, MK(n, n), P = I;
  Eigen::MatrixXd g = Eigen::MatrixXd::Zero(n, 1), gk(n, 1);
  Eigen::VectorXd U = Eigen::VectorXd::Zero(n);
  Eigen::MatrixXd N = Eigen::MatrixXd::Zero(n, 4), NK = Eigen::MatrixXd::Zero(n, 4);
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(n, 4), W(n, 4);
  for (int i = 0; i < 4; ++i) {
    if (i > 0) {
      M = I + a[i] * MK;
      g = a[i] * gk;
      N = a[i] * NK;  // columns j < i (the others are zero)
    }
    W.col(i) = M.transpose() * c;
    gamma_[i] = c.dot(g.col(0));
    for (int j = 0; j < 4; ++j) beta_[i][j] = j < i ? c.dot(N.col(j)) : 0.0;
    apply_L(M, MK);
    apply_L(g, gk);
    gk.col(0) += u;
    apply_L(N, NK);
    NK.col(i) = -v;
    P += b[i] * MK;
    U += b[i] * gk.col(0);
    R += b[i] * NK;
  }
  // P is block diagonal: per wheel mode [[Pyy, Pyv], [Pvy, Pvv]], and the track block.
  Eigen::MatrixXd rest = P;
  pd_.resize(2 * nw);
  po_.resize(2 * nw);
  for (Eigen::Index i = 0; i < nw; ++i) {
    pd_[i] = P(i, i);
    po_[i] = P(i, nw + i);
    pd_[nw + i] = P(nw + i, nw + i);
    po_[nw + i] = P(nw + i, i);
    rest(i, i) = rest(nw + i, nw + i) = rest(i, nw + i) = rest(nw + i, i) = 0.0;
  }
  rest.bottomRightCorner(nt, nt).setZero();
  structured_ = rest.cwiseAbs().maxCoeff() == 0.0 && P.allFinite() && R.allFinite() &&
                W.allFinite() && U.allFinite();
  ptt_.resize(static_cast<std::size_t>(nt * nt));
  for (Eigen::Index k = 0; k < nt; ++k)
    for (Eigen::Index j = 0; j < nt; ++j) ptt_[j * nt + k] = P(2 * nw + j, 2 * nw + k);
  u_.assign(U.data(), U.data() + n);
  r_.resize(static_cast<std::size_t>(4 * n));
  w_.resize(static_cast<std::size_t>(4 * n));
  for (int j = 0; j < 4; ++j)
    for (Eigen::Index k = 0; k < n; ++k) {
      r_[j * n + k] = R(k, j);
      w_[j * n + k] = W(k, j);
    }
  next_.resize(static_cast<std::size_t>(n));
}

}  // namespace modalcpp::detail
