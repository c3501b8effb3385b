"""The paper's worked examples, as data (figures are drawn by :mod:`modalcpp.figures`)."""

from __future__ import annotations

import numpy as np

from . import examples
from .modes import solve_modes


def _rms(a: np.ndarray, axis: int = -1) -> np.ndarray:
    return np.sqrt(np.mean(np.square(a), axis=axis))


def three_dof_study(damping: float = 0.0, kept_modes: int = 1, t_end: float = 50.0,
                    samples: int = 2001) -> dict:
    """Examples 1 (damping 0) and 2 (damping 0.1): the 3-dof chain with X0 = 0 and
    Xdot0 = [1, 1, 0] m/s, exact (all modes) against ``kept_modes`` modes with the
    initial velocity transformed by Eq. 12 (``P^T M Xdot0``).

    Returns a dict with ``t`` (s), ``exact`` and ``approx`` (3, nt) displacements (m),
    ``omega`` (rad/s), ``rms_error`` (per mass, whole span), ``rms_error_first_cycle``
    and ``rms_error_last_cycle`` (per mass, over the first and last period of mode 1),
    ``period`` (s) and the full ``modes``.

    Parameters
    ----------
    damping : float
        Modal damping ratio (dimensionless): 0 (Example 1) or 0.1 (Example 2).
    kept_modes : int
        Modes kept in the approximation.
    t_end : float
        End time (s).
    samples : int
        Output samples.

    Returns
    -------
    dict

    Examples
    --------
    >>> study = mc.paper.three_dof_study(kept_modes=3, t_end=10.0, samples=101)
    >>> bool(study["rms_error"].max() < 1e-12)
    True
    """
    M, K = examples.three_dof()
    v0 = examples.EXAMPLE1_V0
    modes = solve_modes(M, K)
    t = np.linspace(0.0, t_end, samples)
    exact = modes.free_response(t, v0=v0, damping=damping)
    approx = solve_modes(M, K, count=kept_modes).free_response(t, v0=v0, damping=damping)
    err = approx - exact
    period = 2 * np.pi / modes.omega[0]
    first = t <= period
    last = t >= t_end - period
    return {
        "t": t,
        "exact": exact,
        "approx": approx,
        "omega": modes.omega,
        "damping": damping,
        "kept_modes": kept_modes,
        "period": period,
        "rms_error": _rms(err),
        "rms_error_first_cycle": _rms(err[:, first]),
        "rms_error_last_cycle": _rms(err[:, last]),
        "max_abs_error": np.abs(err).max(axis=1),
        "modes": modes,
    }
