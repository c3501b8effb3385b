#pragma once
// Several wheels on one moving modal track (e.g. the wheels of a bogie): each wheel k is a
// ModalWheel with its own load W_k, Hertz contact and excitation r_k, at the rail position
//   x_k(t) = excitation_origin + start + offsets[k] + V t
// (offsets[k] is wheel k's position relative to the first along the direction of travel,
// trailing wheels negative; offsets[0] = 0), and the wheels couple through the rail's
// modes:
//   y_k'' = -2 zeta omega y_k' - omega^2 y_k + phi_k (W_k - f_k) + W_k (psi_k - phi_k),
//   q''   = -2 zeta omega q' - omega^2 q + sum_k phi_r(x_k(t)) f_k,
//   f_k   = contact.force(phi_k . y_k - phi_r(x_k) . q - r_k(start + offsets[k] + V t))
// (with residual flexibilities, the series equation of impact_model.hpp per wheel, each
// wheel's own r_cc, r_cl and the rail's c_r(x_k); the residual cross flexibility between
// two wheels is neglected: the modes above the band act locally).
// State: [y_0, y_0', y_1, y_1', ..., q, q'].
// Quiet start: the static state under all the loads together, q0 = Omega^-2 sum_k
// phi_r(x_k(0)) W_k, each wheel at its static compression on the rail's deflection there.
// Integrator: classical RK4, stage by stage, split at the element-node crossings of every
// wheel and at the excitation breakpoints each wheel passes (CVODE is not offered for
// several wheels: InvalidArgument from the Python layer; a single wheel is ImpactModel).
#include <Eigen/Core>
#include <memory>
#include <optional>
#include <vector>

#include "modalcpp/contact/hertz_contact.hpp"
#include "modalcpp/excitation/excitation.hpp"
#include "modalcpp/impact/impact_model.hpp"
#include "modalcpp/impact/impact_result.hpp"
#include "modalcpp/track/modal_track.hpp"
#include "modalcpp/wheel/modal_wheel.hpp"

namespace modalcpp {

struct MultiWheelResult {
  // One ImpactResult per wheel on the common time grid: its contact force, its contact
  // point's wheel and rail displacements, its excitation, contact-loss intervals (sign
  // changes between steps, as RK4's) and peak (largest sample refined by a parabola).
  std::vector<ImpactResult> wheels;
  SolverStats stats;
};

class MultiWheelModel {
 public:
  /// wheels, excitations, loads (N), offsets (m, offsets[0] == 0): one per wheel
  /// (excitations may hold a single one, shared by all the wheels); track: a moving modal
  /// track longer than twice its end margin (InvalidArgument naming track otherwise).
  /// Ranges of validity (core/ranges.hpp): loads in [1, 1e6] N, speed in (0, 200] m/s,
  /// |start| and |offsets| <= 1e6 m.
  MultiWheelModel(std::vector<ModalWheel> wheels, const Track& track, HertzContact contact,
                  std::vector<Excitation> excitations, std::vector<double> loads,
                  std::vector<double> offsets, double speed, double start = 0.0);

  Eigen::Index wheel_count() const { return static_cast<Eigen::Index>(wheels_.size()); }
  Eigen::Index state_size() const { return n_; }
  double contact_position(Eigen::Index k, double t) const {
    return x0_[static_cast<std::size_t>(k)] + speed_ * t;
  }
  const std::vector<double>& loads() const { return loads_; }
  const std::vector<double>& offsets() const { return offsets_; }
  double speed() const { return speed_; }
  double start() const { return start_; }
  const ModalTrack& track() const { return *track_; }

  Eigen::VectorXd initial_state() const;
  // ds = f(t, s) (allocation-free apart from the first call's scratch in `work`, size
  // (wheels + 1) * modes).
  void rhs(double t, const double* s, double* ds, std::vector<double>& work) const;
  Eigen::VectorXd rhs(double t, const Eigen::Ref<const Eigen::VectorXd>& s) const;
  // Contact forces (N) of every wheel at (t, s).
  Eigen::VectorXd contact_forces(double t, const Eigen::Ref<const Eigen::VectorXd>& s) const;

  // RK4 with options.dt, options.output_dt (multiple of dt), split_at_breakpoints and
  // check_stability (the largest of the single-wheel limits on this track, each wheel at
  // its own load) as in ImpactModel::simulate_rk4; factored_step, initial_condition and
  // initial_state are not used.
  MultiWheelResult simulate_rk4(double t_end, const Rk4Options& options = {}) const;
  // CVODE (BDF or Adams: variant, rtol, atol (empty: the scales of each wheel's
  // single-wheel ImpactModel::default_atol, the track's the largest over the wheels),
  // max_num_steps, max_order; output_dt is required: several wheels record on a uniform
  // grid). Integrates the deviation from the quiet start, stops at every breakpoint and
  // at every root of a wheel's compression (restart). The Newton matrix is block diagonal
  // (one 2x2 block per wheel mode and track mode) plus the contact terms, one rank-one
  // term per wheel: solved by the Woodbury identity in O(n n_wheels) per solve.
  MultiWheelResult simulate_cvode(double t_end, const CvodeOptions& options) const;
  // Dense Jacobian df/ds (column-major, leading dimension ld, every entry written) at
  // (t, s); per wheel the contact stiffness (the Hertz or series tangent) into ks
  // (n_wheels) and the rail shapes at x_k(t) into phis (n_wheels x modes) when not null.
  void jacobian(double t, const double* s, double* jac, Eigen::Index ld, double* ks,
                double* phis) const;
  Eigen::MatrixXd jacobian(double t, const Eigen::Ref<const Eigen::VectorXd>& s) const;
  // Wheel k's Hertz compression (m) at (t, s).
  double compression(Eigen::Index k, double t, const double* s) const;

 private:
  struct Point {
    double wheel, rail, excitation, compression, force;
  };
  Point contact_point(Eigen::Index k, double t, const double* s, const double* phi_r,
                      Excitation::Cursor& cursor) const;
  std::vector<double> breakpoint_times(double t_end) const;

  std::vector<ModalWheel> wheels_;
  std::shared_ptr<const ModalTrack> track_;
  HertzContact contact_;
  std::vector<Excitation> excitations_;
  std::vector<double> loads_, offsets_, x0_;
  double speed_, start_;
  Eigen::Index m_ = 0, n_ = 0;
  std::vector<Eigen::Index> offset_of_;  // first state of wheel k
  Eigen::VectorXd w2_, c_;               // track omega^2, 2 zeta omega
};

}  // namespace modalcpp
