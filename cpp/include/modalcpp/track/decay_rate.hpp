#pragma once
/// \file
/// Track decay rates (EN 15461:2008+A1:2010) from transfer receptances: of the discretely
/// supported FE track (frequency domain, hysteretic damping) and of the infinite rail on
/// a continuous support (from its wavenumbers), and the transfer receptances themselves.
#include <Eigen/Core>
#include <optional>

#include "modalcpp/track/discrete_support_track.hpp"
#include "modalcpp/track/rail_beam.hpp"

namespace modalcpp {

/// The 29 standard excitation positions of EN 15461:2008+A1:2010, 6.7 and Figure 2, in m
/// from the response point x_0 at a mid-span: (0, 0.25, 0.5, ..., 2.5, 3, 3.5, 4, 5, 6, 7,
/// 8, 10, 12, 16, 20, 24, 30, 36, 42, 48, 54, 66) sleeper spacings (spacing > 0, m).
Eigen::VectorXd en15461_positions(double spacing = 0.6);

/// EN 15461 Formula 1 (Annex A): DR = 4.343 / sum_n |Y(x_n)|^2 / |Y(x_0)|^2 dx_n (dB/m),
/// dx_n the rail each position stands for: from halfway to the previous position to
/// halfway to the next, from 0 for x_0, symmetrical about the last position (A.2).
/// distances (m): start at 0, strictly increasing, at least 2; responses (frequencies x
/// positions, complex receptances or mobilities, any common unit). One rate per row.
Eigen::VectorXd en15461_decay_rate(const Eigen::VectorXd& distances,
                                   const Eigen::MatrixXcd& responses);

/// Loss factors for the frequency-domain track: unset ones take the track's own
/// (RailProperties::loss_factor, SupportProperties pad / ballast loss factors).
struct TrackLossFactors {
  std::optional<double> rail, pad, ballast;  ///< hysteretic loss factors (-), >= 0
};

/// Transfer receptances of the FE track (m/N): response at each rail position x (m) to a
/// unit force at x_force (m), N(x)^T [K_r (1 + i eta_r) + K_p (1 + i eta_p) + K_b (1 + i
/// eta_b) - w^2 M]^-1 N(x_force), one sparse complex LU per frequency (f_hz >= 0, Hz).
/// Returns (frequencies x positions). Convention e^{+i w t}. Positions in [0, length()].
Eigen::MatrixXcd discrete_track_receptance(const DiscreteSupportTrack& track,
                                           const Eigen::VectorXd& f_hz, const Eigen::VectorXd& x,
                                           double x_force, const TrackLossFactors& loss = {});

/// EN 15461 decay rates (dB/m) of the FE track at f_hz (Hz, > 0, narrowband): the
/// transfer receptances from the point x_0 = origin (m; a mid-span) to origin +
/// en15461_positions(spacing), which must lie on the rail (InvalidArgument naming origin
/// otherwise, with the bays needed). By reciprocity the receptance at x_n to a force at
/// x_0 equals the standard's x_0-response to a hammer at x_n.
/// Default origin (empty): the mid-span of bay floor((bays - 67) / 2), which leaves the
/// rail's ends about as far behind x_0 as beyond the last position (needs bays >= 67:
/// InvalidArgument naming track otherwise).
Eigen::VectorXd discrete_track_decay_rate(const DiscreteSupportTrack& track,
                                          const Eigen::VectorXd& f_hz,
                                          std::optional<double> origin = std::nullopt,
                                          const TrackLossFactors& loss = {});

/// The wave exponents of the infinite rail on the continuous support (rail_beam.hpp):
/// w(x) = sum_j W_j e^{lambda_j |x|}, Re lambda_j <= 0; column 0 the propagating
/// (least-decaying) wave, column 1 the near field. (frequencies x 2), 1/m.
Eigen::MatrixXcd continuous_rail_wave_exponents(const RailProperties& rail,
                                                const SupportProperties& support,
                                                const Eigen::VectorXd& f_hz, BeamTheory theory);

/// The decay rate of the infinite rail on its continuous support from its waves (dB/m),
/// f_hz > 0:
///   near_field = true (default): EN 15461's formula in the continuous limit, integrated
///     exactly over both waves, DR = 4.343 |Y(0)|^2 / int_0^inf |Y(x)|^2 dx with
///     int |sum_j W_j e^{l_j x}|^2 dx = sum_ij W_i conj(W_j) / -(l_i + conj(l_j)); with it,
///     rho c sigma P |v(0)|^2 8.686 / DR is the rail's radiated power exactly;
///   near_field = false: the propagating wave alone, -8.686 Re(lambda_0) (what EN 15461's
///     formula gives for e^{-beta |x|}: 4.343 / int_0^inf e^{-2 beta x} dx = 8.686 beta).
/// The point response includes the near field, the far one does not: for the free
/// Euler-Bernoulli rail |Y(0)|^2 = 2 |W_0|^2, so the first is up to twice the second.
Eigen::VectorXd continuous_rail_decay_rate(const RailProperties& rail,
                                           const SupportProperties& support,
                                           const Eigen::VectorXd& f_hz,
                                           BeamTheory theory = BeamTheory::timoshenko,
                                           bool near_field = true);

/// Transfer receptances (m/N) of the infinite rail on the continuous support at the
/// distances x (m, >= 0) from the force: both waves (frequencies x distances). At x = 0
/// it is infinite_rail_receptance.
Eigen::MatrixXcd continuous_rail_receptance(const RailProperties& rail,
                                            const SupportProperties& support,
                                            const Eigen::VectorXd& f_hz, const Eigen::VectorXd& x,
                                            BeamTheory theory = BeamTheory::timoshenko);

}  // namespace modalcpp
