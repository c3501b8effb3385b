// Sherman-Morrison and Woodbury for the oscillator Newton matrix (oscillator_newton.hpp).
#include "integrate/oscillator_newton.hpp"

#include <cmath>
#include <string>

#include "modalcpp/core/validation.hpp"

namespace modalcpp::detail {

OscillatorNewton::OscillatorNewton(const NewtonStructure& structure, Eigen::Index n)
    : n_(n),
      p_(static_cast<Eigen::Index>(structure.contacts.size())),
      m_(structure.varying_count),
      osc_(structure.oscillators),
      contacts_(structure.contacts),
      vd_(structure.varying_displacement_first),
      vv_(structure.varying_velocity_first) {
  if (p_ < 1) check::fail("newton_structure", "needs at least one contact");
  if (2 * static_cast<Eigen::Index>(osc_.size()) != n_)
    check::fail("newton_structure", "the oscillators must cover the state (" +
                                        std::to_string(osc_.size()) + " oscillators, " +
                                        std::to_string(n_) + " states)");
  const Eigen::Index no = static_cast<Eigen::Index>(osc_.size());
  i11_.resize(no);
  i12_.resize(no);
  i21_.resize(no);
  i22_.resize(no);
  ks_ = Eigen::VectorXd::Zero(p_);
  phis_ = Eigen::MatrixXd::Zero(m_, p_);
  if (p_ == 1) {
    z_ = Eigen::VectorXd::Zero(n_);
    b_fixed_ = Eigen::VectorXd::Zero(n_);
    const NewtonStructure::Contact& c = contacts_[0];
    for (Eigen::Index i = 0; i < c.shapes.size(); ++i)
      b_fixed_[c.velocity_first + i] = -c.shapes[i];
    for (const Oscillator& o : osc_) vel_of_.push_back(o.velocity);
  } else {
    Z_ = Eigen::MatrixXd::Zero(n_, p_);
  }
}

double OscillatorNewton::c_dot(Eigen::Index k, const double* x) const {
  double s = 0.0;
  const NewtonStructure::Contact& c = contacts_[static_cast<std::size_t>(k)];
  const Eigen::Index o = c.displacement_first;
  for (Eigen::Index i = 0; i < c.shapes.size(); ++i) s += c.shapes[i] * x[o + i];
  for (Eigen::Index j = 0; j < m_; ++j) s -= phis_(j, k) * x[vd_ + j];
  return s;
}

void OscillatorNewton::dinv(const double* r, double* x) const {
  for (std::size_t o = 0; o < osc_.size(); ++o) {
    const double a = r[osc_[o].displacement], v = r[osc_[o].velocity];
    x[osc_[o].displacement] = i11_[o] * a + i12_[o] * v;
    x[osc_[o].velocity] = i21_[o] * a + i22_[o] * v;
  }
}

bool OscillatorNewton::setup(double gamma, const double* data) {
  for (Eigen::Index k = 0; k < p_; ++k) ks_[k] = data[k];
  for (Eigen::Index k = 0; k < p_; ++k)
    for (Eigen::Index j = 0; j < m_; ++j) phis_(j, k) = data[p_ + k * m_ + j];
  const std::size_t no = osc_.size();
  for (std::size_t o = 0; o < no; ++o) {
    // D block [[1, -g], [g w2, 1 + g c]].
    const double w2 = osc_[o].omega2, cw = osc_[o].two_zeta_omega;
    const double det = 1.0 + gamma * cw + gamma * gamma * w2;
    i11_[o] = (1.0 + gamma * cw) / det;
    i12_[o] = gamma / det;
    i21_[o] = -gamma * w2 / det;
    i22_[o] = 1.0 / det;
  }
  if (p_ == 1) {
    // u = -gamma k b has only velocity entries: z = D^-1 u per oscillator.
    const double k = ks_[0];
    Eigen::VectorXd& b = b_fixed_;
    for (Eigen::Index j = 0; j < m_; ++j) b[vv_ + j] = phis_(j, 0);
    for (std::size_t o = 0; o < no; ++o) {
      const double u = -gamma * k * b[vel_of_[o]];
      z_[osc_[o].displacement] = i12_[o] * u;
      z_[osc_[o].velocity] = i22_[o] * u;
    }
    denom_ = 1.0 + c_dot(0, z_.data());
    return std::isfinite(denom_) && denom_ != 0.0;
  }
  Eigen::VectorXd u(n_);
  for (Eigen::Index k = 0; k < p_; ++k) {
    // u_k = -gamma k_k b_k: b_k = -shapes at its velocities, +phi_k at the shared ones.
    u.setZero();
    const NewtonStructure::Contact& c = contacts_[static_cast<std::size_t>(k)];
    for (Eigen::Index i = 0; i < c.shapes.size(); ++i)
      u[c.velocity_first + i] = gamma * ks_[k] * c.shapes[i];
    for (Eigen::Index j = 0; j < m_; ++j) u[vv_ + j] = -gamma * ks_[k] * phis_(j, k);
    dinv(u.data(), Z_.col(k).data());
  }
  Eigen::MatrixXd S = Eigen::MatrixXd::Identity(p_, p_);
  for (Eigen::Index i = 0; i < p_; ++i)
    for (Eigen::Index k = 0; k < p_; ++k) S(i, k) += c_dot(i, Z_.col(k).data());
  small_.compute(S);
  return S.allFinite() && std::abs(small_.determinant()) > 0.0;
}

void OscillatorNewton::solve(const double* r, double* x) const {
  dinv(r, x);
  if (p_ == 1) {
    const double s = c_dot(0, x) / denom_;
    for (Eigen::Index i = 0; i < n_; ++i) x[i] -= z_[i] * s;
    return;
  }
  Eigen::VectorXd vt(p_);
  for (Eigen::Index k = 0; k < p_; ++k) vt[k] = c_dot(k, x);
  const Eigen::VectorXd y = small_.solve(vt);
  for (Eigen::Index i = 0; i < n_; ++i) x[i] -= Z_.row(i).dot(y);
}

}  // namespace modalcpp::detail
