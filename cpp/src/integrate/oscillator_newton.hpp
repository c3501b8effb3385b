#pragma once
// CVODE's Newton matrix for a system of damped oscillators coupled by its contacts
// (NewtonStructure::Kind::oscillators), solved by its structure (internal).
//
// J = J0 + sum_k k_k b_k c_k^T: J0 block diagonal (a 2x2 block [[0, 1], [-omega^2,
// -2 zeta omega]] per oscillator), k_k the contact stiffness, c_k = d delta_k / ds (the
// fixed shapes on its displacements, minus the varying shapes phi_k on the shared ones)
// and b_k = d s' / d f_k (minus the fixed shapes on its velocities, plus phi_k). With
// D = I - gamma J0 (2x2 inverses per oscillator) and U = -gamma [k_1 b_1, ..., k_p b_p],
// V = [c_1, ..., c_p], the Newton matrix I - gamma J = D + U V^T is solved by
//   p = 1:  Sherman-Morrison, x = D^-1 r - z (c^T D^-1 r) / (1 + c^T z), z = D^-1 u;
//   p > 1:  Woodbury, x = D^-1 r - Z (I + V^T Z)^-1 V^T D^-1 r, Z = D^-1 U;
// O(n p) per setup and per solve. Used for a wheel on a moving modal track (p = 1) and
// several wheels on one (MultiWheelModel).
#include <Eigen/Core>
#include <Eigen/LU>
#include <vector>

#include "modalcpp/integrate/contact_system.hpp"

namespace modalcpp::detail {

class OscillatorNewton {
 public:
  // The structure (kind oscillators; every state in exactly one oscillator).
  OscillatorNewton(const NewtonStructure& structure, Eigen::Index n);

  // Factor I - gamma J for the Jacobian data (NewtonStructure::data_size() numbers, as
  // written by ContactSystem::Run::newton_data). false: singular or not finite.
  bool setup(double gamma, const double* data);
  // x = (I - gamma J)^-1 r for the last setup (x and r must not overlap).
  void solve(const double* r, double* x) const;

 private:
  // c_k^T x
  double c_dot(Eigen::Index k, const double* x) const;
  // x = D^-1 r
  void dinv(const double* r, double* x) const;
  Eigen::Index n_, p_, m_;
  std::vector<Oscillator> osc_;
  std::vector<NewtonStructure::Contact> contacts_;
  Eigen::Index vd_, vv_;                   // first varying displacement, velocity
  Eigen::VectorXd ks_;                     // per contact, from the data
  Eigen::MatrixXd phis_;                   // m x p varying shapes, from the data
  Eigen::VectorXd i11_, i12_, i21_, i22_;  // per oscillator, the inverse 2x2 block
  Eigen::VectorXd z_;                      // p = 1: D^-1 u
  double denom_ = 1.0;                     // p = 1: 1 + c^T z
  Eigen::MatrixXd Z_;                      // p > 1: n x p
  Eigen::PartialPivLU<Eigen::MatrixXd> small_;
  std::vector<Eigen::Index> vel_of_;       // oscillator -> its velocity index
  Eigen::VectorXd b_fixed_;                // the fixed part of b (p = 1), dense
};

}  // namespace modalcpp::detail
