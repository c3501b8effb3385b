#include "modalcpp/modal/modes.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "core/dense_product.hpp"
#include "core/huge_pages.hpp"
#include "modal/dense_eigensolver.hpp"
#include "modal/shift_invert_lanczos.hpp"
#include "modalcpp/core/constants.hpp"
#include "modalcpp/core/validation.hpp"

namespace modalcpp {

Modes::Modes(Eigen::VectorXd omega, Eigen::MatrixXd shapes,
             Eigen::Array<bool, Eigen::Dynamic, 1> is_rigid, Eigen::MatrixXd mass,
             Eigen::MatrixXd stiffness, std::string solver)
    : omega_(std::move(omega)),
      shapes_(std::move(shapes)),
      rigid_(std::move(is_rigid)),
      mass_(std::move(mass)),
      stiffness_(std::move(stiffness)),
      solver_(std::move(solver)) {
  if (shapes_.cols() != omega_.size() || rigid_.size() != omega_.size() ||
      mass_.rows() != shapes_.rows() || stiffness_.rows() != shapes_.rows()) {
    throw InvalidArgument("Modes: omega, shapes, is_rigid, mass and stiffness sizes disagree");
  }
}

Eigen::VectorXd Modes::frequency_hz() const { return omega_ / (2.0 * M_PI); }

Eigen::MatrixXd Modes::to_physical(const Eigen::Ref<const Eigen::MatrixXd>& y) const {
  check::size("y (rows)", y.rows(), count(), "one row per mode");
  return detail::product(shapes_, y);
}

DenseSolver dense_solver_from_string(const std::string& name) {
  if (name == "auto") return DenseSolver::automatic;
  if (name == "lapack") return DenseSolver::lapack;
  if (name == "eigen") return DenseSolver::eigen;
  if (name == "lanczos") return DenseSolver::lanczos;
  check::fail("solver", "must be \"auto\", \"lapack\", \"eigen\" or \"lanczos\", got \"" +
                            name + "\"");
}

namespace {

void check_matrices(const Eigen::Ref<const Eigen::MatrixXd>& M,
                    const Eigen::Ref<const Eigen::MatrixXd>& K) {
  check::square("M", M);
  check::square("K", K);
  if (M.rows() != K.rows()) {
    std::ostringstream s;
    s << "has shape (" << K.rows() << ", " << K.cols() << ") but M has shape (" << M.rows()
      << ", " << M.cols() << "); M and K must have the same size";
    check::fail("K", s.str());
  }
  check::finite("M", M);
  check::finite("K", K);
}

// (A + A^T) / 2 of a finite square A, after checking that A is symmetric as
// check::symmetric does (which gives the message). One pass over A in tiles, so that the
// transposed reads stay in cache, where the plain expressions (check, then (A + A^T) / 2)
// read A^T across whole columns twice.
Eigen::MatrixXd symmetrised(const std::string& name, const Eigen::Ref<const Eigen::MatrixXd>& a) {
  const Eigen::Index n = a.rows();
  constexpr Eigen::Index tile = 32;
  Eigen::MatrixXd s = detail::fresh_matrix(n, n);
  double scale = 0.0, asym = 0.0;
  for (Eigen::Index jb = 0; jb < n; jb += tile) {
    const Eigen::Index jend = std::min(jb + tile, n);
    for (Eigen::Index ib = jb; ib < n; ib += tile) {
      const Eigen::Index iend = std::min(ib + tile, n);
      for (Eigen::Index j = jb; j < jend; ++j) {
        for (Eigen::Index i = std::max(ib, j); i < iend; ++i) {
          const double x = a(i, j), y = a(j, i);
          scale = std::max({scale, std::abs(x), std::abs(y)});
          asym = std::max(asym, std::abs(x - y));
          s(i, j) = s(j, i) = 0.5 * (x + y);
        }
      }
    }
  }
  constexpr double rtol = 1e-10;  // check::symmetric's default
  if (asym > rtol * scale) check::symmetric(name, a, rtol);  // throws, with its message
  return s;
}

}  // namespace

Modes solve_modes(const Eigen::Ref<const Eigen::MatrixXd>& M,
                  const Eigen::Ref<const Eigen::MatrixXd>& K, const ModeSelection& given) {
  check_matrices(M, K);
  // Symmetrise exactly: the solvers read one triangle only.
  Eigen::MatrixXd Ms = symmetrised("M", M);
  Eigen::MatrixXd Ks = symmetrised("K", K);
  const Eigen::Index n = M.rows();
  if (given.count.has_value() + given.max_omega.has_value() +
          given.max_frequency_hz.has_value() > 1) {
    check::fail("count", "give at most one of count, max_omega and max_frequency_hz");
  }
  // A band in Hz is the band up to max_omega = 2 pi max_frequency_hz; messages name the
  // spelling given.
  ModeSelection selection = given;
  const char* band_name = "max_omega";
  if (given.max_frequency_hz) {
    check::non_negative("max_frequency_hz", *given.max_frequency_hz);
    selection.max_omega = kTwoPi * *given.max_frequency_hz;
    selection.max_frequency_hz.reset();
    band_name = "max_frequency_hz";
  }
  if (selection.count && (*selection.count < 1 || *selection.count > n)) {
    check::fail("count", "must lie in 1.." + std::to_string(n) + " (the number of DOFs), got " +
                             std::to_string(*selection.count));
  }
  if (selection.max_omega) check::non_negative("max_omega", *selection.max_omega);
  check::positive("rigid_tolerance", selection.rigid_tolerance);

  const bool wants_lapack =
      selection.solver == DenseSolver::lapack || selection.solver == DenseSolver::lanczos;
  if (wants_lapack && !detail::lapack_available(n)) {
    check::fail("solver", detail::lapack_unavailable_reason(n));
  }
  if (selection.solver == DenseSolver::lanczos && !selection.count) {
    check::fail("solver", "lanczos computes the lowest `count` modes: give count (for "
                          "max_omega or all modes use automatic or lapack)");
  }
  const bool lapack = selection.solver != DenseSolver::eigen && detail::lapack_available(n);
  detail::DenseSpectrum spectrum;
  // A band through dstein pays off while it is a fraction of the spectrum.
  const bool band = selection.max_omega || (selection.count && 2 * *selection.count <= n);
  const bool lanczos =
      lapack && selection.count && 4 * *selection.count <= n &&
      (selection.solver == DenseSolver::lanczos ||
       (selection.solver == DenseSolver::automatic && detail::lanczos_pays(n, *selection.count)));
  std::optional<detail::DenseSpectrum> by_lanczos;
  if (lanczos) by_lanczos = detail::lanczos_band(Ms, Ks, *selection.count, selection.rigid_tolerance);
  if (by_lanczos) {
    spectrum = std::move(*by_lanczos);
  } else if (!lapack) {
    spectrum = detail::eigen_full_spectrum(Ms, Ks);
  } else if (band) {
    spectrum = detail::lapack_band(Ms, Ks, {selection.count, selection.max_omega.value_or(0.0),
                                            selection.rigid_tolerance});
  } else {
    spectrum = detail::lapack_full_spectrum(Ms, Ks);
  }
  const Eigen::VectorXd& lambda = spectrum.lambda;  // ascending
  const double scale = std::max(std::abs(spectrum.lowest), std::abs(spectrum.largest));
  const double rigid_limit = selection.rigid_tolerance * scale;
  if (spectrum.lowest < -rigid_limit) {
    std::ostringstream s;
    s << "must be positive semi-definite, but the eigenvalue omega^2 = " << spectrum.lowest
      << " is negative beyond round-off (tolerance " << rigid_limit << ")";
    check::fail("K", s.str());
  }

  std::vector<Eigen::Index> keep;
  for (Eigen::Index j = 0; j < lambda.size(); ++j) {
    const double w = lambda[j] <= rigid_limit ? 0.0 : std::sqrt(lambda[j]);
    if (selection.count && j >= *selection.count) break;
    if (selection.max_omega && w > *selection.max_omega) break;
    keep.push_back(j);
  }
  if (keep.empty()) {
    std::ostringstream s;
    s << "selects no mode: the lowest natural frequency is "
      << std::sqrt(std::max(spectrum.lowest, 0.0)) << " rad/s; raise " << band_name;
    check::fail(band_name, s.str());
  }

  const auto m = static_cast<Eigen::Index>(keep.size());
  Eigen::VectorXd omega(m);
  // The solver's vectors are kept in place when every computed mode is kept.
  Eigen::MatrixXd P;
  if (m == spectrum.vectors.cols()) {
    P = std::move(spectrum.vectors);
  } else {
    P = spectrum.vectors.leftCols(m);
  }
  Eigen::Array<bool, Eigen::Dynamic, 1> rigid(m);
  for (Eigen::Index k = 0; k < m; ++k) {
    const Eigen::Index j = keep[static_cast<std::size_t>(k)];
    rigid[k] = lambda[j] <= rigid_limit;
    omega[k] = rigid[k] ? 0.0 : std::sqrt(lambda[j]);
    detail::fix_sign(P.col(k));
  }
  return Modes(std::move(omega), std::move(P), std::move(rigid), std::move(Ms), std::move(Ks),
               std::move(spectrum.solver));
}

}  // namespace modalcpp
