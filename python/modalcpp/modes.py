"""Normal modes, initial-condition transforms and closed-form responses."""

from __future__ import annotations

from typing import Literal

import numpy as np

from . import _core
from ._arrays import ArrayView, as_count, as_float_array, as_scalar, per_mode, times
from ._mode_set import Method, ModeSet
from ._spelling import one_of
from .sparse_modes import is_sparse, solve_sparse_modes

Quantity = Literal["displacement", "velocity"]


def _check_quantity(quantity: str) -> None:
    if quantity not in ("displacement", "velocity"):
        raise ValueError(f"quantity: must be 'displacement' or 'velocity', got {quantity!r}")


class Modes(ModeSet):
    """Mass-normalised modes of ``K phi = omega^2 M phi`` (from :func:`solve_modes`).

    Attributes
    ----------
    omega : (m,) ndarray
        Natural frequencies in rad/s, ascending; rigid-body modes have exactly 0.
    shapes : (n, m) ndarray
        The mode-shape matrix P with ``P.T @ M @ P = I``; each column's
        largest-magnitude component is positive.
    is_rigid : (m,) bool ndarray
        True for rigid-body modes.
    frequency_hz : (m,) ndarray
        ``omega / (2 pi)`` in Hz.
    mass, stiffness : (n, n) ndarray
        The (symmetrised) matrices the modes were solved from.
    """

    __slots__ = ()
    _to_modal = staticmethod(_core.to_modal)
    _mass_distance = staticmethod(_core.mass_distance)
    _stiffness_distance = staticmethod(_core.stiffness_distance)

    mass = ArrayView("(n, n) kg, the (symmetrised) mass matrix the modes were solved from")
    stiffness = ArrayView("(n, n) N/m, the (symmetrised) stiffness matrix")

    @property
    def solver(self) -> str:
        """What computed the modes: "lapack dsygvd", "lapack dstebz+dstein", "lapack dpotrf
        + lanczos" or "eigen" (see :func:`solve_modes`'s ``solver``)."""
        return self._impl.solver

    # ------------------------------------------------------------- responses
    def _initial(self, x0, v0) -> tuple[np.ndarray, np.ndarray]:
        zero = np.zeros(self.dof)
        x0a = zero if x0 is None else as_float_array(x0, "x0", 1)
        v0a = zero if v0 is None else as_float_array(v0, "v0", 1)
        return x0a, v0a

    def free_response(
        self,
        t,
        x0=None,
        v0=None,
        damping=0.0,
        method: Method = "mass",
        quantity: Quantity = "displacement",
    ) -> np.ndarray:
        """Free vibration from physical initial conditions, by modal superposition.

        Parameters
        ----------
        t : (nt,) array-like
            Times (s), any finite values; t = 0 is the initial instant.
        x0, v0 : (n,) array-like, optional
            Initial displacements (m) and velocities (m/s); zero when omitted.
        damping : float or (m,) array-like
            Modal damping ratio(s) (-), one for all modes or one per kept mode.
        method : {"mass", "least_squares", "stiffness"}
            The initial-condition transform (see :meth:`to_modal`).
        quantity : {"displacement", "velocity"}

        Returns
        -------
        (n, nt) ndarray of displacements (m) or velocities (m/s).
        """
        _check_quantity(quantity)
        x0a, v0a = self._initial(x0, v0)
        zeta = per_mode(damping, self.count)
        disp, vel = _core.free_response(self._impl, times(t), x0a, v0a, zeta, method, quantity)
        return disp if quantity == "displacement" else vel

    def forced_response(
        self,
        t,
        force,
        x0=None,
        v0=None,
        damping=0.0,
        method: Method = "mass",
        quantity: Quantity = "displacement",
    ) -> np.ndarray:
        """Response to a physical force history plus initial conditions.

        ``force`` (n, nt) in N is sampled at the strictly increasing times ``t`` (s) and
        taken as piecewise linear between samples; each mode is integrated exactly by
        its state-transition recurrence. Returns (n, nt) displacements or velocities.

        Parameters
        ----------
        t : (nt,) array-like
            Strictly increasing times (s).
        force : (n, nt) array-like
            Nodal forces (N) at the times ``t``.
        x0, v0 : (n,) array-like, optional
            Initial displacements (m) and velocities (m/s); zero when omitted.
        damping : float or (m,) array-like
            Modal damping ratio(s) (dimensionless).
        method : {"mass", "least_squares", "stiffness"}
            The initial-condition transform.
        quantity : {"displacement", "velocity"}
            What to return.

        Returns
        -------
        (n, nt) ndarray of displacements (m) or velocities (m/s).

        Examples
        --------
        >>> modes = mc.solve_modes(*mc.examples.spring_chain([1.0, 1.0], [100.0, 100.0]))
        >>> t = np.linspace(0.0, 1.0, 11)
        >>> modes.forced_response(t, np.ones((2, 11))).shape
        (2, 11)
        """
        _check_quantity(quantity)
        x0a, v0a = self._initial(x0, v0)
        zeta = per_mode(damping, self.count)
        f = as_float_array(force, "force", ndim=2)
        disp, vel = _core.forced_response(self._impl, times(t), f, x0a, v0a, zeta, method,
                                          quantity)
        return disp if quantity == "displacement" else vel


def solve_modes(M, K, count: int | None = None, max_omega: float | None = None,
                rigid_tolerance: float = 1e-10, *, sparse: bool | None = None,
                max_frequency_hz: float | None = None, solver: str = "auto",
                **sparse_options):
    """Solve ``K phi = omega^2 M phi`` for symmetric M (positive definite) and K.

    Dense array-likes give all modes (or a truncation) as :class:`Modes`. scipy.sparse
    matrices (or ``sparse=True``) give a band as
    :class:`~modalcpp.sparse_modes.SparseModes`, by shift-invert Lanczos with a Sturm
    count so that no mode of the band is missed; exactly one of ``count``, ``max_omega``
    and ``max_frequency_hz`` is then required, and ``sparse_options`` (``ncv``,
    ``tolerance``, ``max_iterations``, ``max_attempts``, ``shift``, ``start_vector``,
    ``slices``, ``factorization``) tune the solve (see ``solve_sparse_modes``).
    ``sparse=False`` solves sparse input densely. ``max_omega`` (rad/s) and
    ``max_frequency_hz`` (Hz) are the same band limit in two units: give at most one
    (TypeError naming both otherwise).

    Parameters
    ----------
    M, K : (n, n) array-like
        Mass (kg) and stiffness (N/m) matrices; symmetric to 1e-10 relative.
    count : int, optional
        Keep the lowest ``count`` modes (1..n).
    max_omega : float, optional
        Keep the modes with ``omega <= max_omega`` (rad/s).
    max_frequency_hz : float, optional
        Keep the modes with ``omega <= 2 pi max_frequency_hz`` (Hz).
    rigid_tolerance : float
        A mode is rigid when ``|omega^2| <= rigid_tolerance * max|omega^2|``.
    solver : {"auto", "lapack", "eigen", "lanczos"}
        The dense eigensolver (dense input only). ``"lapack"``: dsygvd, or for a band the
        dsygvx steps (tridiagonal reduction, bisection, inverse iteration). ``"lanczos"``
        (``count`` only): shift-invert Lanczos on a Cholesky factor of ``K - sigma M``
        with a Sturm count proving the band complete; the lapack path runs where it cannot
        prove it or ``count > n / 4``. ``"eigen"``: Eigen, all modes. ``"auto"``: LAPACK
        when built with it, lanczos for ``count <= n / 20`` at ``n >= 300``. The result's
        ``solver`` names what ran.

    Returns
    -------
    Modes or SparseModes
    """
    if max_frequency_hz is not None and max_omega is not None:
        one_of("max_omega", max_omega, "max_frequency_hz", max_frequency_hz)  # raises
    use_sparse = sparse if sparse is not None else (is_sparse(M) or is_sparse(K))
    if solver != "auto" and use_sparse:
        raise TypeError("solve_modes: solver applies to dense input only (sparse input uses "
                        "factorization=...)")
    if use_sparse:
        return solve_sparse_modes(M, K, count, max_omega, rigid_tolerance,
                                  max_frequency_hz=max_frequency_hz, **sparse_options)
    if sparse_options:
        raise TypeError(f"solve_modes: {', '.join(sorted(sparse_options))} apply to sparse "
                        "input only (pass scipy.sparse matrices or sparse=True)")
    if is_sparse(M):
        M = M.toarray()
    if is_sparse(K):
        K = K.toarray()
    Ma = _column_major(as_float_array(M, "M", ndim=2))
    Ka = _column_major(as_float_array(K, "K", ndim=2))
    c = None if count is None else as_count(count, "count")
    w = None if max_omega is None else as_scalar(max_omega, "max_omega")
    f = None if max_frequency_hz is None else as_scalar(max_frequency_hz, "max_frequency_hz")
    return Modes(_core.solve_modes(Ma, Ka, c, w, as_scalar(rigid_tolerance, "rigid_tolerance"),
                                   solver, f))


def _column_major(a: np.ndarray) -> np.ndarray:
    """A square row-major array as its transpose, a column-major view (no copy on the way in).

    solve_modes only accepts symmetric matrices and symmetrises them, ``(A + A^T) / 2``,
    which is the same, bit for bit, for ``A^T``; non-square arrays keep their shape for the
    error message.
    """
    if a.ndim == 2 and a.shape[0] == a.shape[1] and a.flags.c_contiguous and not a.flags.f_contiguous:
        return a.T
    return a


def weighted_distance(W, a, b) -> float:
    """``(a - b)^T W (a - b)``: the W-weighted squared distance (Eq. 10 with W = M, Eq. 19 with K).

    Parameters
    ----------
    W : (n, n) array-like
        Weight matrix (M in kg or K in N/m).
    a, b : (n,) array-like
        Vectors (m or m/s).

    Returns
    -------
    float

    Examples
    --------
    >>> mc.weighted_distance(np.eye(2), [1.0, 0.0], [0.0, 0.0])
    1.0
    """
    return _core.weighted_distance(
        as_float_array(W, "W", 2), as_float_array(a, "a", 1), as_float_array(b, "b", 1)
    )


def modal_free_response(omega, damping, y0, v0, t) -> tuple[np.ndarray, np.ndarray]:
    """Closed-form free response of decoupled modes.

    Parameters
    ----------
    omega : (m,) array-like
        Natural angular frequencies (rad/s).
    damping : float or (m,) array-like
        Damping ratios (dimensionless).
    y0, v0 : (m,) array-like
        Initial modal displacements (m sqrt(kg)) and velocities (m sqrt(kg)/s).
    t : (nt,) array-like
        Times (s).

    Returns
    -------
    y, ydot : (m, nt) ndarray

    Examples
    --------
    >>> y, ydot = mc.modal_free_response([2 * np.pi], 0.0, [1.0], [0.0], [0.0, 0.5])
    >>> y.round(12).tolist()
    [[1.0, -1.0]]
    """
    om = as_float_array(omega, "omega", 1)
    return _core.modal_free_response(
        om, per_mode(damping, om.size), as_float_array(y0, "y0", 1),
        as_float_array(v0, "v0", 1), times(t),
    )


def modal_forced_response(omega, damping, y0, v0, t, modal_force) -> tuple[np.ndarray, np.ndarray]:
    """Exact response of decoupled modes to a piecewise-linear modal force.

    Parameters
    ----------
    omega : (m,) array-like
        Natural angular frequencies (rad/s).
    damping : float or (m,) array-like
        Damping ratios (dimensionless).
    y0, v0 : (m,) array-like
        Initial modal displacements (m sqrt(kg)) and velocities (m sqrt(kg)/s).
    t : (nt,) array-like
        Strictly increasing times (s).
    modal_force : (m, nt) array-like
        Modal forces (N/sqrt(kg)) at the times ``t``.

    Returns
    -------
    y, ydot : (m, nt) ndarray

    Examples
    --------
    >>> y, _ = mc.modal_forced_response([1.0], 0.0, [0.0], [0.0], [0.0, 1.0], [[1.0, 1.0]])
    >>> round(float(y[0, 1]), 6)  # 1 - cos(1)
    0.459698
    """
    om = as_float_array(omega, "omega", 1)
    return _core.modal_forced_response(
        om, per_mode(damping, om.size), as_float_array(y0, "y0", 1),
        as_float_array(v0, "v0", 1), times(t), as_float_array(modal_force, "modal_force", 2),
    )
