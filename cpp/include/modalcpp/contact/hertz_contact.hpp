#pragma once
// Non-linear Hertzian contact spring (paper Eq. 29): f = c_h * delta^1.5 for delta > 0,
// zero otherwise (loss of contact). delta = x_w - x_r - r (m, positive = compression).
#include <Eigen/Core>
#include <cmath>

namespace modalcpp {

/// The non-linear Hertzian contact spring f = c_h delta^1.5 (N, m; paper Eq. 29).
class HertzContact {
 public:
  /// c_h in N/m^1.5; 9.41e10 is steel on steel (E 2.1e11 Pa, Poisson 0.3), R_wheel 0.46 m,
  /// R_rail head 0.30 m, by Hertz's theory of elliptical contact (K.L. Johnson, Contact
  /// Mechanics, Cambridge University Press 1985, ch. 4).
  /// Range of validity [1e8, 1e13] N/m^1.5 (core/ranges.hpp; InvalidArgument naming c_h).
  explicit HertzContact(double c_h = 9.41e10);

  /// The Hertz constant c_h (N/m^1.5).
  double c_h() const { return c_h_; }
  /// f (N) at compression delta (m): 0 for delta <= 0; NaN for a NaN delta (a diverged
  /// state must not look like a loss of contact).
  double force(double delta) const {
    if (delta > 0.0) return c_h_ * delta * std::sqrt(delta);
    return delta <= 0.0 ? 0.0 : delta;
  }
  /// df/ddelta = 1.5 c_h sqrt(delta) (zero out of contact, NaN for a NaN delta).
  double stiffness(double delta) const {
    if (delta > 0.0) return 1.5 * c_h_ * std::sqrt(delta);
    return delta <= 0.0 ? 0.0 : delta;
  }
  /// Element-wise force(delta) and stiffness(delta) of a vector of compressions.
  Eigen::VectorXd force(const Eigen::Ref<const Eigen::VectorXd>& delta) const;
  /// Element-wise stiffness(delta) (N/m) of compressions delta (m).
  Eigen::VectorXd stiffness(const Eigen::Ref<const Eigen::VectorXd>& delta) const;
  /// The Hertz spring in series with a (residual) flexibility c (m/N, >= 0): given the
  /// free compression u (m; the compression the spring would have with c = 0), the force
  /// f >= 0 solving f = c_h (u - c f)^1.5, i.e. delta = u - c f with f = force(delta).
  /// 0 for u <= 0, NaN for a NaN u; c == 0 gives force(u) exactly. Solved by safeguarded
  /// Newton on the monotone convex h(s) = s^2 + c c_h s^3 - u in s = sqrt(delta), started
  /// from the linearised series spring and kept in a bracket (bisection otherwise).
  /// `delta` (if not null) receives the Hertz compression u - c f.
  double series_force(double u, double c, double* delta = nullptr) const {
    if (c == 0.0) {
      if (delta != nullptr) *delta = u;
      return force(u);
    }
    return series_force_solve(u, c, delta);
  }
  /// df/du of series_force: k / (1 + k c) with k = stiffness(delta) the Hertz tangent at
  /// the Hertz compression delta (m) of that solution.
  double series_stiffness(double delta, double c) const {
    const double k = stiffness(delta);
    return c == 0.0 ? k : k / (1.0 + k * c);
  }
  /// Static compression under load W (N): (W / c_h)^(2/3).
  double static_compression(double load) const;
  /// Linearised stiffness at load W: 1.5 c_h^(2/3) W^(1/3).
  double linear_stiffness(double load) const;

 private:
  double series_force_solve(double u, double c, double* delta) const;
  double c_h_;
};

}  // namespace modalcpp
