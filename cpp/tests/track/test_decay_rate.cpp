// Track decay rates: EN 15461's formula, the continuous rail's transfer receptance at
// x = 0 against infinite_rail_receptance, and the FE track's bad input.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>

#include "modalcpp/track/decay_rate.hpp"
#include "test_helpers.hpp"

namespace {
using Eigen::VectorXd;

TEST(DecayRate, FormulaOnAnExponentialDecay) {
  const VectorXd d = modalcpp::en15461_positions(0.6);
  ASSERT_EQ(d.size(), 29);
  EXPECT_DOUBLE_EQ(d[28], 66 * 0.6);
  const double beta = 0.4;
  Eigen::MatrixXcd y(1, d.size());
  for (Eigen::Index i = 0; i < d.size(); ++i) y(0, i) = std::exp(-beta * d[i]);
  const double dr = modalcpp::en15461_decay_rate(d, y)[0];
  EXPECT_NEAR(dr / (8.686 * beta), 1.0, 0.05);
  EXPECT_INVALID(modalcpp::en15461_decay_rate((d.array() + 1.0).matrix(), y), "distances");
}

TEST(DecayRate, ContinuousRailTransferReceptanceAtTheForce) {
  const auto rail = modalcpp::RailProperties::uic60();
  const auto sup = modalcpp::SupportProperties::medium_pads();
  VectorXd f(3), x(1);
  f << 200.0, 900.0, 3000.0;
  x << 0.0;
  for (auto th : {modalcpp::BeamTheory::euler_bernoulli, modalcpp::BeamTheory::timoshenko}) {
    const Eigen::MatrixXcd y = modalcpp::continuous_rail_receptance(rail, sup, f, x, th);
    const Eigen::VectorXcd h = modalcpp::infinite_rail_receptance(rail, sup, f, th);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(std::abs(y(i, 0) / h[i] - 1.0), 0.0, 1e-10);
    const VectorXd dr = modalcpp::continuous_rail_decay_rate(rail, sup, f, th);
    for (int i = 0; i < 3; ++i) EXPECT_GT(dr[i], 0.0);
  }
}

TEST(DecayRate, DiscreteTrackNeedsTheRail) {
  const modalcpp::DiscreteSupportTrack t(modalcpp::RailProperties::uic60(),
                                         modalcpp::SupportProperties::medium_pads(), 20, 4);
  VectorXd f(1);
  f << 100.0;
  EXPECT_INVALID(modalcpp::discrete_track_decay_rate(t, f), "track");
  EXPECT_INVALID(modalcpp::discrete_track_decay_rate(t, f, 1.0), "origin");
}

}  // namespace
