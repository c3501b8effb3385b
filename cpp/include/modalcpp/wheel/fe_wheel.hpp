#pragma once
// A wheel given as a free-free finite element model (sparse M in kg, K in N/m): its band
// of modes, the modal wheel of the impact model built from them, the static elastic
// deformation under the axle load, and the physical -> modal transforms of the static
// state that the quiet start of the impact model can use.
//
// Load case (displacements positive DOWN, N): the static load W acts downward at the load
// DOFs (shared by the weights, summing to 1; the hub of a wheel) and the contact force W
// pushes the wheel up at the contact DOF. The load must balance on the rigid-body modes.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "modalcpp/modal/band_limit.hpp"
#include "modalcpp/modal/sparse_modes.hpp"
#include "modalcpp/wheel/modal_wheel.hpp"

namespace modalcpp {

/// How the physical static state X0 of the FE wheel becomes modal displacements y0.
enum class FeInitialMethod {
  modal_equilibrium,  // ModalWheel::quiet_start_modal: the exact equilibrium of the modal
                      // wheel (P^T M X_el on the flexible modes, the rigid part chosen so
                      // that the modal contact displacement is x_w0). The default.
  mass,               // y0 = P^T M X0 (paper Eq. 25) of the full static state X0
  least_squares,      // y0 = (P^T P)^-1 P^T X0: unweighted fit (Code_Aster's PROJ_VECT_BASE)
  rigid_only,         // the paper's simplification: rigid displacement only, flexible 0
};

FeInitialMethod fe_initial_method_from_string(const std::string& name);  ///< "mass", ...
/// The transform's name.
std::string to_string(FeInitialMethod method);

/// The static solution and how well it satisfies K x = F.
struct FeStaticSolution {
  Eigen::VectorXd displacement;  // X_el (m), M-orthogonal to the rigid-body modes
  double residual = 0.0;         // ||K X_el - F|| / ||F||
  double balance = 0.0;          // max_r |r^T F| / (W max|r|) over the rigid modes r
  int refinements = 0;           // iterative-refinement steps taken
};

/// A free-free FE wheel: mass (kg) and stiffness (N/m) matrices, its band of modes and the static solutions.
class FeWheel {
 public:
  /// mass, stiffness: n x n, full storage of both triangles (as solve_band_modes).
  /// contact_dof: index of the vertical (radial) DOF at the contact point, in [0, n).
  /// load_dofs: where W acts (distinct, in [0, n)); empty: at the contact DOF (the paper's
  ///   simplification: no static deformation). load_weights: the share of W at each load DOF
  ///   (finite, summing to 1 within 1e-12); empty: equal shares.
  /// band: the modes up to BandLimit::max_frequency_hz(f) (Hz, in [1, 1e5]) or
  ///   BandLimit::max_omega(w) (rad/s, the same band in rad/s); a plain number is
  ///   max_frequency_hz (Hz).
  /// damping: modal damping ratio (-, in [0, 1]), one value for every mode or one per mode
  ///   of the band (rigid modes included, their value is unused).
  /// The band's modes must lie in ModalWheel's ranges (a rigid-body mass of 1-1e5 kg,
  /// flexible modes of 1 Hz-100 kHz, |shapes| <= 10 m/sqrt(kg) at the contact and load):
  /// InvalidArgument naming mass (the FE matrices) otherwise, and its residual flexibility
  /// ModalWheel's (naming stiffness).
  /// include_residual: give the modal wheel the residual static flexibility of the
  ///   modes above the band (ModalWheel::with_residual_flexibility with
  ///   residual_flexibility() and load_residual_flexibility() below; true by default);
  ///   false: the band's modes only.
  FeWheel(const SparseMatrix& mass, const SparseMatrix& stiffness, Eigen::Index contact_dof,
          std::vector<Eigen::Index> load_dofs, Eigen::VectorXd load_weights, BandLimit band,
          const Eigen::VectorXd& damping = Eigen::VectorXd::Constant(1, 1e-3),
          bool include_residual = true);
  /// Solve the band of modes (band in Hz or rad/s) and the residual flexibility (m/N) of a free-free FE wheel.
  FeWheel(const SparseMatrix& mass, const SparseMatrix& stiffness, Eigen::Index contact_dof,
          std::vector<Eigen::Index> load_dofs = {}, Eigen::VectorXd load_weights = {},
          double max_frequency_hz = 5000.0,
          const Eigen::VectorXd& damping = Eigen::VectorXd::Constant(1, 1e-3),
          bool include_residual = true);
  /// The same with the modes already solved (they carry M and K).
  FeWheel(SparseModes modes, Eigen::Index contact_dof, std::vector<Eigen::Index> load_dofs = {},
          Eigen::VectorXd load_weights = {},
          const Eigen::VectorXd& damping = Eigen::VectorXd::Constant(1, 1e-3),
          bool include_residual = true);

  /// The band of modes.
  const SparseModes& modes() const { return modes_; }
  /// The modal wheel: omega, phi = P(contact, :), psi = sum_k w_k P(load_k, :), damping.
  const ModalWheel& modal_wheel() const { return wheel_; }
  /// The number of DOFs.
  Eigen::Index dof() const { return modes_.dof(); }
  /// The contact point's vertical DOF.
  Eigen::Index contact_dof() const { return contact_; }
  /// The DOFs where the static load acts.
  const std::vector<Eigen::Index>& load_dofs() const { return load_dofs_; }
  /// The load's shares at the load DOFs (dimensionless, summing to 1).
  const Eigen::VectorXd& load_weights() const { return load_weights_; }

  /// The load vector F (N): +W w_k at the load DOFs, -W at the contact DOF.
  Eigen::VectorXd load_vector(double load) const;
  /// The elastic deformation X_el (m) of the free-free body under F, relative to its
  /// rigid-body motion (M-orthogonal to the rigid modes). Solved with an LDL^T of
  /// K - sigma M (sigma < 0, a hundredth of the lowest flexible eigenvalue) and iterative
  /// refinement to ||K x - F|| <= 1e-10 ||F||. InvalidArgument naming load_dofs if F does
  /// not balance on the rigid modes (max |r^T F| > 1e-8 W max|r|); SolverError if the
  /// refinement does not converge.
  FeStaticSolution solve_static(double load) const;
  /// The elastic deformation (m) under the load W (N) at the load DOFs and W at the contact.
  Eigen::VectorXd static_deformation(double load) const { return solve_static(load).displacement; }
  /// X_el plus the rigid-body motion (the minimum-norm combination of the rigid modes, a
  /// vertical translation for a symmetric wheel) that puts the contact DOF at x_w0 (m).
  Eigen::VectorXd static_state(double x_w0, double load) const;
  /// Modal displacements y0 (one per mode of modes()) of the static state by `method`.
  Eigen::VectorXd initial_modal(FeInitialMethod method, double x_w0, double load) const;

  // The residual static flexibility at the contact point (inertia-relief style, rigid
  // modes removed), computed at construction whether or not the modal wheel carries it
  // (include_residual): x = G_el e_c, the free-free body's elastic response to a unit
  // force at the contact DOF balanced by its rigid-body inertia (K x = e_c - M R R^T e_c,
  // x M-orthogonal to the rigid modes R), then
  //   residual_flexibility()      r_cc = e_c^T x - sum_flexible phi_n^2 / omega_n^2,
  //   load_residual_flexibility() r_cl = w^T x   - sum_flexible phi_n psi_n / omega_n^2
  //     (w: the load shares),
  // the parts of the full model's static flexibility the band's modes do not carry
  // (G_el is symmetric, so w^T G_el e_c = e_c^T G_el w); static_flexibility() = e_c^T x,
  // the full model's. All in m/N. SolverError at construction if the static solve does
  // not converge.
  double residual_flexibility() const { return residual_.contact; }       ///< m/N, r_cc
  double load_residual_flexibility() const { return residual_.load; }     ///< m/N, r_cl
  double static_flexibility() const { return residual_.static_contact; }  ///< m/N
  /// Whether the modal wheel carries the residual flexibility (the constructor's switch).
  bool include_residual() const { return include_residual_; }

 private:
  SparseModes modes_;
  Eigen::Index contact_ = 0;
  std::vector<Eigen::Index> load_dofs_;
  Eigen::VectorXd load_weights_;
  Eigen::VectorXd damping_;
  ModalWheel wheel_;
  struct ResidualFlexibility {
    double contact = 0.0, load = 0.0, static_contact = 0.0;  // m/N
  };
  ResidualFlexibility residual_;
  bool include_residual_ = true;
  ResidualFlexibility compute_residual() const;
  // Solves K x = F for a rigid-balanced F (LDL^T of K - sigma M, iterative refinement),
  // x M-orthogonal to the rigid modes; `name` for the error message.
  FeStaticSolution solve_balanced(const Eigen::VectorXd& F, const char* name) const;
};

}  // namespace modalcpp
