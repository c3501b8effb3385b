// EquivalentTrack: sum_k a_k x^(k) = sum_k b_k f^(k) realised as a well-scaled
// state-space system (frequency-scaled companion form, then diagonal balancing).
#include <Eigen/Eigenvalues>
#include <cmath>
#include <sstream>

#include "modalcpp/core/validation.hpp"
#include "modalcpp/track/equivalent_track.hpp"

namespace modalcpp {

namespace {

// Index of the last non-zero entry, -1 if all are zero.
Eigen::Index degree(const Eigen::VectorXd& p) {
  for (Eigen::Index k = p.size() - 1; k >= 0; --k) {
    if (p[k] != 0.0) return k;
  }
  return -1;
}

// Parlett-Reinsch balancing (as LAPACK dgebal, job 'S'): a diagonal similarity by powers
// of two such that the off-diagonal norms of row i and column i are comparable. Applies
// A <- T^-1 A T, B <- T^-1 B, C <- C T.
void balance(TrackStateSpace& ss) {
  const Eigen::Index n = ss.size();
  constexpr double radix = 2.0;
  constexpr double radix_sq = radix * radix;
  for (int sweep = 0; sweep < 100; ++sweep) {
    bool converged = true;
    for (Eigen::Index i = 0; i < n; ++i) {
      double c = 0.0, r = 0.0;
      for (Eigen::Index j = 0; j < n; ++j) {
        if (j == i) continue;
        c += std::abs(ss.A(j, i));
        r += std::abs(ss.A(i, j));
      }
      if (c == 0.0 || r == 0.0) continue;
      // Only finite sums scale (the caller refuses a non-finite A first: an infinite sum
      // would never fall below g). Each loop spans at most the exponent range of doubles.
      if (!std::isfinite(c) || !std::isfinite(r)) continue;
      const double s = c + r;
      double f = 1.0;
      double g = r / radix;
      for (int k = 0; c < g && k < 1100; ++k) {
        f *= radix;
        c *= radix_sq;
      }
      g = r * radix;
      for (int k = 0; c >= g && k < 1100; ++k) {
        f /= radix;
        c /= radix_sq;
      }
      if ((c + r) / f < 0.95 * s) {
        converged = false;
        // T_ii = f: row i of A and B divided by f, column i of A and C multiplied by f.
        ss.A.row(i) /= f;
        ss.A.col(i) *= f;
        ss.B[i] /= f;
        ss.C[i] *= f;
      }
    }
    if (converged) break;
  }
}

// The realisation must be finite (coefficients spanning more than double precision give
// an overflowing frequency scale) and stable: a passive track's receptance has its poles
// in the closed left half-plane (a pole on the axis, e.g. a free mass, is allowed).
void check_finite_realisation(const TrackStateSpace& ss) {
  if (!ss.A.allFinite() || !ss.B.allFinite() || !ss.C.allFinite()) {
    check::fail("a", "gives a non-finite state-space realisation: the coefficients span "
                     "more orders of magnitude than double precision represents; rescale them "
                     "(SI units: N/m, N s/m, kg)");
  }
}

void check_realisation(const TrackStateSpace& ss) {
  check_finite_realisation(ss);
  const Eigen::VectorXcd poles = Eigen::EigenSolver<Eigen::MatrixXd>(ss.A, false).eigenvalues();
  const double radius = poles.cwiseAbs().maxCoeff();
  for (Eigen::Index k = 0; k < poles.size(); ++k) {
    if (poles[k].real() > 1e-8 * radius) {
      std::ostringstream s;
      s << "gives an unstable track: its receptance has a pole at s = " << poles[k].real()
        << (poles[k].imag() < 0 ? " - " : " + ") << std::abs(poles[k].imag())
        << "i 1/s, in the right half-plane (a passive track's poles have Re s <= 0); check "
           "the signs of a";
      check::fail("a", s.str());
    }
  }
}

}  // namespace

EquivalentTrack::EquivalentTrack(const Eigen::VectorXd& a, const Eigen::VectorXd& b)
    : a_(a), b_(b) {
  check::finite("a", a);
  check::finite("b", b);
  if (a.size() < 2) {
    check::fail("a", "needs at least two coefficients [a0, a1, ...] (order >= 1), got " +
                         std::to_string(a.size()));
  }
  const Eigen::Index n = a.size() - 1;
  if (a[n] == 0.0) {
    check::fail("a", "leading coefficient a[" + std::to_string(n) +
                         "] is zero; drop trailing zeros so that the highest derivative "
                         "has a non-zero coefficient");
  }
  const Eigen::Index m = degree(b);
  if (m < 0) check::fail("b", "is all zero (a track with zero receptance)");
  if (m >= n) {
    check::fail("b", "has degree " + std::to_string(m) + " >= degree of a (" +
                         std::to_string(n) +
                         "); the receptance must be strictly proper (deg b < deg a)");
  }

  // Frequency scaling s = w0 p with w0 = |a_j / a_n|^(1/(n-j)), j the lowest non-zero
  // coefficient of a (j = 0 for a track with static stiffness): the scaled monic
  // denominator then has its extreme coefficients of magnitude 1.
  Eigen::Index j = 0;
  while (j < n && a[j] == 0.0) ++j;
  const double w0 = (j < n) ? std::pow(std::abs(a[j] / a[n]), 1.0 / double(n - j)) : 1.0;

  // Monic scaled coefficients: alpha_k = a_k w0^k / (a_n w0^n), beta_k likewise.
  Eigen::VectorXd alpha(n), beta = Eigen::VectorXd::Zero(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const double scale = std::pow(w0, double(k - n)) / a[n];
    alpha[k] = a[k] * scale;
    if (k <= m) beta[k] = b[k] * scale;
  }

  // Controllable companion form in p, then back to s: A = w0 A_p, B = w0 B_p, C = C_p.
  ss_.A.setZero(n, n);
  for (Eigen::Index k = 0; k + 1 < n; ++k) ss_.A(k, k + 1) = w0;
  for (Eigen::Index k = 0; k < n; ++k) ss_.A(n - 1, k) = -alpha[k] * w0;
  ss_.B.setZero(n);
  ss_.B[n - 1] = w0;
  ss_.C = beta.transpose();

  check_finite_realisation(ss_);  // before balancing: its scaling needs finite entries
  balance(ss_);

  // Scalar state scaling (does not change A): max |C_i| = 1, so the states have the
  // magnitude of the rail displacement (m) and B carries the compliance.
  const double cmax = ss_.C.cwiseAbs().maxCoeff();
  ss_.C /= cmax;
  ss_.B *= cmax;
  check_realisation(ss_);
}

TrackStateSpace EquivalentTrack::state_space() const { return ss_; }

std::string EquivalentTrack::describe() const {
  std::ostringstream s;
  s.precision(6);
  s << "EquivalentTrack(a=[";
  for (Eigen::Index k = 0; k < a_.size(); ++k) s << (k ? ", " : "") << a_[k];
  s << "], b=[";
  for (Eigen::Index k = 0; k < b_.size(); ++k) s << (k ? ", " : "") << b_[k];
  s << "])";
  return s.str();
}

}  // namespace modalcpp
