// Infinite rail (Euler-Bernoulli or Timoshenko) on a continuous two-layer support.
#include "modalcpp/track/rail_beam.hpp"

#include <cmath>
#include <complex>
#include <sstream>

#include "modalcpp/core/validation.hpp"
#include "modalcpp/core/constants.hpp"

namespace modalcpp {

namespace {

using cd = std::complex<double>;
void check_frequencies(const Eigen::VectorXd& f_hz) {
  check::finite("f_hz", f_hz);
  for (Eigen::Index k = 0; k < f_hz.size(); ++k) {
    if (!(f_hz[k] > 0.0)) {
      std::ostringstream s;
      s << "must be > 0, got " << f_hz[k] << " at index " << k;
      check::fail("f_hz", s.str());
    }
  }
}

// Euler-Bernoulli point receptance. k^4 = q / EI; the root with arg in (-pi/2, 0] makes
// e^{-k|x|} decay and e^{-i k |x|} decay or radiate outward (e^{i(w t - k x)}).
cd euler_bernoulli(cd EI, cd q) {
  const cd k4 = q / EI;
  double theta = std::arg(k4);
  if (theta > 0.0) theta -= 2.0 * kPi;  // into (-2 pi, 0]
  const cd k = std::polar(std::pow(std::abs(k4), 0.25), theta / 4.0);
  return -cd(1.0, 1.0) / (4.0 * EI * k * k * k);
}

// sqrt with Re >= 0 and, on the branch cut (Re == 0, undamped waves), Im >= 0, so that
// lambda = -sqrt(mu) = -i k (k > 0) is the outgoing wave e^{i (w t - k x)} for x > 0.
cd outgoing_sqrt(cd mu) {
  cd r = std::sqrt(mu);
  if (std::real(r) == 0.0 && std::imag(r) < 0.0) r = -r;
  return r;
}

// Timoshenko point receptance (derivation in rail_beam.hpp). For x > 0,
// w = sum W_j e^{lambda_j x}, psi = sum r_j W_j e^{lambda_j x}, r_j = lambda_j + q/(kGA lambda_j);
// psi(0+) = 0 and 2 kGA (w' - psi)(0+) = -F give the closed form.
cd timoshenko(cd EI, cd kGA, double rhoI, double w, cd q) {
  const cd a = kGA * EI;
  const cd b = kGA * rhoI * w * w + q * EI;
  const cd c = q * (rhoI * w * w - kGA);
  // Stable quadratic roots: t = -(b + sign sqrt(D)) / 2 without cancellation.
  cd sq = std::sqrt(b * b - 4.0 * a * c);
  if (std::real(std::conj(b) * sq) < 0.0) sq = -sq;
  const cd t = -0.5 * (b + sq);
  const cd mu1 = t / a;
  const cd mu2 = c / t;
  // Principal square root has Re >= 0; lambda = -sqrt(mu) decays (or, for Re = 0,
  // lambda = -i k with k > 0: an outgoing wave e^{i (w t - k x)}).
  const cd l1 = -outgoing_sqrt(mu1);
  const cd l2 = -outgoing_sqrt(mu2);
  return (l1 * l2 - q / kGA) / (2.0 * q * (l1 + l2));
}

}  // namespace

RailProperties RailProperties::uic60() {
  // 7850 kg/m^3 * 7.69e-3 m^2 = 60.4 kg/m.
  return RailProperties{2.1e11, 0.81e11, 7850.0, 7.69e-3, 3.055e-5, 0.4, 0.01};
}

SupportProperties SupportProperties::medium_pads() {
  return SupportProperties{350e6, 0.25, 162.0, 50e6, 1.0, 0.6};
}

void RailProperties::validate() const {
  check::positive("rail.youngs_modulus", youngs_modulus);
  check::positive("rail.shear_modulus", shear_modulus);
  check::positive("rail.density", density);
  check::positive("rail.area", area);
  check::positive("rail.second_moment", second_moment);
  check::positive("rail.shear_coefficient", shear_coefficient);
  check::non_negative("rail.loss_factor", loss_factor);
}

void SupportProperties::validate() const {
  check::positive("support.pad_stiffness", pad_stiffness);
  check::non_negative("support.pad_loss_factor", pad_loss_factor);
  check::positive("support.sleeper_mass", sleeper_mass);
  check::positive("support.ballast_stiffness", ballast_stiffness);
  check::non_negative("support.ballast_loss_factor", ballast_loss_factor);
  check::positive("support.sleeper_spacing", sleeper_spacing);
}

Eigen::VectorXcd support_stiffness_per_length(const SupportProperties& support,
                                              const Eigen::VectorXd& f_hz) {
  support.validate();
  check::non_negative("f_hz", f_hz);
  const double d = support.sleeper_spacing;
  const cd kp = cd(support.pad_stiffness, support.pad_stiffness * support.pad_loss_factor) / d;
  const cd kb =
      cd(support.ballast_stiffness, support.ballast_stiffness * support.ballast_loss_factor) / d;
  const double ms = support.sleeper_mass / d;
  Eigen::VectorXcd s(f_hz.size());
  for (Eigen::Index i = 0; i < f_hz.size(); ++i) {
    const double w = kTwoPi * f_hz[i];
    const cd lower = kb - ms * w * w;  // sleeper on ballast, per metre
    s[i] = kp * lower / (kp + lower);
  }
  return s;
}

Eigen::VectorXcd infinite_beam_receptance(const RailProperties& rail,
                                          const Eigen::VectorXd& f_hz,
                                          const Eigen::VectorXcd& support_stiffness,
                                          BeamTheory theory) {
  rail.validate();
  check_frequencies(f_hz);
  check::size("support_stiffness", support_stiffness.size(), f_hz.size(),
              "one per entry of f_hz");
  if (!support_stiffness.allFinite()) {
    check::fail("support_stiffness", "contains NaN or infinity; pass finite values only");
  }
  const cd loss(1.0, rail.loss_factor);
  const cd EI = rail.youngs_modulus * rail.second_moment * loss;
  const cd kGA = rail.shear_coefficient * rail.shear_modulus * rail.area * loss;
  const double m = rail.mass_per_length();
  const double rhoI = rail.density * rail.second_moment;
  Eigen::VectorXcd h(f_hz.size());
  for (Eigen::Index i = 0; i < f_hz.size(); ++i) {
    const double w = kTwoPi * f_hz[i];
    const cd q = m * w * w - support_stiffness[i];
    h[i] = theory == BeamTheory::euler_bernoulli ? euler_bernoulli(EI, q)
                                                 : timoshenko(EI, kGA, rhoI, w, q);
  }
  return h;
}

Eigen::VectorXcd infinite_rail_receptance(const RailProperties& rail,
                                          const SupportProperties& support,
                                          const Eigen::VectorXd& f_hz, BeamTheory theory) {
  rail.validate();
  support.validate();
  check_frequencies(f_hz);
  return infinite_beam_receptance(rail, f_hz, support_stiffness_per_length(support, f_hz),
                                  theory);
}

}  // namespace modalcpp
