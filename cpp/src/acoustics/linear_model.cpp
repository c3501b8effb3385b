// The linear frequency-domain wheel/rail model of an ImpactModel (see wheel_rail_noise.hpp).
#include <Eigen/LU>
#include <cmath>
#include <complex>

#include "acoustics/internal.hpp"
#include "modalcpp/acoustics/wheel_rail_noise.hpp"
#include "modalcpp/core/constants.hpp"
#include "modalcpp/core/validation.hpp"

namespace modalcpp::acoustics {

using cd = std::complex<double>;

Eigen::MatrixXcd wheel_modal_receptances(const ModalWheel& wheel, const Eigen::VectorXd& f_hz) {
  const Eigen::VectorXd& om = wheel.omega();
  const Eigen::VectorXd& phi = wheel.contact_shapes();
  const Eigen::VectorXd& zeta = wheel.damping();
  Eigen::MatrixXcd out(f_hz.size(), om.size());
  for (Eigen::Index i = 0; i < f_hz.size(); ++i) {
    const double w = kTwoPi * f_hz[i];
    for (Eigen::Index m = 0; m < om.size(); ++m)
      out(i, m) = phi[m] * phi[m] / cd(om[m] * om[m] - w * w, 2.0 * zeta[m] * om[m] * w);
  }
  return out;
}

LinearResponse linear_response(const ImpactModel& model, const Eigen::VectorXd& f_hz) {
  check::finite("f_hz", f_hz);
  for (Eigen::Index i = 0; i < f_hz.size(); ++i)
    if (!(f_hz[i] > 0.0)) check::fail("f_hz", "must be positive (Hz)");
  LinearResponse r;
  r.frequency = f_hz;
  r.wheel = model.wheel().receptance(f_hz);
  // A moving modal track: its receptance at the contact point of t = 0 (the linear model
  // is time-invariant); any other track: the state-space receptance at the contact point.
  const ModalTrack* mt = model.modal_track();
  r.rail = mt ? mt->receptance(f_hz, model.contact_position(0.0)) : model.track().receptance(f_hz);
  const double kh = model.contact().linear_stiffness(model.load());
  r.contact = Eigen::VectorXcd::Constant(f_hz.size(), cd(1.0 / kh, 0.0));
  r.total = r.wheel + r.rail + r.contact;
  r.force = (-1.0 / r.total.array()).matrix();
  r.wheel_velocity.resize(f_hz.size());
  r.rail_velocity.resize(f_hz.size());
  for (Eigen::Index i = 0; i < f_hz.size(); ++i) {
    const cd iw(0.0, kTwoPi * f_hz[i]);
    r.wheel_velocity[i] = -iw * r.wheel[i] * r.force[i];
    r.rail_velocity[i] = iw * r.rail[i] * r.force[i];
  }
  r.wheel_modes = wheel_modal_receptances(model.wheel(), f_hz);
  return r;
}

}  // namespace modalcpp::acoustics
