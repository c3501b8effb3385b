#pragma once
// Internal to the acoustics module (not installed).
#include <Eigen/Core>

#include "modalcpp/acoustics/bands.hpp"
#include "modalcpp/acoustics/wheel_rail_noise.hpp"

namespace modalcpp::acoustics {

// (frequencies x modes) receptances phi_m^2 / (omega_m^2 - w^2 + 2 i zeta_m omega_m w).
Eigen::MatrixXcd wheel_modal_receptances(const ModalWheel& wheel, const Eigen::VectorXd& f_hz);

// The force deviation F - W of a run from start_time on, as lines (Hz, N^2 mean square per
// line) normalised by ImpactSpectrumOptions; checks the grid and the contact losses.
// `dt` and `record` (s) receive the step and the record length.
LineSpectrum impact_force_lines(const ImpactModel& model, const ImpactResult& result,
                                const ImpactSpectrumOptions& options, double& dt, double& record);

}  // namespace modalcpp::acoustics
