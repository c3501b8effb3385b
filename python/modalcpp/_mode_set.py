"""What the dense :class:`~modalcpp.Modes` and the sparse :class:`~modalcpp.SparseModes`
share: the modal data and the physical -> modal transforms of the paper."""

from __future__ import annotations

from typing import Literal

import numpy as np

from ._arrays import ArrayView, as_float_array

Method = Literal["mass", "least_squares", "stiffness"]


class ModeSet:
    """Base of the mode-set wrappers (not used directly). Subclasses name the compiled
    transform and distance functions for their kind of matrices."""

    __slots__ = ("_impl", "_views")
    _to_modal = staticmethod(lambda impl, x, method: None)
    _mass_distance = staticmethod(lambda impl, x, y: None)
    _stiffness_distance = staticmethod(lambda impl, x, y: None)

    def __init__(self, impl) -> None:
        self._impl = impl
        self._views: dict = {}

    def __reduce__(self):
        # The compiled mode set pickles with every array (py::pickle in the bindings).
        return (type(self), (self._impl,))

    # Read-only views of the C++ arrays, the same object on every access (no copy).
    omega = ArrayView("(m,) rad/s, ascending; rigid-body modes exactly 0")
    frequency_hz = ArrayView("(m,) Hz, omega / (2 pi)")
    shapes = ArrayView("(n, m) the mode-shape matrix P, P^T M P = I")
    is_rigid = ArrayView("(m,) bool, True for rigid-body modes")

    @property
    def count(self) -> int:
        """Number of modes kept (m)."""
        return self._impl.count

    @property
    def dof(self) -> int:
        """Number of physical degrees of freedom (n)."""
        return self._impl.dof

    def __len__(self) -> int:
        return self.count

    def __repr__(self) -> str:
        om = self.omega
        return (f"{type(self).__name__}(dof={self.dof}, count={self.count}, "
                f"rigid={int(self.is_rigid.sum())}, "
                f"omega=[{', '.join(f'{w:.4g}' for w in om[:6])}{', ...' if om.size > 6 else ''}] rad/s)")

    def to_physical(self, y) -> np.ndarray:
        """Modal coordinates y, shape (m,) or (m, k), to physical ``P y``.

        Parameters
        ----------
        y : (m,) or (m, k) array-like
            Modal coordinates (m sqrt(kg)).

        Returns
        -------
        (n,) or (n, k) ndarray
            Physical coordinates (m).
        """
        arr = as_float_array(y, "y", ndim=(1, 2))
        out = self._impl.to_physical(arr.reshape(arr.shape[0], -1))
        return out[:, 0] if arr.ndim == 1 else out

    def to_modal(self, x, method: Method = "mass") -> np.ndarray:
        """Physical displacements or velocities x, shape (n,) or (n, k), to modal (m,) or (m, k).

        ``method="mass"`` (default) is the paper's ``P^T M x`` (Eq. 12 and 25): with a
        truncated mode set it minimises the M-weighted velocity distance (Eq. 10) and the
        K-weighted displacement distance (Eq. 19). ``"least_squares"`` is the unweighted
        ``(P^T P)^-1 P^T x``; ``"stiffness"`` is ``[omega^2]^-1 P^T K x`` (Eq. 21) and
        refuses rigid-body modes.

        Parameters
        ----------
        x : (n,) or (n, k) array-like
            Physical displacements (m) or velocities (m/s).
        method : {"mass", "least_squares", "stiffness"}
            The transform.

        Returns
        -------
        (m,) or (m, k) ndarray
            Modal coordinates (m sqrt(kg), or per s for velocities).

        Examples
        --------
        >>> modes = mc.solve_modes(*mc.examples.three_dof())
        >>> x = np.array([1.0, 0.0, 0.0])
        >>> bool(np.allclose(modes.to_physical(modes.to_modal(x)), x))
        True
        """
        arr = as_float_array(x, "x", ndim=(1, 2))
        out = type(self)._to_modal(self._impl, arr.reshape(arr.shape[0], -1), method)
        return out[:, 0] if arr.ndim == 1 else out

    def mass_distance(self, x, y) -> float:
        """``(x - P y)^T M (x - P y)`` (Eq. 10).

        Parameters
        ----------
        x : (n,) array-like
            Physical coordinates (m or m/s).
        y : (m,) array-like
            Modal coordinates (m sqrt(kg)).

        Returns
        -------
        float
            kg m^2 (or per s^2 for velocities).
        """
        return type(self)._mass_distance(self._impl, as_float_array(x, "x", 1),
                                         as_float_array(y, "y", 1))

    def stiffness_distance(self, x, y) -> float:
        """``(x - P y)^T K (x - P y)`` (Eq. 19).

        Parameters
        ----------
        x : (n,) array-like
            Physical displacements (m).
        y : (m,) array-like
            Modal coordinates (m sqrt(kg)).

        Returns
        -------
        float
            N m (twice the strain energy of the difference).
        """
        return type(self)._stiffness_distance(self._impl, as_float_array(x, "x", 1),
                                              as_float_array(y, "y", 1))
