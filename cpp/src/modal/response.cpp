#include "modalcpp/modal/response.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unsupported/Eigen/MatrixFunctions>

#include "core/dense_product.hpp"
#include "modalcpp/core/validation.hpp"

namespace modalcpp {
namespace {

// The free response of one mode, y = e^{-a t} [y0 c + (v0 + a y0) s] and
// v = e^{-a t} [v0 c - (a v0 + w^2 y0) s], with a = zeta w, q = w^2 - a^2 and
// c, s the solutions of c' = -q s, s' = c, c(0) = 1, s(0) = 0 (cos/sin, cosh/sinh or
// 1, t). Written with the decay folded in, so that no case overflows.
struct DecayedBasis {
  double c;  // e^{-a t} c(t)
  double s;  // e^{-a t} s(t)
};

DecayedBasis decayed_basis(double w, double zeta, double t) {
  const double a = zeta * w;
  const double q = w * w - a * a;  // = w^2 (1 - zeta^2)
  const double qt2 = q * t * t;
  if (std::abs(qt2) < 1e-3) {
    // Series (near-critical damping, rigid modes, or small t): error < 1e-17 relative.
    const double c = 1.0 + qt2 * (-1.0 / 2 + qt2 * (1.0 / 24 + qt2 * (-1.0 / 720 + qt2 / 40320)));
    const double s = t * (1.0 + qt2 * (-1.0 / 6 + qt2 * (1.0 / 120 + qt2 * (-1.0 / 5040 + qt2 / 362880))));
    const double e = std::exp(-a * t);
    return {e * c, e * s};
  }
  if (q > 0.0) {
    const double wd = std::sqrt(q);
    const double e = std::exp(-a * t);
    return {e * std::cos(wd * t), e * std::sin(wd * t) / wd};
  }
  // Over-damped: e^{-a t} cosh(ws t) = (e^{(ws - a) t} + e^{-(ws + a) t}) / 2.
  const double ws = std::sqrt(-q);
  const double e1 = std::exp((ws - a) * t);
  const double e2 = std::exp(-(ws + a) * t);
  return {0.5 * (e1 + e2), 0.5 * (e1 - e2) / ws};
}

void check_modal_inputs(const Eigen::Ref<const Eigen::VectorXd>& omega,
                        const Eigen::Ref<const Eigen::VectorXd>& zeta,
                        const Eigen::Ref<const Eigen::VectorXd>& y0,
                        const Eigen::Ref<const Eigen::VectorXd>& v0) {
  check::non_negative("omega", omega);
  check::size("damping", zeta.size(), omega.size(), "one ratio per mode");
  check::non_negative("damping", zeta);
  check::size("y0", y0.size(), omega.size(), "one entry per mode");
  check::size("v0", v0.size(), omega.size(), "one entry per mode");
  check::finite("y0", y0);
  check::finite("v0", v0);
}

}  // namespace

namespace {

// t_k = t_0 + k h for every k, to 8 ulps of the largest |t| (numpy's linspace and arange
// grids are). Sets h.
bool uniform_grid(const Eigen::Ref<const Eigen::VectorXd>& t, double& h) {
  const Eigen::Index nt = t.size();
  if (nt < 3) return false;
  h = (t[nt - 1] - t[0]) / static_cast<double>(nt - 1);
  const double tol =
      8.0 * std::numeric_limits<double>::epsilon() * std::max(std::abs(t[0]), std::abs(t[nt - 1]));
  for (Eigen::Index k = 1; k < nt - 1; ++k) {
    if (!(std::abs(t[k] - (t[0] + static_cast<double>(k) * h)) <= tol)) return false;
  }
  return true;
}

// The closed form of every mode at column k of h (time tk).
void closed_form_column(const Eigen::Ref<const Eigen::VectorXd>& omega,
                        const Eigen::Ref<const Eigen::VectorXd>& zeta,
                        const Eigen::Ref<const Eigen::VectorXd>& y0,
                        const Eigen::Ref<const Eigen::VectorXd>& v0, double tk, Eigen::Index k,
                        History& h) {
  for (Eigen::Index j = 0; j < omega.size(); ++j) {
    const double w = omega[j], a = zeta[j] * w;
    const DecayedBasis b = decayed_basis(w, zeta[j], tk);
    h.displacement(j, k) = y0[j] * b.c + (v0[j] + a * y0[j]) * b.s;
    h.velocity(j, k) = v0[j] * b.c - (a * v0[j] + w * w * y0[j]) * b.s;
  }
}

}  // namespace

History modal_free_response(const Eigen::Ref<const Eigen::VectorXd>& omega,
                            const Eigen::Ref<const Eigen::VectorXd>& zeta,
                            const Eigen::Ref<const Eigen::VectorXd>& y0,
                            const Eigen::Ref<const Eigen::VectorXd>& v0,
                            const Eigen::Ref<const Eigen::VectorXd>& t) {
  check_modal_inputs(omega, zeta, y0, v0);
  check::times("t", t);
  const Eigen::Index m = omega.size(), nt = t.size();
  History h{Eigen::MatrixXd(m, nt), Eigen::MatrixXd(m, nt)};
  double step = 0.0;
  if (!uniform_grid(t, step)) {
    for (Eigen::Index k = 0; k < nt; ++k) closed_form_column(omega, zeta, y0, v0, t[k], k, h);
    return h;
  }
  // Uniform grid: each mode's state z = [y, v] advances by its exact one-step transition,
  // z_k = Phi(h) z_{k-1} (4 multiply-adds per sample instead of exp, cos and sin), with
  // Phi = [[c + a s, s], [-w^2 s, c - a s]] from the closed form at h. Every
  // kFreeResponseAnchor-th sample is the closed form itself, so the recurrence's round-off
  // (a few ulps of the mode's amplitude per step) cannot accumulate beyond one stretch.
  Eigen::ArrayXd p11(m), p12(m), p21(m), p22(m);
  for (Eigen::Index j = 0; j < m; ++j) {
    const double w = omega[j], a = zeta[j] * w;
    const DecayedBasis b = decayed_basis(w, zeta[j], step);
    p11[j] = b.c + a * b.s;
    p12[j] = b.s;
    p21[j] = -w * w * b.s;
    p22[j] = b.c - a * b.s;
  }
  for (Eigen::Index k = 0; k < nt; ++k) {
    if (k % kFreeResponseAnchor == 0) {
      closed_form_column(omega, zeta, y0, v0, t[k], k, h);
      continue;
    }
    const auto y = h.displacement.col(k - 1).array();
    const auto v = h.velocity.col(k - 1).array();
    h.displacement.col(k).array() = p11 * y + p12 * v;
    h.velocity.col(k).array() = p21 * y + p22 * v;
  }
  return h;
}

namespace {

// Transition of one mode over a step h with a force linear in time:
// [y, v](t+h) = Phi [y, v](t) + G0 f(t) + G1 (f(t+h) - f(t)),
// read off exp(h A_aug) for the state [y, v, f, f'/1] with f' = (f(t+h) - f(t)) / h.
struct StepTransition {
  Eigen::Matrix2d phi;
  Eigen::Vector2d g0, g1;
};

StepTransition step_transition(double w, double zeta, double h) {
  Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
  A(0, 1) = 1.0;
  A(1, 0) = -w * w;
  A(1, 1) = -2.0 * zeta * w;
  A(1, 2) = 1.0;  // y'' += f
  A(2, 3) = 1.0;  // f' = slope (state 3 holds the slope)
  const Eigen::Matrix4d E = (A * h).exp();
  StepTransition s;
  s.phi = E.topLeftCorner<2, 2>();
  s.g0 = E.block<2, 1>(0, 2);
  s.g1 = E.block<2, 1>(0, 3) / h;  // multiplied by (f1 - f0) = slope * h
  return s;
}

}  // namespace

History modal_forced_response(const Eigen::Ref<const Eigen::VectorXd>& omega,
                              const Eigen::Ref<const Eigen::VectorXd>& zeta,
                              const Eigen::Ref<const Eigen::VectorXd>& y0,
                              const Eigen::Ref<const Eigen::VectorXd>& v0,
                              const Eigen::Ref<const Eigen::VectorXd>& t,
                              const Eigen::Ref<const Eigen::MatrixXd>& f) {
  check_modal_inputs(omega, zeta, y0, v0);
  check::increasing("t", t, 1);
  check::size("force (rows)", f.rows(), omega.size(), "one row per mode");
  check::size("force (columns)", f.cols(), t.size(), "one column per time");
  check::finite("force", f);
  const Eigen::Index m = omega.size(), nt = t.size();
  History hist{Eigen::MatrixXd(m, nt), Eigen::MatrixXd(m, nt)};
  hist.displacement.col(0) = y0;
  hist.velocity.col(0) = v0;
  if (nt == 1) return hist;

  // A uniform grid needs one transition per mode; otherwise one per interval.
  const double h0 = t[1] - t[0];
  bool uniform = true;
  for (Eigen::Index k = 2; k < nt && uniform; ++k) {
    uniform = std::abs((t[k] - t[k - 1]) - h0) <= 1e-12 * std::abs(h0) + 1e-15 * std::abs(t[k]);
  }
  for (Eigen::Index j = 0; j < m; ++j) {
    StepTransition st = step_transition(omega[j], zeta[j], h0);
    Eigen::Vector2d z(y0[j], v0[j]);
    for (Eigen::Index k = 1; k < nt; ++k) {
      if (!uniform) st = step_transition(omega[j], zeta[j], t[k] - t[k - 1]);
      z = st.phi * z + st.g0 * f(j, k - 1) + st.g1 * (f(j, k) - f(j, k - 1));
      hist.displacement(j, k) = z[0];
      hist.velocity(j, k) = z[1];
    }
  }
  return hist;
}

namespace {

History to_physical(const Modes& modes, const History& modal, Output output) {
  History h;
  if (output != Output::velocity) h.displacement = detail::product(modes.shapes(), modal.displacement);
  if (output != Output::displacement) h.velocity = detail::product(modes.shapes(), modal.velocity);
  return h;
}

}  // namespace

History free_response(const Modes& modes, const Eigen::Ref<const Eigen::VectorXd>& t,
                      const Eigen::Ref<const Eigen::VectorXd>& x0,
                      const Eigen::Ref<const Eigen::VectorXd>& v0,
                      const Eigen::Ref<const Eigen::VectorXd>& zeta, TransformMethod method,
                      Output output) {
  check::size("x0", x0.size(), modes.dof(), "one entry per physical DOF");
  check::size("v0", v0.size(), modes.dof(), "one entry per physical DOF");
  const Eigen::VectorXd y0 = to_modal(modes, x0, method);
  const Eigen::VectorXd yd0 = to_modal(modes, v0, method);
  return to_physical(modes, modal_free_response(modes.omega(), zeta, y0, yd0, t), output);
}

History forced_response(const Modes& modes, const Eigen::Ref<const Eigen::VectorXd>& t,
                        const Eigen::Ref<const Eigen::MatrixXd>& force,
                        const Eigen::Ref<const Eigen::VectorXd>& x0,
                        const Eigen::Ref<const Eigen::VectorXd>& v0,
                        const Eigen::Ref<const Eigen::VectorXd>& zeta, TransformMethod method,
                      Output output) {
  check::size("x0", x0.size(), modes.dof(), "one entry per physical DOF");
  check::size("v0", v0.size(), modes.dof(), "one entry per physical DOF");
  check::size("force (rows)", force.rows(), modes.dof(), "one row per physical DOF");
  check::finite("force", force);
  const Eigen::VectorXd y0 = to_modal(modes, x0, method);
  const Eigen::VectorXd yd0 = to_modal(modes, v0, method);
  const Eigen::MatrixXd modal_force = detail::product(modes.shapes(), force, true);
  return to_physical(modes, modal_forced_response(modes.omega(), zeta, y0, yd0, t, modal_force),
                     output);
}

}  // namespace modalcpp
