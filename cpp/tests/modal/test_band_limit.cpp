// A band's upper limit in either unit (docs/conventions.md): BandLimit, and the
// max_frequency_hz fields of the mode solvers' options, give the same modes as max_omega.
#include <cmath>

#include "modal/sparse_models.hpp"
#include "modalcpp/core/constants.hpp"
#include "modalcpp/modal/band_limit.hpp"
#include "modalcpp/modal/modes.hpp"
#include "modalcpp/modal/sparse_modes.hpp"
#include "test_helpers.hpp"

using modalcpp::BandLimit;
using modalcpp::kTwoPi;
using Eigen::MatrixXd;

TEST(BandLimit, BothSpellingsConvertAndNameThemselves) {
  const BandLimit hz = BandLimit::max_frequency_hz(5000.0);
  EXPECT_EQ(hz.frequency_hz(), 5000.0);
  EXPECT_EQ(hz.omega(), kTwoPi * 5000.0);
  EXPECT_STREQ(hz.name(), "max_frequency_hz");
  EXPECT_STREQ(hz.unit(), "Hz");
  const BandLimit w = BandLimit::max_omega(1000.0);
  EXPECT_EQ(w.omega(), 1000.0);
  EXPECT_NEAR(w.frequency_hz(), 1000.0 / (2.0 * std::acos(-1.0)), 1e-13);
  EXPECT_STREQ(w.name(), "max_omega");
  EXPECT_STREQ(w.unit(), "rad/s");
  EXPECT_INVALID(BandLimit::max_frequency_hz(0.0), "max_frequency_hz");
  EXPECT_INVALID(BandLimit::max_frequency_hz(std::nan("")), "max_frequency_hz");
  EXPECT_INVALID(BandLimit::max_omega(-1.0), "max_omega");
}

TEST(BandLimit, SolversTakeTheBandInHz) {
  const sparse_models::Model md = sparse_models::fixed_bar(60);
  modalcpp::SparseModeOptions by_omega, by_hz;
  by_omega.max_omega = 100.0;
  by_hz.max_frequency_hz = 100.0 / kTwoPi;
  const modalcpp::SparseModes a = modalcpp::solve_band_modes(md.M, md.K, by_omega);
  const modalcpp::SparseModes b = modalcpp::solve_band_modes(md.M, md.K, by_hz);
  ASSERT_GT(a.count(), 0);
  ASSERT_EQ(a.count(), b.count());
  EXPECT_LT((a.omega() - b.omega()).cwiseAbs().maxCoeff(), 1e-12 * a.omega().maxCoeff());
  by_hz.max_omega = 100.0;  // both spellings: refused, naming them
  EXPECT_INVALID(modalcpp::solve_band_modes(md.M, md.K, by_hz), "count");

  modalcpp::ModeSelection dense_omega, dense_hz;
  dense_omega.max_omega = 100.0;
  dense_hz.max_frequency_hz = 100.0 / kTwoPi;
  const MatrixXd M(md.M), K(md.K);
  const modalcpp::Modes c = modalcpp::solve_modes(M, K, dense_omega);
  const modalcpp::Modes d = modalcpp::solve_modes(M, K, dense_hz);
  ASSERT_EQ(c.count(), a.count());
  ASSERT_EQ(c.count(), d.count());
  EXPECT_LT((c.omega() - d.omega()).cwiseAbs().maxCoeff(), 1e-12 * c.omega().maxCoeff());
  dense_hz.max_frequency_hz = 1e-6;  // below the lowest mode: the message names the Hz form
  EXPECT_INVALID(modalcpp::solve_modes(M, K, dense_hz), "max_frequency_hz");
  dense_hz.max_omega = 100.0;
  EXPECT_INVALID(modalcpp::solve_modes(M, K, dense_hz), "count");
}
