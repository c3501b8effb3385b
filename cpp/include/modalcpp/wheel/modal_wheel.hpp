#pragma once
// A railway wheel represented by its modes at the contact point (paper Eq. 26-28):
// y_n'' + 2 zeta_n omega_n y_n' + omega_n^2 y_n = psi_n W - phi_n f_c,  x_w = sum phi_n y_n.
// phi_n is the mass-normalised radial mode shape at the contact point (m / sqrt(kg)) and
// psi_n the shape where the static load W acts (the axle load at the hub of an FE wheel;
// psi = phi when the load acts at the contact point, as in the paper).
#include <Eigen/Core>

namespace modalcpp {

/// A railway wheel by its modes at the contact point (paper Eq. 26-28): rad/s, m/sqrt(kg), kg.
class ModalWheel {
 public:
  /// One rigid-body mode (omega = 0, phi = 1/sqrt(mass)) plus flexible radial modes of
  /// natural frequency frequencies_hz (Hz), modal mass modal_masses (kg; phi =
  /// 1/sqrt(modal_mass)) and damping ratio damping (-). The three vectors have equal
  /// length (zero flexible modes is allowed: a rigid wheel). Ranges of validity
  /// (core/ranges.hpp; InvalidArgument naming the argument, its value and the range):
  /// mass in [1, 1e5] kg, frequencies_hz in [1, 1e5] Hz, modal_masses in [1e-2, 1e12] kg,
  /// damping in [0, 1].
  ModalWheel(double mass, const Eigen::VectorXd& frequencies_hz,
             const Eigen::VectorXd& modal_masses, const Eigen::VectorXd& damping);
  /// The same wheel with the flexible modes' natural frequencies given as omega (rad/s,
  /// in [2 pi, 2 pi x 1e5] rad/s, the range above) instead of Hz (docs/conventions.md:
  /// `omega` or `frequencies_hz`).
  static ModalWheel from_modal_masses(double mass, const Eigen::VectorXd& omega,
                                      const Eigen::VectorXd& modal_masses,
                                      const Eigen::VectorXd& damping);

  /// Modes solved elsewhere (e.g. solve_modes on an FE model, read at the contact DOF):
  /// omega (rad/s), contact_shapes (phi at the contact point, m/sqrt(kg)), damping ratios.
  /// At least one mode must be rigid (omega == 0): it carries the static displacement, and
  /// the rigid modes must not all have phi == 0. The damping ratio of a rigid mode is
  /// ignored (its modal damping term 2 zeta omega is zero) but must still be in range.
  /// Ranges of validity: omega exactly 0 (rigid) or in [2 pi, 2 pi 1e5] rad/s (1 Hz to
  /// 100 kHz), |contact_shapes| <= 10 m/sqrt(kg), the rigid-body mass 1 / sum(phi_r^2)
  /// over the rigid modes in [1, 1e5] kg, damping in [0, 1].
  static ModalWheel from_modes(const Eigen::VectorXd& omega,
                               const Eigen::VectorXd& contact_shapes,
                               const Eigen::VectorXd& damping);
  /// The same with the load acting elsewhere: load_shapes psi (one per mode, |psi| <= 10
  /// m/sqrt(kg)) is the mass-normalised shape where W acts (for a load shared by several DOFs, their
  /// weighted sum). W at the load and W at the contact must balance on the rigid modes
  /// (|psi_n - phi_n| <= 1e-8 max |phi| for every rigid mode), otherwise the quiet start
  /// would accelerate the body: InvalidArgument naming load_shapes.
  static ModalWheel from_modes(const Eigen::VectorXd& omega,
                               const Eigen::VectorXd& contact_shapes,
                               const Eigen::VectorXd& damping,
                               const Eigen::VectorXd& load_shapes);

  /// The constructor's arguments of a wheel given by modal masses (units as there).
  struct ModalMassTable {
    double mass = 0.0;               ///< kg, the rigid-body mass
    Eigen::VectorXd frequencies_hz;  ///< Hz, the flexible modes' natural frequencies
    Eigen::VectorXd modal_masses;    ///< kg, per flexible mode (phi = 1/sqrt(modal mass))
    Eigen::VectorXd damping;         ///< -, modal damping ratio per flexible mode
  };
  /// The built-in default: a REPRESENTATIVE wheel, not a measured one (the paper's FE
  /// mode table is not available). 600 kg, twelve radial modes:
  ///   f (Hz):          1150 1560 1980 2380 2700 3050 3390 3700 4010 4320 4640 4950
  ///   modal mass (kg):  320  250  180  140  220  120  160  110  200  130  170  150
  ///   damping ratio:   1e-2 1e-3, then 1e-4 for the remaining ten.
  static ModalWheel representative();
  /// The table representative() is built from (the single copy of these numbers).
  static ModalMassTable representative_table();

  /// The number of modes, the rigid mode included.
  Eigen::Index mode_count() const { return omega_.size(); }
  const Eigen::VectorXd& omega() const { return omega_; }            ///< rad/s, mode 0 rigid
  const Eigen::VectorXd& contact_shapes() const { return phi_; }    ///< m / sqrt(kg)
  const Eigen::VectorXd& damping() const { return zeta_; }          ///< -
  const Eigen::VectorXd& load_shapes() const { return psi_; }       ///< m / sqrt(kg)
  /// Whether the static load acts at the contact point.
  bool load_at_contact() const { return psi_ == phi_; }
  /// Whether each mode is rigid (omega == 0).
  Eigen::Array<bool, Eigen::Dynamic, 1> is_rigid() const { return omega_.array() == 0.0; }

  /// The residual (static) flexibility of the modes left out of the band (mode-
  /// acceleration / residual-flexibility correction, off by default: the paper's model):
  ///   contact: r_cc = e_c^T G_res e_c (m/N, >= 0), the contact point's quasi-static
  ///     displacement per unit force at the contact point;
  ///   load: r_cl = e_c^T G_res w (m/N), its displacement per unit load at the load DOFs
  ///     (equal to r_cc when the load acts at the contact point),
  /// with G_res = G_el - P_f Omega_f^-2 P_f^T the part of the free-free body's elastic
  /// (inertia-relief) flexibility G_el that the flexible modes of the band do not carry.
  /// In ImpactModel the contact point then moves by residual_displacement(W, f) =
  /// W r_cl - f r_cc on top of phi . y (see impact_model.hpp). FeWheel computes them.
  /// Returns a copy with these values; ranges of validity: contact in [0, 1e-6] m/N,
  /// load in [-1e-6, 1e-6] m/N (InvalidArgument naming contact or load otherwise).
  ModalWheel with_residual_flexibility(double contact, double load) const;
  double residual_flexibility() const { return r_cc_; }        ///< m/N
  double load_residual_flexibility() const { return r_cl_; }   ///< m/N
  /// Whether a residual flexibility (m/N) is set.
  bool has_residual_flexibility() const { return r_cc_ != 0.0 || r_cl_ != 0.0; }
  /// W r_cl - f r_cc (m): the contact point's quasi-static displacement from the modes
  /// above the band under the load W and the contact force f (N).
  double residual_displacement(double load, double force) const {
    return load * r_cl_ - force * r_cc_;
  }

  /// Complex point receptance at the contact point (m/N), Eq. 26, rigid modes included
  /// (-phi^2 / omega^2 for a free mass), plus residual_flexibility() (0 unless set).
  /// f_hz must be > 0 where rigid modes exist.
  Eigen::VectorXcd receptance(const Eigen::VectorXd& f_hz) const;

  /// Modal displacements of the quiet start: the wheel displaced rigidly by x_w0 (m) at
  /// the contact point with the load W and the contact force W cancelling there (no
  /// elastic deformation). This is the paper's transform P^T M X0 of that rigid
  /// displacement: flexible modes are M-orthogonal to it and get zero; the rigid modes
  /// share it by minimum norm (y_r = phi_r x_w0 / sum phi_r^2).
  Eigen::VectorXd rigid_displacement_modal(double x_w0) const;

  /// Modal static deformation under W at the load and W at the contact point: flexible
  /// modes y_n = W (psi_n - phi_n) / omega_n^2, rigid modes 0. This is P^T M X_el of the
  /// FE static deformation X_el (exact: P^T M K^+ F = Omega^-2 P^T F for a self-balanced
  /// F), so it needs no FE matrices. Zero when the load acts at the contact point.
  Eigen::VectorXd static_deformation_modal(double load) const;
  /// The quiet start (ImpactModel's paper_transform): static_deformation_modal(load) plus
  /// the rigid displacement (shared as in rigid_displacement_modal) that puts the contact
  /// point at x_w0. An exact equilibrium of the modal wheel with f_c = W. With a residual
  /// flexibility the contact point is phi . y + residual_displacement(W, W): the rigid part
  /// puts that at x_w0 (phi . y = x_w0 + W (r_cc - r_cl)).
  Eigen::VectorXd quiet_start_modal(double x_w0, double load) const;

 private:
  ModalWheel() = default;
  // The rigid mode plus flexible modes of natural frequency `frequencies` (Hz if in_hz,
  // else rad/s) and modal masses; checks name frequencies_hz or omega.
  void set_modal_masses(double mass, const Eigen::VectorXd& frequencies, bool in_hz,
                        const Eigen::VectorXd& modal_masses, const Eigen::VectorXd& damping);
  Eigen::VectorXd omega_, phi_, zeta_, psi_;
  double r_cc_ = 0.0, r_cl_ = 0.0;
};

}  // namespace modalcpp
