"""A band of modes of a large sparse model (scipy.sparse M and K), by shift-invert Lanczos
with a Sturm-count check (C++: Spectra on an LDL^T factorisation of K - sigma M).

scipy is needed only here (to pass sparse matrices); the package imports without it.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from . import _core
from ._arrays import ArrayView, as_count, as_float_array, as_scalar, error_renamed, per_mode
from ._mode_set import Method, ModeSet
from ._spelling import one_of



def _scipy_sparse():
    try:
        import scipy.sparse as sp
    except ImportError:  # pragma: no cover - depends on the environment
        raise ImportError(
            "sparse matrices and Matrix Market files need scipy (pip install scipy); dense "
            "numpy arrays work without it (solve_modes(M, K, ..., sparse=False))"
        ) from None
    return sp


def is_sparse(value) -> bool:
    """True for scipy.sparse matrices and arrays (tested without importing scipy)."""
    return type(value).__module__.startswith("scipy.sparse")


def as_csc(value, name: str):
    """``value`` (scipy.sparse or a 2-D array-like) as a float64 csc_matrix with sorted,
    summed indices (what the C++ side maps), or TypeError/ValueError naming it."""
    sp = _scipy_sparse()
    if is_sparse(value):
        if np.issubdtype(value.dtype, np.complexfloating):
            raise TypeError(f"{name}: must be real, got a complex sparse matrix")
        if value.ndim != 2:
            raise ValueError(f"{name}: must be 2-D, got shape {value.shape}")
        out = sp.csc_matrix(value, dtype=np.float64, copy=True)
    else:
        out = sp.csc_matrix(as_float_array(value, name, ndim=2))
    out.sum_duplicates()
    out.sort_indices()
    return out


@dataclasses.dataclass(frozen=True)
class SolveReport:
    """What the sparse solver did.

    sturm_count: eigenvalues below the cut-off by the inertia of ``K - lambda_c M``;
    found: modes returned; attempts: Lanczos solves (retries when the count disagreed);
    ncv: basis size of the last attempt; shifts: its shifts (rad^2/s^2);
    factorizations: numerical factorisations in all; factorization: what factored the
    shift-invert solves ("cholmod supernodal LL^T", "eigen simplicial LDL^T", both joined by
    " + " when a shift was not below the spectrum, "dense", or "" when no solve was needed;
    Sturm counts always use Eigen's LDL^T); max_residual: the largest relative
    residual ``||K p - w^2 M p|| / (||K p|| + w^2 ||M p||)``; max_orthogonality_error:
    ``max |P^T M P - I|``; log: one line per attempt saying what was done and why.
    """

    sturm_count: int
    found: int
    attempts: int
    ncv: int
    shifts: tuple[float, ...]
    factorizations: int
    factorization: str
    max_residual: float
    max_orthogonality_error: float
    log: str

    @classmethod
    def _from_core(cls, r) -> "SolveReport":
        return cls(int(r.sturm_count), int(r.found), int(r.attempts), int(r.ncv),
                   tuple(float(s) for s in r.shifts), int(r.factorizations),
                   str(r.factorization), float(r.max_residual), float(r.max_orthogonality_error), str(r.log))

    def as_dict(self) -> dict:
        """The report as a dict of plain Python values (``shifts`` a list, rad^2/s^2).

        Returns
        -------
        dict
        """
        d = dataclasses.asdict(self)
        d["shifts"] = list(self.shifts)
        return d


class SparseModes(ModeSet):
    """Mass-normalised band of modes of a sparse model (from ``solve_modes`` with sparse input).

    Attributes
    ----------
    omega : (m,) ndarray
        rad/s ascending; rigid-body modes exactly 0.
    frequency_hz : (m,) ndarray
    shapes : (n, m) ndarray
        P with ``P.T @ M @ P = I``; each column's largest-magnitude entry is positive.
    is_rigid : (m,) bool ndarray
    residuals : (m,) ndarray
        Relative residual of each mode (for rigid modes scaled by ``max K_ii / M_ii``).
    report : SolveReport
    mass, stiffness : scipy.sparse.csc_matrix (n, n)
    """

    __slots__ = ()
    _to_modal = staticmethod(_core.sparse_to_modal)
    _mass_distance = staticmethod(_core.sparse_mass_distance)
    _stiffness_distance = staticmethod(_core.sparse_stiffness_distance)

    residuals = ArrayView("(m,) relative residual of each mode")
    mass = ArrayView("(n, n) kg, scipy.sparse.csc_matrix (a read-only copy, made once)")
    stiffness = ArrayView("(n, n) N/m, scipy.sparse.csc_matrix (a read-only copy, made once)")

    @property
    def report(self) -> SolveReport:
        """What the sparse solver did (a :class:`SolveReport`)."""
        return SolveReport._from_core(self._impl.report)

    def receptance(self, f_hz, dof_out: int, dof_in: int, damping=0.0) -> np.ndarray:
        """Receptance ``x[dof_out] / F[dof_in]`` (m/N, complex) at frequencies ``f_hz``
        (Hz, > 0) from the band of modes with modal damping ratio(s) ``damping`` (-):
        ``sum_k p_ok p_ik / (w_k^2 - w^2 + 2 i zeta_k w_k w)`` (rigid modes ``-1/w^2``).
        Modes above the band are missing: the result is valid well below the cut-off.
        Argument order (0.2.0): frequency first, then the response and force DOFs.

        Parameters
        ----------
        f_hz : float or array_like
            Frequencies (Hz), > 0.
        dof_out : int
            Response DOF.
        dof_in : int
            Force DOF.
        damping : float or array_like
            Modal damping ratio(s) (dimensionless).

        Returns
        -------
        ndarray of complex
            Receptance (m/N), one per frequency.
        """
        f = np.atleast_1d(as_float_array(f_hz, "f_hz", ndim=(0, 1)))
        zeta = np.atleast_1d(as_float_array(damping, "damping", ndim=(0, 1)))
        return self._impl.receptance(f, self._dof(dof_out, "dof_out"),
                                     self._dof(dof_in, "dof_in"), zeta)

    def _dof(self, value, name: str) -> int:
        i = as_count(value, name)
        if not 0 <= i < self.dof:
            raise ValueError(f"{name}: DOF index {i} outside 0..{self.dof - 1}")
        return i


def solve_sparse_modes(M, K, count: int | None = None, max_omega: float | None = None,
                       rigid_tolerance: float = 1e-10, *, max_frequency_hz: float | None = None,
                       ncv: int = 0, tolerance: float = 1e-12, max_iterations: int = 1000,
                       max_attempts: int = 4, shift: float | None = None,
                       start_vector=None, slices: int = 0,
                       factorization: str = "auto", sturm_factorization: str = "auto",
                       block_size: int = 0) -> SparseModes:
    """Band of modes of sparse (scipy.sparse) M (kg, positive definite) and K (N/m,
    semi-definite).

    Exactly one of ``count`` (the lowest modes), ``max_omega`` (rad/s, all modes up to it)
    and ``max_frequency_hz`` (Hz, the same band limit in Hz) is required. The other options tune the Lanczos solve: ``ncv`` basis size (0:
    automatic), ``tolerance``, ``max_iterations`` restarts, ``max_attempts`` solves before
    giving up while the Sturm count disagrees, ``shift`` (rad^2/s^2; default a small
    negative value below the band), ``start_vector`` (n,), ``slices`` (spectrum slicing).
    ``factorization`` picks what factors ``K - sigma M`` for the solves: ``"auto"`` (CHOLMOD's
    supernodal LL^T when this build has it, ``build_info()["cholmod"]``, and the shift lies
    below the spectrum; else Eigen's SimplicialLDLT), ``"cholmod"`` (the same, ValueError
    without CHOLMOD) or ``"simplicial"`` (Eigen's SimplicialLDLT throughout, the reference);
    ``report.factorization`` says what ran. ``sturm_factorization`` picks what counts the
    eigenvalues below the cut-off (the inertia of ``K - lambda M``): ``"auto"`` (MUMPS's
    multifrontal LDL^T when this build has it, ``build_info()["mumps"]``, unless
    ``factorization="simplicial"``; else Eigen's SimplicialLDLT), ``"mumps"`` (ValueError
    without MUMPS) or ``"simplicial"``; the log says what counted. ``block_size``: vectors
    per Lanczos step (0: automatic).

    Parameters
    ----------
    M, K : scipy.sparse matrix, shape (n, n)
        Mass (kg) and stiffness (N/m) matrices.
    count : int, optional
        The lowest ``count`` modes.
    max_omega : float, optional
        All modes up to it (rad/s).
    rigid_tolerance : float
        Relative threshold below which a mode is rigid (dimensionless).
    max_frequency_hz : float, optional
        All modes up to it (Hz).

    Returns
    -------
    SparseModes

    Raises
    ------
    TypeError
        Unless exactly one of ``count``, ``max_omega``, ``max_frequency_hz`` is given.
    """
    for name, value in (("factorization", factorization),
                        ("sturm_factorization", sturm_factorization)):
        if not isinstance(value, str):
            raise TypeError(f"{name}: must be a string, \"auto\", \"cholmod\" (factorization), "
                            f"\"mumps\" (sturm_factorization) or \"simplicial\", got "
                            f"{type(value).__name__}")
    Ms, Ks = as_csc(M, "M"), as_csc(K, "K")
    c = None if count is None else as_count(count, "count")
    if max_frequency_hz is not None and max_omega is not None:
        one_of("max_omega", max_omega, "max_frequency_hz", max_frequency_hz)  # raises
    w = None if max_omega is None else as_scalar(max_omega, "max_omega")
    f = None if max_frequency_hz is None else as_scalar(max_frequency_hz, "max_frequency_hz")
    sv = None if start_vector is None else as_float_array(start_vector, "start_vector", 1)
    impl = _core.solve_band_modes(
        Ms, Ks, c, w, as_count(ncv, "ncv"), as_scalar(tolerance, "tolerance"),
        as_count(max_iterations, "max_iterations"), as_count(max_attempts, "max_attempts"),
        None if shift is None else as_scalar(shift, "shift"),
        as_scalar(rigid_tolerance, "rigid_tolerance"), sv, as_count(slices, "slices"),
        factorization, f, sturm_factorization, as_count(block_size, "block_size"))
    return SparseModes(impl)


def count_eigenvalues_below(M, K, lam: float, sturm_factorization: str = "auto") -> int:
    """Number of eigenvalues ``omega^2`` of ``K phi = omega^2 M phi`` below ``lam`` (rad^2/s^2),
    from the inertia of ``K - lam M`` (Sturm sequence), by MUMPS's or Eigen's LDL^T as
    ``sturm_factorization`` says (``"auto"``: MUMPS when built with it, ``"mumps"``,
    ``"simplicial"``)."""
    if not isinstance(sturm_factorization, str):
        raise TypeError("sturm_factorization: must be a string, \"auto\", \"mumps\" or "
                        f"\"simplicial\", got {type(sturm_factorization).__name__}")
    try:
        return int(_core.count_eigenvalues_below(as_csc(M, "M"), as_csc(K, "K"),
                                                 as_scalar(lam, "lam"), sturm_factorization))
    except ValueError as err:  # the C++ parameter is lambda
        raise error_renamed(err, {"lambda": "lam"}) from None
