// TwoLayerTrack::fit (Levenberg-Marquardt on log magnitude and phase, parameters in log
// space) and the stored default TwoLayerTrack::uic60_medium().
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numeric>
#include <optional>
#include <sstream>
#include <vector>

#include "modalcpp/core/validation.hpp"
#include "modalcpp/track/two_layer_track.hpp"
#include "modalcpp/core/constants.hpp"

namespace modalcpp {

namespace {

using cd = std::complex<double>;
using Vec6 = Eigen::Matrix<double, 6, 1>;
constexpr int kParams = 6;
constexpr double kDbPerNeper = 8.6858896380650365530225783783321;  // 20 / ln 10

Vec6 to_params(const TwoLayerTrack& t) {
  Vec6 p;
  p << t.rail_mass, t.pad_stiffness, t.pad_damping, t.sleeper_mass, t.ballast_stiffness,
      t.ballast_damping;
  return p;
}

TwoLayerTrack from_params(const Vec6& p) { return TwoLayerTrack(p[0], p[1], p[2], p[3], p[4], p[5]); }

// Residuals log(H_fit / H_target) = [ln-magnitude ratio, wrapped phase difference] per
// frequency, and (if J != nullptr) their derivatives with respect to the log parameters.
// H = D_s / (D_r D_s - P^2), P = c_p s + k_p, D_r = m_r s^2 + P,
// D_s = m_s s^2 + P + c_b s + k_b, s = i w.
void residuals(const Vec6& logp, const Eigen::VectorXd& w, const Eigen::VectorXcd& target,
               Eigen::VectorXd& r, Eigen::MatrixXd* J) {
  const Vec6 p = logp.array().exp();
  const double mr = p[0], kp = p[1], cp = p[2], ms = p[3], kb = p[4], cb = p[5];
  const Eigen::Index n = w.size();
  r.resize(2 * n);
  if (J) J->resize(2 * n, kParams);
  for (Eigen::Index i = 0; i < n; ++i) {
    const cd s(0.0, w[i]);
    const cd s2 = s * s;
    const cd P = cp * s + kp;
    const cd Dr = mr * s2 + P;
    const cd Ds = ms * s2 + P + cb * s + kb;
    const cd Delta = Dr * Ds - P * P;
    const cd z = std::log((Ds / Delta) / target[i]);
    r[2 * i] = z.real();
    r[2 * i + 1] = z.imag();
    if (J) {
      // d/dtheta of (D_r, D_s, P) for theta = m_r, k_p, c_p, m_s, k_b, c_b.
      const cd dDr[kParams] = {s2, 1.0, s, 0.0, 0.0, 0.0};
      const cd dDs[kParams] = {0.0, 1.0, s, s2, 1.0, s};
      const cd dP[kParams] = {0.0, 1.0, s, 0.0, 0.0, 0.0};
      for (int k = 0; k < kParams; ++k) {
        const cd dDelta = dDr[k] * Ds + Dr * dDs[k] - 2.0 * P * dP[k];
        const cd dz = (dDs[k] / Ds - dDelta / Delta) * p[k];  // d/d log theta
        (*J)(2 * i, k) = dz.real();
        (*J)(2 * i + 1, k) = dz.imag();
      }
    }
  }
}

struct LmOutcome {
  Vec6 logp;
  double cost;
  int iterations;
};

// Levenberg-Marquardt (Marquardt's diagonal scaling), each step solved by QR of the
// augmented system [J; sqrt(lambda D)] dp = [-r; 0]. Steps are limited to a factor e^2
// per parameter to keep exp() in range.
LmOutcome levenberg_marquardt(Vec6 logp, const Eigen::VectorXd& w,
                              const Eigen::VectorXcd& target) {
  constexpr int max_iter = 500;
  Eigen::VectorXd r, r_new;
  Eigen::MatrixXd J;
  residuals(logp, w, target, r, &J);
  double cost = 0.5 * r.squaredNorm();
  double lambda = 1e-3;
  int it = 0;
  for (; it < max_iter; ++it) {
    const Eigen::VectorXd g = J.transpose() * r;
    Vec6 d = J.colwise().squaredNorm().transpose();
    for (int k = 0; k < kParams; ++k) d[k] = std::max(d[k], 1e-12 * d.maxCoeff() + 1e-300);
    bool accepted = false;
    Vec6 step = Vec6::Zero();
    while (lambda < 1e16) {
      Eigen::MatrixXd Ja(J.rows() + kParams, kParams);
      Ja.topRows(J.rows()) = J;
      Ja.bottomRows(kParams) = (lambda * d).cwiseSqrt().asDiagonal();
      Eigen::VectorXd ra = Eigen::VectorXd::Zero(J.rows() + kParams);
      ra.head(J.rows()) = -r;
      step = Ja.colPivHouseholderQr().solve(ra);
      const double smax = step.cwiseAbs().maxCoeff();
      if (smax > 2.0) step *= 2.0 / smax;
      const Vec6 trial = logp + step;
      residuals(trial, w, target, r_new, nullptr);
      const double cost_new = 0.5 * r_new.squaredNorm();
      if (std::isfinite(cost_new) && cost_new < cost) {
        const double decrease = cost - cost_new;
        logp = trial;
        cost = cost_new;
        residuals(logp, w, target, r, &J);
        lambda = std::max(lambda / 3.0, 1e-12);
        accepted = true;
        if (decrease <= 1e-14 * cost || step.cwiseAbs().maxCoeff() < 1e-11) return {logp, cost, it + 1};
        break;
      }
      lambda *= 4.0;
    }
    if (!accepted) break;  // no descent possible: a (local) minimum to working precision
    if (g.cwiseAbs().maxCoeff() < 1e-14 * std::max(cost, 1e-300)) break;
  }
  return {logp, cost, it};
}

// Starting points derived from the target: static stiffness from the lowest frequency,
// rail mass from the mass-like asymptote at the highest, sleeper mass and pad stiffness
// from the first two magnitude peaks where they exist.
std::vector<Vec6> default_starts(const Eigen::VectorXd& f, const Eigen::VectorXcd& h) {
  std::vector<Eigen::Index> order(f.size());
  std::iota(order.begin(), order.end(), Eigen::Index(0));
  std::sort(order.begin(), order.end(), [&](Eigen::Index i, Eigen::Index j) { return f[i] < f[j]; });
  const double w_hi = kTwoPi * f[order.back()];
  const double K0 = 1.0 / std::abs(h[order.front()]);
  const double mr0 = 1.0 / (std::abs(h[order.back()]) * w_hi * w_hi);
  std::vector<double> peaks;  // frequencies of interior local maxima of |H|
  for (std::size_t k = 1; k + 1 < order.size(); ++k) {
    const double a = std::abs(h[order[k - 1]]), b = std::abs(h[order[k]]), c = std::abs(h[order[k + 1]]);
    if (b > a && b >= c) peaks.push_back(f[order[k]]);
  }
  double ms0 = 5.0 * mr0;
  double kp0 = 3.0 * K0;
  if (!peaks.empty()) {
    const double w1 = kTwoPi * peaks.front();
    ms0 = std::max(K0 / (w1 * w1) - mr0, mr0);
  }
  if (peaks.size() >= 2) {
    const double w2 = kTwoPi * peaks[1];
    kp0 = mr0 * w2 * w2;
  }
  std::vector<Vec6> starts;
  for (double kp_factor : {1.0, 0.5, 2.0}) {
    double kp = std::max(kp0 * kp_factor, 1.5 * K0);
    const double kb = 1.0 / (1.0 / K0 - 1.0 / kp);
    for (double zeta : {0.2, 0.05, 0.6}) {
      Vec6 p;
      p << mr0, kp, 2.0 * zeta * std::sqrt(kp * mr0), ms0, kb,
          2.0 * zeta * std::sqrt(kb * (mr0 + ms0));
      starts.push_back(p.array().log());
    }
  }
  return starts;
}

void check_fit_input(const Eigen::VectorXd& f_hz, const Eigen::VectorXcd& receptance) {
  if (f_hz.size() < kParams) {
    check::fail("f_hz", "needs at least " + std::to_string(kParams) +
                            " frequencies (one per fitted parameter), got " +
                            std::to_string(f_hz.size()));
  }
  check::finite("f_hz", f_hz);
  for (Eigen::Index i = 0; i < f_hz.size(); ++i) {
    if (!(f_hz[i] > 0.0)) {
      std::ostringstream s;
      s << "must be > 0, got " << f_hz[i] << " at index " << i;
      check::fail("f_hz", s.str());
    }
  }
  check::size("receptance", receptance.size(), f_hz.size(), "one per entry of f_hz");
  if (!receptance.allFinite()) {
    check::fail("receptance", "contains NaN or infinity; pass finite values only");
  }
  for (Eigen::Index i = 0; i < receptance.size(); ++i) {
    if (receptance[i] == cd(0.0, 0.0)) {
      check::fail("receptance", "is zero at index " + std::to_string(i) +
                                    " (its logarithm is fitted)");
    }
  }
}

TwoLayerTrack::FitResult fit_from(const std::vector<Vec6>& starts, const Eigen::VectorXd& f_hz,
                                  const Eigen::VectorXcd& receptance) {
  const Eigen::VectorXd w = kTwoPi * f_hz;
  LmOutcome best{starts.front(), std::numeric_limits<double>::infinity(), 0};
  for (const Vec6& s : starts) {
    const LmOutcome o = levenberg_marquardt(s, w, receptance);
    if (o.cost < best.cost) best = o;
  }
  Eigen::VectorXd r;
  residuals(best.logp, w, receptance, r, nullptr);
  const Eigen::Index n = f_hz.size();
  double mag_sq = 0.0, mag_max = 0.0, ph_sq = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    mag_sq += r[2 * i] * r[2 * i];
    mag_max = std::max(mag_max, std::abs(r[2 * i]));
    ph_sq += r[2 * i + 1] * r[2 * i + 1];
  }
  const Vec6 p = best.logp.array().exp();
  std::optional<TwoLayerTrack> track;
  try {
    track.emplace(from_params(p));
  } catch (const InvalidArgument& e) {
    // The best fit left the physical ranges: the target is not a track's receptance.
    check::fail("receptance", std::string("is not a two-layer track's: its best fit has ") +
                                  e.what() + "; check the units (m/N) and the frequencies (Hz)");
  }
  return TwoLayerTrack::FitResult{*track, kDbPerNeper * std::sqrt(mag_sq / double(n)),
                                  kDbPerNeper * mag_max, std::sqrt(ph_sq / double(n)),
                                  best.iterations};
}

}  // namespace

TwoLayerTrack::FitResult TwoLayerTrack::fit(const Eigen::VectorXd& f_hz,
                                            const Eigen::VectorXcd& receptance) {
  check_fit_input(f_hz, receptance);
  return fit_from(default_starts(f_hz, receptance), f_hz, receptance);
}

TwoLayerTrack::FitResult TwoLayerTrack::fit(const Eigen::VectorXd& f_hz,
                                            const Eigen::VectorXcd& receptance,
                                            const TwoLayerTrack& initial_guess) {
  check_fit_input(f_hz, receptance);
  // Log-space parameters: every initial value must be strictly positive.
  check::positive("initial_guess.rail_mass", initial_guess.rail_mass);
  check::positive("initial_guess.pad_stiffness", initial_guess.pad_stiffness);
  check::positive("initial_guess.pad_damping", initial_guess.pad_damping);
  check::positive("initial_guess.sleeper_mass", initial_guess.sleeper_mass);
  check::positive("initial_guess.ballast_stiffness", initial_guess.ballast_stiffness);
  check::positive("initial_guess.ballast_damping", initial_guess.ballast_damping);
  return fit_from({Vec6(to_params(initial_guess).array().log())}, f_hz, receptance);
}

TwoLayerTrack TwoLayerTrack::uic60_medium() {
  // Stored result of TwoLayerTrack::fit (default starting points) to the Euler-Bernoulli
  // infinite UIC60 rail on the continuous medium-pad support,
  //   f = 200 log-spaced points 20-2000 Hz (f_i = 20 * 100^(i/199)),
  //   target = infinite_rail_receptance(RailProperties::uic60(),
  //                                     SupportProperties::medium_pads(), f),
  // objective: ln-magnitude ratio and wrapped phase difference, equal weights.
  // Measured fit error: 1.54 dB rms, 4.79 dB worst (at 547 Hz, the rail-on-pad peak),
  // 0.276 rad rms phase; 23 LM iterations. Static stiffness 119.9 MN/m (beam, lossless:
  // 112.3 MN/m); peaks at 63.5 Hz and 611 Hz (beam: 76.7 Hz and 553 Hz).
  // To regenerate: run that fit and print the six parameters with 10 significant digits;
  // test TrackFit.StoredUic60MediumReproducesBeamAndRefitAgrees refits and fails (printing
  // the new values) if they drift from these by more than 1e-6 relative.
  // (An earlier fit of this model to the same target, m_r 39.8, k_p 5.81e8, c_p 7.35e4,
  // m_s 362, k_b 1.72e8, c_b 2.33e5 (unpublished working values, not a published track),
  // gives 1.22 dB rms / 3.39 dB worst but 0.313 rad phase: a higher value of this
  // objective, so it was presumably fitted with a heavier weight on magnitude.)
  return TwoLayerTrack(37.7304461,    // rail_mass, kg
                       593814107.5,   // pad_stiffness, N/m
                       87093.16433,   // pad_damping, N s/m
                       360.0784641,   // sleeper_mass, kg
                       150262839.0,   // ballast_stiffness, N/m
                       240417.7989);  // ballast_damping, N s/m
}

}  // namespace modalcpp
