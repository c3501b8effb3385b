#include "modalcpp/modal/sparse_modes.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymGEigsShiftSolver.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdint>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "modal/shift_invert_lanczos.hpp"
#include "modal/shifted_factor.hpp"
#include "modalcpp/core/validation.hpp"
#include "modalcpp/core/constants.hpp"

namespace modalcpp {

using detail::fix_sign;
using detail::fmt;
using detail::seconds_since;
using detail::seeded_vector;
using detail::ShiftedFactor;
using detail::ShiftedFactorizer;
using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;
using FoundSet = detail::FoundSet<SparseMatrix>;
using detail::LanczosResult;
using detail::Stopwatch;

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
  if (o.start_vector) {
    check::size("start_vector", o.start_vector->size(), n, "one entry per DOF");
    check::finite("start_vector", *o.start_vector);
    if (o.start_vector->norm() == 0.0) check::fail("start_vector", "must not be zero");
  }
}

LanczosResult run_lanczos(const ShiftedFactor& factor, const SparseMatrix& M,
                          const MatrixXd& deflate, Index nev, Index ncv, VectorXd start,
                          const SparseModeOptions& o) {
  return detail::run_lanczos<Spectra::SparseSymMatProd<double>>(
      factor, M, deflate, nev, ncv, std::move(start), o.max_iterations, o.tolerance);
}

// Dense fallback when the band holds a large part of all modes (Lanczos needs nev < n/2).
LanczosResult run_dense(const SparseMatrix& M, const SparseMatrix& K) {
  LanczosResult r;
  const MatrixXd Md = MatrixXd(M), Kd = MatrixXd(K);
  Eigen::GeneralizedSelfAdjointEigenSolver<MatrixXd> es(0.5 * (Kd + Kd.transpose()),
                                                        0.5 * (Md + Md.transpose()));
  r.converged = es.info() == Eigen::Success;
  r.lambda = es.eigenvalues();
  r.vectors = es.eigenvectors();
  r.note = "dense generalized eigen-solve of all " + std::to_string(M.rows()) + " modes";
  return r;
}

// Sturm count with a singular (eigenvalue-hitting) lambda moved up slightly.
Index sturm(ShiftedFactorizer& fz, double& lambda, double scale, int& factorizations) {
  for (int k = 0; k < 8; ++k) {
    ShiftedFactor f(fz, lambda, ShiftedFactor::Use::inertia);
    factorizations += f.factorizations();
    if (!f.singular()) return f.negative_pivots();
    lambda += std::max(std::abs(lambda), scale) * 1e-9 * std::pow(10.0, k);
  }
  throw SolverError("solve_band_modes: K - lambda M stays singular near lambda = " +
                        fmt(lambda) + "; check the matrices",
                    "SINGULAR_SHIFT");
}

// The factorisations that served the shift-invert solves, in order of first use.
struct MethodsUsed {
  std::vector<std::string> names;
  void add(const std::string& name) {
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  }
  std::string joined() const {
    std::string out;
    for (const std::string& n : names) out += (out.empty() ? "" : " + ") + n;
    return out;
  }
};

}  // namespace

SparseFactorization sparse_factorization_from_string(const std::string& name) {
  if (name == "auto") return SparseFactorization::automatic;
  if (name == "cholmod") return SparseFactorization::cholmod;
  if (name == "simplicial") return SparseFactorization::simplicial;
  check::fail("factorization", "must be \"auto\", \"cholmod\" or \"simplicial\", got \"" +
                                   name + "\"");
}

Index count_eigenvalues_below(const SparseMatrix& mass, const SparseMatrix& stiffness,
                              double lambda) {
  check_sparse("M", mass);
  check_sparse("K", stiffness);
  check::size("stiffness (rows)", stiffness.rows(), mass.rows(), "the size of mass");
  check::finite("lambda", lambda);
  ShiftedFactor f(mass, stiffness, lambda);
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
                             const SparseModeOptions& options) {
  const auto t_start = std::chrono::steady_clock::now();
  check_inputs(M, K, options);
  const SparseModeOptions o = band_in_omega(options);
  const Index n = M.rows();
  SparseSolveReport rep;
  std::ostringstream log;
  ShiftedFactorizer fz(M, K,
                       o.factorization != SparseFactorization::simplicial &&
                           detail::cholmod_available());
  MethodsUsed methods;

  bool diagonal_mass = true;  // lumped: positive definite iff every diagonal entry > 0
  for (Index k = 0; k < M.outerSize() && diagonal_mass; ++k) {
    for (SparseMatrix::InnerIterator it(M, k); it; ++it) {
      if (it.row() != it.col() && it.value() != 0.0) diagonal_mass = false;
    }
  }
  if (diagonal_mass) {
    for (Index i = 0; i < n; ++i) {
      if (!(M.coeff(i, i) > 0.0)) {
        check::fail("M", "must be positive definite, but the lumped (diagonal) mass has " +
                                fmt(M.coeff(i, i)) + " at DOF " + std::to_string(i) +
                                "; check for zero or negative masses");
      }
    }
  } else {  // M positive definite: all pivots of its LDL^T positive.
    ShiftedFactor fm(fz, -1.0, ShiftedFactor::Use::solves, 0.0);  // M itself
    rep.factorizations += fm.factorizations();
    if (fm.singular() || fm.negative_pivots() > 0) {
      check::fail("M", "must be positive definite (its LDL^T factorisation has " +
                              std::to_string(fm.negative_pivots()) +
                              " negative pivots or a zero one); check for zero or negative "
                              "masses");
    }
  }
  double dmax = 0.0;
  for (Index i = 0; i < n; ++i) dmax = std::max(dmax, std::abs(K.coeff(i, i)) / M.coeff(i, i));
  if (!(dmax > 0.0)) check::fail("K", "has a zero diagonal; nothing to solve");
  const double rigid_limit = o.rigid_tolerance * dmax;

  const bool band_mode = o.max_omega.has_value();
  double cutoff = band_mode ? (*o.max_omega) * (*o.max_omega) * (1.0 + 1e-12) : 0.0;
  const double sigma0 = o.shift ? *o.shift : (band_mode ? -1e-3 * cutoff : -1e-8 * dmax);

  // The first shift, and K positive semi-definite (nothing below a negative shift).
  double sigma = sigma0;
  std::unique_ptr<ShiftedFactor> f0;
  for (int k = 0; k < 8; ++k) {
    const Stopwatch watch;
    f0 = std::make_unique<ShiftedFactor>(fz, sigma, ShiftedFactor::Use::solves);
    rep.factorizations += f0->factorizations();
    log << "shift " << fmt(sigma) << ": " << f0->method() << ", " << watch.elapsed()
        << (f0->factorizations() > 1 ? " (not positive definite for CHOLMOD's LL^T)" : "")
        << "\n";
    if (!f0->singular()) break;
    log << "shift " << fmt(sigma) << " is (numerically) an eigenvalue; moved it\n";
    sigma -= std::max(std::abs(sigma), rigid_limit) * 0.37;
  }
  if (f0->singular()) {
    throw SolverError("solve_band_modes: K - sigma M is singular for every shift tried near " +
                          fmt(sigma0) + "; pass another shift",
                      "SINGULAR_SHIFT");
  }
  {
    double check_at = std::min(sigma, -rigid_limit);
    Index below = f0->negative_pivots();
    if (check_at != sigma) below = sturm(fz, check_at, dmax, rep.factorizations);
    if (below > 0) {
      check::fail("K", "must be positive semi-definite, but " + std::to_string(below) +
                                   " eigenvalues of K phi = lambda M phi lie below " +
                                   fmt(check_at) + " (Sturm count); check its assembly and "
                                   "constraints");
    }
  }

  Index target = 0;  // modes below `cutoff` (once known)
  bool band_known = band_mode;
  if (band_mode) {
    const Stopwatch watch;
    target = sturm(fz, cutoff, dmax, rep.factorizations);
    rep.sturm_count = target;
    log << "Sturm count: " << target << " eigenvalues below omega^2 = " << fmt(cutoff)
        << " (max_omega " << fmt(*o.max_omega) << " rad/s; eigen simplicial LDL^T, "
        << watch.elapsed() << ")";
  }
  log << (band_mode ? "; " : "") << "checks and " << rep.factorizations
      << " factorisations took " << fmt(seconds_since(t_start)) << " s\n";

  FoundSet found;
  const auto auto_ncv = [&](Index nev) { return std::max(2 * nev + 1, nev + 20); };
  Index ncv_last = o.ncv;
  bool done = band_mode && target == 0;
  int attempt = 0;
  while (!done) {
    if (attempt >= o.max_attempts) {
      std::ostringstream s;
      s << "solve_band_modes: after " << attempt << " attempts " << found.below(cutoff)
        << " modes were found below omega^2 = " << fmt(cutoff) << " but the Sturm count is "
        << target << "; raise max_attempts or ncv. Log:\n"
        << log.str();
      throw SolverError(s.str(), "STURM_MISMATCH");
    }
    ++attempt;
    std::vector<double> shifts;
    const Index before = found.size();
    const Index missing_total =
        band_known ? target - found.below(cutoff) : *o.count - found.size();
    log << "attempt " << attempt << ": ";
    if (2 * (found.size() + missing_total) + 2 >= n || (band_known && 2 * target >= n)) {
      LanczosResult r = run_dense(M, K);
      ++rep.factorizations;
      found = FoundSet{};
      found.add_block(M, r.vectors, r.lambda);
      shifts.push_back(0.0);
      methods.add("dense");
      log << r.note << " (the band is too large a part of the spectrum for Lanczos)";
    } else if (!band_known || attempt == 2 || (attempt == 1 && o.slices <= 1)) {
      // A plain shift-invert solve at sigma, deflated against what was found.
      Index ncv = attempt == 1 ? (o.ncv > 0 ? o.ncv : auto_ncv(missing_total))
                               : 2 * std::max(ncv_last, auto_ncv(missing_total));
      const Index room = n - found.size();
      ncv = std::min(std::max(ncv, missing_total + 1), room);
      const Index nev = std::min(missing_total, ncv - 1);
      VectorXd start = (attempt == 1 && o.start_vector) ? *o.start_vector
                                                        : seeded_vector(n, attempt);
      LanczosResult r = run_lanczos(*f0, M, found.X, nev, ncv, start, o);
      methods.add(f0->method());
      found.add_block(M, r.vectors, r.lambda);
      ncv_last = ncv;
      shifts.push_back(sigma);
      log << "shift " << fmt(sigma) << ", nev " << nev << ", ncv " << ncv
          << (before > 0 ? ", deflated against the " + std::to_string(before) + " modes found" : "")
          << (attempt == 1 && o.start_vector ? ", user start vector" : ", seeded start vector")
          << ": " << r.note;
    } else {
      // Spectrum slicing: intervals of [sigma, cutoff], one shift each; `slices` of them
      // in a first attempt, 2^(attempt-2) (times `slices`) in a retry.
      const Index pieces = attempt == 1 ? Index(o.slices)
                                        : std::max<Index>(o.slices, 1) << std::min(attempt - 2, 10);
      std::vector<double> edges(pieces + 1);
      std::vector<Index> counts(pieces + 1);
      edges[0] = sigma;
      counts[0] = 0;
      for (Index p = 1; p <= pieces; ++p) {
        edges[p] = p == pieces ? cutoff : sigma + (cutoff - sigma) * double(p) / double(pieces);
        counts[p] = p == pieces ? target : sturm(fz, edges[p], dmax, rep.factorizations);
      }
      log << "spectrum slicing into " << pieces << " intervals";
      for (Index p = 0; p < pieces; ++p) {
        const Index inside = counts[p + 1] - counts[p];
        const Index have = std::count_if(found.lambda.begin(), found.lambda.end(), [&](double l) {
          return l >= edges[p] && l < edges[p + 1];
        });
        if (inside <= have) continue;
        double mid = 0.5 * (edges[p] + edges[p + 1]);
        ShiftedFactor f(fz, mid, ShiftedFactor::Use::solves);
        rep.factorizations += f.factorizations();
        if (f.singular()) continue;
        methods.add(f.method());
        const Index margin = std::min<Index>(inside - have, 5);
        const Index nev = std::min(inside - have + margin, n - found.size() - 2);
        const Index ncv = std::min(2 * std::max(ncv_last, auto_ncv(nev)), n - found.size());
        LanczosResult r = run_lanczos(f, M, found.X, nev, ncv, seeded_vector(n, 100 * attempt + p), o);
        Index added = 0;
        for (Index j = 0; j < r.lambda.size(); ++j) {
          if (r.lambda[j] <= cutoff && found.add(M, r.vectors.col(j), r.lambda[j])) ++added;
        }
        shifts.push_back(mid);
        log << "; [" << fmt(edges[p]) << ", " << fmt(edges[p + 1]) << "): Sturm " << inside
            << ", had " << have << ", shift " << fmt(mid) << ", nev " << nev << ", +" << added;
        ncv_last = std::max(ncv_last, ncv);
      }
    }
    rep.shifts = shifts;
    rep.ncv = ncv_last;

    if (!band_known && found.size() >= *o.count) {
      // Verify the lowest `count`: the Sturm count just above the count-th eigenvalue. A
      // degenerate cluster cut by `count` or a missed lower mode makes it larger; the
      // band up to there is then completed, and the lowest `count` kept.
      std::vector<double> sorted = found.lambda;
      std::sort(sorted.begin(), sorted.end());
      const double top = sorted[static_cast<std::size_t>(*o.count - 1)];
      cutoff = top <= rigid_limit ? 10.0 * rigid_limit : top + 1e-8 * std::abs(top);
      target = sturm(fz, cutoff, dmax, rep.factorizations);
      rep.sturm_count = target;
      band_known = true;
      log << "; Sturm count " << target << " below omega^2 = " << fmt(cutoff)
          << " (just above the highest of the lowest " << *o.count << ")";
    }
    const Index have = band_known ? found.below(cutoff) : found.size();
    if (band_known) {
      log << "; found " << have << " of " << target << " below the cut-off";
      done = have >= target;
      if (!done) {
        log << (attempt + 1 < 3 ? "; retry with a doubled basis and a new start vector, "
                                  "deflated against the modes found"
                                : "; retry by spectrum slicing");
      }
    } else {
      log << "; found " << have << " of " << *o.count << "; retry";
    }
    log << "\n";
  }

  const auto t_final = std::chrono::steady_clock::now();
  // Rayleigh-Ritz in the span of the vectors kept: exact M-orthonormality within clusters.
  std::vector<Index> keep;
  for (Index j = 0; j < found.size(); ++j) {
    if (found.lambda[static_cast<std::size_t>(j)] <= cutoff || !band_mode) keep.push_back(j);
  }
  MatrixXd Q(n, static_cast<Index>(keep.size()));
  for (std::size_t j = 0; j < keep.size(); ++j) Q.col(static_cast<Index>(j)) = found.X.col(keep[j]);
  // A shift far closer to 0 than the band (the default for `count`, chosen before the band
  // was known) makes K - sigma M ill-conditioned on the rigid-body modes and pollutes the
  // vectors (residuals ~1e-9). One step of subspace iteration with a factor at
  // -1e-3 cutoff then cleans most of it (1 factorisation, m solves; residuals ~1e-11).
  if (Q.cols() > 0 && !band_mode && !o.shift && std::abs(sigma) < 1e-4 * cutoff) {
    double refine = -1e-3 * cutoff;
    ShiftedFactor fr(fz, refine, ShiftedFactor::Use::solves);
    rep.factorizations += fr.factorizations();
    if (!fr.singular()) {
      methods.add(fr.method());
      const MatrixXd MQ = M * Q;
      MatrixXd Y(n, Q.cols());
      for (Index j = 0; j < Q.cols(); ++j) {
        fr.solve(MQ.col(j).data(), Y.col(j).data());
        Y.col(j) /= std::sqrt(Y.col(j).dot(M * Y.col(j)));  // keeps P^T M P well-conditioned
      }
      Q = Y;
      log << "refinement: one subspace-iteration step with shift " << fmt(refine)
          << " (the first shift " << fmt(sigma) << " lay far below the band)\n";
    }
  }
  VectorXd lambda(0);
  MatrixXd P(n, 0);
  if (Q.cols() > 0) {
    const MatrixXd MQ = M * Q, KQ = K * Q;
    MatrixXd Mr = Q.transpose() * MQ, Kr = Q.transpose() * KQ;
    Mr = 0.5 * (Mr + Mr.transpose()).eval();
    Kr = 0.5 * (Kr + Kr.transpose()).eval();
    Eigen::GeneralizedSelfAdjointEigenSolver<MatrixXd> es(Kr, Mr);
    if (es.info() != Eigen::Success) {
      throw SolverError("solve_band_modes: the final Rayleigh-Ritz step failed", "RAYLEIGH_RITZ");
    }
    lambda = es.eigenvalues();
    P = Q * es.eigenvectors();
  }
  Index m = P.cols();
  if (band_mode) {
    while (m > 0 && lambda[m - 1] > cutoff) --m;
  } else {
    m = std::min<Index>(m, *o.count);
  }
  P.conservativeResize(n, m);
  lambda.conservativeResize(m);

  VectorXd omega(m), residuals(m);
  Eigen::Array<bool, Eigen::Dynamic, 1> rigid(m);
  for (Index k = 0; k < m; ++k) {
    auto p = P.col(k);
    p /= std::sqrt(p.dot(M * p));
    fix_sign(p);
    rigid[k] = std::abs(lambda[k]) <= rigid_limit;
    omega[k] = rigid[k] ? 0.0 : std::sqrt(std::max(lambda[k], 0.0));
    const VectorXd Kp = K * p, Mp = M * p;
    // Rigid modes: ||K p|| is itself round-off, so scale by the stiffness scale instead.
    const double denom = rigid[k] ? dmax * Mp.norm() : Kp.norm() + std::abs(lambda[k]) * Mp.norm();
    residuals[k] = (Kp - lambda[k] * Mp).norm() / denom;
  }
  rep.found = m;
  rep.attempts = attempt;
  rep.factorization = methods.joined();
  rep.max_residual = m > 0 ? residuals.maxCoeff() : 0.0;
  rep.max_orthogonality_error =
      m > 0 ? (P.transpose() * (M * P) - MatrixXd::Identity(m, m)).cwiseAbs().maxCoeff() : 0.0;
  if (band_mode && target == 0) log << "no eigenvalue below the cut-off; no modes\n";
  log << "final Rayleigh-Ritz and residuals: " << fmt(seconds_since(t_final)) << " s; total "
      << fmt(seconds_since(t_start)) << " s\n";
  rep.log = log.str();
  return SparseModes(std::move(omega), std::move(P), std::move(rigid), std::move(residuals),
                     std::move(rep), M, K);
}

}  // namespace modalcpp
