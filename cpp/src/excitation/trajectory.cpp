// Excitations from samples: a wheel-centre trajectory (linear or natural cubic spline)
// or a rail profile (through the exact circle envelope, rail_profile_envelope.cpp).
#include <cmath>
#include <sstream>
#include <vector>

#include "excitation/terms.hpp"
#include "modalcpp/core/ranges.hpp"
#include "modalcpp/core/validation.hpp"
#include "modalcpp/excitation/excitation.hpp"

namespace modalcpp {
namespace {

std::vector<double> to_std(const Eigen::VectorXd& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

// Kink between slopes sl and sr larger than `tolerance` (an angle, rad)?
bool kinks(double sl, double sr, double tolerance) {
  return std::fabs(std::atan(sr) - std::atan(sl)) > tolerance;
}

}  // namespace

Excitation Excitation::from_trajectory(const Eigen::VectorXd& x, const Eigen::VectorXd& r,
                                       Interpolation interpolation, double kink_tolerance) {
  check::increasing("x", x, 2);
  check::in_range("x", x, ranges::position);
  // Samples closer than 1 nm (far below any wavelength of rail roughness, above the
  // resolution of a double at the largest position, 1.2e-10 m at 1e6 m) would give slopes
  // and spline curvatures that overflow: refused.
  for (Eigen::Index i = 0; i + 1 < x.size(); ++i) {
    if (x[i + 1] - x[i] < 1e-9) {
      std::ostringstream s;
      s << "samples must be at least 1e-9 m apart, got " << x[i + 1] - x[i] << " m between "
        << "index " << i << " and " << i + 1 << "; resample the trajectory";
      check::fail("x", s.str());
    }
  }
  check::size("r", r.size(), x.size(), "one value per sample of x");
  check::finite("r", r);
  check::in_range("r", r, ranges::trajectory_value);
  check::in_range("kink_tolerance", kink_tolerance,
                  PhysicalRange{0.0, kPi, "rad", "a slope change's angle"});
  if (interpolation != Interpolation::linear && interpolation != Interpolation::cubic) {
    check::fail("interpolation", "must be Interpolation::linear or Interpolation::cubic");
  }
  using excitation_detail::Piece;
  const Eigen::Index n = x.size();
  std::vector<Piece> pieces(static_cast<std::size_t>(n - 1));
  std::vector<double> starts = to_std(x);
  std::vector<double> breakpoints;

  if (interpolation == Interpolation::linear) {
    for (Eigen::Index i = 0; i + 1 < n; ++i) {
      Piece& p = pieces[static_cast<std::size_t>(i)];
      p.c0 = r[i];
      p.c1 = (r[i + 1] - r[i]) / (x[i + 1] - x[i]);
    }
  } else {
    // Natural cubic spline: second derivatives M (M_0 = M_{n-1} = 0) from the usual
    // tridiagonal system, solved by the Thomas algorithm (diagonally dominant).
    std::vector<double> M(static_cast<std::size_t>(n), 0.0);
    if (n > 2) {
      const std::size_t m = static_cast<std::size_t>(n - 2);
      std::vector<double> diag(m), upper(m), rhs(m);
      for (std::size_t k = 0; k < m; ++k) {
        const Eigen::Index i = static_cast<Eigen::Index>(k) + 1;
        const double h0 = x[i] - x[i - 1], h1 = x[i + 1] - x[i];
        diag[k] = 2.0 * (h0 + h1);
        upper[k] = h1;
        rhs[k] = 6.0 * ((r[i + 1] - r[i]) / h1 - (r[i] - r[i - 1]) / h0);
      }
      for (std::size_t k = 1; k < m; ++k) {
        const Eigen::Index i = static_cast<Eigen::Index>(k) + 1;
        const double lower = x[i] - x[i - 1];
        const double w = lower / diag[k - 1];
        diag[k] -= w * upper[k - 1];
        rhs[k] -= w * rhs[k - 1];
      }
      for (std::size_t k = m; k-- > 0;) {
        const double next = k + 1 < m ? M[k + 2] : 0.0;
        M[k + 1] = (rhs[k] - upper[k] * next) / diag[k];
      }
    }
    for (Eigen::Index i = 0; i + 1 < n; ++i) {
      const std::size_t k = static_cast<std::size_t>(i);
      const double h = x[i + 1] - x[i];
      Piece& p = pieces[k];
      p.c0 = r[i];
      p.c1 = (r[i + 1] - r[i]) / h - h * (2.0 * M[k] + M[k + 1]) / 6.0;
      p.c2 = 0.5 * M[k];
      p.c3 = (M[k + 1] - M[k]) / (6.0 * h);
    }
  }

  // Kinks: the held ends (slope 0 outside) and, for linear, the interior samples.
  double s_first = 0.0, s_last = 0.0;
  pieces.front().eval(x[0], x[0], s_first);
  pieces.back().eval(x[n - 1], x[n - 2], s_last);
  if (kinks(0.0, s_first, kink_tolerance)) breakpoints.push_back(x[0]);
  if (interpolation == Interpolation::linear) {
    for (std::size_t k = 1; k + 1 < static_cast<std::size_t>(n); ++k) {
      if (kinks(pieces[k - 1].c1, pieces[k].c1, kink_tolerance)) {
        breakpoints.push_back(starts[k]);
      }
    }
  }
  if (kinks(s_last, 0.0, kink_tolerance)) breakpoints.push_back(x[n - 1]);

  Excitation e;
  e.terms_.push_back(std::make_shared<const excitation_detail::PiecewiseTerm>(
      std::move(starts), std::move(pieces), std::move(breakpoints)));
  return e;
}

Excitation Excitation::from_rail_profile(const Eigen::VectorXd& x, const Eigen::VectorXd& z,
                                         double wheel_radius) {
  check::increasing("x", x, 2);
  check::in_range("x", x, ranges::position);
  check::size("z", z.size(), x.size(), "one height per sample of x");
  check::finite("z", z);
  check::in_range("z", z, ranges::profile_height);
  check::in_range("wheel_radius", wheel_radius, ranges::wheel_radius);
  Excitation e;
  e.terms_.push_back(
      excitation_detail::rail_profile_envelope(to_std(x), to_std(z), wheel_radius));
  return e;
}

}  // namespace modalcpp
