// Track base: frequency response and statics of a state-space track.
#include "modalcpp/track/state_space.hpp"

#include <Eigen/LU>
#include <complex>
#include <sstream>

#include "modalcpp/core/validation.hpp"
#include "modalcpp/core/constants.hpp"

namespace modalcpp {

namespace {
// A^-1 B for the statics; a singular A (no static stiffness) is a caller error.
Eigen::VectorXd solve_static(const TrackStateSpace& ss) {
  Eigen::FullPivLU<Eigen::MatrixXd> lu(ss.A);
  if (!lu.isInvertible()) {
    throw SolverError(
        "Track: the state matrix A is singular, the track has no static stiffness "
        "(static compliance and equilibrium state are undefined)",
        "singular_A");
  }
  return lu.solve(ss.B);
}

}  // namespace

Eigen::VectorXcd TrackStateSpace::receptance(const Eigen::VectorXd& f_hz) const {
  check::non_negative("f_hz", f_hz);
  const Eigen::Index n = size();
  const Eigen::MatrixXcd Ac = A.cast<std::complex<double>>();
  const Eigen::VectorXcd Bc = B.cast<std::complex<double>>();
  const Eigen::RowVectorXcd Cc = C.cast<std::complex<double>>();
  Eigen::VectorXcd h(f_hz.size());
  Eigen::MatrixXcd M(n, n);
  for (Eigen::Index k = 0; k < f_hz.size(); ++k) {
    const std::complex<double> iw(0.0, kTwoPi * f_hz[k]);
    M = -Ac;
    M.diagonal().array() += iw;
    Eigen::PartialPivLU<Eigen::MatrixXcd> lu(M);
    h[k] = (Cc * lu.solve(Bc))(0, 0);
  }
  return h;
}

Eigen::VectorXcd Track::receptance(const Eigen::VectorXd& f_hz) const {
  return state_space().receptance(f_hz);
}

double Track::static_compliance() const {
  const TrackStateSpace ss = state_space();
  return -(ss.C * solve_static(ss))(0, 0);
}

Eigen::VectorXd Track::static_state(double load) const {
  check::finite("load", load);
  const TrackStateSpace ss = state_space();
  return -solve_static(ss) * load;
}

}  // namespace modalcpp
