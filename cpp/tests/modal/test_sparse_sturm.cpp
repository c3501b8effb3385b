// The Sturm counts of the sparse band modes (the inertia of K - lambda M) by MUMPS's
// multifrontal LDL^T against the dense truth (the number of eigenvalues of the dense pencil
// below lambda, and closed forms), against Eigen's SimplicialLDLT, and the band solve's
// block sizes against the dense solver. In a build without MUMPS asking for it is an
// InvalidArgument.
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "modalcpp/core/build_info.hpp"
#include "modalcpp/modal/modes.hpp"
#include "modalcpp/modal/sparse_modes.hpp"
#include "modal/sparse_models.hpp"
#include "test_helpers.hpp"

namespace modalcpp {
namespace {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;
using sparse_models::Model;

bool have_mumps() { return build_info().mumps; }

VectorXd dense_eigenvalues(const Model& md) {
  Eigen::GeneralizedSelfAdjointEigenSolver<MatrixXd> es(MatrixXd(md.K), MatrixXd(md.M),
                                                        Eigen::EigenvaluesOnly);
  return es.eigenvalues();
}

// Probes half-way between consecutive distinct eigenvalues (and below, above all), with the
// true count below each.
std::vector<std::pair<double, Index>> probes(const VectorXd& lam, Index every) {
  std::vector<std::pair<double, Index>> out;
  const double span = lam[lam.size() - 1] - lam[0];
  out.emplace_back(lam[0] - 0.01 * span - 1.0, 0);
  for (Index j = 1; j < lam.size(); j += every) {
    if (lam[j] - lam[j - 1] > 1e-9 * span) out.emplace_back(0.5 * (lam[j - 1] + lam[j]), j);
  }
  out.emplace_back(lam[lam.size() - 1] * 1.5 + 1.0, lam.size());
  return out;
}

void expect_counts(const Model& md, Index every, const char* name) {
  const VectorXd lam = dense_eigenvalues(md);
  for (const auto& [probe, truth] : probes(lam, every)) {
    EXPECT_EQ(count_eigenvalues_below(md.M, md.K, probe, SturmFactorization::mumps), truth)
        << name << " at " << probe;
    EXPECT_EQ(count_eigenvalues_below(md.M, md.K, probe, SturmFactorization::simplicial), truth)
        << name << " at " << probe;
  }
}

TEST(SparseSturm, MumpsInertiaEqualsTheDenseCount) {
  if (!have_mumps()) GTEST_SKIP() << "built without MUMPS";
  // Free-free (3 rigid modes: K singular), consistent mass, degenerate pairs, 2-D fill-in.
  expect_counts(sparse_models::free_lattice(12, 10), 3, "free lattice");
  expect_counts(sparse_models::fixed_bar(300), 7, "fixed bar");
  expect_counts(sparse_models::ring(200, 0.0), 5, "free ring");
  expect_counts(sparse_models::membrane(18), 5, "membrane");
}

TEST(SparseSturm, MumpsInertiaEqualsTheClosedFormOnALargerMembrane) {
  if (!have_mumps()) GTEST_SKIP() << "built without MUMPS";
  // 90 x 90 = 8100 DOFs: eigenvalues 4 / h^2 (sin^2(i pi h / 2) + sin^2(j pi h / 2)).
  const int m = 90;
  const Model md = sparse_models::membrane(m);
  const std::vector<double> lam = sparse_models::membrane_eigenvalues(m);
  for (std::size_t j : {std::size_t(1), std::size_t(17), std::size_t(400), std::size_t(4000),
                        std::size_t(8000)}) {
    if (lam[j] - lam[j - 1] < 1e-9 * lam[j]) continue;  // inside a degenerate pair
    const double probe = 0.5 * (lam[j - 1] + lam[j]);
    EXPECT_EQ(count_eigenvalues_below(md.M, md.K, probe, SturmFactorization::mumps),
              static_cast<Index>(j))
        << "probe " << probe;
  }
}

TEST(SparseSturm, AnEigenvalueIsASingularCountOnBothPaths) {
  // lambda = 0 for the free-free lattice: K itself, singular (3 rigid modes).
  const Model md = sparse_models::free_lattice(8, 6);
  for (SturmFactorization how : {SturmFactorization::mumps, SturmFactorization::simplicial}) {
    if (how == SturmFactorization::mumps && !have_mumps()) continue;
    try {
      count_eigenvalues_below(md.M, md.K, 0.0, how);
      ADD_FAILURE() << "no SolverError at an eigenvalue";
    } catch (const SolverError& e) {
      EXPECT_EQ(e.flag(), "SINGULAR_SHIFT");
    }
  }
}

TEST(SparseSturm, BandSolveReportsWhatCounted) {
  const Model md = sparse_models::free_lattice(20, 15);
  SparseModeOptions o;
  o.max_omega = 2.0;
  const SparseModes a = solve_band_modes(md.M, md.K, o);
  EXPECT_EQ(a.report().sturm_factorization, build_info().sturm_factorization);
  EXPECT_NE(a.report().log.find("Sturm count: " + std::to_string(a.report().sturm_count) +
                                " eigenvalues below"),
            std::string::npos);
  o.sturm_factorization = SturmFactorization::simplicial;
  const SparseModes b = solve_band_modes(md.M, md.K, o);
  EXPECT_EQ(b.report().sturm_factorization, "eigen simplicial LDL^T");
  EXPECT_EQ(a.report().sturm_count, b.report().sturm_count);
  ASSERT_EQ(a.count(), b.count());
  for (Index k = 0; k < a.count(); ++k) EXPECT_EQ(a.omega()[k], b.omega()[k]);
}

TEST(SparseSturm, OptionAndBuildInfo) {
  const BuildInfo b = build_info();
  EXPECT_EQ(b.mumps, !b.mumps_version.empty());
  EXPECT_EQ(b.sturm_factorization, b.mumps ? "mumps multifrontal LDL^T" : "eigen simplicial LDL^T");
  EXPECT_EQ(sturm_factorization_from_string("auto"), SturmFactorization::automatic);
  EXPECT_EQ(sturm_factorization_from_string("mumps"), SturmFactorization::mumps);
  EXPECT_EQ(sturm_factorization_from_string("simplicial"), SturmFactorization::simplicial);
  EXPECT_INVALID(sturm_factorization_from_string("ldlt"), "sturm_factorization");
  const Model md = sparse_models::membrane(10);
  if (!b.mumps) {
    SparseModeOptions o;
    o.count = 3;
    o.sturm_factorization = SturmFactorization::mumps;
    EXPECT_INVALID(solve_band_modes(md.M, md.K, o), "sturm_factorization");
    EXPECT_INVALID(count_eigenvalues_below(md.M, md.K, 1.0, SturmFactorization::mumps),
                   "sturm_factorization");
  }
}

// Every block size gives the dense solver's band (max_omega between the 31st and 32nd
// frequencies): frequencies to 1e-10, M-orthonormal shapes, small residuals (free-free with
// rigid modes, and degenerate pairs).
TEST(SparseSturm, BlockSizesGiveTheDenseBand) {
  const Model lattice = sparse_models::free_lattice(20, 15);  // 600 DOFs, 3 rigid
  const Model ring = sparse_models::ring(400, 50.0);          // degenerate pairs
  for (const Model* md : {&lattice, &ring}) {
    const Index want = 31;
    ModeSelection sel;
    sel.count = want;
    const Modes d = solve_modes(MatrixXd(md->M), MatrixXd(md->K), sel);  // dense, LAPACK
    sel.count = want + 1;
    const Modes d1 = solve_modes(MatrixXd(md->M), MatrixXd(md->K), sel);
    for (Index block : {0, 1, 2, 3, 4, 8}) {
      SparseModeOptions o;
      o.max_omega = 0.5 * (d1.omega()[want - 1] + d1.omega()[want]);
      o.block_size = block;
      const SparseModes s = solve_band_modes(md->M, md->K, o);
      SCOPED_TRACE("block " + std::to_string(block) + "\n" + s.report().log);
      ASSERT_EQ(s.count(), want);
      for (Index k = 0; k < want; ++k) {
        const double ref = d.omega()[k];
        if (d.is_rigid()[k]) {
          EXPECT_EQ(s.omega()[k], 0.0);
          EXPECT_TRUE(s.is_rigid()[k]);
        } else {
          EXPECT_NEAR(s.omega()[k], ref, 1e-10 * ref) << "mode " << k;
        }
      }
      EXPECT_LT(s.report().max_orthogonality_error, 1e-12);
      EXPECT_LT(s.report().max_residual, 1e-9);
    }
  }
}

}  // namespace
}  // namespace modalcpp
