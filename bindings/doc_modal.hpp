// Docstrings of the modal bindings (numpydoc; units in parentheses), kept apart
// from the .def calls so that help(), the API reference and _core.pyi show them.
#pragma once

namespace modalcpp_bindings::doc_modal {

inline constexpr const char* Modes_omega = R"doc(Natural angular frequencies (rad/s), ascending, rigid modes 0.)doc";

inline constexpr const char* Modes_shapes = R"doc(Mass-normalised mode shapes P (n, m), P^T M P = I.)doc";

inline constexpr const char* Modes_is_rigid = R"doc(Whether each mode is rigid (bool).)doc";

inline constexpr const char* Modes_mass = R"doc(The mass matrix M (kg).)doc";

inline constexpr const char* Modes_stiffness = R"doc(The stiffness matrix K (N/m).)doc";

inline constexpr const char* Modes_frequency_hz = R"doc(Natural frequencies (Hz).)doc";

inline constexpr const char* Modes_count = R"doc(The number of modes m.)doc";

inline constexpr const char* Modes_dof = R"doc(The number of DOFs n.)doc";

inline constexpr const char* Modes_solver = R"doc(The dense eigensolver that ran.)doc";

inline constexpr const char* Modes_to_physical = R"doc(Physical coordinates x = P y.

Parameters
----------
y : ndarray
    Modal coordinates (m sqrt(kg)), shape (m,) or (m, k).

Returns
-------
ndarray
    Physical coordinates (m).)doc";

inline constexpr const char* solve_modes = R"doc(The modes of a dense model (the Python solve_modes wraps this).

Parameters
----------
M : ndarray or sparse
    Mass matrix (kg).
K : ndarray or sparse
    Stiffness matrix (N/m).
count : int or None
    Number of modes.
max_omega : float or None
    Top of the band (rad/s).
rigid_tolerance : float
    Relative threshold below which a mode is rigid (dimensionless).
solver : str
    The dense eigensolver.
max_frequency_hz : float or None
    Top of the band (Hz).)doc";

inline constexpr const char* to_modal = R"doc(The initial-condition transform of physical coordinates (the paper's P^T M x, or another method).

Parameters
----------
modes : Modes
    The modes.
x : ndarray
    Physical coordinates (m).
method : str
    'mass', 'least_squares' or 'stiffness'.

Returns
-------
ndarray
    Modal coordinates (m sqrt(kg)).)doc";

inline constexpr const char* weighted_distance = R"doc(The W-weighted distance sqrt((a - b)^T W (a - b)).

Parameters
----------
W : ndarray
    Weight matrix.
a : ndarray
    Vector.
b : ndarray
    Vector.

Returns
-------
float
    Distance.)doc";

inline constexpr const char* mass_distance = R"doc(The M-weighted distance between x and P y.

Parameters
----------
modes : Modes
    The modes.
x : ndarray
    Physical coordinates (m).
y : ndarray
    Modal coordinates (m sqrt(kg)).

Returns
-------
float
    Distance (m sqrt(kg)).)doc";

inline constexpr const char* stiffness_distance = R"doc(The K-weighted distance between x and P y.

Parameters
----------
modes : Modes
    The modes.
x : ndarray
    Physical coordinates (m).
y : ndarray
    Modal coordinates (m sqrt(kg)).

Returns
-------
float
    Distance (m sqrt(N/m)).)doc";

inline constexpr const char* modal_free_response = R"doc(Free response of uncoupled damped modal oscillators.

Parameters
----------
omega : ndarray
    Natural angular frequencies (rad/s).
damping : ndarray
    Damping ratios (dimensionless).
y0 : ndarray
    Initial modal displacements.
v0 : ndarray
    Initial modal velocities.
t : ndarray
    Times (s).

Returns
-------
ndarray
    Modal displacements, shape (m, nt).)doc";

inline constexpr const char* modal_forced_response = R"doc(Response of uncoupled damped modal oscillators to a modal force.

Parameters
----------
omega : ndarray
    Natural angular frequencies (rad/s).
damping : ndarray
    Damping ratios (dimensionless).
y0 : ndarray
    Initial modal displacements.
v0 : ndarray
    Initial modal velocities.
t : ndarray
    Times (s).
modal_force : ndarray
    Modal force per time (N/sqrt(kg)).

Returns
-------
ndarray
    Modal displacements, shape (m, nt).)doc";

inline constexpr const char* free_response = R"doc(Physical free response by modal superposition from physical initial conditions.

Parameters
----------
modes : Modes
    The modes.
t : ndarray
    Times (s).
x0 : ndarray
    Initial displacements (m).
v0 : ndarray
    Initial velocities (m/s).
damping : ndarray
    Damping ratios (dimensionless).
method : str
    The transform.
quantity : str
    'displacement', 'velocity' or 'both'.)doc";

inline constexpr const char* forced_response = R"doc(Physical forced response by modal superposition.

Parameters
----------
modes : Modes
    The modes.
t : ndarray
    Times (s).
force : ndarray
    Nodal forces per time (N).
x0 : ndarray
    Initial displacements (m).
v0 : ndarray
    Initial velocities (m/s).
damping : ndarray
    Damping ratios (dimensionless).
method : str
    The transform.
quantity : str
    'displacement', 'velocity' or 'both'.)doc";

inline constexpr const char* SparseSolveReport_sturm_count = R"doc(Eigenvalues below the cut-off by the inertia of K - lambda_c M.)doc";

inline constexpr const char* SparseSolveReport_found = R"doc(Modes returned.)doc";

inline constexpr const char* SparseSolveReport_attempts = R"doc(Lanczos solves.)doc";

inline constexpr const char* SparseSolveReport_ncv = R"doc(Basis size of the last attempt.)doc";

inline constexpr const char* SparseSolveReport_shifts = R"doc(Shifts of the last attempt (rad^2/s^2).)doc";

inline constexpr const char* SparseSolveReport_factorizations = R"doc(Numerical factorisations in all.)doc";

inline constexpr const char* SparseSolveReport_factorization = R"doc(What factored the shift-invert solves.)doc";

inline constexpr const char* SparseSolveReport_max_residual = R"doc(The largest relative residual (dimensionless).)doc";

inline constexpr const char* SparseSolveReport_max_orthogonality_error = R"doc(``max |P^T M P - I|`` (dimensionless).)doc";

inline constexpr const char* SparseSolveReport_log = R"doc(One line per attempt: what was done and why.)doc";

inline constexpr const char* SparseModes_omega = R"doc(Natural angular frequencies (rad/s), ascending.)doc";

inline constexpr const char* SparseModes_shapes = R"doc(Mass-normalised mode shapes P (n, m).)doc";

inline constexpr const char* SparseModes_is_rigid = R"doc(Whether each mode is rigid (bool).)doc";

inline constexpr const char* SparseModes_residuals = R"doc(The relative residual of each mode (dimensionless).)doc";

inline constexpr const char* SparseModes_report = R"doc(What the sparse solver did (SparseSolveReport).)doc";

inline constexpr const char* SparseModes_mass = R"doc(The mass matrix (kg), sparse.)doc";

inline constexpr const char* SparseModes_stiffness = R"doc(The stiffness matrix (N/m), sparse.)doc";

inline constexpr const char* SparseModes_frequency_hz = R"doc(Natural frequencies (Hz).)doc";

inline constexpr const char* SparseModes_receptance = R"doc(Receptance x[dof_out] / F[dof_in] from the band of modes.

Parameters
----------
f_hz : ndarray
    Frequencies (Hz).
dof_out : int
    Response DOF.
dof_in : int
    Force DOF.
damping : ndarray
    Damping ratios (dimensionless).

Returns
-------
ndarray of complex
    Receptance (m/N).)doc";

inline constexpr const char* SparseModes_to_physical = R"doc(Physical coordinates x = P y.

Parameters
----------
y : ndarray
    Modal coordinates (m sqrt(kg)).

Returns
-------
ndarray
    Physical coordinates (m).)doc";

inline constexpr const char* SparseModes_count = R"doc(The number of modes m.)doc";

inline constexpr const char* SparseModes_dof = R"doc(The number of DOFs n.)doc";

inline constexpr const char* solve_band_modes = R"doc(The band of modes of a sparse model by shift-invert block Lanczos with a Sturm check.

Parameters
----------
M : ndarray or sparse
    Mass matrix (kg).
K : ndarray or sparse
    Stiffness matrix (N/m).
count : int or None
    Number of modes.
max_omega : float or None
    Top of the band (rad/s).
ncv : int
    Basis size (0: automatic).
tolerance : float
    Convergence tolerance (dimensionless).
max_iterations : int
    Restarts.
max_attempts : int
    Retries when the count disagrees.
shift : float or None
    Shift (rad^2/s^2).
rigid_tolerance : float
    Rigid-mode threshold (dimensionless).
start_vector : ndarray or None
    Start vector.
slices : int
    Spectrum slices.
factorization : str
    'auto', 'cholmod', 'eigen' or 'dense'.
max_frequency_hz : float or None
    Top of the band (Hz).
sturm_factorization : str
    What counts the eigenvalues.
block_size : int
    Lanczos block size (0: automatic).)doc";

inline constexpr const char* count_eigenvalues_below = R"doc(The number of eigenvalues below lam by the inertia of K - lam M.

Parameters
----------
M : ndarray or sparse
    Mass matrix (kg).
K : ndarray or sparse
    Stiffness matrix (N/m).
lam : float
    Cut-off omega^2 (rad^2/s^2).
sturm_factorization : str
    The factorisation.

Returns
-------
int
    Count.)doc";

inline constexpr const char* sparse_to_modal = R"doc(The initial-condition transform for sparse modes.

Parameters
----------
modes : SparseModes
    The modes.
x : ndarray
    Physical coordinates (m).
method : str
    'mass', 'least_squares' or 'stiffness'.

Returns
-------
ndarray
    Modal coordinates (m sqrt(kg)).)doc";

inline constexpr const char* sparse_mass_distance = R"doc(The M-weighted distance between x and P y.

Parameters
----------
modes : SparseModes
    The modes.
x : ndarray
    Physical coordinates (m).
y : ndarray
    Modal coordinates (m sqrt(kg)).

Returns
-------
float
    Distance (m sqrt(kg)).)doc";

inline constexpr const char* sparse_stiffness_distance = R"doc(The K-weighted distance between x and P y.

Parameters
----------
modes : SparseModes
    The modes.
x : ndarray
    Physical coordinates (m).
y : ndarray
    Modal coordinates (m sqrt(kg)).

Returns
-------
float
    Distance (m sqrt(N/m)).)doc";

inline constexpr const char* BandLimit_max_omega = R"doc(A band up to omega.

Parameters
----------
omega : float
    Top of the band (rad/s).)doc";

inline constexpr const char* BandLimit_max_frequency_hz = R"doc(A band up to f_hz.

Parameters
----------
f_hz : float
    Top of the band (Hz).)doc";

inline constexpr const char* BandLimit_omega = R"doc(The top of the band (rad/s).)doc";

inline constexpr const char* BandLimit_frequency_hz = R"doc(The top of the band (Hz).)doc";

inline constexpr const char* BandLimit_name = R"doc('max_omega' or 'max_frequency_hz': how it was given.)doc";

inline constexpr const char* BandLimit_value = R"doc(The value as given (rad/s or Hz).)doc";

}  // namespace modalcpp_bindings::doc_modal
