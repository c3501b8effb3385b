// A wheel from a free-free FE model: band modes, modal wheel, static deformation under
// the axle load and the transforms of the static state into modal coordinates.
#include "modalcpp/wheel/fe_wheel.hpp"

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "modalcpp/core/ranges.hpp"
#include "modalcpp/core/validation.hpp"
#include "modalcpp/core/constants.hpp"

namespace modalcpp {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {
Index checked_dof(const std::string& name, Index dof, Index n) {
  if (dof < 0 || dof >= n) {
    std::ostringstream s;
    s << "must be a DOF index in [0, " << n << "), got " << dof;
    check::fail(name, s.str());
  }
  return dof;
}

std::vector<Index> checked_load_dofs(std::vector<Index> dofs, Index contact, Index n) {
  if (dofs.empty()) return {contact};
  for (std::size_t k = 0; k < dofs.size(); ++k) {
    checked_dof("load_dofs", dofs[k], n);
  }
  std::vector<Index> sorted = dofs;
  std::sort(sorted.begin(), sorted.end());
  const auto dup = std::adjacent_find(sorted.begin(), sorted.end());
  if (dup != sorted.end()) {
    std::ostringstream s;
    s << "must be distinct DOF indices, DOF " << *dup
      << " appears twice (give it its total share in load_weights instead)";
    check::fail("load_dofs", s.str());
  }
  return dofs;
}

VectorXd checked_weights(const VectorXd& weights, std::size_t count) {
  const Index m = static_cast<Index>(count);
  if (weights.size() == 0) return VectorXd::Constant(m, 1.0 / static_cast<double>(m));
  check::size("load_weights", weights.size(), m, "one per entry of load_dofs");
  check::finite("load_weights", weights);
  const double sum = weights.sum();
  if (!(std::abs(sum - 1.0) <= 1e-12)) {
    std::ostringstream s;
    s.precision(17);
    s << "must sum to 1 (the share of W at each load DOF), got a sum of " << sum
      << "; divide them by their sum";
    check::fail("load_weights", s.str());
  }
  return weights;
}

VectorXd checked_damping(const VectorXd& damping, Index modes) {
  if (damping.size() != 1 && damping.size() != modes) {
    std::ostringstream s;
    s << "must hold one ratio for every mode (size 1) or one per mode of the band (size "
      << modes << "), got size " << damping.size();
    check::fail("damping", s.str());
  }
  check::in_range("damping", damping, ranges::damping_ratio);
  return damping.size() == 1 ? VectorXd::Constant(modes, damping[0]) : damping;
}

// The band's top in the unit it was given in: [1, 1e5] Hz (ranges::wheel_frequency) or
// the same band in rad/s.
void check_band(const BandLimit& band) {
  const PhysicalRange& hz = ranges::wheel_frequency;
  if (std::string(band.unit()) == "Hz") {
    check::in_range(band.name(), band.value(), hz);
  } else {
    const PhysicalRange rad{kTwoPi * hz.lo, kTwoPi * hz.hi, "rad/s",
                            "a wheel band's top in rad/s (2 pi x 1 Hz to 2 pi x 100 kHz)"};
    check::in_range(band.name(), band.value(), rad);
  }
}

SparseModes solve_checked(const SparseMatrix& mass, const SparseMatrix& stiffness,
                          Index contact_dof, const std::vector<Index>& load_dofs,
                          const BandLimit& band) {
  // Cheap index checks before the (expensive) solve.
  checked_dof("contact_dof", contact_dof, mass.rows());
  checked_load_dofs(load_dofs, contact_dof, mass.rows());
  check_band(band);
  SparseModeOptions options;
  options.max_omega = band.omega();
  return solve_band_modes(mass, stiffness, options);
}

// Largest |psi_r - phi_r| over the rigid modes, relative to max |phi| (as ModalWheel's).
double rigid_imbalance(const SparseModes& modes, const VectorXd& phi, const VectorXd& psi,
                       Index* worst) {
  const double scale = phi.cwiseAbs().maxCoeff();
  double out = 0.0;
  for (Index i = 0; i < modes.count(); ++i) {
    if (!modes.is_rigid()[i]) continue;
    const double e = std::abs(psi[i] - phi[i]) / (scale > 0.0 ? scale : 1.0);
    if (e >= out) {
      out = e;
      if (worst != nullptr) *worst = i;
    }
  }
  return out;
}

ModalWheel wheel_of(const SparseModes& modes, Index contact, const std::vector<Index>& loads,
                    const VectorXd& weights, const VectorXd& damping) {
  if (!modes.is_rigid().any()) {
    check::fail("modes",
                "has no rigid-body mode; an FE wheel must be free-free (its rigid vertical "
                "translation carries the static displacement)");
  }
  const MatrixXd& P = modes.shapes();
  const VectorXd phi = P.row(contact).transpose();
  VectorXd psi = VectorXd::Zero(modes.count());
  for (std::size_t k = 0; k < loads.size(); ++k) {
    psi += weights[static_cast<Index>(k)] * P.row(loads[k]).transpose();
  }
  Index worst = 0;
  const double e = rigid_imbalance(modes, phi, psi, &worst);
  if (e > 1e-8) {
    std::ostringstream s;
    s << "W at the load DOFs and W at the contact DOF do not balance on rigid mode " << worst
      << " (relative imbalance " << e
      << "): the wheel would accelerate from the quiet start; load DOFs placed symmetrically "
         "about the vertical line through the contact point (e.g. all hub nodes, equal "
         "shares) balance";
    check::fail("load_dofs", s.str());
  }
  try {
    return ModalWheel::from_modes(modes.omega(), phi, damping, psi);
  } catch (const InvalidArgument& e) {
    // The modes' ranges (a wheel's mass, frequencies, shapes) come from the FE matrices.
    check::fail("mass", std::string("and stiffness give modes outside a wheel's ranges of "
                                    "validity (") + e.what() +
                            "); check the FE model's units (kg, N/m, m)");
  }
}

MatrixXd rigid_shapes(const SparseModes& modes) {
  MatrixXd R(modes.dof(), modes.is_rigid().count());
  Index j = 0;
  for (Index i = 0; i < modes.count(); ++i) {
    if (modes.is_rigid()[i]) R.col(j++) = modes.shapes().col(i);
  }
  return R;
}

}  // namespace

FeInitialMethod fe_initial_method_from_string(const std::string& name) {
  if (name == "modal_equilibrium") return FeInitialMethod::modal_equilibrium;
  if (name == "mass") return FeInitialMethod::mass;
  if (name == "least_squares") return FeInitialMethod::least_squares;
  if (name == "rigid_only") return FeInitialMethod::rigid_only;
  check::fail("method", "must be 'modal_equilibrium', 'mass', 'least_squares' or "
                        "'rigid_only', got '" + name + "'");
}

std::string to_string(FeInitialMethod method) {
  switch (method) {
    case FeInitialMethod::modal_equilibrium: return "modal_equilibrium";
    case FeInitialMethod::mass: return "mass";
    case FeInitialMethod::least_squares: return "least_squares";
    case FeInitialMethod::rigid_only: return "rigid_only";
  }
  return "unknown";
}

FeWheel::FeWheel(const SparseMatrix& mass, const SparseMatrix& stiffness, Index contact_dof,
                 std::vector<Index> load_dofs, VectorXd load_weights, BandLimit band,
                 const VectorXd& damping, bool include_residual)
    : FeWheel(solve_checked(mass, stiffness, contact_dof, load_dofs, band), contact_dof,
              std::move(load_dofs), std::move(load_weights), damping, include_residual) {}

FeWheel::FeWheel(const SparseMatrix& mass, const SparseMatrix& stiffness, Index contact_dof,
                 std::vector<Index> load_dofs, VectorXd load_weights, double max_frequency_hz,
                 const VectorXd& damping, bool include_residual)
    : FeWheel(mass, stiffness, contact_dof, std::move(load_dofs), std::move(load_weights),
              BandLimit::max_frequency_hz(max_frequency_hz), damping, include_residual) {}

FeWheel::FeWheel(SparseModes modes, Index contact_dof, std::vector<Index> load_dofs,
                 VectorXd load_weights, const VectorXd& damping, bool include_residual)
    : modes_(std::move(modes)),
      contact_(checked_dof("contact_dof", contact_dof, modes_.dof())),
      load_dofs_(checked_load_dofs(std::move(load_dofs), contact_, modes_.dof())),
      load_weights_(checked_weights(load_weights, load_dofs_.size())),
      damping_(checked_damping(damping, modes_.count())),
      wheel_(wheel_of(modes_, contact_, load_dofs_, load_weights_, damping_)),
      residual_(compute_residual()),
      include_residual_(include_residual) {
  if (include_residual_) {
    try {
      wheel_ = wheel_.with_residual_flexibility(std::max(0.0, residual_.contact), residual_.load);
    } catch (const InvalidArgument& e) {
      check::fail("stiffness",
                  std::string("gives a residual flexibility outside a wheel's range of "
                              "validity (") +
                      e.what() +
                      "); check the FE model's units (kg, N/m, m) or pass "
                      "include_residual=false");
    }
  }
}

FeWheel::ResidualFlexibility FeWheel::compute_residual() const {
  const MatrixXd R = rigid_shapes(modes_);
  VectorXd F = VectorXd::Zero(dof());
  F[contact_] = 1.0;
  // Balance the unit force by the rigid-body inertia: F - M R (R^T F) (R^T M R = I).
  F -= modes_.mass() * (R * R.row(contact_).transpose());
  const VectorXd x = solve_balanced(F, "contact_dof").displacement;
  ResidualFlexibility out;
  out.static_contact = x[contact_];
  double load_total = 0.0;
  for (std::size_t k = 0; k < load_dofs_.size(); ++k)
    load_total += load_weights_[static_cast<Index>(k)] * x[load_dofs_[k]];
  double modal_cc = 0.0, modal_cl = 0.0;
  const VectorXd& phi = wheel_.contact_shapes();
  const VectorXd& psi = wheel_.load_shapes();
  for (Index i = 0; i < modes_.count(); ++i) {
    if (modes_.is_rigid()[i]) continue;
    const double w2 = modes_.omega()[i] * modes_.omega()[i];
    modal_cc += phi[i] * phi[i] / w2;
    modal_cl += phi[i] * psi[i] / w2;
  }
  out.contact = out.static_contact - modal_cc;
  out.load = load_total - modal_cl;
  return out;
}

VectorXd FeWheel::load_vector(double load) const {
  check::finite("load", load);
  VectorXd F = VectorXd::Zero(dof());
  for (std::size_t k = 0; k < load_dofs_.size(); ++k) {
    F[load_dofs_[k]] += load * load_weights_[static_cast<Index>(k)];
  }
  F[contact_] -= load;  // the contact force pushes the wheel up
  return F;
}

FeStaticSolution FeWheel::solve_static(double load) const {
  FeStaticSolution out = solve_balanced(load_vector(load), "load");
  out.balance = rigid_imbalance(modes_, wheel_.contact_shapes(), wheel_.load_shapes(), nullptr);
  return out;
}

FeStaticSolution FeWheel::solve_balanced(const VectorXd& F, const char* name) const {
  FeStaticSolution out;
  out.displacement = VectorXd::Zero(dof());
  const double fnorm = F.norm();
  if (fnorm == 0.0) return out;  // W = 0, or the load at the contact DOF: no deformation
  const SparseMatrix& M = modes_.mass();
  const SparseMatrix& K = modes_.stiffness();
  // Shift: a hundredth of the lowest flexible eigenvalue of the band (refinement then
  // gains ~2 digits per step), else a tiny fraction of the largest K_ii / M_ii.
  double sigma = 0.0;
  for (Index i = 0; i < modes_.count(); ++i) {
    if (!modes_.is_rigid()[i]) {
      sigma = -1e-2 * modes_.omega()[i] * modes_.omega()[i];
      break;
    }
  }
  if (sigma == 0.0) {
    double q = 0.0;
    for (Index i = 0; i < dof(); ++i) q = std::max(q, K.coeff(i, i) / M.coeff(i, i));
    sigma = -1e-6 * q;
  }
  const SparseMatrix A = K - sigma * M;
  Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower, Eigen::AMDOrdering<int>> ldlt(A);
  if (ldlt.info() != Eigen::Success) {
    throw SolverError("FeWheel::solve_static: the LDL^T factorisation of K - sigma M failed "
                      "(sigma = " + std::to_string(sigma) + "); check that M is positive "
                      "definite and K positive semi-definite");
  }
  VectorXd& x = out.displacement;
  VectorXd r = F;
  double res = 1.0;
  for (int it = 0; it < 60; ++it) {
    x += ldlt.solve(r);
    r = F - K * x;
    const double next = r.norm() / fnorm;
    ++out.refinements;
    if (next <= 1e-14 || next >= 0.5 * res) {
      res = std::min(res, next);
      break;
    }
    res = next;
  }
  // Remove the rigid-body motion (round-off of the balance, amplified by 1/|sigma|).
  const MatrixXd R = rigid_shapes(modes_);
  x -= R * (R.transpose() * (M * x));
  out.residual = (K * x - F).norm() / fnorm;
  if (!(out.residual <= 1e-10)) {
    std::ostringstream s;
    s << "FeWheel::solve_static (" << name << "): iterative refinement stopped at a relative residual "
      << out.residual << " after " << out.refinements
      << " steps (wanted <= 1e-10); K may not be positive semi-definite or the load may "
         "not balance";
    throw SolverError(s.str());
  }
  return out;
}

VectorXd FeWheel::static_state(double x_w0, double load) const {
  check::finite("x_w0", x_w0);
  VectorXd x = static_deformation(load);
  const MatrixXd R = rigid_shapes(modes_);
  const VectorXd rc = R.row(contact_).transpose();
  const double sq = rc.squaredNorm();
  if (!(sq > 0.0)) {
    check::fail("contact_dof", "is not moved by any rigid-body mode; choose the vertical DOF "
                               "of the contact point");
  }
  x += R * (rc * ((x_w0 - x[contact_]) / sq));
  return x;
}

VectorXd FeWheel::initial_modal(FeInitialMethod method, double x_w0, double load) const {
  switch (method) {
    case FeInitialMethod::modal_equilibrium: return wheel_.quiet_start_modal(x_w0, load);
    case FeInitialMethod::rigid_only: return wheel_.rigid_displacement_modal(x_w0);
    case FeInitialMethod::mass: {
      const VectorXd X0 = static_state(x_w0, load);
      return modes_.shapes().transpose() * (modes_.mass() * X0);
    }
    case FeInitialMethod::least_squares: {
      const VectorXd X0 = static_state(x_w0, load);
      return modes_.shapes().colPivHouseholderQr().solve(X0);
    }
  }
  check::fail("method", "unknown FeInitialMethod");
}

}  // namespace modalcpp
