// DiscreteSupportTrack and its ModalTrack: assembly, static deflection, direct and modal
// receptances, the pinned-pinned resonance, the P^T M static transform.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <iostream>
#include <vector>

#include "modalcpp/modal/modes.hpp"
#include "modalcpp/track/discrete_support_track.hpp"
#include "test_helpers.hpp"

namespace modalcpp {
namespace {

using modalcpp_test::logspace;

DiscreteSupportTrack short_track(int bays = 20) {
  return DiscreteSupportTrack(RailProperties::uic60(), SupportProperties::medium_pads(), bays, 6);
}

TEST(DiscreteTrack, LayoutAndMatrices) {
  const DiscreteSupportTrack t = short_track(10);
  EXPECT_EQ(t.node_count(), 61);
  EXPECT_EQ(t.dof_count(), 2 * 61 + 11);
  EXPECT_EQ(t.sleeper_dof(0), 122);
  EXPECT_DOUBLE_EQ(t.length(), 6.0);
  // Bay floor(10 / 4) = 2 would lie inside the end margin of 3 bays: bay 3 instead.
  EXPECT_DOUBLE_EQ(t.default_excitation_origin(), 3.5 * 0.6);
  EXPECT_DOUBLE_EQ(short_track(20).default_excitation_origin(), 5.5 * 0.6);  // unchanged
  const Eigen::MatrixXd M = Eigen::MatrixXd(t.mass()), K = Eigen::MatrixXd(t.stiffness());
  EXPECT_LT((M - M.transpose()).cwiseAbs().maxCoeff(), 1e-12 * M.cwiseAbs().maxCoeff());
  EXPECT_LT((K - K.transpose()).cwiseAbs().maxCoeff(), 1e-12 * K.cwiseAbs().maxCoeff());
  // Total mass: rail 60.37 kg/m x 6 m plus 11 sleepers (a unit translation of every w and
  // sleeper DOF).
  Eigen::VectorXd u = Eigen::VectorXd::Zero(t.dof_count());
  for (Eigen::Index i = 0; i < t.node_count(); ++i) u[2 * i] = 1.0;
  for (int j = 0; j <= 10; ++j) u[t.sleeper_dof(j)] = 1.0;
  const double total = RailProperties::uic60().mass_per_length() * 6.0 + 11 * 162.0;
  EXPECT_NEAR(u.dot(M * u), total, 1e-10 * total);
  // The rigid translation strains only the ballast: u^T K u = 11 k_b.
  EXPECT_NEAR(u.dot(K * u), 11 * 50e6, 1e-6 * 11 * 50e6);
  // The load vector of a force at a node is the unit vector of its w DOF.
  const Eigen::VectorXd f = t.load_vector(0.6);
  EXPECT_DOUBLE_EQ(f[12], 1.0);
  EXPECT_NEAR(f.cwiseAbs().sum(), 1.0, 1e-15);
}

// Static stiffness of the long default-type track against the beam on a continuous
// elastic foundation (Winkler, k' = (k_p k_b / (k_p + k_b)) / d): 2 (k'^3 EI 64)^(1/4)/...
// i.e. K_static = 8 beta^3 EI with beta = (k' / (4 EI))^(1/4). A discrete support is
// stiffer over a sleeper than at mid-span; both lie within 10 % of the continuous value.
TEST(DiscreteTrack, StaticDeflectionNearTheContinuousSupportValue) {
  const DiscreteSupportTrack t = short_track(30);
  const RailProperties r = RailProperties::uic60();
  const double ei = r.youngs_modulus * r.second_moment;
  const double kser = 350e6 * 50e6 / 400e6 / 0.6;
  const double beta = std::pow(kser / (4.0 * ei), 0.25);
  const double k_cont = 8.0 * beta * beta * beta * ei;
  const double x_mid = 15.5 * 0.6, x_sl = 15 * 0.6;
  const double k_mid = 1.0 / t.load_vector(x_mid).dot(t.static_deflection(x_mid, 1.0));
  const double k_sl = 1.0 / t.load_vector(x_sl).dot(t.static_deflection(x_sl, 1.0));
  std::cout << "static stiffness: continuous " << k_cont / 1e6 << " MN/m, mid-span "
            << k_mid / 1e6 << ", above sleeper " << k_sl / 1e6 << "\n";
  EXPECT_GT(k_sl, k_mid);
  EXPECT_NEAR(k_mid / k_cont, 1.0, 0.1);
  EXPECT_NEAR(k_sl / k_cont, 1.0, 0.1);
  // Without loss factors the receptance at 0 Hz is that compliance (complex LU against
  // the real LDL^T of the same matrices).
  RailProperties r0 = r;
  r0.loss_factor = 0.0;
  SupportProperties s0 = SupportProperties::medium_pads();
  s0.pad_loss_factor = s0.ballast_loss_factor = 0.0;
  const Eigen::VectorXcd h0 =
      DiscreteSupportTrack(r0, s0, 30, 6).receptance(Eigen::VectorXd::Zero(1), x_mid);
  EXPECT_NEAR(h0[0].real() * k_mid, 1.0, 1e-10);
  EXPECT_NEAR(h0[0].imag() * k_mid, 0.0, 1e-12);
}

// (a) Mid-span vs above a sleeper: alike at low frequency, the pinned-pinned peak only at
// mid-span (above the sleeper the rail sits on a node of that mode: a trough).
// (b) The peak within 10 % of the closed-form simply supported span estimate.
TEST(DiscreteTrack, PinnedPinnedResonanceAtMidSpanOnly) {
  const DiscreteSupportTrack t = short_track(20);
  const double x_mid = 10.5 * 0.6, x_sl = 10 * 0.6;
  const Eigen::VectorXd low = logspace(20.0, 60.0, 5);
  const Eigen::VectorXcd lm = t.receptance(low, x_mid), ls = t.receptance(low, x_sl);
  for (Eigen::Index i = 0; i < low.size(); ++i)
    EXPECT_NEAR(std::abs(lm[i]) / std::abs(ls[i]), 1.0, 0.06) << low[i] << " Hz";
  Eigen::VectorXd f(301);
  for (int i = 0; i <= 300; ++i) f[i] = 700.0 + 2.0 * i;  // 700-1300 Hz, 2 Hz steps
  const Eigen::VectorXcd hm = t.receptance(f, x_mid), hs = t.receptance(f, x_sl);
  Eigen::Index im, is;
  hm.cwiseAbs().maxCoeff(&im);
  hs.cwiseAbs().minCoeff(&is);
  const double f_pp = f[im], est = pinned_pinned_frequency_hz(t.rail(), 0.6);
  std::cout << "pinned-pinned: mid-span peak " << f_pp << " Hz (|H| " << std::abs(hm[im])
            << " m/N), above-sleeper trough " << f[is] << " Hz (|H| " << std::abs(hs[is])
            << "), closed-form estimate " << est << " Hz\n";
  EXPECT_GT(im, 0);
  EXPECT_LT(im, f.size() - 1);  // a true interior maximum
  EXPECT_NEAR(f_pp / est, 1.0, 0.10);
  EXPECT_GT(std::abs(hm[im]) / std::abs(hs[im]), 5.0);
  EXPECT_NEAR(f[is] / f_pp, 1.0, 0.10);
}

// The modal sum equals the direct FE receptance when the modal damping is exact: with
// one loss factor for every part, zeta_k = eta / 2 and the two differ only by viscous
// against hysteretic damping off resonance (second order in eta = 0.02) and by the
// truncated modes above 20 kHz (their quasi-static residual, below 0.5 % at 2 kHz).
// Viscous against hysteretic: the imaginary parts differ by up to eta |H| well below a
// resonance (eta w_k^2 against eta w_k w), so the complex difference is bounded by about
// eta = 0.02; the tolerance is 1.5 eta. Antiresonance troughs (the magnitude an order below
// its neighbours) are measured against the largest |H| within +-4 samples.
TEST(DiscreteTrack, ModalReceptanceMatchesDirectWithUniformLossFactor) {
  RailProperties r = RailProperties::uic60();
  r.loss_factor = 0.02;
  SupportProperties s = SupportProperties::medium_pads();
  s.pad_loss_factor = s.ballast_loss_factor = 0.02;
  const DiscreteSupportTrack t(r, s, 20, 6);
  // The FE model's modes and residual band, without the element-interior corrections (the
  // direct receptance is the FE model's, which ripples inside the elements).
  const ModalTrack full = t.modal_track(20000.0);
  const ModalTrack mt(full.omega(), full.damping(), full.rail_shapes(), full.element_length(),
                      full.shear_parameter(), full.excitation_origin(), full.end_margin(),
                      full.residual_band());
  for (Eigen::Index k = 0; k < mt.mode_count(); ++k) EXPECT_NEAR(mt.damping()[k], 0.01, 1e-9);
  const Eigen::VectorXd f = logspace(30.0, 2000.0, 120);
  for (double x : {6.3, 6.0, 6.17}) {
    const Eigen::VectorXcd hd = t.receptance(f, x), hm = mt.receptance(f, x);
    double err = 0.0;
    for (Eigen::Index i = 0; i < f.size(); ++i) {
      const Eigen::Index a = std::max<Eigen::Index>(0, i - 4);
      const Eigen::Index b = std::min<Eigen::Index>(f.size() - 1, i + 4);
      const double ref = hd.segment(a, b - a + 1).cwiseAbs().maxCoeff();
      err = std::max(err, std::abs(hm[i] - hd[i]) / ref);
    }
    std::cout << "uniform eta: modal vs direct at x = " << x << ": max rel " << err << "\n";
    EXPECT_LT(err, 0.03) << "x = " << x;
  }
}

// With the real (non-proportional) loss factors the strain-energy damping is an
// approximation. Above the heavily damped whole-track band (ballast eta = 1: below
// ~200 Hz the viscous modal form cannot reproduce a hysteretic 1 / (k (1 + i)) and is
// 30-40 % off) and below the cut-off's truncation region, the magnitudes agree within
// 1.5 dB; measured worst values are printed.
TEST(DiscreteTrack, ModalReceptanceOfTheDefaultTrackAwayFromHeavyDamping) {
  const DiscreteSupportTrack t = short_track(20);
  const ModalTrack mt = t.modal_track(5000.0);
  const Eigen::VectorXd f = logspace(300.0, 2500.0, 120);
  for (double x : {6.3, 6.0}) {
    const Eigen::VectorXcd hd = t.receptance(f, x), hm = mt.receptance(f, x);
    double worst = 0.0;
    for (Eigen::Index i = 0; i < f.size(); ++i) {
      // Skip the deep above-sleeper trough near the pinned-pinned frequency, where the
      // magnitude is two orders down and the relative error is meaningless.
      if (std::abs(hd[i]) < 0.2 * hd.cwiseAbs().maxCoeff()) continue;
      worst = std::max(worst, std::abs(20.0 * std::log10(std::abs(hm[i]) / std::abs(hd[i]))));
    }
    std::cout << "default track: modal vs direct 300-2500 Hz at x = " << x << ": worst "
              << worst << " dB\n";
    EXPECT_LT(worst, 1.5) << "x = " << x;
  }
}

// q0 = W phi(x) / omega^2 is P^T M X0 of the FE static deflection X0 = K^-1 F (to the
// accuracy of the eigenvectors), and its truncation error at the contact point is small:
// for the FE model's shapes (no interior inertia term; with it, q0 is the static state
// under the corrected force distribution, and with the residual the rail's deflection
// under the load is the beam's: checked at the end).
TEST(DiscreteTrack, ModalStaticStateIsTheMassWeightedTransform) {
  const DiscreteSupportTrack t = short_track(20);
  const double fmax = 5000.0;
  const ModalTrack corrected = t.modal_track(fmax);
  const ModalTrack mt = t.modal_track(fmax, t.default_excitation_origin(), false);
  SparseModeOptions opt;
  opt.max_omega = 2.0 * 3.14159265358979323846 * fmax;
  const SparseModes modes = solve_band_modes(t.mass(), t.stiffness(), opt);
  ASSERT_EQ(modes.count(), mt.mode_count());
  const double W = 1e5;
  for (double x : {6.3, 6.0, 5.93}) {
    const Eigen::VectorXd X0 = t.static_deflection(x, W);
    const Eigen::VectorXd y = modes.shapes().transpose() * (t.mass() * X0);
    const Eigen::VectorXd q = mt.static_state_at(x, W).head(mt.mode_count());
    EXPECT_LT((y - q).cwiseAbs().maxCoeff(), 1e-8 * q.cwiseAbs().maxCoeff()) << "x = " << x;
    const double exact = t.load_vector(x).dot(X0);
    const double modal = mt.shapes_at(x).dot(q);
    std::cout << "static deflection at x = " << x << ": FE " << exact << " m, modal "
              << modal << " m, truncation error " << (modal - exact) / exact << "\n";
    EXPECT_LT(modal, exact);  // the truncated modal sum misses only positive terms
    EXPECT_NEAR(modal / exact, 1.0, 0.05);
    const Eigen::VectorXd qc = corrected.static_state_at(x, W).head(mt.mode_count());
    EXPECT_NEAR(corrected.shapes_at(x).dot(qc) + corrected.residual_at(x) * W,
                t.beam_static_flexibility(x) * W, 1e-9 * exact);
  }
}

// The residual flexibility of the modes above the band, exact per element: the modal
// track's static receptance at the contact point equals the FE model's N^T K^-1 N
// (independently: one sparse static solve per position) anywhere along a bay; without
// it the band alone is 0.8 % short. The goal is 0.05 %.
// (With the element-interior corrections, on by default with the residual, the target is
// the continuous beam's flexibility, beam_static_flexibility: the FE one plus the static
// interior correction; the tests below check that against the mesh.)
TEST(DiscreteTrack, ResidualFlexibilityMakesTheStaticReceptanceTheFeOne) {
  const DiscreteSupportTrack t;  // the default 60-bay track
  const ModalTrack on = t.modal_track(5000.0, t.default_excitation_origin(), true);
  const ModalTrack off = t.modal_track(5000.0, t.default_excitation_origin(), false);
  EXPECT_TRUE(on.has_residual_flexibility());
  EXPECT_TRUE(on.has_interior_inertia());
  EXPECT_FALSE(off.has_residual_flexibility());
  EXPECT_FALSE(off.has_interior_inertia());
  const Eigen::VectorXd f0 = Eigen::VectorXd::Zero(1);
  double worst_on = 0.0, worst_off = 0.0, best_off = 1.0;
  const double x0 = 15.0 * t.spacing();  // bay 15, sleeper to sleeper, 97 positions
  for (int i = 0; i <= 96; ++i) {
    const double x = x0 + t.spacing() * i / 96.0;
    const double fe = t.beam_static_flexibility(x);
    const double e_on = std::abs(on.receptance(f0, x)[0].real() / fe - 1.0);
    const double e_off = std::abs(off.receptance(f0, x)[0].real() / fe - 1.0);
    worst_on = std::max(worst_on, e_on);
    worst_off = std::max(worst_off, e_off);
    best_off = std::min(best_off, e_off);
    EXPECT_EQ(on.receptance(f0, x)[0].imag(), 0.0);
  }
  std::cout << "static receptance error along a bay: with residual " << worst_on
            << ", band only " << best_off << " - " << worst_off << "\n";
  RecordProperty("static_receptance_error_with_residual", std::to_string(worst_on));
  RecordProperty("static_receptance_error_band_only", std::to_string(worst_off));
  EXPECT_LT(worst_on, 5e-4);
  EXPECT_LT(worst_on, 1e-9);  // exact per element: round-off only
  EXPECT_GT(best_off, 3e-3);
  // The slope of residual_at against central differences, inside an element.
  const double x = x0 + 0.013, h = 1e-6;
  double slope = 0.0;
  const double c = on.residual_at(x, &slope);
  EXPECT_GT(c, 0.0);
  EXPECT_NEAR(slope, (on.residual_at(x + h) - on.residual_at(x - h)) / (2.0 * h),
              1e-5 * std::abs(c) / t.element_length());
  EXPECT_EQ(off.residual_at(x), 0.0);
  // At a node (no interior terms there) the residual adds the same real constant to the
  // modal sum at every frequency.
  const Eigen::VectorXd fz = Eigen::VectorXd::LinSpaced(3, 100.0, 2000.0);
  const double xn = x0 + 7.0 * t.element_length();
  const double cn = on.residual_at(xn);
  const Eigen::VectorXcd h_on = on.receptance(fz, xn), h_off = off.receptance(fz, xn);
  for (Eigen::Index i = 0; i < fz.size(); ++i) {
    EXPECT_NEAR((h_on[i] - h_off[i]).real(), cn, 1e-12 * std::abs(h_off[i]));
    EXPECT_NEAR(h_on[i].imag(), h_off[i].imag(), 1e-13 * std::abs(h_off[i]));
  }
  EXPECT_INVALID(ModalTrack(on.omega(), on.damping(), on.rail_shapes(), on.element_length(),
                            on.shear_parameter(), 9.0, 0.0, Eigen::MatrixXd::Zero(4, 4)),
                 "residual_band");
}

// Issue 25: the static receptance under the load is the continuous beam's on every mesh.
// Along one bay (121 positions, most of them inside elements), 20 bays: the modal track's
// 0 Hz receptance at 12 and 24 elements per bay (modes up to 3 kHz, the residual and the
// interior corrections) against beam_static_flexibility on a 96-element mesh; without the
// interior corrections (the FE model, which the residual band alone reproduces) the
// coarse meshes are off by the 0.1-0.6 %. The goal is 0.005 %; the full
// measurement (241 positions, 12-96 against 192) is benchmarks/mesh_lines_table.py.
DiscreteSupportTrack track20(int epb) {
  return DiscreteSupportTrack(RailProperties::uic60(), SupportProperties::medium_pads(), 20, epb);
}

TEST(DiscreteTrack, StaticReceptanceUnderTheLoadIsTheBeamsOnEveryMesh) {
  const DiscreteSupportTrack fine = track20(96);
  const double x0 = 5.0 * fine.spacing();
  std::vector<double> xs, ref;
  for (int i = 0; i <= 120; ++i) {
    xs.push_back(x0 + fine.spacing() * i / 120.0);
    ref.push_back(fine.beam_static_flexibility(xs.back()));
  }
  const Eigen::VectorXd f0 = Eigen::VectorXd::Zero(1);
  for (int epb : {12, 24}) {
    const DiscreteSupportTrack t = track20(epb);
    const ModalTrack mt = t.modal_track(3000.0);
    double worst = 0.0, worst_fe = 0.0;
    for (std::size_t i = 0; i < xs.size(); ++i) {
      worst = std::max(worst, std::abs(mt.receptance(f0, xs[i])[0].real() / ref[i] - 1.0));
      worst_fe = std::max(worst_fe, std::abs(t.static_flexibility(xs[i]) / ref[i] - 1.0));
    }
    std::cout << epb << " elements per bay: static receptance against the 96-element beam "
              << worst << " (the FE model's: " << worst_fe << ")\n";
    RecordProperty("static_receptance_error_epb" + std::to_string(epb), std::to_string(worst));
    EXPECT_LT(worst, 5e-5);   // the 0.005 %
    EXPECT_LT(worst, 1e-8);   // exact: round-off only
    EXPECT_GT(worst_fe, 1e-3);  // what the mesh alone gives (0.27 % at 24, 0.54 % at 12)
  }
  // The beam's flexibility is smooth across element nodes: its slope does not jump there
  // (the FE model's jumps by about 2 / (kappa G A): the shear springs of the interior
  // correction at the two sides of a node).
  const DiscreteSupportTrack t = track20(12);
  const ModalTrack mt = t.modal_track(3000.0);
  const double xn = x0 + 5.0 * t.element_length(), h = 1e-7;
  const RailProperties r = RailProperties::uic60();
  const double kga = r.shear_coefficient * r.shear_modulus * r.area;
  auto beam_slope = [&](double a, double b) {
    return (t.beam_static_flexibility(b) - t.beam_static_flexibility(a)) / (b - a);
  };
  auto fe_slope = [&](double a, double b) {
    return (t.static_flexibility(b) - t.static_flexibility(a)) / (b - a);
  };
  const double jump_beam = beam_slope(xn, xn + h) - beam_slope(xn - h, xn);
  const double jump_fe = fe_slope(xn, xn + h) - fe_slope(xn - h, xn);
  EXPECT_NEAR(jump_fe, -2.0 / kga, 0.02 * 2.0 / kga);
  EXPECT_LT(std::abs(jump_beam), 1e-3 * 2.0 / kga);
  // The model's own slope (residual_at's, for CVODE's rate of compression) by central
  // differences inside an element.
  double slope = 0.0;
  const double xi = xn + 0.37 * t.element_length();
  const double c = mt.residual_at(xi, &slope);
  EXPECT_NEAR(slope, (mt.residual_at(xi + 1e-6) - mt.residual_at(xi - 1e-6)) / 2e-6,
              1e-5 * c / t.element_length());
}

// The interior inertia term: inside an element the dynamic receptance of the continuous
// beam varies smoothly with x; that of the mesh ripples with the element (the shape
// functions are static solutions, the modes are not). Ripple = the residual of a cubic
// fit over two elements, relative to the mean; at 24 elements per bay, 1 and 2 kHz. The
// comparison: the same modes and residual with the static interior correction alone.
double ripple(const std::vector<double>& xs, const std::vector<double>& v) {
  const Eigen::Index n = static_cast<Eigen::Index>(xs.size());
  Eigen::MatrixXd A(n, 4);
  Eigen::VectorXd b(n);
  const double xm = 0.5 * (xs.front() + xs.back()), w = xs.back() - xs.front();
  for (Eigen::Index i = 0; i < n; ++i) {
    const double u = (xs[static_cast<std::size_t>(i)] - xm) / w;
    A.row(i) << 1.0, u, u * u, u * u * u;
    b[i] = v[static_cast<std::size_t>(i)];
  }
  const Eigen::VectorXd r = b - A * A.colPivHouseholderQr().solve(b);
  return (r.maxCoeff() - r.minCoeff()) / b.cwiseAbs().mean();
}

TEST(DiscreteTrack, InteriorInertiaRemovesTheElementRippleOfTheDynamicReceptance) {
  const DiscreteSupportTrack t = track20(24);
  const ModalTrack with = t.modal_track(5000.0);
  const ModalTrack band(with.omega(), with.damping(), with.rail_shapes(), with.element_length(),
                        with.shear_parameter(), with.excitation_origin(), with.end_margin(),
                        with.residual_band());
  const double le = t.element_length();
  const double e0 = std::floor(5.25 * t.spacing() / le) * le;
  std::vector<double> xs;
  for (int i = 0; i <= 20; ++i) xs.push_back(e0 + le * i / 10.0);
  for (double f : {1000.0, 2000.0}) {
    const Eigen::VectorXd fz = Eigen::VectorXd::Constant(1, f);
    std::vector<double> a, b;
    for (double x : xs) {
      a.push_back(std::abs(with.receptance(fz, x)[0]));
      b.push_back(std::abs(band.receptance(fz, x)[0] + with.interior_flexibility_at(x)));
    }
    const double ra = ripple(xs, a), rb = ripple(xs, b);
    std::cout << f << " Hz, 24 elements per bay: receptance ripple " << ra
              << " with the interior inertia, " << rb << " with the static correction alone\n";
    EXPECT_GT(rb, 1e-3);       // the mesh's ripple (1.6e-3 at 1 kHz, 7e-3 at 2 kHz)
    EXPECT_LT(ra, rb / 20.0);  // measured 5e-4 and 2e-2 of it
  }
  // A shear parameter that does not belong to the rail is refused.
  EXPECT_INVALID(ModalTrack(with.omega(), with.damping(), with.rail_shapes(),
                            with.element_length(), 1.1 * with.shear_parameter(),
                            with.excitation_origin(), 0.0, {}, RailProperties::uic60()),
                 "shear_parameter");
}

// Mesh convergence: the track's natural frequencies up to the band's top against a
// converged mesh (192 elements per bay, 4x finer than the default): the default 48
// (= elements_per_bay_for(5 kHz)) holds them within 0.2 %, elements_per_bay_for(3 kHz)
// does the same for a 3 kHz band, the old default 12 did not (2 %), and the error falls
// as h^2.
Eigen::VectorXd track_frequencies_hz(int epb, double fmax) {
  const DiscreteSupportTrack t(RailProperties::uic60(), SupportProperties::medium_pads(), 20,
                               epb);
  return t.modal_track(1.05 * fmax, t.default_excitation_origin(), false).omega() /
         (2.0 * 3.14159265358979323846);
}

double worst_relative_error(const Eigen::VectorXd& f, const Eigen::VectorXd& ref, double fmax) {
  double worst = 0.0;
  for (Eigen::Index k = 0; k < f.size() && f[k] <= fmax; ++k)
    worst = std::max(worst, std::abs(f[k] / ref[k] - 1.0));
  return worst;
}

TEST(DiscreteTrack, DefaultMeshHoldsTheModesToTheBandsTop) {
  EXPECT_EQ(DiscreteSupportTrack().elements_per_bay(), 48);
  EXPECT_EQ(DiscreteSupportTrack::elements_per_bay_for(5000.0), 48);
  EXPECT_EQ(DiscreteSupportTrack::elements_per_bay_for(100.0), 12);
  const int epb3 = DiscreteSupportTrack::elements_per_bay_for(3000.0);
  EXPECT_EQ(epb3, 29);
  const Eigen::VectorXd ref = track_frequencies_hz(192, 5000.0);
  const double e12 = worst_relative_error(track_frequencies_hz(12, 5000.0), ref, 5000.0);
  const double e24 = worst_relative_error(track_frequencies_hz(24, 5000.0), ref, 5000.0);
  const double e48 = worst_relative_error(track_frequencies_hz(48, 5000.0), ref, 5000.0);
  const double e3k = worst_relative_error(track_frequencies_hz(epb3, 5000.0), ref, 3000.0);
  std::cout << "track modes up to 5 kHz against 192 elements per bay: 12 -> " << e12
            << ", 24 -> " << e24 << ", 48 -> " << e48 << "; up to 3 kHz with " << epb3
            << " -> " << e3k << "\n";
  RecordProperty("mode_error_5kHz_epb48", std::to_string(e48));
  RecordProperty("mode_error_5kHz_epb12", std::to_string(e12));
  EXPECT_LT(e48, 2e-3);
  EXPECT_LT(e3k, 2e-3);
  EXPECT_GT(e12, 1e-2);
  EXPECT_GT(e24 / e48, 3.0);  // second order in the element length
  EXPECT_LT(e24 / e48, 5.0);
  EXPECT_INVALID(DiscreteSupportTrack::elements_per_bay_for(-1.0), "max_frequency_hz");
}

TEST(DiscreteTrack, ModalTrackShapesAndKernels) {
  const DiscreteSupportTrack t = short_track(8);
  const ModalTrack mt = t.modal_track(3000.0);
  const Eigen::Index m = mt.mode_count();
  // Shapes at a node are the nodal w rows; between nodes continuous; slopes by FD.
  const Eigen::VectorXd at_node = mt.shapes_at(0.6);
  EXPECT_LT((at_node - mt.rail_shapes().row(12).transpose()).cwiseAbs().maxCoeff(), 1e-15);
  Eigen::VectorXd phi(m), dphi(m), pp(m), pm(m);
  const double x = 1.234, h = 1e-6;
  mt.shapes_at(x, phi.data(), dphi.data());
  mt.shapes_at(x + h, pp.data(), nullptr);
  mt.shapes_at(x - h, pm.data(), nullptr);
  EXPECT_LT((dphi - (pp - pm) / (2 * h)).cwiseAbs().maxCoeff(), 1e-6 * dphi.cwiseAbs().maxCoeff());
  Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(m, -1.0, 2.0), qd = q.reverse();
  double rate = 0.0;
  const double xr = mt.displacement_at(x, q.data(), qd.data(), 30.0, &rate);
  EXPECT_NEAR(xr, phi.dot(q), 1e-14 * phi.cwiseAbs().sum() * 2);
  EXPECT_NEAR(rate, phi.dot(qd) + 30.0 * dphi.dot(q), 1e-12 * std::abs(rate));
  Eigen::VectorXd acc = Eigen::VectorXd::Ones(m);
  mt.add_force_at(x, 2.5, acc.data());
  EXPECT_LT((acc - (Eigen::VectorXd::Ones(m) + 2.5 * phi)).cwiseAbs().maxCoeff(), 1e-14);
  // Kinks are the interior nodes in the open interval.
  const std::vector<double> k = mt.kinks(0.05, 0.35);
  ASSERT_EQ(k.size(), 3u);
  EXPECT_NEAR(k[0], 0.1, 1e-15);
  EXPECT_NEAR(k[2], 0.3, 1e-15);
  // The state-space view reproduces the modal receptance.
  const Eigen::VectorXd f = logspace(100.0, 2000.0, 7);
  const Eigen::VectorXcd a = mt.receptance(f, x);
  const TrackStateSpace ss = mt.state_space_at(x);
  EXPECT_EQ(ss.size(), 2 * m);
  ModalTrack copy = mt;
  copy.set_excitation_origin(x);
  // (The state-space view carries the modes only, no feedthrough: ModalTrack's
  // receptance adds the residual flexibility on top, Track's does not.)
  const Eigen::VectorXcd b = copy.Track::receptance(f).array() + mt.residual_at(x);
  EXPECT_LT((copy.receptance(f) - a).cwiseAbs().maxCoeff(), 1e-15 * a.cwiseAbs().maxCoeff());
  EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-9 * a.cwiseAbs().maxCoeff());
  EXPECT_NE(copy.as_modal(), nullptr);
}

TEST(DiscreteTrack, BadInput) {
  RailProperties r = RailProperties::uic60();
  SupportProperties s = SupportProperties::medium_pads();
  EXPECT_INVALID(DiscreteSupportTrack(r, s, 3, 6), "bays");
  EXPECT_INVALID(DiscreteSupportTrack(r, s, 10, 0), "elements_per_bay");
  s.pad_stiffness = -1.0;
  EXPECT_INVALID(DiscreteSupportTrack(r, s, 10, 6), "support.pad_stiffness");
  s = SupportProperties::medium_pads();
  r.loss_factor = std::nan("");
  EXPECT_INVALID(DiscreteSupportTrack(r, s, 10, 6), "rail.loss_factor");
  const DiscreteSupportTrack t = short_track(6);
  EXPECT_INVALID(t.load_vector(-0.1), "x");
  EXPECT_INVALID(t.load_vector(3.7), "x");
  EXPECT_INVALID(t.receptance(modalcpp_test::vec({-1.0}), 1.0), "f_hz");
  EXPECT_INVALID(t.modal_track(-5.0), "max_frequency_hz");
  EXPECT_INVALID(t.modal_track(10.0), "max_frequency_hz");  // no mode below 10 Hz
  EXPECT_INVALID(t.modal_track(2000.0, 4.0), "excitation_origin");
  EXPECT_INVALID(pinned_pinned_frequency_hz(RailProperties::uic60(), 0.0), "spacing");
  const ModalTrack mt = t.modal_track(2000.0);
  EXPECT_INVALID(ModalTrack(mt.omega(), mt.damping().head(1), mt.rail_shapes(), 0.1, 0.0, 1.0),
                 "damping");
  EXPECT_INVALID(ModalTrack(mt.omega(), mt.damping(), mt.rail_shapes().topRows(3), 0.1, 0.0, 0.1),
                 "rail_shapes");
  EXPECT_INVALID(ModalTrack(-mt.omega(), mt.damping(), mt.rail_shapes(), 0.1, 0.0, 1.0), "omega");
}

// The band in rad/s (BandLimit::max_omega) selects the same modes as in Hz, and names
// itself in errors.
TEST(DiscreteTrack, BandInEitherUnit) {
  const DiscreteSupportTrack t = short_track(10);
  const ModalTrack hz = t.modal_track(2000.0);
  const ModalTrack w = t.modal_track(BandLimit::max_omega(kTwoPi * 2000.0));
  ASSERT_EQ(hz.mode_count(), w.mode_count());
  EXPECT_EQ(hz.omega(), w.omega());
  EXPECT_INVALID(t.modal_track(BandLimit::max_omega(20.0)), "max_omega");  // no mode below
  EXPECT_EQ(DiscreteSupportTrack::elements_per_bay_for(5000.0), 48);
  EXPECT_EQ(DiscreteSupportTrack::elements_per_bay_for(BandLimit::max_omega(kTwoPi * 5000.0)),
            48);
}

}  // namespace
}  // namespace modalcpp
