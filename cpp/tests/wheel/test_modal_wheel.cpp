// Tests of ModalWheel (paper Eq. 26-28) and HertzContact (Eq. 29).
#include <gtest/gtest.h>

#include "test_helpers.hpp"

#include <Eigen/LU>
#include <cmath>
#include <complex>
#include <limits>
#include <string>

#include "modalcpp/contact/hertz_contact.hpp"
#include "modalcpp/core/errors.hpp"
#include "modalcpp/wheel/modal_wheel.hpp"

namespace {

using modalcpp_test::vec;
using modalcpp_test::kTwoPi;

using modalcpp::HertzContact;
using modalcpp::InvalidArgument;
using modalcpp::ModalWheel;


// Receptance of the modal wheel written as a first-order state-space system
// [y; y'] and solved by a dense complex LU: an independent route to Eq. 26.
std::complex<double> state_space_receptance(const ModalWheel& w, double f) {
  const Eigen::Index n = w.mode_count();
  Eigen::MatrixXcd A = Eigen::MatrixXcd::Zero(2 * n, 2 * n);
  Eigen::VectorXcd B = Eigen::VectorXcd::Zero(2 * n);
  Eigen::RowVectorXcd C = Eigen::RowVectorXcd::Zero(2 * n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double wn = w.omega()[i];
    A(i, n + i) = 1.0;
    A(n + i, i) = -wn * wn;
    A(n + i, n + i) = -2.0 * w.damping()[i] * wn;
    B[n + i] = w.contact_shapes()[i];
    C[i] = w.contact_shapes()[i];
  }
  Eigen::MatrixXcd M = -A;
  M.diagonal().array() += std::complex<double>(0.0, kTwoPi * f);
  return (C * M.partialPivLu().solve(B))(0, 0);
}

TEST(ModalWheel, LayoutRigidModeFirst) {
  const ModalWheel w(500.0, vec({1000.0, 2000.0}), vec({100.0, 400.0}), vec({0.01, 0.002}));
  ASSERT_EQ(w.mode_count(), 3);
  EXPECT_EQ(w.omega()[0], 0.0);
  EXPECT_DOUBLE_EQ(w.contact_shapes()[0], 1.0 / std::sqrt(500.0));
  EXPECT_DOUBLE_EQ(w.omega()[1], kTwoPi * 1000.0);
  EXPECT_DOUBLE_EQ(w.omega()[2], kTwoPi * 2000.0);
  EXPECT_DOUBLE_EQ(w.contact_shapes()[1], 0.1);
  EXPECT_DOUBLE_EQ(w.contact_shapes()[2], 0.05);
  EXPECT_EQ(w.damping()[0], 0.0);
  EXPECT_DOUBLE_EQ(w.damping()[1], 0.01);
  EXPECT_DOUBLE_EQ(w.damping()[2], 0.002);
  const auto rigid = w.is_rigid();
  EXPECT_TRUE(rigid[0]);
  EXPECT_FALSE(rigid[1]);
  EXPECT_FALSE(rigid[2]);
}

TEST(ModalWheel, RigidWheelIsAFreeMass) {
  const ModalWheel w(600.0, Eigen::VectorXd(), Eigen::VectorXd(), Eigen::VectorXd());
  ASSERT_EQ(w.mode_count(), 1);
  const Eigen::VectorXcd h = w.receptance(vec({10.0, 1000.0}));
  for (int k = 0; k < 2; ++k) {
    const double om = kTwoPi * (k == 0 ? 10.0 : 1000.0);
    EXPECT_NEAR(h[k].real(), -1.0 / (600.0 * om * om), 1e-15 / (600.0 * om * om));
    EXPECT_EQ(h[k].imag(), 0.0);
  }
}

TEST(ModalWheel, RepresentativeValues) {
  const ModalWheel w = ModalWheel::representative();
  ASSERT_EQ(w.mode_count(), 13);
  const double f[] = {1150, 1560, 1980, 2380, 2700, 3050, 3390, 3700, 4010, 4320, 4640, 4950};
  const double mm[] = {320, 250, 180, 140, 220, 120, 160, 110, 200, 130, 170, 150};
  EXPECT_EQ(w.omega()[0], 0.0);
  EXPECT_DOUBLE_EQ(w.contact_shapes()[0], 1.0 / std::sqrt(600.0));
  for (int i = 0; i < 12; ++i) {
    EXPECT_DOUBLE_EQ(w.omega()[i + 1], kTwoPi * f[i]) << i;
    EXPECT_DOUBLE_EQ(w.contact_shapes()[i + 1], 1.0 / std::sqrt(mm[i])) << i;
    const double zeta = i == 0 ? 1e-2 : (i == 1 ? 1e-3 : 1e-4);
    EXPECT_DOUBLE_EQ(w.damping()[i + 1], zeta) << i;
  }
  EXPECT_EQ(w.is_rigid().count(), 1);
}

TEST(ModalWheel, ReceptanceMatchesStateSpaceAndDirectSum) {
  const ModalWheel w = ModalWheel::representative();
  Eigen::VectorXd f(400);
  for (int i = 0; i < f.size(); ++i) f[i] = 10.0 * std::pow(1000.0, i / 399.0);  // 10 Hz-10 kHz
  const Eigen::VectorXcd h = w.receptance(f);
  for (int i = 0; i < f.size(); ++i) {
    const std::complex<double> ref = state_space_receptance(w, f[i]);
    EXPECT_LT(std::abs(h[i] - ref), 1e-9 * std::abs(ref)) << f[i];
  }
  // Direct sum at one frequency, written out term by term.
  const double om = kTwoPi * 2000.0;
  std::complex<double> sum = -1.0 / (600.0 * om * om);
  const double fn[] = {1150, 1560, 1980, 2380, 2700, 3050, 3390, 3700, 4010, 4320, 4640, 4950};
  const double mm[] = {320, 250, 180, 140, 220, 120, 160, 110, 200, 130, 170, 150};
  for (int i = 0; i < 12; ++i) {
    const double wn = kTwoPi * fn[i];
    const double zeta = i == 0 ? 1e-2 : (i == 1 ? 1e-3 : 1e-4);
    sum += (1.0 / mm[i]) / std::complex<double>(wn * wn - om * om, 2.0 * zeta * wn * om);
  }
  const std::complex<double> h2000 = w.receptance(vec({2000.0}))[0];
  EXPECT_LT(std::abs(h2000 - sum), 1e-12 * std::abs(sum));
}

TEST(ModalWheel, ReceptancePeaksAtLightlyDampedModes) {
  const ModalWheel w = ModalWheel::representative();
  // At f_n the mode n term is phi^2 / (2 i zeta wn^2): for zeta = 1e-4 it dominates.
  const double wn = kTwoPi * 2380.0;
  const double peak = (1.0 / 140.0) / (2.0 * 1e-4 * wn * wn);
  const std::complex<double> h = w.receptance(vec({2380.0}))[0];
  EXPECT_NEAR(std::abs(h), peak, 0.01 * peak);
  EXPECT_NEAR(std::arg(h), -kTwoPi / 4.0, 0.02);  // -90 degrees at resonance
  // At low frequency: rigid mass -1/(m w^2) plus the quasi-static flexible compliance
  // sum phi_n^2 / wn^2 (about 2.7e-10 m/N against 4.2e-7 m/N at 10 Hz).
  const double om = kTwoPi * 10.0;
  const std::complex<double> h10 = w.receptance(vec({10.0}))[0];
  double flexible_static = 0.0;
  for (Eigen::Index n = 1; n < w.mode_count(); ++n) {
    flexible_static += std::pow(w.contact_shapes()[n] / w.omega()[n], 2);
  }
  EXPECT_GT(flexible_static, 1e-10);
  EXPECT_NEAR(h10.real() + 1.0 / (600.0 * om * om), flexible_static, 1e-3 * flexible_static);
}

TEST(ModalWheel, FromModesMatchesConstructorAndIgnoresRigidDamping) {
  const ModalWheel a(500.0, vec({1000.0, 2000.0}), vec({100.0, 400.0}), vec({0.01, 0.002}));
  Eigen::VectorXd zeta = a.damping();
  zeta[0] = 0.3;  // damping of a rigid mode is ignored (2 zeta omega = 0)
  const ModalWheel b = ModalWheel::from_modes(a.omega(), a.contact_shapes(), zeta);
  const Eigen::VectorXd f = vec({50.0, 999.0, 1500.0, 4000.0});
  const Eigen::VectorXcd ha = a.receptance(f), hb = b.receptance(f);
  for (int i = 0; i < f.size(); ++i) EXPECT_LT(std::abs(ha[i] - hb[i]), 1e-15 * std::abs(ha[i]));
  EXPECT_EQ(b.mode_count(), 3);
}

TEST(ModalWheel, RigidDisplacementModalSingleRigidMode) {
  const ModalWheel w = ModalWheel::representative();
  const double x0 = 3.2e-4;
  const Eigen::VectorXd y = w.rigid_displacement_modal(x0);
  ASSERT_EQ(y.size(), 13);
  EXPECT_DOUBLE_EQ(y[0], x0 * std::sqrt(600.0));  // y_10 = x_w0 / phi_1 (paper)
  for (int i = 1; i < 13; ++i) EXPECT_EQ(y[i], 0.0) << i;
  EXPECT_NEAR(w.contact_shapes().dot(y), x0, 1e-18);
}

TEST(ModalWheel, RigidDisplacementModalTwoRigidModesMinimumNorm) {
  // Two rigid modes (e.g. bounce and pitch of a wheelset, both moving the contact point).
  const ModalWheel w = ModalWheel::from_modes(vec({0.0, 0.0, 7000.0}), vec({0.03, 0.04, 0.1}),
                                              vec({0.0, 0.0, 1e-3}));
  const double x0 = 1e-3;
  const Eigen::VectorXd y = w.rigid_displacement_modal(x0);
  // Minimum norm: y_r = phi_r x0 / (0.03^2 + 0.04^2) = phi_r x0 / 0.0025.
  EXPECT_NEAR(y[0], 0.03 * x0 / 0.0025, 1e-15);
  EXPECT_NEAR(y[1], 0.04 * x0 / 0.0025, 1e-15);
  EXPECT_EQ(y[2], 0.0);
  EXPECT_NEAR(w.contact_shapes().dot(y), x0, 1e-16);
  // Any other split (y0, y1) with the same contact displacement has a larger norm.
  const double y0 = 0.5 * x0 / 0.03, y1 = 0.5 * x0 / 0.04;
  EXPECT_GT(y0 * y0 + y1 * y1, y.squaredNorm());
}

TEST(ModalWheel, BadInputsThrowNamingTheArgument) {
  const Eigen::VectorXd f = vec({1000.0, 2000.0}), m = vec({100.0, 200.0}), z = vec({0.01, 0.01});
  const double nan = std::nan("");
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_INVALID(ModalWheel(0.0, f, m, z), "mass");
  EXPECT_INVALID(ModalWheel(-600.0, f, m, z), "mass");
  EXPECT_INVALID(ModalWheel(nan, f, m, z), "mass");
  EXPECT_INVALID(ModalWheel(inf, f, m, z), "mass");
  EXPECT_INVALID(ModalWheel(600.0, vec({1000.0, 0.0}), m, z), "frequencies_hz");
  EXPECT_INVALID(ModalWheel(600.0, vec({1000.0, -5.0}), m, z), "frequencies_hz");
  EXPECT_INVALID(ModalWheel(600.0, vec({1000.0, nan}), m, z), "frequencies_hz");
  EXPECT_INVALID(ModalWheel(600.0, vec({1000.0, inf}), m, z), "frequencies_hz");
  EXPECT_INVALID(ModalWheel(600.0, f, vec({100.0, 0.0}), z), "modal_masses");
  EXPECT_INVALID(ModalWheel(600.0, f, vec({-100.0, 1.0}), z), "modal_masses");
  EXPECT_INVALID(ModalWheel(600.0, f, vec({100.0, nan}), z), "modal_masses");
  EXPECT_INVALID(ModalWheel(600.0, f, vec({100.0}), z), "modal_masses");
  EXPECT_INVALID(ModalWheel(600.0, f, m, vec({0.01, -1e-4})), "damping");
  EXPECT_INVALID(ModalWheel(600.0, f, m, vec({0.01, nan})), "damping");
  EXPECT_INVALID(ModalWheel(600.0, f, m, vec({0.01, 0.01, 0.01})), "damping");

  EXPECT_INVALID(ModalWheel::from_modes(vec({100.0, 200.0}), vec({0.1, 0.1}), vec({0.0, 0.0})),
                 "omega");  // no rigid mode
  EXPECT_INVALID(ModalWheel::from_modes(vec({0.0, -200.0}), vec({0.1, 0.1}), vec({0.0, 0.0})),
                 "omega");
  EXPECT_INVALID(ModalWheel::from_modes(vec({0.0, nan}), vec({0.1, 0.1}), vec({0.0, 0.0})),
                 "omega");
  EXPECT_INVALID(ModalWheel::from_modes(Eigen::VectorXd(), Eigen::VectorXd(), Eigen::VectorXd()),
                 "omega");
  EXPECT_INVALID(ModalWheel::from_modes(vec({0.0, 200.0}), vec({0.1}), vec({0.0, 0.0})),
                 "contact_shapes");
  EXPECT_INVALID(ModalWheel::from_modes(vec({0.0, 200.0}), vec({0.1, inf}), vec({0.0, 0.0})),
                 "contact_shapes");
  EXPECT_INVALID(ModalWheel::from_modes(vec({0.0, 200.0}), vec({0.0, 0.1}), vec({0.0, 0.0})),
                 "contact_shapes");  // rigid mode does not move the contact point
  EXPECT_INVALID(ModalWheel::from_modes(vec({0.0, 200.0}), vec({0.1, 0.1}), vec({0.0})),
                 "damping");
  EXPECT_INVALID(ModalWheel::from_modes(vec({0.0, 200.0}), vec({0.1, 0.1}), vec({-0.1, 0.0})),
                 "damping");  // rigid-mode damping is ignored but must still be >= 0

  const ModalWheel w = ModalWheel::representative();
  EXPECT_INVALID(w.receptance(vec({100.0, 0.0})), "f_hz");
  EXPECT_INVALID(w.receptance(vec({-100.0})), "f_hz");
  EXPECT_INVALID(w.receptance(vec({nan})), "f_hz");
  EXPECT_INVALID(w.rigid_displacement_modal(nan), "x_w0");
}

}  // namespace

// The same wheel from its natural frequencies in rad/s (docs/conventions.md: omega or
// frequencies_hz), bit for bit; and the representative table is the one representative()
// is built from.
TEST(ModalWheel, FromModalMassesTakesOmega) {
  const ModalWheel::ModalMassTable t = ModalWheel::representative_table();
  ASSERT_EQ(t.frequencies_hz.size(), 12);
  EXPECT_EQ(t.mass, 600.0);
  const ModalWheel hz = ModalWheel::representative();
  const ModalWheel w = ModalWheel::from_modal_masses(t.mass, kTwoPi * t.frequencies_hz,
                                                     t.modal_masses, t.damping);
  EXPECT_EQ(w.omega(), hz.omega());
  EXPECT_EQ(w.contact_shapes(), hz.contact_shapes());
  EXPECT_EQ(w.damping(), hz.damping());
  EXPECT_EQ(w.omega()[1], kTwoPi * 1150.0);
  EXPECT_INVALID(ModalWheel::from_modal_masses(600.0, vec({-1.0}), vec({100.0}), vec({0.0})),
                 "omega");
  EXPECT_INVALID(ModalWheel::from_modal_masses(600.0, vec({1e4, 2e4}), vec({100.0}),
                                               vec({0.0, 0.0})),
                 "modal_masses");
}
