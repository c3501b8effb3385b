// Docstrings of the wheel bindings (numpydoc; units in parentheses), kept apart
// from the .def calls so that help(), the API reference and _core.pyi show them.
#pragma once

namespace modalcpp_bindings::doc_wheel {

inline constexpr const char* ModalWheel_init = R"doc(A modal wheel from its modal masses (first overload), or a copy of ``other``.

Parameters
----------
mass : float
    Rigid-body mass (kg).
frequencies_hz : ndarray
    Natural frequencies of the flexible modes (Hz).
modal_masses : ndarray
    Modal masses (kg).
damping : ndarray
    Damping ratios (dimensionless), one per flexible mode.
other : ModalWheel
    The wheel to copy.)doc";

inline constexpr const char* ModalWheel_from_modes = R"doc(A wheel from modes solved elsewhere, read at the contact point (and at the load).

Parameters
----------
omega : ndarray
    Natural angular frequencies (rad/s), at least one 0.
contact_shapes : ndarray
    Mass-normalised shapes at the contact point (m/sqrt(kg)).
damping : ndarray
    Damping ratios (dimensionless).
load_shapes : ndarray
    Mass-normalised shapes where the static load acts (m/sqrt(kg)).)doc";

inline constexpr const char* ModalWheel_from_modal_masses = R"doc(The wheel of the constructor with the frequencies as omega.

Parameters
----------
mass : float
    Rigid-body mass (kg).
omega : ndarray
    Natural angular frequencies of the flexible modes (rad/s).
modal_masses : ndarray
    Modal masses (kg).
damping : ndarray
    Damping ratios (dimensionless).)doc";

inline constexpr const char* ModalWheel_representative = R"doc(The built-in representative wheel (600 kg, twelve radial modes 1150-4950 Hz); not a measured one.)doc";

inline constexpr const char* ModalWheel_representative_table = R"doc(The representative wheel's table: mass (kg), frequencies_hz (Hz), modal_masses (kg), damping (dimensionless).)doc";

inline constexpr const char* ModalWheel_mode_count = R"doc(The number of modes, the rigid mode included.)doc";

inline constexpr const char* ModalWheel_omega = R"doc(Natural angular frequencies (rad/s), mode 0 rigid (0), shape (n,).)doc";

inline constexpr const char* ModalWheel_contact_shapes = R"doc(Mass-normalised mode shapes at the contact point (m/sqrt(kg)), shape (n,).)doc";

inline constexpr const char* ModalWheel_damping = R"doc(Modal damping ratios (dimensionless), shape (n,).)doc";

inline constexpr const char* ModalWheel_load_shapes = R"doc(Mass-normalised mode shapes where the static load acts (m/sqrt(kg)), shape (n,).)doc";

inline constexpr const char* ModalWheel_load_at_contact = R"doc(Whether the static load acts at the contact point (load shapes equal contact shapes).)doc";

inline constexpr const char* ModalWheel_static_deformation_modal = R"doc(Modal static deformation under W at the load and W at the contact: y_n = W (psi_n - phi_n) / omega_n^2, rigid modes 0.

Parameters
----------
load : float
    Static wheel load W (N).

Returns
-------
ndarray
    Modal coordinates (m sqrt(kg)).)doc";

inline constexpr const char* ModalWheel_quiet_start_modal = R"doc(The quiet start: the static deformation plus the rigid displacement that puts the contact point at x_w0.

Parameters
----------
x_w0 : float
    Contact-point displacement (m).
load : float
    Static wheel load W (N).

Returns
-------
ndarray
    Modal coordinates (m sqrt(kg)).)doc";

inline constexpr const char* ModalWheel_is_rigid = R"doc(Whether each mode is a rigid-body mode (omega == 0), shape (n,).)doc";

inline constexpr const char* ModalWheel_receptance_array = R"doc(Complex point receptance at the contact point, Eq. 26, rigid modes and residual flexibility included.

Parameters
----------
f_hz : ndarray
    Frequencies (Hz), > 0.

Returns
-------
ndarray of complex
    Receptance (m/N).)doc";

inline constexpr const char* ModalWheel_rigid_displacement_modal = R"doc(Modal coordinates of a rigid displacement x_w0 of the contact point (the paper's transform P^T M X0).

Parameters
----------
x_w0 : float
    Contact-point displacement (m).

Returns
-------
ndarray
    Modal coordinates (m sqrt(kg)).)doc";

inline constexpr const char* ModalWheel_with_residual_flexibility = R"doc(A copy carrying the residual static flexibility of the modes above the band.

Parameters
----------
contact : float
    r_cc (m/N), >= 0.
load : float
    r_cl (m/N).)doc";

inline constexpr const char* ModalWheel_residual_flexibility = R"doc(The residual flexibility r_cc at the contact point (m/N); 0 unless set.)doc";

inline constexpr const char* ModalWheel_load_residual_flexibility = R"doc(The residual flexibility r_cl per unit load at the load DOFs (m/N).)doc";

inline constexpr const char* ModalWheel_has_residual_flexibility = R"doc(Whether a residual flexibility is set (bool).)doc";

inline constexpr const char* ModalWheel_residual_displacement = R"doc(The contact point's quasi-static displacement from the modes above the band, W r_cl - f r_cc.

Parameters
----------
load : float
    Static wheel load W (N).
force : float
    Contact force f (N).

Returns
-------
float
    Displacement (m).)doc";

inline constexpr const char* FeStaticSolution_displacement = R"doc(The static displacement (m), one per DOF.)doc";

inline constexpr const char* FeStaticSolution_residual = R"doc(The relative residual ``||K x - F|| / ||F||`` (dimensionless).)doc";

inline constexpr const char* FeStaticSolution_balance = R"doc(The rigid-mode imbalance of F, relative (dimensionless).)doc";

inline constexpr const char* FeStaticSolution_refinements = R"doc(The number of iterative refinement steps.)doc";

inline constexpr const char* FeWheel_init = R"doc(A free-free FE wheel and its band of modes (the Python FeWheel wraps this).

Parameters
----------
mass : scipy.sparse matrix
    Mass matrix M (kg).
stiffness : scipy.sparse matrix
    Stiffness matrix K (N/m).
contact_dof : int
    The contact point's vertical DOF.
load_dofs : list of int
    Where the static load acts.
load_weights : ndarray
    Shares of the load (dimensionless), summing to 1.
band : BandLimit
    Top of the band (Hz or rad/s).
damping : ndarray
    Damping ratios (dimensionless).
include_residual : bool
    Whether the modal wheel carries the residual flexibility.)doc";

inline constexpr const char* FeWheel_include_residual = R"doc(Whether the modal wheel carries the residual flexibility (bool).)doc";

inline constexpr const char* FeWheel_residual_flexibility = R"doc(r_cc (m/N): the residual static flexibility at the contact point.)doc";

inline constexpr const char* FeWheel_load_residual_flexibility = R"doc(r_cl (m/N): the contact point's residual displacement per unit load at the load DOFs.)doc";

inline constexpr const char* FeWheel_static_flexibility = R"doc(The full FE model's static (inertia-relief) flexibility at the contact point (m/N).)doc";

inline constexpr const char* FeWheel_dof = R"doc(The number of DOFs n.)doc";

inline constexpr const char* FeWheel_contact_dof = R"doc(The index of the contact point's vertical DOF.)doc";

inline constexpr const char* FeWheel_load_dofs = R"doc(The indices of the DOFs where the static load acts.)doc";

inline constexpr const char* FeWheel_load_weights = R"doc(The shares of W at the load DOFs (dimensionless), summing to 1.)doc";

inline constexpr const char* FeWheel_modal_wheel = R"doc(The modal wheel for ImpactModel (contact and load shapes, damping).)doc";

inline constexpr const char* FeWheel_omega = R"doc(Natural angular frequencies of the band (rad/s), ascending, shape (m,).)doc";

inline constexpr const char* FeWheel_frequency_hz = R"doc(Natural frequencies of the band (Hz), shape (m,).)doc";

inline constexpr const char* FeWheel_shapes = R"doc(Mass-normalised mode shapes P (n, m), P^T M P = I.)doc";

inline constexpr const char* FeWheel_is_rigid = R"doc(Whether each mode is rigid (bool), shape (m,).)doc";

inline constexpr const char* FeWheel_residuals = R"doc(The relative residual of each mode of the band (dimensionless), shape (m,).)doc";

inline constexpr const char* FeWheel_sturm_count = R"doc(The number of eigenvalues below the band's top by the Sturm count.)doc";

inline constexpr const char* FeWheel_solve_log = R"doc(What the eigensolver did, one line per attempt.)doc";

inline constexpr const char* FeWheel_load_vector = R"doc(Nodal forces: +W shared at the load DOFs, -W at the contact.

Parameters
----------
load : float
    Static wheel load W (N).

Returns
-------
ndarray
    Forces (N), shape (n,).)doc";

inline constexpr const char* FeWheel_solve_static = R"doc(The static solution under W at the load and W at the contact.

Parameters
----------
load : float
    Static wheel load W (N).

Returns
-------
FeStaticSolution
    Displacement (m), residual, balance.)doc";

inline constexpr const char* FeWheel_static_state = R"doc(The full static state: the wheel displaced by x_w0 at the contact plus its elastic deformation under W.

Parameters
----------
x_w0 : float
    Contact-point displacement (m).
load : float
    Static wheel load W (N).

Returns
-------
ndarray
    Displacements (m), shape (n,).)doc";

inline constexpr const char* FeWheel_initial_modal = R"doc(Modal initial conditions of the static state by one of the transforms.

Parameters
----------
method : str
    'modal_equilibrium', 'mass', 'least_squares' or 'rigid_only'.
x_w0 : float
    Contact-point displacement (m).
load : float
    Static wheel load W (N).

Returns
-------
ndarray
    Modal coordinates (m sqrt(kg)).)doc";

inline constexpr const char* ModalWheel_class = R"doc(A wheel by its modes at the contact point (C++ object; modalcpp.ModalWheel adds the Python conveniences).)doc";

inline constexpr const char* FeStaticSolution_class = R"doc(A static FE solution: displacement (m), residual, balance, refinements.)doc";

inline constexpr const char* FeWheel_class = R"doc(A free-free FE wheel and its band of modes (C++ object; modalcpp.FeWheel wraps it).)doc";

}  // namespace modalcpp_bindings::doc_wheel
