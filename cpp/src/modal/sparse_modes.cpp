#include "modalcpp/modal/sparse_modes.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <optional>
#include <cstdint>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "modal/shift_invert_lanczos.hpp"
#include "modal/shifted_factor.hpp"
#include "modal/mumps_inertia.hpp"
#include "modal/sparse_band_solver.hpp"
#include "modalcpp/core/validation.hpp"
#include "modalcpp/core/constants.hpp"

namespace modalcpp {

using detail::fmt;
using detail::ShiftedFactor;
using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

SparseModes::SparseModes(VectorXd omega, MatrixXd shapes,
                         Eigen::Array<bool, Eigen::Dynamic, 1> is_rigid, VectorXd residuals,
                         SparseSolveReport report, SparseMatrix mass, SparseMatrix stiffness)
    : omega_(std::move(omega)),
      shapes_(std::move(shapes)),
      rigid_(std::move(is_rigid)),
      residuals_(std::move(residuals)),
      report_(std::move(report)),
      mass_(std::move(mass)),
      stiffness_(std::move(stiffness)) {
  if (shapes_.cols() != omega_.size() || rigid_.size() != omega_.size() ||
      residuals_.size() != omega_.size() || mass_.rows() != shapes_.rows() ||
      stiffness_.rows() != shapes_.rows()) {
    throw InvalidArgument(
        "SparseModes: omega, shapes, is_rigid, residuals, mass and stiffness sizes disagree");
  }
}

Eigen::MatrixXd SparseModes::to_physical(const Eigen::Ref<const Eigen::MatrixXd>& y) const {
  check::size("y (rows)", y.rows(), count(), "one row per mode");
  return shapes_ * y;
}

VectorXd SparseModes::frequency_hz() const { return omega_ / (2.0 * M_PI); }

Eigen::VectorXcd SparseModes::receptance(const VectorXd& f_hz, Eigen::Index dof_out,
                                         Eigen::Index dof_in, const VectorXd& damping) const {
  const VectorXd& zeta = damping;
  for (auto [name, d] : {std::pair<const char*, Eigen::Index>{"dof_out", dof_out},
                         std::pair<const char*, Eigen::Index>{"dof_in", dof_in}}) {
    if (d < 0 || d >= dof()) {
      check::fail(name, "DOF index " + std::to_string(d) + " outside 0.." +
                            std::to_string(dof() - 1));
    }
  }
  check::finite("f_hz", f_hz);
  for (Eigen::Index j = 0; j < f_hz.size(); ++j)
    if (!(f_hz[j] > 0.0)) check::fail("f_hz", "frequencies must be positive (Hz)");
  if (zeta.size() != 1) check::size("damping", zeta.size(), count(), "1 or one per mode");
  check::non_negative("damping", zeta);
  Eigen::VectorXcd h = Eigen::VectorXcd::Zero(f_hz.size());
  for (Eigen::Index k = 0; k < count(); ++k) {
    const double num = shapes_(dof_out, k) * shapes_(dof_in, k);
    const double z = zeta.size() == 1 ? zeta[0] : zeta[k];
    const double wk = omega_[k];
    for (Eigen::Index j = 0; j < f_hz.size(); ++j) {
      const double w = 2.0 * M_PI * f_hz[j];
      h[j] += num / std::complex<double>(wk * wk - w * w, 2.0 * z * wk * w);
    }
  }
  return h;
}

namespace {

// ---------------------------------------------------------------- input checks

void check_sparse(const std::string& name, const SparseMatrix& A) {
  if (A.rows() != A.cols() || A.rows() < 2) {
    std::ostringstream s;
    s << "must be a square matrix with at least 2 rows, got shape (" << A.rows() << ", "
      << A.cols() << ")";
    check::fail(name, s.str());
  }
  double scale = 0.0;
  for (Index k = 0; k < A.outerSize(); ++k) {
    for (SparseMatrix::InnerIterator it(A, k); it; ++it) {
      if (!std::isfinite(it.value())) {
        std::ostringstream s;
        s << "contains NaN or infinity (at row " << it.row() << ", column " << it.col()
          << "); pass finite values only";
        check::fail(name, s.str());
      }
      scale = std::max(scale, std::abs(it.value()));
    }
  }
  const SparseMatrix At = A.transpose();
  const SparseMatrix D = A - At;
  double asym = 0.0;
  for (Index k = 0; k < D.outerSize(); ++k) {
    for (SparseMatrix::InnerIterator it(D, k); it; ++it) asym = std::max(asym, std::abs(it.value()));
  }
  if (asym > 1e-10 * scale) {
    std::ostringstream s;
    s << "must be symmetric with both triangles stored: max |A - A^T| = " << asym
      << " exceeds 1e-10 * max |A| = " << 1e-10 * scale
      << "; symmetrise it, e.g. (A + A^T) / 2 (expand symmetric lower-triangle storage first)";
    check::fail(name, s.str());
  }
}

void check_sturm_factorization(SturmFactorization how) {
  if (how == SturmFactorization::mumps && !detail::mumps_available()) {
    check::fail("sturm_factorization",
                "\"mumps\" needs a build with MUMPS (CMake option MODALCPP_USE_MUMPS, Debian "
                "libmumps-seq-dev), and this one has none (build_info().mumps is false); use "
                "\"auto\" or \"simplicial\"");
  }
}

void check_inputs(const SparseMatrix& M, const SparseMatrix& K, const SparseModeOptions& o) {
  check_sparse("M", M);
  check_sparse("K", K);
  if (K.rows() != M.rows()) {
    std::ostringstream s;
    s << "has shape (" << K.rows() << ", " << K.cols() << ") but mass has shape (" << M.rows()
      << ", " << M.cols() << "); they must have the same size";
    check::fail("K", s.str());
  }
  const Index n = M.rows();
  if (o.count.has_value() + o.max_omega.has_value() + o.max_frequency_hz.has_value() != 1) {
    check::fail("count", "give exactly one of count, max_omega and max_frequency_hz");
  }
  if (o.count && (*o.count < 1 || *o.count >= n)) {
    check::fail("count", "must lie in 1.." + std::to_string(n - 1) +
                             " (fewer than the number of DOFs; use the dense solver for all "
                             "modes), got " + std::to_string(*o.count));
  }
  if (o.max_omega) check::positive("max_omega", *o.max_omega);
  if (o.max_frequency_hz) check::positive("max_frequency_hz", *o.max_frequency_hz);
  if (o.ncv < 0) check::fail("ncv", "must be 0 (automatic) or positive");
  if (o.block_size < 0 || o.block_size > 64) check::fail("block_size", "must lie in 0..64 (0: automatic)");
  check::positive("tolerance", o.tolerance);
  if (o.max_iterations < 1) check::fail("max_iterations", "must be at least 1");
  if (o.max_attempts < 1) check::fail("max_attempts", "must be at least 1");
  if (o.slices < 0 || o.slices > 1024) check::fail("slices", "must lie in 0..1024");
  if (o.shift) check::finite("shift", *o.shift);
  check::positive("rigid_tolerance", o.rigid_tolerance);
  if (o.factorization == SparseFactorization::cholmod && !detail::cholmod_available()) {
    check::fail("factorization",
                "\"cholmod\" needs a build with CHOLMOD (SuiteSparse; CMake option "
                "MODALCPP_USE_CHOLMOD), and this one has none (build_info().cholmod is false); "
                "use \"auto\" or \"simplicial\"");
  }
  check_sturm_factorization(o.sturm_factorization);
  if (o.start_vector) {
    check::size("start_vector", o.start_vector->size(), n, "one entry per DOF");
    check::finite("start_vector", *o.start_vector);
    if (o.start_vector->norm() == 0.0) check::fail("start_vector", "must not be zero");
  }
}

}  // namespace

SparseFactorization sparse_factorization_from_string(const std::string& name) {
  if (name == "auto") return SparseFactorization::automatic;
  if (name == "cholmod") return SparseFactorization::cholmod;
  if (name == "simplicial") return SparseFactorization::simplicial;
  check::fail("factorization", "must be \"auto\", \"cholmod\" or \"simplicial\", got \"" +
                                   name + "\"");
}

SturmFactorization sturm_factorization_from_string(const std::string& name) {
  if (name == "auto") return SturmFactorization::automatic;
  if (name == "mumps") return SturmFactorization::mumps;
  if (name == "simplicial") return SturmFactorization::simplicial;
  check::fail("sturm_factorization", "must be \"auto\", \"mumps\" or \"simplicial\", got \"" +
                                         name + "\"");
}

Index count_eigenvalues_below(const SparseMatrix& mass, const SparseMatrix& stiffness,
                              double lambda, SturmFactorization how) {
  check_sparse("M", mass);
  check_sparse("K", stiffness);
  check::size("stiffness (rows)", stiffness.rows(), mass.rows(), "the size of mass");
  check::finite("lambda", lambda);
  check_sturm_factorization(how);
  const bool mumps = how == SturmFactorization::mumps ||
                     (how == SturmFactorization::automatic && detail::mumps_available());
  detail::ShiftedFactorizer fz(mass, stiffness, false, mumps);
  std::optional<ShiftedFactor> factor;
  if (mumps) {
    factor.emplace(fz, lambda, ShiftedFactor::Use::inertia);
  } else {
    factor.emplace(mass, stiffness, lambda);
  }
  const ShiftedFactor& f = *factor;
  if (f.singular()) {
    throw SolverError("count_eigenvalues_below: K - lambda M is numerically singular at lambda = " +
                          fmt(lambda) + " (an eigenvalue); move lambda slightly",
                      "SINGULAR_SHIFT");
  }
  return f.negative_pivots();
}

namespace {
// The options with a band given in Hz as max_omega = 2 pi max_frequency_hz (rad/s).
SparseModeOptions band_in_omega(SparseModeOptions o) {
  if (o.max_frequency_hz) {
    o.max_omega = kTwoPi * *o.max_frequency_hz;
    o.max_frequency_hz.reset();
  }
  return o;
}
}  // namespace

SparseModes solve_band_modes(const SparseMatrix& M, const SparseMatrix& K,
                             const SparseModeOptions& o) {
  check_inputs(M, K, o);
  return detail::BandSolver(M, K, band_in_omega(o)).run();
}

}  // namespace modalcpp
