// RK4 stability polynomial, the stable step of one eigenvalue and the limit of a system
// matrix (see modalcpp/integrate/rk4_stability.hpp).
#include "modalcpp/integrate/rk4_stability.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "modalcpp/core/validation.hpp"
#include "modalcpp/core/constants.hpp"

namespace modalcpp {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
using cplx = std::complex<double>;

// The first |z| along the direction e^{i theta} (Re < 0) where |R| exceeds 1: scan
// |z| in steps of 1e-3 up to 4 (the RK4 region lies within |z| < 3), then bisect.
double boundary_radius(cplx direction) {
  auto stable = [&](double rho) { return std::abs(rk4_stability_polynomial(rho * direction)) <= 1.0 + 1e-12; };
  constexpr double kStep = 1e-3;
  double lo = 0.0;
  for (int k = 1; k <= 4000; ++k) {
    double hi = k * kStep;
    if (!stable(hi)) {
      for (int it = 0; it < 60; ++it) {
        const double mid = 0.5 * (lo + hi);
        (stable(mid) ? lo : hi) = mid;
      }
      return lo;
    }
    lo = hi;
  }
  return kInf;  // not reached for Re(direction) < 0
}

// Eigenvector of J for the (approximate) eigenvalue lambda by inverse iteration.
Eigen::VectorXcd inverse_iteration(const Eigen::MatrixXcd& J, cplx lambda) {
  const Eigen::Index n = J.rows();
  const double shift = 1e-10 * std::max(std::abs(lambda), 1.0);
  Eigen::MatrixXcd M = J;
  M.diagonal().array() -= lambda + cplx(shift, shift);
  const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(M);
  Eigen::VectorXcd x(n);
  for (Eigen::Index i = 0; i < n; ++i) x[i] = cplx(1.0 + 0.01 * i, 0.3 - 0.007 * i);
  for (int it = 0; it < 3; ++it) {
    x = lu.solve(x);
    x /= x.norm();
  }
  return x;
}

std::string sig(double v, int digits) {
  std::ostringstream s;
  s << std::setprecision(digits) << v;
  return s.str();
}

// A frequency in Hz: whole hertz from 100 Hz up ("4984", "11620"), else 4 digits.
std::string hz(double f) {
  std::ostringstream s;
  if (f >= 100.0) {
    s << std::fixed << std::setprecision(0) << f;
  } else {
    s << std::setprecision(4) << f;
  }
  return s.str();
}

}  // namespace

cplx rk4_stability_polynomial(cplx z) {
  return 1.0 + z * (1.0 + z * (0.5 + z * (1.0 / 6.0 + z / 24.0)));
}

double rk4_stable_step(cplx lambda) {
  if (!(std::isfinite(lambda.real()) && std::isfinite(lambda.imag()))) return 0.0;
  if (lambda.real() >= 0.0) {
    if (lambda.imag() == 0.0) return kInf;
    return 2.0 * std::sqrt(2.0) / std::abs(lambda.imag());
  }
  const double r = std::abs(lambda);
  return boundary_radius(lambda / r) / r;
}

Rk4StabilityLimit rk4_stability_limit(const Eigen::Ref<const Eigen::MatrixXd>& J,
                                      Eigen::Index wheel_states) {
  check::square("J", J);
  check::finite("J", J);
  Rk4StabilityLimit out;
  out.dt = kInf;
  const Eigen::Index n = J.rows();
  if (n == 0) {
    out.description = "no states";
    return out;
  }
  const Eigen::EigenSolver<Eigen::MatrixXd> es(J, /*computeEigenvectors=*/false);
  if (es.info() != Eigen::Success) {
    throw SolverError("rk4_stability_limit: the eigenvalue solver did not converge",
                      "EIGEN_NO_CONVERGENCE", 0.0);
  }
  const Eigen::VectorXcd& ev = es.eigenvalues();
  Eigen::Index best = -1;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double h = rk4_stable_step(ev[i]);
    if (h < out.dt) {
      out.dt = h;
      best = i;
    }
  }
  if (best < 0) {
    out.description = "no oscillating or decaying mode (every eigenvalue is real and >= 0)";
    return out;
  }
  // Take the eigenvalue with Im >= 0 of a conjugate pair (same limit, same shares).
  out.eigenvalue = ev[best].imag() < 0.0 ? std::conj(ev[best]) : ev[best];
  out.frequency_hz = std::abs(out.eigenvalue.imag()) / kTwoPi;

  const Eigen::MatrixXcd Jc = J.cast<cplx>();
  const Eigen::VectorXcd v = inverse_iteration(Jc, out.eigenvalue);
  const Eigen::VectorXcd u = inverse_iteration(Jc.transpose(), out.eigenvalue);
  double wheel = 0.0, total = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double p = std::abs(u[i] * v[i]);
    total += p;
    if (i < wheel_states) wheel += p;
  }
  out.wheel_participation = total > 0.0 ? wheel / total : 0.0;

  std::ostringstream d;
  const char* owner = out.wheel_participation >= 0.5 ? "wheel" : "track";
  const long pct = std::lround(100.0 * out.wheel_participation);
  if (out.eigenvalue.imag() != 0.0) {
    d << "the " << hz(out.frequency_hz) << " Hz " << owner << " mode (wheel participation "
      << pct << " %)";
  } else {
    d << "the non-oscillating " << owner << " mode (eigenvalue " << sig(out.eigenvalue.real(), 3)
      << " 1/s, wheel participation " << pct << " %)";
  }
  out.description = d.str();
  return out;
}

}  // namespace modalcpp
