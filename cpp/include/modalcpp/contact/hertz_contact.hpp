#pragma once
// Non-linear Hertzian contact spring (paper Eq. 29): f = c_h * delta^1.5 for delta > 0,
// zero otherwise (loss of contact). delta = x_w - x_r - r (m, positive = compression).
#include <cmath>

namespace modalcpp {

class HertzContact {
 public:
  // c_h in N/m^1.5; 9.41e10 is steel on steel, R_wheel 0.46 m, R_rail head 0.30 m.
  explicit HertzContact(double c_h = 9.41e10);

  double c_h() const { return c_h_; }
  double force(double delta) const { return delta > 0.0 ? c_h_ * delta * std::sqrt(delta) : 0.0; }
  // df/ddelta = 1.5 c_h sqrt(delta) (zero out of contact).
  double stiffness(double delta) const { return delta > 0.0 ? 1.5 * c_h_ * std::sqrt(delta) : 0.0; }
  // Static compression under load W (N): (W / c_h)^(2/3).
  double static_compression(double load) const;
  // Linearised stiffness at load W: 1.5 c_h^(2/3) W^(1/3).
  double linear_stiffness(double load) const;

 private:
  double c_h_;
};

}  // namespace modalcpp
