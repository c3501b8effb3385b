// Sparse band modes through CHOLMOD's supernodal LL^T against the reference path (Eigen's
// SimplicialLDLT, factorization = simplicial): the same eigenvalues to round-off, the same
// shapes (sign convention included; degenerate pairs as subspaces), the same Sturm counts
// and the same errors. In a build without CHOLMOD the automatic path is the reference one,
// and asking for CHOLMOD is an InvalidArgument.
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>

#include "modalcpp/core/build_info.hpp"
#include "modalcpp/modal/sparse_modes.hpp"
#include "modal/sparse_models.hpp"
#include "test_helpers.hpp"

namespace modalcpp {
namespace {

using Eigen::Index;
using Eigen::MatrixXd;
using sparse_models::Model;

const char* const kCholmod = "cholmod supernodal LL^T";
const char* const kEigen = "eigen simplicial LDL^T";

bool have_cholmod() { return build_info().cholmod; }

SparseModes solve_with(const Model& md, SparseModeOptions o, SparseFactorization f) {
  o.factorization = f;
  return solve_band_modes(md.M, md.K, o);
}

// sin of the largest principal angle between two M-orthonormal bases.
double subspace_gap(const MatrixXd& A, const MatrixXd& B, const SparseMatrix& M) {
  Eigen::JacobiSVD<MatrixXd> svd(A.transpose() * (M * B));
  const double smin = svd.singularValues().minCoeff();
  return std::sqrt(std::max(0.0, 1.0 - smin * smin));
}

// a (the fast path) against b (the reference): frequencies to round-off relative to the
// band's top (omega^2 is found to ~1e-13 of the spectrum's scale), each isolated shape to
// 1e-8 (vector accuracy ~ residual / relative gap), clusters as subspaces.
void expect_same(const SparseModes& a, const SparseModes& b, const SparseMatrix& M,
                 double max_residual = 1e-9) {
  ASSERT_EQ(a.count(), b.count());
  EXPECT_EQ(a.report().sturm_count, b.report().sturm_count);
  const Index m = a.count();
  const double wmax = b.omega().maxCoeff();
  for (Index k = 0; k < m; ++k) {
    EXPECT_NEAR(a.omega()[k], b.omega()[k], 1e-12 * wmax) << "mode " << k;
    EXPECT_EQ(a.is_rigid()[k], b.is_rigid()[k]) << "mode " << k;
  }
  Index start = 0;
  while (start < m) {
    Index end = start + 1;
    while (end < m && b.omega()[end] - b.omega()[end - 1] <= 1e-6 * wmax) ++end;
    if (end - start == 1 && b.omega()[start] != 0.0) {
      const double err = (a.shapes().col(start) - b.shapes().col(start)).cwiseAbs().maxCoeff();
      EXPECT_LT(err, 1e-8 * b.shapes().col(start).cwiseAbs().maxCoeff()) << "mode " << start;
    } else {
      EXPECT_LT(subspace_gap(a.shapes().middleCols(start, end - start),
                             b.shapes().middleCols(start, end - start), M),
                1e-7)
          << "cluster at mode " << start;
    }
    start = end;
  }
  EXPECT_LT(a.report().max_residual, max_residual);
}

// The lowest `count` of membrane(m) or more, ending on a whole degenerate cluster.
Index whole_clusters(int m, Index count) {
  const std::vector<double> lam = sparse_models::membrane_eigenvalues(m);
  while (lam[count] - lam[count - 1] <= 1e-9 * lam[count]) ++count;
  return count;
}

struct Case {
  const char* name;
  Model model;
  SparseModeOptions options;
};

SparseModeOptions band(double max_omega) {
  SparseModeOptions o;
  o.max_omega = max_omega;
  return o;
}

SparseModeOptions lowest(Index count) {
  SparseModeOptions o;
  o.count = count;
  return o;
}

TEST(SparseCholmod, AgreesWithSimplicialLdltOnSeveralModels) {
  const Case cases[] = {
      // 2-D grid, lumped mass, degenerate pairs (i, j) / (j, i).
      {"membrane band", sparse_models::membrane(40), band(40.0)},
      {"membrane count", sparse_models::membrane(33), lowest(whole_clusters(33, 25))},
      // Free-free: K singular (3 rigid modes), the default count shift -1e-8 max K_ii/M_ii
      // makes K - sigma M nearly singular (the "singular-ish" case) and the refinement step.
      {"free lattice count", sparse_models::free_lattice(14, 11), lowest(30)},
      {"free lattice band", sparse_models::free_lattice(14, 11), band(25.0)},
      // Consistent (non-diagonal) mass: its positive-definiteness check is a factorisation.
      {"consistent-mass bar", sparse_models::fixed_bar(400), band(40.0)},
      // A ring with one rigid mode and degenerate pairs.
      {"free ring", sparse_models::ring(300, 0.0), lowest(21)},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const SparseModes ref = solve_with(c.model, c.options, SparseFactorization::simplicial);
    EXPECT_EQ(ref.report().factorization, kEigen);
    const SparseModes fast = solve_with(c.model, c.options, SparseFactorization::automatic);
    EXPECT_EQ(fast.report().factorization, have_cholmod() ? kCholmod : kEigen);
    EXPECT_GT(fast.count(), 5);
    expect_same(fast, ref, c.model.M);
  }
  // The membrane against its closed-form eigenvalues (independent truth).
  const std::vector<double> lam = sparse_models::membrane_eigenvalues(40);
  const SparseModes s = solve_band_modes(sparse_models::membrane(40).M,
                                         sparse_models::membrane(40).K, band(40.0));
  ASSERT_EQ(s.count(), std::count_if(lam.begin(), lam.end(), [](double l) { return l <= 1600.0; }));
  for (Index k = 0; k < s.count(); ++k) {
    EXPECT_NEAR(s.omega()[k] * s.omega()[k], lam[static_cast<std::size_t>(k)], 1e-11 * lam[k]);
  }
}

TEST(SparseCholmod, ShiftInsideTheSpectrumFallsBackToTheLdlt) {
  // A user shift between eigenvalues: K - sigma M is indefinite, CHOLMOD's LL^T stops at a
  // negative pivot and Eigen's LDL^T factors the shift instead (2 factorisations for it).
  const Model md = sparse_models::membrane(30);
  SparseModeOptions o = band(30.0);
  o.shift = 300.0;  // omega^2 = 300: about 20 eigenvalues below it, 60 below the cut-off
  const SparseModes ref = solve_with(md, o, SparseFactorization::simplicial);
  const SparseModes fast = solve_with(md, o, SparseFactorization::automatic);
  EXPECT_EQ(fast.report().factorization, kEigen);
  EXPECT_EQ(fast.report().factorizations, ref.report().factorizations + (have_cholmod() ? 1 : 0));
  if (have_cholmod()) {
    EXPECT_NE(fast.report().log.find("not positive definite for CHOLMOD"), std::string::npos)
        << fast.report().log;
  }
  expect_same(fast, ref, md.M);
  // Spectrum slicing: shifts in the middle of each slice, the same fall-back.
  SparseModeOptions s = band(30.0);
  s.slices = 3;
  expect_same(solve_with(md, s, SparseFactorization::automatic),
              solve_with(md, s, SparseFactorization::simplicial), md.M);
}

TEST(SparseCholmod, ShiftOnARigidModeIsMovedOnBothPaths) {
  // shift = 0 on a free-free model: K - 0 M = K is singular. Both paths see it (CHOLMOD: a
  // round-off pivot, or a failed LL^T and then the LDL^T) and move the shift.
  const Model md = sparse_models::free_lattice(10, 8);
  SparseModeOptions o = lowest(12);
  o.shift = 0.0;
  const SparseModes ref = solve_with(md, o, SparseFactorization::simplicial);
  const SparseModes fast = solve_with(md, o, SparseFactorization::automatic);
  for (const SparseModes* s : {&ref, &fast}) {
    EXPECT_NE(s->report().log.find("is (numerically) an eigenvalue; moved it"), std::string::npos)
        << s->report().log;
  }
  // The moved shift, -0.37e-10 max K_ii / M_ii, is so close to the rigid modes that
  // K - sigma M is ill-conditioned there (a user shift gets no refinement step): residuals
  // ~1e-8 on both paths (measured 1.2e-8 simplicial, 3.0e-8 CHOLMOD), against ~1e-13 with
  // the default shift.
  EXPECT_LT(ref.report().max_residual, 1e-7);
  expect_same(fast, ref, md.M, 1e-7);
}

TEST(SparseCholmod, BadInputGivesTheSameErrorsOnBothPaths) {
  const Model md = sparse_models::ring(50, 10.0);
  const Model bar = sparse_models::fixed_bar(50);
  SparseMatrix negbar = bar.M;  // consistent mass, not positive definite
  negbar.coeffRef(5, 5) = -0.2;
  SparseMatrix negk = md.K;  // indefinite stiffness
  negk.coeffRef(7, 7) = -2000.0;
  const auto message = [](const SparseMatrix& M, const SparseMatrix& K, SparseFactorization f) {
    SparseModeOptions o = lowest(3);
    o.factorization = f;
    try {
      solve_band_modes(M, K, o);
    } catch (const InvalidArgument& e) {
      return std::string(e.what());
    }
    return std::string("no InvalidArgument");
  };
  for (const auto& [M, K, name] : {std::make_tuple(negbar, bar.K, "M"),
                                   std::make_tuple(md.M, negk, "K")}) {
    const std::string ref = message(M, K, SparseFactorization::simplicial);
    EXPECT_EQ(ref.rfind(std::string(name) + ":", 0), 0u) << ref;
    EXPECT_EQ(message(M, K, SparseFactorization::automatic), ref);
  }
  EXPECT_EQ(message(negbar, bar.K, SparseFactorization::simplicial),
            "M: must be positive definite (its LDL^T factorisation has 1 negative pivots or a "
            "zero one); check for zero or negative masses");
}

TEST(SparseCholmod, FactorizationOptionAndBuildInfo) {
  const BuildInfo b = build_info();
  EXPECT_EQ(b.cholmod, !b.cholmod_version.empty());
  EXPECT_EQ(b.sparse_factorization, b.cholmod ? kCholmod : kEigen);
  EXPECT_EQ(sparse_factorization_from_string("auto"), SparseFactorization::automatic);
  EXPECT_EQ(sparse_factorization_from_string("cholmod"), SparseFactorization::cholmod);
  EXPECT_EQ(sparse_factorization_from_string("simplicial"), SparseFactorization::simplicial);
  EXPECT_INVALID(sparse_factorization_from_string("supernodal"), "factorization");
  const Model md = sparse_models::membrane(20);
  if (b.cholmod) {
    EXPECT_EQ(solve_with(md, lowest(5), SparseFactorization::cholmod).report().factorization,
              kCholmod);
  } else {
    EXPECT_INVALID(solve_with(md, lowest(5), SparseFactorization::cholmod), "factorization");
  }
}

}  // namespace
}  // namespace modalcpp
