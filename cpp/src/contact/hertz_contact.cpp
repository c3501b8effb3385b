// Non-linear Hertzian contact spring (paper Eq. 29).
#include "modalcpp/contact/hertz_contact.hpp"

#include <cmath>

#include "modalcpp/core/validation.hpp"

namespace modalcpp {

HertzContact::HertzContact(double c_h) : c_h_(c_h) { check::positive("c_h", c_h); }

Eigen::VectorXd HertzContact::force(const Eigen::Ref<const Eigen::VectorXd>& delta) const {
  return delta.unaryExpr([this](double d) { return force(d); });
}

Eigen::VectorXd HertzContact::stiffness(const Eigen::Ref<const Eigen::VectorXd>& delta) const {
  return delta.unaryExpr([this](double d) { return stiffness(d); });
}

double HertzContact::static_compression(double load) const {
  check::non_negative("load", load);
  return std::cbrt((load / c_h_) * (load / c_h_));
}

double HertzContact::linear_stiffness(double load) const {
  check::non_negative("load", load);
  return 1.5 * std::pow(c_h_, 2.0 / 3.0) * std::cbrt(load);
}

}  // namespace modalcpp
