#pragma once
// Internal to modalcpp: the classical RK4 step of ImpactModel with a time-invariant track
// for a fixed step h, in factored form (see rk4_integrator.cpp's file comment):
//   s_new = P s + U + sum_j R_j f_j,   f_j = f_c(delta_j),
//   delta_j = w_j . s + gamma_j + sum_{i<j} beta_ji f_i - r(t_j).
// Also the wheel half of the moving-modal-track step (factored_modal_rk4_step.hpp), built
// with an empty track: outputs(), gamma(), beta() and update() are its pieces.
#include <Eigen/Core>
#include <cstring>
#include <vector>

#include "integrate/simd2.hpp"
#include "modalcpp/contact/hertz_contact.hpp"
#include "modalcpp/track/state_space.hpp"

namespace modalcpp::detail {

class FactoredRk4Step {
 public:
  // ds/dt = L s + u - v f_c(c.s - r(t)) of the model with wheel modes (phi, omega^2,
  // 2 zeta omega, the load W and its modal offset) and the track; series_c (m/N) and
  // series_offset (m) a residual flexibility in series with the contact (both 0: none).
  // L is block diagonal (one 2x2 block per wheel mode, the track's block), so the set-up
  // goes block by block in O(wheel modes + track states^3); structured() is false when a
  // coefficient is not finite (the caller then steps stage by stage).
  FactoredRk4Step(const Eigen::VectorXd& phi, const Eigen::VectorXd& omega2,
                  const Eigen::VectorXd& two_zeta_omega, const TrackStateSpace& track,
                  double load, const Eigen::VectorXd& load_offset, const HertzContact& contact,
                  double h, double series_c = 0.0, double series_offset = 0.0);

  bool structured() const { return structured_; }
  Eigen::Index size() const { return n_; }
  double gamma(int i) const { return gamma_[i]; }
  double beta(int i, int j) const { return beta_[i][j]; }

  // One step of s (state at the start) given r at the stage times; returns delta at
  // the start.
  double step(double* __restrict s, double r_a, double r_m, double r_b) {
    double d[4];
    outputs(s, d);
    double f[4];
    double d1 = d[0] + gamma_[0] - r_a;
    // With a residual flexibility the d_j are free compressions, f_j the series force.
    if (series_) {
      f[0] = contact_.series_force(d1 + series_offset_, series_c_, &d1);
    } else {
      f[0] = contact_.force(d1);
    }
    const double d2 = d[1] + gamma_[1] + beta_[1][0] * f[0] - r_m;
    f[1] = series_ ? contact_.series_force(d2 + series_offset_, series_c_) : contact_.force(d2);
    const double d3 = d[2] + gamma_[2] + beta_[2][0] * f[0] + beta_[2][1] * f[1] - r_m;
    f[2] = series_ ? contact_.series_force(d3 + series_offset_, series_c_) : contact_.force(d3);
    const double d4 =
        d[3] + gamma_[3] + beta_[3][0] * f[0] + beta_[3][1] * f[1] + beta_[3][2] * f[2] - r_b;
    f[3] = series_ ? contact_.series_force(d4 + series_offset_, series_c_) : contact_.force(d4);
    update(s, f);
    return d1;
  }

  // d_j = w_j . s for the four stages (s: size() doubles).
  void outputs(const double* __restrict s, double* d) const {
    const Eigen::Index n = n_;
    const double* __restrict w0 = w_.data();
    const double* __restrict w1 = w0 + n;
    const double* __restrict w2 = w1 + n;
    const double* __restrict w3 = w2 + n;
    Eigen::Index k = 0;
#ifdef MODALCPP_V2D
    v2d a0 = splat2(0.0), a1 = a0, a2 = a0, a3 = a0, b0 = a0, b1 = a0, b2 = a0, b3 = a0;
    for (; k + 4 <= n; k += 4) {
      const v2d x = load2(s + k), y = load2(s + k + 2);
      a0 += load2(w0 + k) * x;
      b0 += load2(w0 + k + 2) * y;
      a1 += load2(w1 + k) * x;
      b1 += load2(w1 + k + 2) * y;
      a2 += load2(w2 + k) * x;
      b2 += load2(w2 + k + 2) * y;
      a3 += load2(w3 + k) * x;
      b3 += load2(w3 + k + 2) * y;
    }
    a0 += b0;
    a1 += b1;
    a2 += b2;
    a3 += b3;
    d[0] = a0[0] + a0[1];
    d[1] = a1[0] + a1[1];
    d[2] = a2[0] + a2[1];
    d[3] = a3[0] + a3[1];
#else
    d[0] = d[1] = d[2] = d[3] = 0.0;
#endif
    for (; k < n; ++k) {
      d[0] += w0[k] * s[k];
      d[1] += w1[k] * s[k];
      d[2] += w2[k] * s[k];
      d[3] += w3[k] * s[k];
    }
  }

  // s = P s + U + R f (s: size() doubles).
  void update(double* __restrict s, const double* f) {
    const Eigen::Index nw = nw_, nt = nt_, n = n_;
    double* __restrict out = next_.data();
    const double* r[4] = {r_.data(), r_.data() + n, r_.data() + 2 * n, r_.data() + 3 * n};
    // Wheel displacements (partner: the velocity of the same mode), then velocities.
    affine_update(nw, pd_.data(), s, po_.data(), s + nw, u_.data(), r, f, out);
    const double* rv[4] = {r[0] + nw, r[1] + nw, r[2] + nw, r[3] + nw};
    affine_update(nw, pd_.data() + nw, s + nw, po_.data() + nw, s, u_.data() + nw, rv, f,
                  out + nw);
    // Track block (small, dense).
    const Eigen::Index o = 2 * nw;
    const double* __restrict ptt = ptt_.data();  // row-major nt x nt
    const double* __restrict st = s + o;
    for (Eigen::Index j = 0; j < nt; ++j) {
      const Eigen::Index q = o + j;
      const double* __restrict row = ptt + j * nt;
      double acc = (u_[q] + r[0][q] * f[0]) + (r[1][q] * f[1] + r[2][q] * f[2]) + r[3][q] * f[3];
      for (Eigen::Index k = 0; k < nt; ++k) acc += row[k] * st[k];
      out[q] = acc;
    }
    std::memcpy(s, out, static_cast<std::size_t>(n) * sizeof(double));
  }

 private:
  // out[i] = pd[i] a[i] + po[i] b[i] + u[i] + sum_j r_j[i] f_j for i < m.
  static void affine_update(Eigen::Index m, const double* __restrict pd,
                            const double* __restrict a, const double* __restrict po,
                            const double* __restrict b, const double* __restrict u,
                            const double* const* r, const double* f, double* __restrict out) {
    const double* __restrict r0 = r[0];
    const double* __restrict r1 = r[1];
    const double* __restrict r2 = r[2];
    const double* __restrict r3 = r[3];
    Eigen::Index i = 0;
#ifdef MODALCPP_V2D
    const v2d f0 = splat2(f[0]), f1 = splat2(f[1]), f2 = splat2(f[2]), f3 = splat2(f[3]);
    for (; i + 2 <= m; i += 2) {
      const v2d x = load2(pd + i) * load2(a + i) + load2(po + i) * load2(b + i) +
                    ((load2(u + i) + load2(r0 + i) * f0) +
                     (load2(r1 + i) * f1 + load2(r2 + i) * f2) + load2(r3 + i) * f3);
      store2(out + i, x);
    }
#endif
    for (; i < m; ++i)
      out[i] = pd[i] * a[i] + po[i] * b[i] +
               ((u[i] + r0[i] * f[0]) + (r1[i] * f[1] + r2[i] * f[2]) + r3[i] * f[3]);
  }

  Eigen::Index nw_, nt_, n_;
  HertzContact contact_;
  bool series_ = false;  // residual flexibility c in series with the contact
  double series_c_ = 0.0, series_offset_ = 0.0;
  std::vector<double> pd_, po_, ptt_, u_, r_, w_, next_;
  double gamma_[4] = {0, 0, 0, 0};
  double beta_[4][4] = {};
  bool structured_ = false;
};

}  // namespace modalcpp::detail
