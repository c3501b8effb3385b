#include "modal/sparse_band_solver.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/dense_product.hpp"
#include "modal/sparse_lanczos.hpp"
#include "modalcpp/core/validation.hpp"

namespace modalcpp::detail {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

bool use_mumps(const SparseModeOptions& o) {
  if (o.sturm_factorization == SturmFactorization::mumps) return true;
  return o.sturm_factorization == SturmFactorization::automatic &&
         o.factorization != SparseFactorization::simplicial;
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

Index auto_ncv(Index nev) { return std::max(2 * nev + 1, nev + 20); }

}  // namespace

void BandSolver::MethodsUsed::add(const std::string& name) {
  if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
}

std::string BandSolver::MethodsUsed::joined() const {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : " + ") + n;
  return out;
}

BandSolver::BandSolver(const SparseMatrix& M, const SparseMatrix& K, const SparseModeOptions& o)
    : M_(M),
      K_(K),
      o_(o),
      n_(M.rows()),
      t_start_(std::chrono::steady_clock::now()),
      fz_(M, K, o.factorization != SparseFactorization::simplicial && cholmod_available(),
          use_mumps(o)),
      band_mode_(o.max_omega.has_value()),
      band_known_(o.max_omega.has_value()),
      ncv_last_(o.ncv) {}

// Vectors per Lanczos step. Automatic: 8 (multi-RHS solves and BLAS 3 Gram-Schmidt; 1e5
// DOFs measured 25-37 % less CPU time than 1, docs/large_models.md) for a band whose shift
// lies at least 5e-4 of the cut-off below 0 (the default: 1e-3), else 1. A shift much
// closer to 0 (`count`'s default, -1e-8 max K_ii / M_ii, or a small user shift) puts the
// rigid modes' 1 / |sigma| 1e4 times or more above the band's, and the block method's Ritz
// values then stagnate at that round-off (measured: 7 of 31 converged in 1000 restarts on
// the free lattice), where single-vector Lanczos converges.
Index BandSolver::block_size() const {
  if (o_.block_size > 0) return o_.block_size;
  return band_mode_ && std::abs(sigma_) >= 5e-4 * cutoff_ ? 8 : 1;
}

// Sturm count with a singular (eigenvalue-hitting) lambda moved up slightly.
Index BandSolver::sturm(double& lambda) {
  for (int k = 0; k < 8; ++k) {
    ShiftedFactor f(fz_, lambda, ShiftedFactor::Use::inertia);
    rep_.factorizations += f.factorizations();
    rep_.sturm_factorization = f.method();
    if (!f.singular()) return f.negative_pivots();
    lambda += std::max(std::abs(lambda), dmax_) * 1e-9 * std::pow(10.0, k);
  }
  throw SolverError("solve_band_modes: K - lambda M stays singular near lambda = " +
                        fmt(lambda) + "; check the matrices",
                    "SINGULAR_SHIFT");
}

void BandSolver::check_mass() {
  bool diagonal_mass = true;  // lumped: positive definite iff every diagonal entry > 0
  for (Index k = 0; k < M_.outerSize() && diagonal_mass; ++k) {
    for (SparseMatrix::InnerIterator it(M_, k); it; ++it) {
      if (it.row() != it.col() && it.value() != 0.0) diagonal_mass = false;
    }
  }
  if (diagonal_mass) {
    for (Index i = 0; i < n_; ++i) {
      if (!(M_.coeff(i, i) > 0.0)) {
        check::fail("M", "must be positive definite, but the lumped (diagonal) mass has " +
                             fmt(M_.coeff(i, i)) + " at DOF " + std::to_string(i) +
                             "; check for zero or negative masses");
      }
    }
  } else {  // M positive definite: all pivots of its LDL^T positive.
    ShiftedFactor fm(fz_, -1.0, ShiftedFactor::Use::solves, 0.0);  // M itself
    rep_.factorizations += fm.factorizations();
    if (fm.singular() || fm.negative_pivots() > 0) {
      check::fail("M", "must be positive definite (its LDL^T factorisation has " +
                           std::to_string(fm.negative_pivots()) +
                           " negative pivots or a zero one); check for zero or negative "
                           "masses");
    }
  }
  for (Index i = 0; i < n_; ++i) dmax_ = std::max(dmax_, std::abs(K_.coeff(i, i)) / M_.coeff(i, i));
  if (!(dmax_ > 0.0)) check::fail("K", "has a zero diagonal; nothing to solve");
  rigid_limit_ = o_.rigid_tolerance * dmax_;
  if (band_mode_) cutoff_ = (*o_.max_omega) * (*o_.max_omega) * (1.0 + 1e-12);
}

// The first shift, and K positive semi-definite (nothing below a negative shift).
void BandSolver::factor_first_shift() {
  const double sigma0 = o_.shift ? *o_.shift : (band_mode_ ? -1e-3 * cutoff_ : -1e-8 * dmax_);
  sigma_ = sigma0;
  for (int k = 0; k < 8; ++k) {
    const Stopwatch watch;
    f0_ = std::make_unique<ShiftedFactor>(fz_, sigma_, ShiftedFactor::Use::solves);
    rep_.factorizations += f0_->factorizations();
    log_ << "shift " << fmt(sigma_) << ": " << f0_->method() << ", " << watch.elapsed()
         << (f0_->factorizations() > 1 ? " (not positive definite for CHOLMOD's LL^T)" : "")
         << "\n";
    if (!f0_->singular()) break;
    log_ << "shift " << fmt(sigma_) << " is (numerically) an eigenvalue; moved it\n";
    sigma_ -= std::max(std::abs(sigma_), rigid_limit_) * 0.37;
  }
  if (f0_->singular()) {
    throw SolverError("solve_band_modes: K - sigma M is singular for every shift tried near " +
                          fmt(sigma0) + "; pass another shift",
                      "SINGULAR_SHIFT");
  }
  double check_at = std::min(sigma_, -rigid_limit_);
  Index below = f0_->negative_pivots();
  if (check_at != sigma_) below = sturm(check_at);
  if (below > 0) {
    check::fail("K", "must be positive semi-definite, but " + std::to_string(below) +
                         " eigenvalues of K phi = lambda M phi lie below " + fmt(check_at) +
                         " (Sturm count); check its assembly and constraints");
  }
}

void BandSolver::count_band() {
  if (band_mode_) {
    const Stopwatch watch;
    target_ = sturm(cutoff_);
    rep_.sturm_count = target_;
    log_ << "Sturm count: " << target_ << " eigenvalues below omega^2 = " << fmt(cutoff_)
         << " (max_omega " << fmt(*o_.max_omega) << " rad/s; " << rep_.sturm_factorization
         << ", " << watch.elapsed() << ")";
  }
  log_ << (band_mode_ ? "; " : "") << "checks and " << rep_.factorizations
       << " factorisations took " << fmt(seconds_since(t_start_)) << " s\n";
}

void BandSolver::dense_attempt() {
  LanczosResult r = run_dense(M_, K_);
  ++rep_.factorizations;
  found_ = FoundSet<SparseMatrix>{};
  found_.add_block(M_, r.vectors, r.lambda);
  shifts_.push_back(0.0);
  methods_.add("dense");
  log_ << r.note << " (the band is too large a part of the spectrum for Lanczos)";
}

// A plain shift-invert solve at sigma, deflated against what was found.
void BandSolver::plain_attempt(Index missing_total) {
  const Index before = found_.size();
  Index ncv = attempt_ == 1 ? (o_.ncv > 0 ? o_.ncv : auto_ncv(missing_total))
                            : 2 * std::max(ncv_last_, auto_ncv(missing_total));
  const Index room = n_ - found_.size();
  ncv = std::min(std::max(ncv, missing_total + 1), room);
  const Index nev = std::min(missing_total, ncv - 1);
  const bool user_start = attempt_ == 1 && o_.start_vector;
  const VectorXd start = user_start ? *o_.start_vector : seeded_vector(n_, attempt_);
  LanczosResult r = run_lanczos(*f0_, M_, found_.X, nev, ncv, start, o_.max_iterations,
                                o_.tolerance, block_size(), static_cast<std::uint64_t>(attempt_));
  methods_.add(f0_->method());
  found_.add_block(M_, r.vectors, r.lambda, /*orthonormal=*/true);
  ncv_last_ = ncv;
  shifts_.push_back(sigma_);
  log_ << "shift " << fmt(sigma_) << ", nev " << nev << ", ncv " << ncv
       << (before > 0 ? ", deflated against the " + std::to_string(before) + " modes found" : "")
       << (user_start ? ", user start vector" : ", seeded start vector") << ": " << r.note;
}

// Spectrum slicing: intervals of [sigma, cutoff], one shift each; `slices` of them in a
// first attempt, 2^(attempt-2) (times `slices`) in a retry.
void BandSolver::slicing_attempt() {
  const Index pieces = attempt_ == 1 ? Index(o_.slices)
                                     : std::max<Index>(o_.slices, 1) << std::min(attempt_ - 2, 10);
  std::vector<double> edges(pieces + 1);
  std::vector<Index> counts(pieces + 1);
  edges[0] = sigma_;
  counts[0] = 0;
  for (Index p = 1; p <= pieces; ++p) {
    edges[p] = p == pieces ? cutoff_ : sigma_ + (cutoff_ - sigma_) * double(p) / double(pieces);
    counts[p] = p == pieces ? target_ : sturm(edges[p]);
  }
  log_ << "spectrum slicing into " << pieces << " intervals";
  for (Index p = 0; p < pieces; ++p) {
    const Index inside = counts[p + 1] - counts[p];
    const Index have = std::count_if(found_.lambda.begin(), found_.lambda.end(), [&](double l) {
      return l >= edges[p] && l < edges[p + 1];
    });
    if (inside <= have) continue;
    double mid = 0.5 * (edges[p] + edges[p + 1]);
    ShiftedFactor f(fz_, mid, ShiftedFactor::Use::solves);
    rep_.factorizations += f.factorizations();
    if (f.singular()) continue;
    methods_.add(f.method());
    const Index margin = std::min<Index>(inside - have, 5);
    const Index nev = std::min(inside - have + margin, n_ - found_.size() - 2);
    const Index ncv = std::min(2 * std::max(ncv_last_, auto_ncv(nev)), n_ - found_.size());
    const LanczosResult r =
        run_lanczos(f, M_, found_.X, nev, ncv, seeded_vector(n_, 100 * attempt_ + p),
                    o_.max_iterations, o_.tolerance, block_size(),
                    static_cast<std::uint64_t>(100 * attempt_ + p));
    Index added = 0;
    for (Index j = 0; j < r.lambda.size(); ++j) {
      if (r.lambda[j] <= cutoff_ && found_.add(M_, r.vectors.col(j), r.lambda[j])) ++added;
    }
    shifts_.push_back(mid);
    log_ << "; [" << fmt(edges[p]) << ", " << fmt(edges[p + 1]) << "): Sturm " << inside
         << ", had " << have << ", shift " << fmt(mid) << ", nev " << nev << ", +" << added;
    ncv_last_ = std::max(ncv_last_, ncv);
  }
}

// `count` mode: verify the lowest `count` by the Sturm count just above the count-th
// eigenvalue. A degenerate cluster cut by `count` or a missed lower mode makes it larger;
// the band up to there is then completed, and the lowest `count` kept.
void BandSolver::verify_count() {
  std::vector<double> sorted = found_.lambda;
  std::sort(sorted.begin(), sorted.end());
  const double top = sorted[static_cast<std::size_t>(*o_.count - 1)];
  cutoff_ = top <= rigid_limit_ ? 10.0 * rigid_limit_ : top + 1e-8 * std::abs(top);
  target_ = sturm(cutoff_);
  rep_.sturm_count = target_;
  band_known_ = true;
  log_ << "; Sturm count " << target_ << " below omega^2 = " << fmt(cutoff_)
       << " (just above the highest of the lowest " << *o_.count << ")";
}

void BandSolver::solve_attempts() {
  bool done = band_mode_ && target_ == 0;
  while (!done) {
    if (attempt_ >= o_.max_attempts) {
      std::ostringstream s;
      s << "solve_band_modes: after " << attempt_ << " attempts " << found_.below(cutoff_)
        << " modes were found below omega^2 = " << fmt(cutoff_) << " but the Sturm count is "
        << target_ << "; raise max_attempts or ncv. Log:\n"
        << log_.str();
      throw SolverError(s.str(), "STURM_MISMATCH");
    }
    ++attempt_;
    shifts_.clear();
    const Index missing_total =
        band_known_ ? target_ - found_.below(cutoff_) : *o_.count - found_.size();
    log_ << "attempt " << attempt_ << ": ";
    if (2 * (found_.size() + missing_total) + 2 >= n_ || (band_known_ && 2 * target_ >= n_)) {
      dense_attempt();
    } else if (!band_known_ || attempt_ == 2 || (attempt_ == 1 && o_.slices <= 1)) {
      plain_attempt(missing_total);
    } else {
      slicing_attempt();
    }
    rep_.shifts = shifts_;
    rep_.ncv = ncv_last_;
    if (!band_known_ && found_.size() >= *o_.count) verify_count();
    const Index have = band_known_ ? found_.below(cutoff_) : found_.size();
    if (band_known_) {
      log_ << "; found " << have << " of " << target_ << " below the cut-off";
      done = have >= target_;
      if (!done) {
        log_ << (attempt_ + 1 < 3 ? "; retry with a doubled basis and a new start vector, "
                                    "deflated against the modes found"
                                  : "; retry by spectrum slicing");
      }
    } else {
      log_ << "; found " << have << " of " << *o_.count << "; retry";
    }
    log_ << "\n";
  }
}

// The vectors found below the cut-off (band) or all of them (count).
MatrixXd BandSolver::kept_vectors() {
  std::vector<Index> keep;
  for (Index j = 0; j < found_.size(); ++j) {
    if (found_.lambda[static_cast<std::size_t>(j)] <= cutoff_ || !band_mode_) keep.push_back(j);
  }
  MatrixXd Q(n_, static_cast<Index>(keep.size()));
  for (std::size_t j = 0; j < keep.size(); ++j) Q.col(static_cast<Index>(j)) = found_.X.col(keep[j]);
  return Q;
}

// A shift far closer to 0 than the band (the default for `count`, chosen before the band
// was known) makes K - sigma M ill-conditioned on the rigid-body modes and pollutes the
// vectors (residuals ~1e-9). One step of subspace iteration with a factor at -1e-3 cutoff
// then cleans most of it (1 factorisation, m solves; residuals ~1e-11).
void BandSolver::refine(MatrixXd& Q) {
  if (!(Q.cols() > 0 && !band_mode_ && !o_.shift && std::abs(sigma_) < 1e-4 * cutoff_)) return;
  const double shift = -1e-3 * cutoff_;
  ShiftedFactor fr(fz_, shift, ShiftedFactor::Use::solves);
  rep_.factorizations += fr.factorizations();
  if (fr.singular()) return;
  methods_.add(fr.method());
  const MatrixXd MQ = M_ * Q;
  MatrixXd Y(n_, Q.cols());
  for (Index j = 0; j < Q.cols(); ++j) {
    fr.solve(MQ.col(j).data(), Y.col(j).data());
    Y.col(j) /= std::sqrt(Y.col(j).dot(M_ * Y.col(j)));  // keeps P^T M P well-conditioned
  }
  Q = Y;
  log_ << "refinement: one subspace-iteration step with shift " << fmt(shift)
       << " (the first shift " << fmt(sigma_) << " lay far below the band)\n";
}

// Rayleigh-Ritz in the span of Q (exact M-orthonormality within clusters), then the
// modes of the band (or the lowest `count`), mass-normalised and signed, their residuals.
SparseModes BandSolver::finish(MatrixXd Q) {
  const auto t_final = std::chrono::steady_clock::now();
  VectorXd lambda(0);
  MatrixXd P(n_, 0), MP(n_, 0), KP(n_, 0);
  if (Q.cols() > 0) {
    const MatrixXd MQ = M_ * Q, KQ = K_ * Q;
    MatrixXd Mr = product(Q, MQ, true), Kr = product(Q, KQ, true);
    Mr = 0.5 * (Mr + Mr.transpose()).eval();
    Kr = 0.5 * (Kr + Kr.transpose()).eval();
    Eigen::GeneralizedSelfAdjointEigenSolver<MatrixXd> es(Kr, Mr);
    if (es.info() != Eigen::Success) {
      throw SolverError("solve_band_modes: the final Rayleigh-Ritz step failed", "RAYLEIGH_RITZ");
    }
    lambda = es.eigenvalues();
    Index m = lambda.size();
    if (band_mode_) {
      while (m > 0 && lambda[m - 1] > cutoff_) --m;
    } else {
      m = std::min<Index>(m, *o_.count);
    }
    lambda.conservativeResize(m);
    const MatrixXd Y = es.eigenvectors().leftCols(m);
    P = product(Q, Y);
    MP = product(MQ, Y);  // M P and K P by linearity, without new sparse products
    KP = product(KQ, Y);
  }
  const Index m = P.cols();
  VectorXd omega(m), residuals(m);
  Eigen::Array<bool, Eigen::Dynamic, 1> rigid(m);
  for (Index k = 0; k < m; ++k) {
    double scale = 1.0 / std::sqrt(P.col(k).dot(MP.col(k)));
    P.col(k) *= scale;
    const VectorXd before = P.col(k);
    fix_sign(P.col(k));
    if (P.col(k).dot(before) < 0.0) scale = -scale;
    MP.col(k) *= scale;
    KP.col(k) *= scale;
    rigid[k] = std::abs(lambda[k]) <= rigid_limit_;
    omega[k] = rigid[k] ? 0.0 : std::sqrt(std::max(lambda[k], 0.0));
    // Rigid modes: ||K p|| is itself round-off, so scale by the stiffness scale instead.
    const double denom = rigid[k] ? dmax_ * MP.col(k).norm()
                                  : KP.col(k).norm() + std::abs(lambda[k]) * MP.col(k).norm();
    residuals[k] = (KP.col(k) - lambda[k] * MP.col(k)).norm() / denom;
  }
  rep_.found = m;
  rep_.attempts = attempt_;
  rep_.factorization = methods_.joined();
  rep_.max_residual = m > 0 ? residuals.maxCoeff() : 0.0;
  rep_.max_orthogonality_error =
      m > 0 ? (product(P, MP, true) - MatrixXd::Identity(m, m)).cwiseAbs().maxCoeff() : 0.0;
  if (band_mode_ && target_ == 0) log_ << "no eigenvalue below the cut-off; no modes\n";
  log_ << "final Rayleigh-Ritz and residuals: " << fmt(seconds_since(t_final)) << " s; total "
       << fmt(seconds_since(t_start_)) << " s\n";
  rep_.log = log_.str();
  return SparseModes(std::move(omega), std::move(P), std::move(rigid), std::move(residuals),
                     std::move(rep_), M_, K_);
}

SparseModes BandSolver::run() {
  check_mass();
  factor_first_shift();
  count_band();
  solve_attempts();
  MatrixXd Q = kept_vectors();
  refine(Q);
  return finish(std::move(Q));
}

}  // namespace modalcpp::detail
