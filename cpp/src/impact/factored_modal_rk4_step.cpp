// The factored RK4 step on a moving modal track (factored_modal_rk4_step.hpp): its
// per-mode coefficients from the stage recursion of each 2x2 track block.
#include "impact/factored_modal_rk4_step.hpp"

#include <cmath>

namespace modalcpp::detail {

namespace {

struct V2 {
  double q = 0.0, p = 0.0;
};
// A 2x2 matrix by columns: column 0 is the image of e_q, column 1 of e_p.
struct M2 {
  V2 c0, c1;
};

}  // namespace

FactoredModalRk4Step::FactoredModalRk4Step(const Eigen::VectorXd& phi,
                                           const Eigen::VectorXd& omega2,
                                           const Eigen::VectorXd& two_zeta_omega, double load,
                                           const Eigen::VectorXd& load_offset,
                                           const HertzContact& contact, double h,
                                           const ModalTrack& track, bool series,
                                           double wheel_c, double wheel_offset)
    : wheel_(phi, omega2, two_zeta_omega, TrackStateSpace{}, load, load_offset, contact, h),
      track_(track),
      nw2_(2 * phi.size()),
      m_(track.mode_count()),
      le_(track.element_length()),
      shear_(track.shear_parameter()),
      contact_(contact),
      series_(series),
      has_track_residual_(track.has_residual_flexibility()),
      wheel_c_(wheel_c),
      wheel_offset_(wheel_offset) {
  const Eigen::Index m = m_;
  coef_.assign(static_cast<std::size_t>(kCoefCount * m), 0.0);
  shapes_.assign(static_cast<std::size_t>(3 * m), 0.0);
  phi_a_ = shapes_.data();
  phi_m_ = phi_a_ + m;
  phi_b_ = phi_m_ + m;

  // The same stage recursion as FactoredRk4Step's, per track block L = [[0, 1], [-w^2,
  // -2 zeta w]] on (q, p) with the input e1 (per unit phi_j f_j) at stage j.
  const double a[4] = {0.0, 0.5 * h, 0.5 * h, h};
  const double b[4] = {h / 6.0, h / 3.0, h / 3.0, h / 6.0};
  const Eigen::VectorXd w = track.omega();
  const Eigen::VectorXd& zeta = track.damping();
  bool exact_zeros = true;
  // The entries that are the same for every mode: their value at mode 0, checked.
  bool uniform = true;
  auto same = [&](double& slot, double v, Eigen::Index k) {
    if (k == 0) slot = v;
    uniform = uniform && v == slot;
  };
  bool finite = wheel_.structured();
  auto at = [&](Coef c, Eigen::Index k) -> double& {
    return coef_[static_cast<std::size_t>(c) * m + k];
  };
  for (Eigen::Index k = 0; k < m; ++k) {
    const double w2 = w[k] * w[k], c2 = 2.0 * zeta[k] * w[k];
    auto L = [&](const V2& x) { return V2{x.p, -w2 * x.q + -c2 * x.p}; };
    M2 M{{1.0, 0.0}, {0.0, 1.0}}, MK, P = M;
    V2 N[4], NK[4], rho[4];  // N[j]: coefficient of phi_j f_j in x_i
    for (int i = 0; i < 4; ++i) {
      if (i > 0) {
        M.c0 = V2{1.0 + a[i] * MK.c0.q, a[i] * MK.c0.p};
        M.c1 = V2{a[i] * MK.c1.q, 1.0 + a[i] * MK.c1.p};
        for (int j = 0; j < i; ++j) N[j] = V2{a[i] * NK[j].q, a[i] * NK[j].p};
      }
      // Row q of M_i: (M_i s)_q = M_i(q, q) q + M_i(q, p) p.
      if (i == 1) {
        uniform = uniform && M.c0.q == 1.0;
        same(m2p_, M.c1.q, k);
      }
      if (i == 2) { at(kM3q, k) = M.c0.q; at(kM3p, k) = M.c1.q; }
      if (i == 3) { at(kM4q, k) = M.c0.q; at(kM4p, k) = M.c1.q; }
      if (i == 2) {
        same(n31_, N[0].q, k);
        exact_zeros = exact_zeros && N[1].q == 0.0;
      }
      if (i == 3) {
        at(kN41, k) = N[0].q;
        same(n42_, N[1].q, k);
        exact_zeros = exact_zeros && N[2].q == 0.0;
      }
      if (i == 1) exact_zeros = exact_zeros && N[0].q == 0.0;
      MK = M2{L(M.c0), L(M.c1)};
      for (int j = 0; j < i; ++j) NK[j] = L(N[j]);
      NK[i] = V2{0.0, 1.0};
      P.c0.q += b[i] * MK.c0.q;
      P.c0.p += b[i] * MK.c0.p;
      P.c1.q += b[i] * MK.c1.q;
      P.c1.p += b[i] * MK.c1.p;
      for (int j = 0; j <= i; ++j) {
        rho[j].q += b[i] * NK[j].q;
        rho[j].p += b[i] * NK[j].p;
      }
    }
    at(kP00, k) = P.c0.q;
    at(kP01, k) = P.c1.q;
    at(kP10, k) = P.c0.p;
    at(kP11, k) = P.c1.p;
    at(kR1q, k) = rho[0].q;
    at(kR1p, k) = rho[0].p;
    at(kR2q, k) = rho[1].q;
    at(kR2p, k) = rho[1].p;
    same(r3q_, rho[2].q, k);
    at(kR3p, k) = rho[2].p;
    same(r4p_, rho[3].p, k);
    exact_zeros = exact_zeros && rho[3].q == 0.0;
  }
  for (double v : coef_) finite = finite && std::isfinite(v);
  structured_ = exact_zeros && uniform && finite;
  rows_.assign(static_cast<std::size_t>(4 * m), 0.0);
}

void FactoredModalRk4Step::enter_element(Eigen::Index e) {
  const Eigen::Index m = m_;
  const Eigen::MatrixXd& shapes = track_.rail_shapes();  // (2 nodes) x m
  for (int l = 0; l < 4; ++l)
    for (Eigen::Index k = 0; k < m; ++k) rows_[l * m + k] = shapes(2 * e + l, k);
  const double* n41 = coef(kN41);
  for (int l = 0; l < 4; ++l) {
    for (int j = l; j < 4; ++j) {
      const double* rl = rows_.data() + l * m;
      const double* rj = rows_.data() + j * m;
      double g = 0.0, g41 = 0.0;
      for (Eigen::Index k = 0; k < m; ++k) {
        const double r = rl[k] * rj[k];
        g += r;
        g41 += r * n41[k];
      }
      gram_[l][j] = gram_[j][l] = g;
      gram41_[l][j] = gram41_[j][l] = g41;
    }
  }
  element_ = e;
}

}  // namespace modalcpp::detail
