#pragma once
// What the integrators return (integrators.hpp): every contact's recorded quantities on
// one time grid, with peaks, contact-loss intervals and the solver statistics. Models turn
// it into their own result types (ImpactResult, MultiWheelResult) by moving its storage.
#include <Eigen/Core>
#include <utility>
#include <vector>

#include "modalcpp/integrate/solver_stats.hpp"

namespace modalcpp {

/// Contacts (rows) by time samples (columns), row-major: row k is contact k's history.
using ContactMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using ContactFlags = Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// Output histories of a run on its time grid (s).
struct Trajectory {
  Eigen::VectorXd time;                  ///< s, strictly increasing
  ContactMatrix contact_force;           ///< N
  ContactMatrix wheel_displacement;      ///< m, positive down
  ContactMatrix rail_displacement;       ///< m, positive down
  ContactMatrix excitation;              ///< m
  ContactFlags in_contact;               ///< compression > 0
  /// Per contact: the largest force (N) and its time (s). RK4 and systems without
  /// compression rates: the largest sample refined by the parabola through it and its
  /// two neighbours (an interior, strict local maximum in contact). CVODE with
  /// compression rates: the largest of the samples and of the forces at the located
  /// extrema of the compression.
  Eigen::VectorXd peak_force, peak_time;
  /// Per contact: [t_loss, t_regain] (s) of each loss of contact; t_regain = the end time
  /// if not regained (t_loss = 0 if the run starts out of contact). RK4: sign changes of
  /// the compression between steps, located by linear interpolation; CVODE: roots.
  std::vector<std::vector<std::pair<double, double>>> contact_loss_intervals;
  SolverStats stats;
  /// The system's own recorded quantities (ContactSystem::output_count() rows, one column
  /// per sample; 0 rows by default), e.g. a vehicle's suspension forces.
  ContactMatrix outputs;
};

}  // namespace modalcpp
