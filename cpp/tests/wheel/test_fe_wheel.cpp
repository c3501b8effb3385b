// FeWheel: a free-free FE body in the impact model. The static deformation, its modal
// transforms and the quiet start they give, on a small generated lattice with a dense
// (independent) solution as the truth.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <map>
#include <string>
#include <sstream>
#include <vector>

#include "modalcpp/contact.hpp"
#include "modalcpp/excitation.hpp"
#include "modalcpp/impact/impact_model.hpp"
#include "modalcpp/impact/quiet_start.hpp"
#include "modalcpp/io/dof_map.hpp"
#include "modalcpp/io/matrix_market.hpp"
#include "modalcpp/modal/modes.hpp"
#include "modalcpp/track.hpp"
#include "modalcpp/wheel/fe_wheel.hpp"
#include "test_helpers.hpp"

namespace modalcpp {
namespace {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

// A free-free plane lattice of point masses (2 + 2 j kg in row j, heavier towards the
// bottom like a rim; not uniform, so that least squares and P^T M differ) joined by
// axial springs along the rows and columns (5e9 N/m) and the diagonals (2.5e9 N/m): NX x NY nodes 0.05 m apart,
// y pointing down, DOFs [u, v] per node. The contact is the vertical DOF of the middle
// node of the bottom row, the "hub" the vertical DOFs of the top row (symmetric about
// the middle column, so the load balances the contact force on all three rigid modes).
constexpr int NX = 9, NY = 6;

struct Lattice {
  SparseMatrix M, K;
  MatrixXd Md, Kd;
  Index contact;
  std::vector<Index> hub;
};

Index node(int i, int j) { return j * NX + i; }

Lattice lattice() {
  const Index n = 2 * NX * NY;
  MatrixXd K = MatrixXd::Zero(n, n);
  auto spring = [&](int a, int b, double k, double ex, double ey) {
    const double e[2] = {ex, ey};
    for (int p = 0; p < 2; ++p) {
      for (int q = 0; q < 2; ++q) {
        const double v = k * e[p] * e[q];
        K(2 * a + p, 2 * a + q) += v;
        K(2 * b + p, 2 * b + q) += v;
        K(2 * a + p, 2 * b + q) -= v;
        K(2 * b + p, 2 * a + q) -= v;
      }
    }
  };
  const double d = std::sqrt(0.5);
  for (int j = 0; j < NY; ++j) {
    for (int i = 0; i < NX; ++i) {
      if (i + 1 < NX) spring(node(i, j), node(i + 1, j), 5e9, 1.0, 0.0);
      if (j + 1 < NY) spring(node(i, j), node(i, j + 1), 5e9, 0.0, 1.0);
      if (i + 1 < NX && j + 1 < NY) spring(node(i, j), node(i + 1, j + 1), 2.5e9, d, d);
      if (i > 0 && j + 1 < NY) spring(node(i, j), node(i - 1, j + 1), 2.5e9, -d, d);
    }
  }
  Lattice L;
  L.Kd = K;
  L.Md = MatrixXd::Zero(n, n);
  for (int j = 0; j < NY; ++j) {
    for (int i = 0; i < NX; ++i) {
      L.Md.diagonal().segment(2 * node(i, j), 2).setConstant(2.0 + 2.0 * j);
    }
  }
  L.K = K.sparseView();
  L.M = L.Md.sparseView();
  L.contact = 2 * node(NX / 2, NY - 1) + 1;
  for (int i = 0; i < NX; ++i) L.hub.push_back(2 * node(i, 0) + 1);
  return L;
}

double lattice_mass(const Lattice& L) { return L.Md.trace() / 2.0; }  // kg

// A cut-off (Hz) halfway between the dense frequencies number `last` and `last + 1`.
double cutoff_after(const Modes& dense, Index last) {
  const VectorXd f = dense.frequency_hz();
  return 0.5 * (f[last] + f[last + 1]);
}

struct Fixture {
  Lattice L = lattice();
  Modes dense = solve_modes(L.Md, L.Kd);
  double f_max = cutoff_after(dense, 14);  // 3 rigid + 12 flexible modes
  FeWheel wheel{L.M, L.K, L.contact, L.hub, {}, f_max, VectorXd::Constant(1, 1e-3)};
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

TEST(FeWheelLattice, BandMatchesTheDenseSolver) {
  const Fixture& f = fixture();
  ASSERT_EQ(f.wheel.modes().count(), 15);
  EXPECT_EQ(f.wheel.modes().is_rigid().count(), 3);
  for (Index i = 3; i < 15; ++i) {
    EXPECT_NEAR(f.wheel.modes().omega()[i], f.dense.omega()[i], 1e-9 * f.dense.omega()[i]);
  }
  EXPECT_EQ(f.wheel.modal_wheel().mode_count(), 15);
}

TEST(FeWheelLattice, StaticDeformationSolvesKxFAndIsMOrthogonalToTheRigidModes) {
  const Fixture& f = fixture();
  const double W = 1e5;
  const FeStaticSolution s = f.wheel.solve_static(W);
  const VectorXd F = f.wheel.load_vector(W);
  EXPECT_NEAR(F.sum(), 0.0, 1e-9 * W);
  EXPECT_LT(s.residual, 1e-10);
  EXPECT_LT((f.L.Kd * s.displacement - F).norm(), 1e-10 * F.norm());
  // Independent truth: the minimum-norm solution of the dense K x = F, M-orthogonalised
  // to the dense solver's rigid modes.
  VectorXd x = f.L.Kd.completeOrthogonalDecomposition().solve(F);
  MatrixXd R = f.dense.shapes().leftCols(3);
  x -= R * (R.transpose() * f.L.Md * x);
  EXPECT_LT((s.displacement - x).norm(), 1e-8 * x.norm());
  EXPECT_LT((R.transpose() * f.L.Md * s.displacement).norm(),
            1e-10 * std::sqrt(lattice_mass(f.L)) * x.norm());
  EXPECT_GT(x.norm(), 0.0);
}

TEST(FeWheelLattice, PtMOfTheStaticDeformationIsStaticDeformationModal) {
  const Fixture& f = fixture();
  const double W = 1e5;
  const VectorXd X_el = f.wheel.static_deformation(W);
  const VectorXd y = f.wheel.modes().shapes().transpose() * (f.L.Md * X_el);
  const VectorXd expected = f.wheel.modal_wheel().static_deformation_modal(W);
  EXPECT_LT((y - expected).norm(), 1e-8 * expected.norm());
  // The static state puts the contact DOF at x_w0 and only adds rigid motion.
  const double x_w0 = 1.2e-3;
  const VectorXd X0 = f.wheel.static_state(x_w0, W);
  EXPECT_NEAR(X0[f.L.contact], x_w0, 1e-15);
  const VectorXd y0 = f.wheel.initial_modal(FeInitialMethod::mass, x_w0, W);
  const VectorXd eq = f.wheel.initial_modal(FeInitialMethod::modal_equilibrium, x_w0, W);
  // mass and modal_equilibrium agree on the flexible modes (both P^T M X_el)...
  EXPECT_LT((y0.tail(12) - eq.tail(12)).norm(), 1e-8 * eq.tail(12).norm());
  // ...and differ in the rigid part by the residual (truncated) contact displacement.
  const VectorXd& phi = f.wheel.modal_wheel().contact_shapes();
  const double truncated = X_el[f.L.contact] - phi.dot(expected);
  // The modal equilibrium puts the contact point, residual deflection included, at x_w0.
  const double res = f.wheel.modal_wheel().residual_displacement(W, W);
  EXPECT_NEAR(phi.dot(eq) + res, x_w0, 1e-15);
  EXPECT_NEAR(phi.dot(y0), x_w0 - truncated, 1e-12 * x_w0);
  EXPECT_GT(std::abs(truncated), 1e-3 * std::abs(X_el[f.L.contact]));
  // The truncated part is the residual deflection W (r_cl - r_cc): with it, P^T M of the
  // full static state is the modal equilibrium too.
  EXPECT_NEAR(truncated, res, 1e-8 * std::abs(truncated));
  EXPECT_NEAR(phi.dot(y0) + res, x_w0, 1e-12 * x_w0);
}

// The residual flexibility against an independent truth: the sum over the dense
// solver's flexible modes ABOVE the band (the complete mode set of the lattice), which
// is what the static solve less the band's modes must equal.
TEST(FeWheelLattice, ResidualFlexibilityIsTheModeSumAboveTheBand) {
  const Fixture& f = fixture();
  struct {
    double contact, load, static_contact;
  } const r{f.wheel.residual_flexibility(), f.wheel.load_residual_flexibility(),
            f.wheel.static_flexibility()};
  const MatrixXd& P = f.dense.shapes();
  double cc = 0.0, cl = 0.0, all_cc = 0.0;
  for (Index k = 3; k < P.cols(); ++k) {
    const double w2 = f.dense.omega()[k] * f.dense.omega()[k];
    double psi = 0.0;
    for (Index h : f.L.hub) psi += P(h, k) / static_cast<double>(f.L.hub.size());
    all_cc += P(f.L.contact, k) * P(f.L.contact, k) / w2;
    if (k < 15) continue;  // in the band
    cc += P(f.L.contact, k) * P(f.L.contact, k) / w2;
    cl += P(f.L.contact, k) * psi / w2;
  }
  EXPECT_NEAR(r.static_contact, all_cc, 1e-9 * all_cc);
  EXPECT_NEAR(r.contact, cc, 1e-8 * all_cc);
  EXPECT_NEAR(r.load, cl, 1e-8 * all_cc);
  EXPECT_GT(r.contact, 1e-3 * all_cc);
  // The modal wheel carries them (default on), its receptance includes r_cc, and a wheel
  // built without them has none.
  const ModalWheel& mw = f.wheel.modal_wheel();
  EXPECT_EQ(mw.residual_flexibility(), r.contact);
  EXPECT_EQ(mw.load_residual_flexibility(), r.load);
  const FeWheel off(f.wheel.modes(), f.L.contact, f.L.hub, {}, VectorXd::Constant(1, 1e-3),
                    false);
  EXPECT_FALSE(off.modal_wheel().has_residual_flexibility());
  EXPECT_FALSE(off.include_residual());
  EXPECT_TRUE(f.wheel.include_residual());
  // The FE model's values do not depend on the switch.
  EXPECT_EQ(off.residual_flexibility(), r.contact);
  EXPECT_EQ(off.load_residual_flexibility(), r.load);
  const VectorXd fz = VectorXd::LinSpaced(5, 10.0, 4000.0);
  const Eigen::VectorXcd h_on = mw.receptance(fz), h_off = off.modal_wheel().receptance(fz);
  for (Index i = 0; i < fz.size(); ++i) {
    EXPECT_NEAR((h_on[i] - h_off[i]).real(), r.contact, 1e-12 * std::abs(h_off[i]));
    EXPECT_EQ(h_on[i].imag(), h_off[i].imag());
  }
}

TEST(FeWheelLattice, LoadAtTheContactHasNoDeformationAndAllMethodsAgree) {
  const Fixture& f = fixture();
  const FeWheel w(f.wheel.modes(), f.L.contact);
  EXPECT_TRUE(w.modal_wheel().load_at_contact());
  EXPECT_EQ(w.static_deformation(1e5).norm(), 0.0);
  const VectorXd a = w.initial_modal(FeInitialMethod::rigid_only, 1e-3, 1e5);
  for (auto m : {FeInitialMethod::modal_equilibrium, FeInitialMethod::mass,
                 FeInitialMethod::least_squares}) {
    EXPECT_LT((w.initial_modal(m, 1e-3, 1e5) - a).norm(), 1e-10 * a.norm()) << to_string(m);
  }
}

// The quiet starts of modalcpp::quiet_start_comparison (20 ms of RK4, level UIC60 track,
// W = 100 kN) by method.
std::map<FeInitialMethod, QuietStartRow> quiet_starts(const FeWheel& w) {
  QuietStartOptions o;
  o.t_end = 0.02;
  std::map<FeInitialMethod, QuietStartRow> out;
  for (QuietStartRow& r :
       quiet_start_comparison(w, TwoLayerTrack::uic60_medium(), HertzContact(), o)) {
    out[r.method] = std::move(r);
  }
  EXPECT_EQ(out.size(), o.methods.size());
  return out;
}

TEST(FeWheelLattice, QuietStartComparisonOrdering) {
  const Fixture& f = fixture();
  const auto out = quiet_starts(f.wheel);
  const double W = 1e5;
  const QuietStartRow& eq = out.at(FeInitialMethod::modal_equilibrium);
  // The modal equilibrium is exact: nothing moves (round-off only).
  EXPECT_LT(std::abs(eq.initial_compression_error), 1e-15);
  EXPECT_LT(eq.max_force_error, 1e-6 * W);
  // rigid_only starts with the flexible modes undeformed and the modal contact point at
  // x_w0: off by the residual deflection W (r_cl - r_cc) of the wheel (0 without it).
  EXPECT_NEAR(out.at(FeInitialMethod::rigid_only).initial_compression_error,
              f.wheel.modal_wheel().residual_displacement(W, W), 1e-15);
  // The paper's P^T M disturbs less than rigid-only and least squares.
  const double mass = out.at(FeInitialMethod::mass).max_force_error;
  EXPECT_LT(mass, out.at(FeInitialMethod::rigid_only).max_force_error);
  EXPECT_LT(mass, out.at(FeInitialMethod::least_squares).max_force_error);
  for (const auto& [m, r] : out) {
    // The row's statistics are those of its own history: 20 ms at 2 us, every step.
    ASSERT_EQ(r.time.size(), 10001);
    EXPECT_DOUBLE_EQ(r.max_force_error, r.force_error.cwiseAbs().maxCoeff());
    EXPECT_LE(r.rms_force_error, r.max_force_error);
    EXPECT_GT(r.rms_force_error, 0.0);
    std::ostringstream e, fmax;
    e << r.initial_compression_error;
    fmax << r.max_force_error;
    RecordProperty(to_string(m) + "_initial_compression_error_m", e.str());
    RecordProperty(to_string(m) + "_max_force_error_N", fmax.str());
  }
}

TEST(FeWheelLattice, QuietStartComparisonChecksItsOptions) {
  const Fixture& f = fixture();
  const TwoLayerTrack track = TwoLayerTrack::uic60_medium();
  QuietStartOptions o;
  o.load = -1.0;
  EXPECT_INVALID(quiet_start_comparison(f.wheel, track, HertzContact(), o), "load");
  o = QuietStartOptions{};
  o.dt = 0.0;
  EXPECT_INVALID(quiet_start_comparison(f.wheel, track, HertzContact(), o), "dt");
  o = QuietStartOptions{};
  o.methods.clear();
  EXPECT_INVALID(quiet_start_comparison(f.wheel, track, HertzContact(), o), "methods");
}

// The shipped disc-wheel MODEL (examples/models/disc_wheel, found from this file's path).
std::string disc_wheel_file(const std::string& name) {
  const std::string here = __FILE__;
  return here.substr(0, here.rfind("cpp/tests/")) + "examples/models/disc_wheel/" + name;
}

TEST(FeWheelDiscModel, ShippedModelGivesTheDocumentedBandAndOrdering) {
  const SparseMatrix M = read_matrix_market(disc_wheel_file("mass.mtx"));
  const SparseMatrix K = read_matrix_market(disc_wheel_file("stiffness.mtx"));
  const DofMap dofs = read_dof_map_csv(disc_wheel_file("dofs.csv"));
  ASSERT_EQ(M.rows(), 4096);
  ASSERT_EQ(dofs.at("contact").size(), 1u);
  ASSERT_EQ(dofs.at("hub").size(), 128u);
  const FeWheel w(M, K, dofs.at("contact")[0], dofs.at("hub"), {}, 5000.0,
                  VectorXd::Constant(1, 1e-3));
  // The band of the model's README (checked there against scipy's eigsh): 3 + 15 modes,
  // the first flexible pair at 1460.25 Hz, the last at 4889.42 Hz.
  ASSERT_EQ(w.modes().count(), 18);
  EXPECT_EQ(w.modes().is_rigid().count(), 3);
  EXPECT_NEAR(w.modes().frequency_hz()[3], 1460.25, 0.01);
  EXPECT_NEAR(w.modes().frequency_hz()[17], 4889.42, 0.01);
  const FeStaticSolution s = w.solve_static(1e5);
  EXPECT_LT(s.residual, 1e-10);
  EXPECT_LT(s.balance, 1e-10);
  const auto out = quiet_starts(w);
  const double mass = out.at(FeInitialMethod::mass).max_force_error;
  EXPECT_LT(out.at(FeInitialMethod::modal_equilibrium).max_force_error, 1e-6 * 1e5);
  EXPECT_LT(mass, out.at(FeInitialMethod::least_squares).max_force_error);
  EXPECT_LT(mass, out.at(FeInitialMethod::rigid_only).max_force_error);
  // The goal: with the residual flexibility (default) the paper's P^T M of the
  // full FE static state disturbs the level-rail force by < 0.5 kN; without it 14.6 kN.
  EXPECT_LT(mass, 500.0);
  RecordProperty("mass_max_force_error_with_residual_N", std::to_string(mass));
  const FeWheel off(w.modes(), dofs.at("contact")[0], dofs.at("hub"), {},
                    VectorXd::Constant(1, 1e-3), false);
  const double mass_off = quiet_starts(off).at(FeInitialMethod::mass).max_force_error;
  EXPECT_NEAR(mass_off, 14.6e3, 0.05e3);
  RecordProperty("mass_max_force_error_without_residual_N", std::to_string(mass_off));
}

TEST(FeWheelLattice, BadInputIsRefused) {
  const Fixture& f = fixture();
  const SparseModes& modes = f.wheel.modes();
  const Index n = modes.dof();
  EXPECT_INVALID(FeWheel(modes, n), "contact_dof");
  EXPECT_INVALID(FeWheel(modes, -1), "contact_dof");
  EXPECT_INVALID(FeWheel(modes, f.L.contact, {1, n}), "load_dofs");
  EXPECT_INVALID(FeWheel(modes, f.L.contact, {1, 3, 1}), "load_dofs");
  EXPECT_INVALID(FeWheel(modes, f.L.contact, f.L.hub, VectorXd::Constant(NX, 0.2)),
                 "load_weights");
  EXPECT_INVALID(FeWheel(modes, f.L.contact, f.L.hub, VectorXd::Constant(2, 0.5)),
                 "load_weights");
  // One corner of the top row: does not balance the contact force on the rotation.
  EXPECT_INVALID(FeWheel(modes, f.L.contact, {f.L.hub.front()}), "load_dofs");
  EXPECT_INVALID(FeWheel(modes, f.L.contact, f.L.hub, {}, VectorXd::Constant(3, 1e-3)),
                 "damping");
  EXPECT_INVALID(FeWheel(modes, f.L.contact, f.L.hub, {}, VectorXd::Constant(1, -1.0)),
                 "damping");
  EXPECT_INVALID(FeWheel(f.L.M, f.L.K, f.L.contact, f.L.hub, {}, 0.0), "max_frequency_hz");
  EXPECT_INVALID(FeWheel(f.L.M, f.L.K, f.L.contact, f.L.hub, {}, BandLimit::max_omega(-1.0)),
                 "max_omega");
  // The band in rad/s selects the same modes as in Hz.
  const FeWheel by_omega(f.L.M, f.L.K, f.L.contact, f.L.hub, {},
                         BandLimit::max_omega(kTwoPi * f.f_max), VectorXd::Constant(1, 1e-3));
  EXPECT_EQ(by_omega.modes().omega(), f.wheel.modes().omega());
  EXPECT_EQ(by_omega.residual_flexibility(), f.wheel.residual_flexibility());
  EXPECT_INVALID(FeWheel(f.L.M, f.L.K, 2 * n, f.L.hub), "contact_dof");
  EXPECT_INVALID(fe_initial_method_from_string("nope"), "method");
  EXPECT_EQ(fe_initial_method_from_string("least_squares"), FeInitialMethod::least_squares);
  EXPECT_INVALID(f.wheel.static_state(NAN, 1e5), "x_w0");
  // Per-mode damping of the right size is accepted.
  const FeWheel ok(modes, f.L.contact, f.L.hub, {}, VectorXd::Constant(modes.count(), 2e-3));
  EXPECT_EQ(ok.modal_wheel().damping()[5], 2e-3);
}

}  // namespace
}  // namespace modalcpp
