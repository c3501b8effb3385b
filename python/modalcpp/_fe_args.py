"""Argument conversion for FE models: sparse matrices and DOF selections by index or
name. Shared by :class:`modalcpp.FeWheel` and :meth:`modalcpp.ModalWheel.from_fe`."""

from __future__ import annotations

import numbers

import numpy as np

from . import _core
from ._arrays import as_float_array, as_scalar
from ._spelling import as_switch
from .fe_io import resolve_dofs
from .sparse_modes import as_csc


def as_sparse(value, name: str):
    """``value`` (scipy.sparse or a dense 2-D array-like) as a square float64 CSC matrix."""
    out = as_csc(value, name)
    if out.shape[0] != out.shape[1]:
        raise ValueError(f"{name}: must be square, got shape {out.shape}")
    return out


def dof_list(value, name: str, dofs: dict | None) -> list[int]:
    """DOF indices from an index, a name in ``dofs``, a sequence of these, or None (none)."""
    if value is None:
        return []
    if isinstance(value, float) or isinstance(value, bool):
        raise TypeError(f"{name}: expected a DOF index, a name, a sequence of these or None, "
                        f"got {type(value).__name__}")
    if not isinstance(value, (str, numbers.Integral, list, tuple)):
        try:
            value = list(value)
        except TypeError:
            raise TypeError(f"{name}: expected a DOF index, a name, a sequence of these or None, "
                            f"got {type(value).__name__}") from None
        value = [int(v) if isinstance(v, numbers.Integral) else v for v in value]
    return [int(i) for i in resolve_dofs(value, dofs, name=name)]


def fe_wheel_impl(M, K, contact_dof, load_dofs, load_weights, band: _core.BandLimit, damping,
                  dofs: dict | None, include_residual: bool = True) -> _core.FeWheel:
    """The compiled FeWheel from Python arguments (see :class:`modalcpp.FeWheel`)."""
    m = as_sparse(M, "M")
    k = as_sparse(K, "K")
    if m.shape != k.shape:
        raise ValueError(f"K: has shape {k.shape} but M has {m.shape}; they must match")
    loads = dof_list(load_dofs, "load_dofs", dofs)
    contact = dof_list(contact_dof, "contact_dof", dofs)
    if len(contact) != 1:
        raise ValueError(f"contact_dof: must select one DOF, got {len(contact)}")
    weights = (np.zeros(0) if load_weights is None
               else as_float_array(load_weights, "load_weights", 1))
    z = np.atleast_1d(as_float_array(damping, "damping", (0, 1)))
    return _core.FeWheel(m, k, contact[0], loads, weights, band, z,
                         as_switch(include_residual, "include_residual"))
