// Modal wheel at the contact point (paper Eq. 26-28).
#include "modalcpp/wheel/modal_wheel.hpp"

#include <cmath>
#include <complex>
#include <sstream>

#include "modalcpp/core/ranges.hpp"
#include "modalcpp/core/validation.hpp"
#include "modalcpp/core/constants.hpp"

namespace modalcpp {

namespace {

// A flexible mode's omega (rad/s) must lie in the range of wheel frequencies; a rigid
// one is exactly 0.
void check_flexible_omega(const Eigen::VectorXd& omega) {
  const double lo = kTwoPi * ranges::wheel_frequency.lo, hi = kTwoPi * ranges::wheel_frequency.hi;
  for (Eigen::Index i = 0; i < omega.size(); ++i) {
    if (omega[i] != 0.0 && !(omega[i] >= lo && omega[i] <= hi)) {
      std::ostringstream s;
      s << "must be exactly 0 (a rigid mode) or in [" << lo << ", " << hi
        << "] rad/s (" << ranges::wheel_frequency.lo << " to " << ranges::wheel_frequency.hi
        << " Hz, " << ranges::wheel_frequency.what << "), got " << omega[i]
        << " rad/s at index " << i << "; set rigid-body modes to exactly 0";
      check::fail("omega", s.str());
    }
  }
}

}  // namespace

ModalWheel::ModalWheel(double mass, const Eigen::VectorXd& frequencies_hz,
                       const Eigen::VectorXd& modal_masses, const Eigen::VectorXd& damping) {
  set_modal_masses(mass, frequencies_hz, true, modal_masses, damping);
}

ModalWheel ModalWheel::from_modal_masses(double mass, const Eigen::VectorXd& omega,
                                         const Eigen::VectorXd& modal_masses,
                                         const Eigen::VectorXd& damping) {
  ModalWheel w;
  w.set_modal_masses(mass, omega, false, modal_masses, damping);
  return w;
}

void ModalWheel::set_modal_masses(double mass, const Eigen::VectorXd& frequencies, bool in_hz,
                                  const Eigen::VectorXd& modal_masses,
                                  const Eigen::VectorXd& damping) {
  const std::string name = in_hz ? "frequencies_hz" : "omega";
  check::in_range("mass", mass, ranges::wheel_mass);
  if (in_hz) {
    check::in_range(name, frequencies, ranges::wheel_frequency);
  } else {
    // Flexible modes only (the rigid one is built from mass): in the wheel band in rad/s.
    const PhysicalRange rad{kTwoPi * ranges::wheel_frequency.lo,
                            kTwoPi * ranges::wheel_frequency.hi, "rad/s",
                            "a flexible wheel mode's natural frequency in rad/s"};
    check::in_range(name, frequencies, rad);
  }
  check::size("modal_masses", modal_masses.size(), frequencies.size(),
              "one per entry of " + name);
  check::in_range("modal_masses", modal_masses, ranges::wheel_modal_mass);
  check::size("damping", damping.size(), frequencies.size(), "one per entry of " + name);
  check::in_range("damping", damping, ranges::damping_ratio);

  const Eigen::Index n = frequencies.size() + 1;
  omega_.resize(n);
  phi_.resize(n);
  zeta_.resize(n);
  omega_[0] = 0.0;
  phi_[0] = 1.0 / std::sqrt(mass);
  zeta_[0] = 0.0;  // a rigid mode has no modal damping term (2 zeta omega = 0)
  for (Eigen::Index i = 1; i < n; ++i) {
    omega_[i] = in_hz ? kTwoPi * frequencies[i - 1] : frequencies[i - 1];
    phi_[i] = 1.0 / std::sqrt(modal_masses[i - 1]);
    zeta_[i] = damping[i - 1];
  }
  psi_ = phi_;
}

ModalWheel ModalWheel::from_modes(const Eigen::VectorXd& omega,
                                  const Eigen::VectorXd& contact_shapes,
                                  const Eigen::VectorXd& damping) {
  if (omega.size() == 0) {
    check::fail("omega", "must hold at least one mode (a rigid one, omega == 0)");
  }
  check::non_negative("omega", omega);
  check_flexible_omega(omega);
  check::size("contact_shapes", contact_shapes.size(), omega.size(), "one per mode in omega");
  check::finite("contact_shapes", contact_shapes);
  check::in_range("contact_shapes", contact_shapes, ranges::wheel_shape);
  check::size("damping", damping.size(), omega.size(), "one per mode in omega");
  check::in_range("damping", damping, ranges::damping_ratio);

  double rigid_sq = 0.0;
  Eigen::Index rigid_count = 0;
  for (Eigen::Index i = 0; i < omega.size(); ++i) {
    if (omega[i] == 0.0) {
      ++rigid_count;
      rigid_sq += contact_shapes[i] * contact_shapes[i];
    }
  }
  if (rigid_count == 0) {
    check::fail("omega",
                "has no rigid mode (omega == 0); the rigid mode carries the static "
                "displacement, so include it (phi = 1/sqrt(mass) for a free wheel)");
  }
  if (!(rigid_sq > 0.0)) {
    check::fail("contact_shapes",
                "is zero for every rigid mode (omega == 0); a rigid mode must move the "
                "contact point");
  }
  // The rigid modes' shapes at the contact point carry the body's mass: for a free body
  // translating, sum phi_r^2 = 1 / mass.
  if (!(1.0 / rigid_sq >= ranges::wheel_mass.lo && 1.0 / rigid_sq <= ranges::wheel_mass.hi)) {
    std::ostringstream s;
    s << "give a rigid-body mass 1 / sum(phi_r^2) = " << 1.0 / rigid_sq
      << " kg at the contact point (sum over the rigid modes, omega == 0), outside ["
      << ranges::wheel_mass.lo << ", " << ranges::wheel_mass.hi << "] kg ("
      << ranges::wheel_mass.what << "); check the mass normalisation of the shapes";
    check::fail("contact_shapes", s.str());
  }

  ModalWheel w;
  w.omega_ = omega;
  w.phi_ = contact_shapes;
  w.zeta_ = damping;
  w.psi_ = contact_shapes;
  return w;
}

ModalWheel ModalWheel::from_modes(const Eigen::VectorXd& omega,
                                  const Eigen::VectorXd& contact_shapes,
                                  const Eigen::VectorXd& damping,
                                  const Eigen::VectorXd& load_shapes) {
  ModalWheel w = from_modes(omega, contact_shapes, damping);
  check::size("load_shapes", load_shapes.size(), omega.size(), "one per mode in omega");
  check::finite("load_shapes", load_shapes);
  check::in_range("load_shapes", load_shapes, ranges::wheel_shape);
  const double scale = contact_shapes.cwiseAbs().maxCoeff();
  for (Eigen::Index i = 0; i < omega.size(); ++i) {
    if (omega[i] == 0.0 && std::abs(load_shapes[i] - contact_shapes[i]) > 1e-8 * scale) {
      std::ostringstream s;
      s << "W at the load and W at the contact do not balance on rigid mode " << i
        << " (load shape " << load_shapes[i] << ", contact shape " << contact_shapes[i]
        << "): the body would accelerate from the quiet start; put the load where it "
           "balances the contact force (e.g. on the vertical line through the contact "
           "point, shared symmetrically over the hub)";
      check::fail("load_shapes", s.str());
    }
  }
  w.psi_ = load_shapes;
  return w;
}

ModalWheel::ModalMassTable ModalWheel::representative_table() {
  // REPRESENTATIVE wheel, NOT MEASURED. The paper's FE mode table is not available; these
  // numbers only follow what is published of ~920 mm wheels (D.J. Thompson, "Wheel-rail
  // noise generation, part II: wheel vibration", J. Sound Vib. 161 (1993) 401-419, and
  // Railway Noise and Vibration, Elsevier 2009, ch. 5): radial modes 1-5 kHz a few
  // hundred Hz apart, modal masses of the order of the rim mass, damping ~1e-2 (no nodal
  // diameter), ~1e-3 (one), ~1e-4 (two or more).
  //   f (Hz):          1150 1560 1980 2380 2700 3050 3390 3700 4010 4320 4640 4950
  //   modal mass (kg):  320  250  180  140  220  120  160  110  200  130  170  150
  //   damping ratio:   1e-2 1e-3 then 1e-4 for the remaining ten.
  // Total (rigid-mode) mass 600 kg as in the paper.
  ModalMassTable t;
  t.mass = 600.0;
  t.frequencies_hz.resize(12);
  t.modal_masses.resize(12);
  t.damping.resize(12);
  t.frequencies_hz << 1150, 1560, 1980, 2380, 2700, 3050, 3390, 3700, 4010, 4320, 4640, 4950;
  t.modal_masses << 320, 250, 180, 140, 220, 120, 160, 110, 200, 130, 170, 150;
  t.damping.setConstant(1e-4);
  t.damping[0] = 1e-2;
  t.damping[1] = 1e-3;
  return t;
}

ModalWheel ModalWheel::representative() {
  const ModalMassTable t = representative_table();
  return ModalWheel(t.mass, t.frequencies_hz, t.modal_masses, t.damping);
}

Eigen::VectorXcd ModalWheel::receptance(const Eigen::VectorXd& f_hz) const {
  check::finite("f_hz", f_hz);
  const bool has_rigid = is_rigid().any();
  for (Eigen::Index k = 0; k < f_hz.size(); ++k) {
    if (f_hz[k] < 0.0 || (has_rigid && f_hz[k] == 0.0)) {
      std::ostringstream s;
      s << "must be > 0 (the wheel has a rigid mode, infinite receptance at 0 Hz), got "
        << f_hz[k] << " at index " << k;
      check::fail("f_hz", s.str());
    }
  }
  Eigen::VectorXcd h(f_hz.size());
  for (Eigen::Index k = 0; k < f_hz.size(); ++k) {
    const double w = kTwoPi * f_hz[k];
    std::complex<double> sum = 0.0;
    for (Eigen::Index n = 0; n < omega_.size(); ++n) {
      const double wn = omega_[n];
      const std::complex<double> den(wn * wn - w * w, 2.0 * zeta_[n] * wn * w);
      sum += phi_[n] * phi_[n] / den;
    }
    h[k] = sum + r_cc_;
  }
  return h;
}

Eigen::VectorXd ModalWheel::rigid_displacement_modal(double x_w0) const {
  check::finite("x_w0", x_w0);
  const auto rigid = is_rigid();
  double sq = 0.0;
  for (Eigen::Index n = 0; n < omega_.size(); ++n) {
    if (rigid[n]) sq += phi_[n] * phi_[n];
  }
  Eigen::VectorXd y = Eigen::VectorXd::Zero(omega_.size());
  for (Eigen::Index n = 0; n < omega_.size(); ++n) {
    if (rigid[n]) y[n] = phi_[n] * x_w0 / sq;
  }
  return y;
}

Eigen::VectorXd ModalWheel::static_deformation_modal(double load) const {
  check::finite("load", load);
  Eigen::VectorXd y = Eigen::VectorXd::Zero(omega_.size());
  for (Eigen::Index n = 0; n < omega_.size(); ++n) {
    if (omega_[n] > 0.0) y[n] = load * (psi_[n] - phi_[n]) / (omega_[n] * omega_[n]);
  }
  return y;
}

Eigen::VectorXd ModalWheel::quiet_start_modal(double x_w0, double load) const {
  check::finite("x_w0", x_w0);
  Eigen::VectorXd y = static_deformation_modal(load);
  const double target = has_residual_flexibility() ? x_w0 - residual_displacement(load, load)
                                                   : x_w0;
  return y + rigid_displacement_modal(target - phi_.dot(y));
}

ModalWheel ModalWheel::with_residual_flexibility(double contact, double load) const {
  check::in_range("contact", contact, ranges::residual_flexibility);
  check::in_range("load", load, ranges::load_residual_flexibility);
  ModalWheel w = *this;
  w.r_cc_ = contact;
  w.r_cl_ = load;
  return w;
}

}  // namespace modalcpp
