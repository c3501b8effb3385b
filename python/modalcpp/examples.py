"""Small systems from the paper (and for tests), as (M, K) numpy arrays."""

from __future__ import annotations

import numpy as np

from . import _core
from ._arrays import as_float_array, as_scalar


def three_dof() -> tuple[np.ndarray, np.ndarray]:
    """The paper's Example 1: m1 = m3 = 1 kg, m2 = 2 kg, k1 = k4 = 1 N/m, k2 = k3 = 2 N/m.

    A chain fixed at both ends; natural frequencies 0.66, 1.73 and 2.14 rad/s.
    Returns (M, K), each (3, 3), in kg and N/m.

    Returns
    -------
    M, K : ndarray, shape (3, 3)
        Mass (kg) and stiffness (N/m) matrices.

    Examples
    --------
    >>> M, K = mc.examples.three_dof()
    >>> np.sqrt(np.sort(np.linalg.eigvals(np.linalg.solve(M, K)))).round(2).tolist()  # rad/s
    [0.66, 1.73, 2.14]
    """
    return _core.examples.three_dof()


def spring_chain(masses, springs) -> tuple[np.ndarray, np.ndarray]:
    """A chain of masses (kg) and springs (N/m): ``springs[0]`` ties mass 0 to the left
    wall, ``springs[i]`` joins masses i-1 and i, and an (n+1)-th spring ties the last mass
    to the right wall (n springs: right end free). Returns (M, K).

    Parameters
    ----------
    masses : (n,) array_like
        Masses (kg).
    springs : (n,) or (n + 1,) array_like
        Spring stiffnesses (N/m).

    Returns
    -------
    M, K : ndarray, shape (n, n)
        Mass (kg) and stiffness (N/m) matrices.

    Examples
    --------
    >>> M, K = mc.examples.spring_chain([1.0, 1.0], [100.0, 100.0])
    >>> K.tolist()
    [[200.0, -100.0], [-100.0, 100.0]]
    """
    return _core.examples.spring_chain(as_float_array(masses, "masses", 1),
                                       as_float_array(springs, "springs", 1))


def free_free_pair(m1: float = 1.0, m2: float = 2.0, k: float = 3.0) -> tuple[np.ndarray, np.ndarray]:
    """Two masses (kg) joined by one spring (N/m), free-free: one rigid-body mode.

    Parameters
    ----------
    m1, m2 : float
        Masses (kg).
    k : float
        Spring stiffness (N/m).

    Returns
    -------
    M, K : ndarray, shape (2, 2)
        Mass (kg) and stiffness (N/m) matrices.

    Examples
    --------
    >>> mc.examples.free_free_pair()[1].tolist()
    [[3.0, -3.0], [-3.0, 3.0]]
    """
    return _core.examples.free_free_pair(as_scalar(m1, "m1"), as_scalar(m2, "m2"), as_scalar(k, "k"))


EXAMPLE1_V0 = np.array([1.0, 1.0, 0.0])
"""Initial velocities (m/s) of the paper's Examples 1 and 2 (X0 = 0)."""
