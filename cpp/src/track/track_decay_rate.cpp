// Track decay rates and transfer receptances (see track/decay_rate.hpp).
#include "modalcpp/track/decay_rate.hpp"

#include <Eigen/SparseLU>
#include <cmath>
#include <complex>
#include <sstream>

#include "modalcpp/core/constants.hpp"
#include "modalcpp/core/errors.hpp"
#include "modalcpp/core/validation.hpp"

namespace modalcpp {

namespace {
using cd = std::complex<double>;

void positive_frequencies(const Eigen::VectorXd& f_hz) {
  check::finite("f_hz", f_hz);
  for (Eigen::Index i = 0; i < f_hz.size(); ++i)
    if (!(f_hz[i] > 0.0)) {
      std::ostringstream s;
      s << "must be > 0, got " << f_hz[i] << " at index " << i;
      check::fail("f_hz", s.str());
    }
}

cd outgoing_sqrt(cd mu) {
  cd r = std::sqrt(mu);
  if (std::real(r) == 0.0 && std::imag(r) < 0.0) r = -r;
  return r;
}

// Wave exponents and amplitudes (per unit force) of the infinite rail, x >= 0.
struct Waves {
  cd l[2], W[2];
};

Waves waves(const RailProperties& rail, cd s, double w, BeamTheory theory) {
  const cd loss(1.0, rail.loss_factor);
  const cd EI = rail.youngs_modulus * rail.second_moment * loss;
  const cd q = rail.mass_per_length() * w * w - s;
  Waves out;
  if (theory == BeamTheory::euler_bernoulli) {
    // EI k^4 = q, arg k in (-pi/2, 0]: w = -(i e^{-i k x} + e^{-k x}) / (4 EI k^3)
    const cd k4 = q / EI;
    double theta = std::arg(k4);
    if (theta > 0.0) theta -= 2.0 * kPi;
    const cd k = std::polar(std::pow(std::abs(k4), 0.25), theta / 4.0);
    const cd c = -1.0 / (4.0 * EI * k * k * k);
    out.l[0] = cd(0.0, -1.0) * k;
    out.W[0] = cd(0.0, 1.0) * c;
    out.l[1] = -k;
    out.W[1] = c;
  } else {
    const cd kGA = rail.shear_coefficient * rail.shear_modulus * rail.area * loss;
    const double rhoI = rail.density * rail.second_moment;
    const cd a = kGA * EI, b = kGA * rhoI * w * w + q * EI, c = q * (rhoI * w * w - kGA);
    cd sq = std::sqrt(b * b - 4.0 * a * c);
    if (std::real(std::conj(b) * sq) < 0.0) sq = -sq;
    const cd t = -0.5 * (b + sq);
    cd l1 = -outgoing_sqrt(t / a), l2 = -outgoing_sqrt(c / t);
    if (std::abs(std::real(l1)) > std::abs(std::real(l2))) std::swap(l1, l2);
    // psi = r_j W_j e^{l_j x}, r = l + q / (kGA l); psi(0) = 0, 2 kGA (w' - psi)(0) = -F
    const cd r1 = l1 + q / (kGA * l1), r2 = l2 + q / (kGA * l2);
    const cd W1 = -1.0 / (2.0 * kGA * (l1 - l2 * r1 / r2));
    out.l[0] = l1;
    out.l[1] = l2;
    out.W[0] = W1;
    out.W[1] = -r1 * W1 / r2;
  }
  // the propagating wave first
  if (std::abs(std::real(out.l[0])) > std::abs(std::real(out.l[1]))) {
    std::swap(out.l[0], out.l[1]);
    std::swap(out.W[0], out.W[1]);
  }
  return out;
}
}  // namespace

Eigen::VectorXd en15461_positions(double spacing) {
  check::positive("spacing", spacing);
  static const double bays[29] = {0,   0.25, 0.5, 0.75, 1,  1.25, 1.5, 1.75, 2,  2.25,
                                  2.5, 3,    3.5, 4,    5,  6,    7,   8,    10, 12,
                                  16,  20,   24,  30,   36, 42,   48,  54,   66};
  Eigen::VectorXd x(29);
  for (int i = 0; i < 29; ++i) x[i] = bays[i] * spacing;
  return x;
}

Eigen::VectorXd en15461_decay_rate(const Eigen::VectorXd& distances,
                                   const Eigen::MatrixXcd& responses) {
  check::increasing("distances", distances, 2);
  if (distances[0] != 0.0) check::fail("distances", "must start at 0 (the response point x_0)");
  check::size("responses", responses.cols(), distances.size(), "one column per distance");
  const Eigen::Index n = distances.size();
  Eigen::VectorXd dx(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double lo = i == 0 ? 0.0 : 0.5 * (distances[i] + distances[i - 1]);
    const double hi = i + 1 == n ? distances[i] + 0.5 * (distances[i] - distances[i - 1])
                                 : 0.5 * (distances[i] + distances[i + 1]);
    dx[i] = hi - lo;
  }
  Eigen::VectorXd out(responses.rows());
  for (Eigen::Index f = 0; f < responses.rows(); ++f) {
    const double y0 = std::norm(responses(f, 0));
    if (!(y0 > 0.0) || !std::isfinite(y0))
      check::fail("responses", "the response at x_0 must be finite and non-zero");
    double sum = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) sum += std::norm(responses(f, i)) / y0 * dx[i];
    out[f] = 4.343 / sum;
  }
  return out;
}

Eigen::MatrixXcd discrete_track_receptance(const DiscreteSupportTrack& track,
                                           const Eigen::VectorXd& f_hz, const Eigen::VectorXd& x,
                                           double x_force, const TrackLossFactors& loss) {
  check::finite("f_hz", f_hz);
  check::non_negative("f_hz", f_hz);
  check::finite("x", x);
  const double er = loss.rail.value_or(track.rail().loss_factor);
  const double ep = loss.pad.value_or(track.support().pad_loss_factor);
  const double eb = loss.ballast.value_or(track.support().ballast_loss_factor);
  check::non_negative("rail_loss_factor", er);
  check::non_negative("pad_loss_factor", ep);
  check::non_negative("ballast_loss_factor", eb);
  using CSparse = Eigen::SparseMatrix<cd, Eigen::ColMajor, int>;
  const CSparse kc = track.rail_stiffness().cast<cd>() * cd(1.0, er) +
                     track.pad_stiffness().cast<cd>() * cd(1.0, ep) +
                     track.ballast_stiffness().cast<cd>() * cd(1.0, eb);
  const CSparse mc = track.mass().cast<cd>();
  const Eigen::VectorXcd fc = track.load_vector(x_force).cast<cd>();
  Eigen::MatrixXd nx(fc.size(), x.size());
  for (Eigen::Index j = 0; j < x.size(); ++j) nx.col(j) = track.load_vector(x[j]);
  Eigen::SparseLU<CSparse, Eigen::COLAMDOrdering<int>> lu;
  Eigen::MatrixXcd out(f_hz.size(), x.size());
  for (Eigen::Index i = 0; i < f_hz.size(); ++i) {
    const double w = kTwoPi * f_hz[i];
    CSparse d = kc - cd(w * w, 0.0) * mc;
    d.makeCompressed();
    if (i == 0) lu.analyzePattern(d);
    lu.factorize(d);
    if (lu.info() != Eigen::Success) {
      std::ostringstream s;
      s << "discrete_track_receptance: complex LU of the dynamic stiffness failed at "
        << f_hz[i] << " Hz (" << lu.lastErrorMessage() << ")";
      throw SolverError(s.str(), "SparseLU", 0.0);
    }
    const Eigen::VectorXcd u = lu.solve(fc);
    out.row(i) = (nx.transpose().cast<cd>() * u).transpose();
  }
  return out;
}

Eigen::VectorXd discrete_track_decay_rate(const DiscreteSupportTrack& track,
                                          const Eigen::VectorXd& f_hz,
                                          std::optional<double> origin_opt,
                                          const TrackLossFactors& loss) {
  positive_frequencies(f_hz);
  if (!origin_opt) {
    if (track.bays() < 67) {
      std::ostringstream s;
      s << "has " << track.bays()
        << " bays; the EN 15461 positions reach 66 bays beyond x_0, so the decay rate needs "
           "at least 67 (give origin explicitly, or build the track with more bays)";
      check::fail("track", s.str());
    }
    origin_opt = (std::floor((track.bays() - 67) / 2.0) + 0.5) * track.spacing();
  }
  const double origin = *origin_opt;
  check::finite("origin", origin);
  const Eigen::VectorXd d = en15461_positions(track.spacing());
  if (origin < 0.0 || origin + d[d.size() - 1] > track.length()) {
    std::ostringstream s;
    s << "the EN 15461 positions run from " << origin << " m to " << origin + d[d.size() - 1]
      << " m, beyond the rail [0, " << track.length() << " m]; use origin in [0, "
      << track.length() - d[d.size() - 1] << "] m or a track of at least "
      << static_cast<int>(std::ceil((origin + d[d.size() - 1]) / track.spacing())) << " bays";
    check::fail("origin", s.str());
  }
  const Eigen::VectorXd x = (d.array() + origin).matrix();
  return en15461_decay_rate(d, discrete_track_receptance(track, f_hz, x, origin, loss));
}

Eigen::MatrixXcd continuous_rail_wave_exponents(const RailProperties& rail,
                                                const SupportProperties& support,
                                                const Eigen::VectorXd& f_hz, BeamTheory theory) {
  rail.validate();
  positive_frequencies(f_hz);
  const Eigen::VectorXcd s = support_stiffness_per_length(support, f_hz);
  Eigen::MatrixXcd out(f_hz.size(), 2);
  for (Eigen::Index i = 0; i < f_hz.size(); ++i) {
    const Waves wv = waves(rail, s[i], kTwoPi * f_hz[i], theory);
    out(i, 0) = wv.l[0];
    out(i, 1) = wv.l[1];
  }
  return out;
}

Eigen::VectorXd continuous_rail_decay_rate(const RailProperties& rail,
                                           const SupportProperties& support,
                                           const Eigen::VectorXd& f_hz, BeamTheory theory,
                                           bool near_field) {
  if (!near_field) {
    const Eigen::MatrixXcd l = continuous_rail_wave_exponents(rail, support, f_hz, theory);
    return (-20.0 / std::log(10.0) * l.col(0).real().array()).matrix();
  }
  rail.validate();
  positive_frequencies(f_hz);
  const Eigen::VectorXcd s = support_stiffness_per_length(support, f_hz);
  Eigen::VectorXd out(f_hz.size());
  for (Eigen::Index i = 0; i < f_hz.size(); ++i) {
    const Waves wv = waves(rail, s[i], kTwoPi * f_hz[i], theory);
    cd integral = 0.0;
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b)
        integral += wv.W[a] * std::conj(wv.W[b]) / -(wv.l[a] + std::conj(wv.l[b]));
    out[i] = 10.0 / std::log(10.0) * std::norm(wv.W[0] + wv.W[1]) / std::real(integral);
  }
  return out;
}

Eigen::MatrixXcd continuous_rail_receptance(const RailProperties& rail,
                                            const SupportProperties& support,
                                            const Eigen::VectorXd& f_hz, const Eigen::VectorXd& x,
                                            BeamTheory theory) {
  rail.validate();
  positive_frequencies(f_hz);
  check::finite("x", x);
  check::non_negative("x", x);
  const Eigen::VectorXcd s = support_stiffness_per_length(support, f_hz);
  Eigen::MatrixXcd out(f_hz.size(), x.size());
  for (Eigen::Index i = 0; i < f_hz.size(); ++i) {
    const Waves wv = waves(rail, s[i], kTwoPi * f_hz[i], theory);
    for (Eigen::Index j = 0; j < x.size(); ++j)
      out(i, j) = wv.W[0] * std::exp(wv.l[0] * x[j]) + wv.W[1] * std::exp(wv.l[1] * x[j]);
  }
  return out;
}

}  // namespace modalcpp
