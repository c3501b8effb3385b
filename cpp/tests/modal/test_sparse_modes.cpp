// Sparse band modes (shift-invert Lanczos + Sturm count) against the dense solver.
#include <Eigen/Eigenvalues>
#include <cmath>
#include <vector>

#include "modalcpp/modal/initial_conditions.hpp"
#include "modalcpp/modal/modes.hpp"
#include "modalcpp/modal/sparse_modes.hpp"
#include "modal/sparse_models.hpp"
#include "test_helpers.hpp"

using modalcpp::SparseMatrix;
using modalcpp::SparseModeOptions;
using sparse_models::Model;
using sparse_models::fixed_bar;
using sparse_models::free_lattice;
using sparse_models::from_triplets;
using sparse_models::ring;
using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

modalcpp::Modes dense_modes(const Model& md, Index count) {
  modalcpp::ModeSelection sel;
  sel.count = count;
  return modalcpp::solve_modes(MatrixXd(md.M), MatrixXd(md.K), sel);
}

modalcpp::Modes first_modes(const modalcpp::Modes& d, Index m) {
  return modalcpp::Modes(d.omega().head(m), d.shapes().leftCols(m), d.is_rigid().head(m),
                         d.mass(), d.stiffness());
}

// Largest principal-angle sine between span(A) and span(B), both M-orthonormal.
double subspace_gap(const MatrixXd& A, const MatrixXd& B, const SparseMatrix& M) {
  const MatrixXd C = A.transpose() * (M * B);
  Eigen::JacobiSVD<MatrixXd> svd(C);
  const double smin = svd.singularValues().minCoeff();
  return std::sqrt(std::max(0.0, 1.0 - smin * smin));
}

// Compares sparse with dense mode by mode; degenerate clusters compared as subspaces.
void expect_same_modes(const modalcpp::SparseModes& s, const modalcpp::Modes& d,
                       const SparseMatrix& M, double cluster_rtol = 1e-8) {
  ASSERT_EQ(s.count(), d.count());
  const Index m = s.count();
  const double wmax = d.omega().maxCoeff();
  for (Index k = 0; k < m; ++k) {
    const double ref = d.omega()[k];
    if (ref == 0.0) {
      EXPECT_EQ(s.omega()[k], 0.0) << "mode " << k;
      EXPECT_TRUE(s.is_rigid()[k]);
    } else {
      EXPECT_NEAR(s.omega()[k], ref, 1e-9 * ref) << "mode " << k;
      EXPECT_FALSE(s.is_rigid()[k]);
    }
  }
  // Clusters of (nearly) equal frequencies.
  Index start = 0;
  while (start < m) {
    Index end = start + 1;
    while (end < m && d.omega()[end] - d.omega()[end - 1] <= cluster_rtol * wmax) ++end;
    const Index size = end - start;
    if (size == 1 && d.omega()[start] != 0.0) {
      // Unique mode: same shape including the sign convention.
      const double err = (s.shapes().col(start) - d.shapes().col(start)).cwiseAbs().maxCoeff();
      EXPECT_LT(err, 1e-6 * d.shapes().col(start).cwiseAbs().maxCoeff()) << "mode " << start;
    } else {
      EXPECT_LT(subspace_gap(s.shapes().middleCols(start, size),
                             d.shapes().middleCols(start, size), M),
                1e-6)
          << "cluster at mode " << start << " of size " << size;
    }
    start = end;
  }
  const MatrixXd G = s.shapes().transpose() * (M * s.shapes());
  EXPECT_LT((G - MatrixXd::Identity(m, m)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT(s.residuals().maxCoeff(), 1e-9);
  EXPECT_DOUBLE_EQ(s.report().max_residual, s.residuals().maxCoeff());
}

}  // namespace

TEST(SparseModes, FreeLatticeCountMatchesDense) {
  const Model md = free_lattice(20, 15);  // 600 DOFs
  SparseModeOptions o;
  o.count = 40;
  const auto s = modalcpp::solve_band_modes(md.M, md.K, o);
  const auto d = dense_modes(md, 40);
  EXPECT_EQ(s.is_rigid().count(), 3);
  EXPECT_EQ(d.is_rigid().count(), 3);
  expect_same_modes(s, d, md.M);
  EXPECT_EQ(s.report().found, 40);
  EXPECT_GE(s.report().sturm_count, 40);
  EXPECT_FALSE(s.report().log.empty());
}

TEST(SparseModes, FreeLatticeBandMatchesDense) {
  const Model md = free_lattice(26, 20);  // 1040 DOFs
  const auto d = dense_modes(md, 61);
  // A cut-off half-way between the 60th and 61st frequencies.
  const double cut = 0.5 * (d.omega()[59] + d.omega()[60]);
  SparseModeOptions o;
  o.max_omega = cut;
  const auto s = modalcpp::solve_band_modes(md.M, md.K, o);
  EXPECT_EQ(s.report().sturm_count, 60);
  expect_same_modes(s, first_modes(d, 60), md.M);
  EXPECT_EQ(s.report().attempts, 1) << s.report().log;
}

TEST(SparseModes, DegenerateRingMatchesDenseAsSubspaces) {
  const Model md = ring(400, 50.0);
  SparseModeOptions o;
  o.count = 31;  // 1 + 15 pairs: the cut falls between clusters
  const auto s = modalcpp::solve_band_modes(md.M, md.K, o);
  const auto d = dense_modes(md, 31);
  // Closed form: omega_j^2 = (ground + 4 k sin^2(pi j / n)) / m.
  for (Index j = 0; j < 31; ++j) {
    const Index wave = (j + 1) / 2;
    const double w2 = (50.0 + 4 * 500.0 * std::pow(std::sin(M_PI * wave / 400.0), 2)) / 2.0;
    EXPECT_NEAR(s.omega()[j], std::sqrt(w2), 1e-9 * std::sqrt(w2)) << j;
  }
  expect_same_modes(s, d, md.M);
}

TEST(SparseModes, DegenerateClusterCutByCountIsCompleted) {
  // count = 2 cuts the first pair: the Sturm check sees 3 modes up to the 2nd eigenvalue.
  const Model md = ring(300, 50.0);
  SparseModeOptions o;
  o.count = 2;
  const auto s = modalcpp::solve_band_modes(md.M, md.K, o);
  EXPECT_EQ(s.count(), 2);
  EXPECT_EQ(s.report().sturm_count, 3) << s.report().log;
  const auto d = dense_modes(md, 3);
  EXPECT_NEAR(s.omega()[1], d.omega()[1], 1e-9 * d.omega()[1]);
  // The returned second mode lies in the dense pair's span.
  const MatrixXd C = d.shapes().middleCols(1, 2).transpose() * (md.M * s.shapes().col(1));
  EXPECT_NEAR(C.norm(), 1.0, 1e-9);
}

TEST(SparseModes, FreeRingRigidModeAndBand) {
  const Model md = ring(500, 0.0);  // one rigid mode
  SparseModeOptions o;
  o.max_omega = std::sqrt(4 * 500.0 * std::pow(std::sin(M_PI * 10.5 / 500.0), 2) / 2.0);
  const auto s = modalcpp::solve_band_modes(md.M, md.K, o);
  EXPECT_EQ(s.count(), 21);  // rigid + 10 pairs
  EXPECT_TRUE(s.is_rigid()[0]);
  EXPECT_EQ(s.omega()[0], 0.0);
  EXPECT_EQ(s.is_rigid().count(), 1);
  expect_same_modes(s, dense_modes(md, 21), md.M);
}

TEST(SparseModes, SturmCountEqualsDenseEigenvalueCount) {
  const Model md = free_lattice(12, 10);
  const MatrixXd Md = MatrixXd(md.M), Kd = MatrixXd(md.K);
  Eigen::GeneralizedSelfAdjointEigenSolver<MatrixXd> es(Kd, Md, Eigen::EigenvaluesOnly);
  const VectorXd lam = es.eigenvalues();
  for (Index j : {3, 10, 57, 150}) {
    const double probe = 0.5 * (lam[j - 1] + lam[j]);
    EXPECT_EQ(modalcpp::count_eigenvalues_below(md.M, md.K, probe), j);
  }
  EXPECT_EQ(modalcpp::count_eigenvalues_below(md.M, md.K, -1.0), 0);
  EXPECT_EQ(modalcpp::count_eigenvalues_below(md.M, md.K, 2 * lam.maxCoeff()), md.M.rows());
}

TEST(SparseModes, StartVectorBlindToAPartMissesModesAndRetryRecovers) {
  // Two unconnected bars (an assembly with a forgotten tie) and a start vector that is zero
  // on the second: the LDL^T solve and M keep that block exactly zero, so the first Lanczos
  // run converges to modes of the first bar only, some of them above the cut-off. The Sturm
  // count sees the band's modes of the second bar missing; the retry (new start vector,
  // deflated against the modes found) recovers them.
  const Model a = fixed_bar(300), b = fixed_bar(170);
  const Index na = a.M.rows(), nb = b.M.rows(), n = na + nb;
  std::vector<Eigen::Triplet<double>> mt, kt;
  for (const auto& [src, off] : {std::pair<const Model*, Index>{&a, 0}, {&b, na}}) {
    for (Index k = 0; k < src->M.outerSize(); ++k) {
      for (SparseMatrix::InnerIterator it(src->M, k); it; ++it)
        mt.emplace_back(it.row() + off, it.col() + off, it.value());
      for (SparseMatrix::InnerIterator it(src->K, k); it; ++it)
        kt.emplace_back(it.row() + off, it.col() + off, it.value());
    }
  }
  const Model md{from_triplets(n, mt), from_triplets(n, kt)};
  VectorXd v = VectorXd::Zero(n);
  v.head(na).setConstant(1.0);
  const auto d = dense_modes(md, 30);
  SparseModeOptions o;
  o.max_omega = 0.5 * (d.omega()[23] + d.omega()[24]);  // 24 modes, ~9 of them of bar b
  o.start_vector = v;
  const auto s = modalcpp::solve_band_modes(md.M, md.K, o);
  SCOPED_TRACE(s.report().log);
  EXPECT_EQ(s.report().sturm_count, 24);
  EXPECT_EQ(s.report().attempts, 2);
  EXPECT_NE(s.report().log.find("found 15 of 24 below the cut-off; retry"), std::string::npos);
  expect_same_modes(s, first_modes(d, 24), md.M);
  // Without the retry the miss is an error naming the Sturm count.
  o.max_attempts = 1;
  try {
    modalcpp::solve_band_modes(md.M, md.K, o);
    ADD_FAILURE() << "no SolverError with a single attempt";
  } catch (const modalcpp::SolverError& e) {
    EXPECT_NE(std::string(e.what()).find("Sturm count is 24"), std::string::npos) << e.what();
    EXPECT_EQ(e.flag(), "STURM_MISMATCH");
  }
}

TEST(SparseModes, TooFewLanczosVectorsIsCaughtAndRetried) {
  const Model md = free_lattice(20, 15);
  SparseModeOptions o;
  o.count = 30;
  o.ncv = 32;            // barely more than nev
  o.max_iterations = 2;  // and no time to converge
  const auto s = modalcpp::solve_band_modes(md.M, md.K, o);
  EXPECT_GE(s.report().attempts, 2) << s.report().log;
  expect_same_modes(s, dense_modes(md, 30), md.M);
}

TEST(SparseModes, SpectrumSlicingMatchesDense) {
  const Model md = fixed_bar(600);
  const auto d = dense_modes(md, 30);
  SparseModeOptions o;
  o.max_omega = 0.5 * (d.omega()[28] + d.omega()[29]);
  o.slices = 4;
  const auto s = modalcpp::solve_band_modes(md.M, md.K, o);
  SCOPED_TRACE(s.report().log);
  EXPECT_NE(s.report().log.find("spectrum slicing into 4 intervals"), std::string::npos);
  EXPECT_GE(s.report().shifts.size(), 2u);  // intervals already complete are skipped
  expect_same_modes(s, first_modes(d, 29), md.M);
}

TEST(SparseModes, ResultsAreDeterministic) {
  const Model md = free_lattice(15, 12);
  SparseModeOptions o;
  o.count = 25;
  const auto a = modalcpp::solve_band_modes(md.M, md.K, o);
  const auto b = modalcpp::solve_band_modes(md.M, md.K, o);
  EXPECT_EQ(a.omega(), b.omega());
  EXPECT_EQ(a.shapes(), b.shapes());
}

TEST(SparseModes, ToModalMatchesDense) {
  const Model md = free_lattice(12, 10);
  SparseModeOptions o;
  o.count = 12;
  const auto s = modalcpp::solve_band_modes(md.M, md.K, o);
  const auto d = dense_modes(md, 12);
  const VectorXd x = VectorXd::LinSpaced(md.M.rows(), -1.0, 2.0).array().sin();
  for (auto method : {modalcpp::TransformMethod::mass, modalcpp::TransformMethod::least_squares}) {
    const VectorXd ys = modalcpp::to_modal(s, x, method);
    const VectorXd yd = modalcpp::to_modal(d, x, method);
    // Distances are basis-invariant; compare them (and the reconstructions).
    EXPECT_LT((s.shapes() * ys - d.shapes() * yd).norm(), 1e-8 * x.norm());
  }
  const VectorXd y = modalcpp::to_modal(s, x);
  EXPECT_NEAR(modalcpp::mass_distance(s, x, y), modalcpp::mass_distance(d, x, modalcpp::to_modal(d, x)),
              1e-9 * x.squaredNorm());
  EXPECT_NEAR(modalcpp::stiffness_distance(s, x, y),
              modalcpp::stiffness_distance(d, x, modalcpp::to_modal(d, x)), 1e-6 * x.squaredNorm());
  EXPECT_INVALID(modalcpp::to_modal(s, x, modalcpp::TransformMethod::stiffness), "method");
  EXPECT_INVALID(modalcpp::to_modal(s, VectorXd::Ones(3)), "x");
  // to_physical is P y, and inverts to_modal on the span of the band (P^T M P = I).
  const MatrixXd Y = MatrixXd::Random(12, 3);
  const MatrixXd X = s.to_physical(Y);
  EXPECT_LT((X - s.shapes() * Y).norm(), 1e-14 * X.norm());
  EXPECT_LT((modalcpp::to_modal(s, X) - Y).norm(), 1e-10 * Y.norm());
  EXPECT_INVALID(s.to_physical(MatrixXd::Ones(11, 1)), "y (rows)");
}

TEST(SparseModes, StiffnessTransformWithoutRigidModes) {
  const Model md = ring(200, 50.0);
  SparseModeOptions o;
  o.count = 5;
  const auto s = modalcpp::solve_band_modes(md.M, md.K, o);
  const VectorXd x = s.shapes() * modalcpp_test::vec({0.3, -1.0, 2.0, 0.5, 0.1});
  const VectorXd yk = modalcpp::to_modal(s, x, modalcpp::TransformMethod::stiffness);
  const VectorXd ym = modalcpp::to_modal(s, x, modalcpp::TransformMethod::mass);
  EXPECT_LT((yk - ym).norm(), 1e-9);  // x in the span: Eq. 21 equals Eq. 25
}

TEST(SparseModes, LargeShareOfTheSpectrumFallsBackToDense) {
  const Model md = ring(41, 0.0);  // 1 rigid mode + 20 pairs
  SparseModeOptions o;
  o.count = 31;  // more than half the spectrum: Lanczos is pointless, a dense solve is used
  const auto s = modalcpp::solve_band_modes(md.M, md.K, o);
  EXPECT_NE(s.report().log.find("dense generalized eigen-solve"), std::string::npos);
  expect_same_modes(s, dense_modes(md, 31), md.M);
}

TEST(SparseModes, NoModeBelowTheCutOff) {
  const Model md = ring(100, 50.0);
  SparseModeOptions o;
  o.max_omega = 1.0;  // lowest is 5 rad/s
  const auto s = modalcpp::solve_band_modes(md.M, md.K, o);
  EXPECT_EQ(s.count(), 0);
  EXPECT_EQ(s.report().sturm_count, 0);
}

TEST(SparseModes, BadInput) {
  const Model md = ring(50, 10.0);
  SparseModeOptions o;
  o.count = 3;
  EXPECT_INVALID(modalcpp::solve_band_modes(SparseMatrix(50, 49), md.K, o), "M");
  EXPECT_INVALID(modalcpp::solve_band_modes(md.M, ring(40, 1.0).K, o), "K");
  SparseMatrix bad = md.K;
  bad.coeffRef(0, 1) += 1.0;  // not symmetric
  EXPECT_INVALID(modalcpp::solve_band_modes(md.M, bad, o), "K");
  SparseMatrix nan = md.M;
  nan.coeffRef(3, 3) = std::nan("");
  EXPECT_INVALID(modalcpp::solve_band_modes(nan, md.K, o), "M");
  SparseMatrix negm = md.M;
  negm.coeffRef(7, 7) = -1.0;
  EXPECT_INVALID(modalcpp::solve_band_modes(negm, md.K, o), "M");
  const Model bar = fixed_bar(50);  // consistent (non-diagonal) mass: checked by LDL^T
  SparseMatrix negbar = bar.M;
  negbar.coeffRef(5, 5) = -0.2;
  EXPECT_INVALID(modalcpp::solve_band_modes(negbar, bar.K, o), "M");
  SparseMatrix negk = md.K;
  negk.coeffRef(7, 7) = -2000.0;  // indefinite stiffness
  EXPECT_INVALID(modalcpp::solve_band_modes(md.M, negk, o), "K");
  SparseModeOptions none;
  EXPECT_INVALID(modalcpp::solve_band_modes(md.M, md.K, none), "count");
  SparseModeOptions both = o;
  both.max_omega = 10.0;
  EXPECT_INVALID(modalcpp::solve_band_modes(md.M, md.K, both), "count");
  SparseModeOptions big;
  big.count = 50;
  EXPECT_INVALID(modalcpp::solve_band_modes(md.M, md.K, big), "count");
  SparseModeOptions neg;
  neg.max_omega = -1.0;
  EXPECT_INVALID(modalcpp::solve_band_modes(md.M, md.K, neg), "max_omega");
  SparseModeOptions sv = o;
  sv.start_vector = VectorXd::Ones(3);
  EXPECT_INVALID(modalcpp::solve_band_modes(md.M, md.K, sv), "start_vector");
}

namespace modalcpp {
namespace {

// With every mode in the band, the modal receptance is the exact dynamic flexibility
// (K - w^2 M)^-1 (independent truth: a dense LU); damping enters as 2 i zeta w_k w.
TEST(SparseModesReceptance, AllModesGiveTheDirectDynamicFlexibility) {
  const Model md = ring(60, 0.3);
  SparseModeOptions o;
  o.max_omega = 1e6;  // the whole spectrum (the solver falls back to dense and says so)
  const SparseModes s = solve_band_modes(md.M, md.K, o);
  ASSERT_EQ(s.count(), 60);
  const Eigen::MatrixXd K = Eigen::MatrixXd(md.K), M = Eigen::MatrixXd(md.M);
  const Eigen::VectorXd f = (Eigen::VectorXd(3) << 0.013, 0.21, 0.37).finished();
  const Eigen::VectorXcd h = s.receptance(f, 7, 19, Eigen::VectorXd::Zero(1));
  for (Eigen::Index j = 0; j < f.size(); ++j) {
    const double w = 2.0 * M_PI * f[j];
    const Eigen::MatrixXd D = K - w * w * M;
    const double direct = D.partialPivLu().solve(Eigen::VectorXd::Unit(60, 19))[7];
    EXPECT_NEAR(h[j].real(), direct, 1e-9 * std::abs(direct)) << f[j] << " Hz";
    EXPECT_EQ(h[j].imag(), 0.0);
  }
  const Eigen::VectorXcd hd = s.receptance(f, 7, 19, Eigen::VectorXd::Constant(1, 0.05));
  EXPECT_GT((hd - h).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_INVALID(s.receptance(f, 60, 0, Eigen::VectorXd::Zero(1)), "dof_out");
  EXPECT_INVALID(s.receptance(f, 0, -1, Eigen::VectorXd::Zero(1)), "dof_in");
  EXPECT_INVALID(s.receptance(-f, 0, 0, Eigen::VectorXd::Zero(1)), "f_hz");
  EXPECT_INVALID(s.receptance(f, 0, 0, Eigen::VectorXd::Zero(2)), "damping");
}

}  // namespace
}  // namespace modalcpp
