"""Argument conversion shared by the Python layer: array-likes in, float64 arrays out.

Every error names the argument. Semantic checks (symmetry, definiteness, signs,
finiteness) live in the C++ library so that C++ callers get the same words.
"""

from __future__ import annotations

import numbers

import numpy as np


def as_float_array(value, name: str, ndim: int | tuple[int, ...] | None = None) -> np.ndarray:
    """Return ``value`` as a float64 numpy array, or raise TypeError/ValueError naming it."""
    if value is None:
        raise TypeError(f"{name}: expected a real numeric array-like, got None")
    if isinstance(value, (str, bytes)):
        raise TypeError(f"{name}: expected a real numeric array-like, got {type(value).__name__}")
    try:
        arr = np.asarray(value)
    except ValueError:  # a ragged nesting of sequences
        raise ValueError(
            f"{name}: expected a rectangular array (every row of the same length), got a "
            f"ragged {type(value).__name__}") from None
    if arr.dtype == object:
        try:
            arr = arr.astype(np.float64)
        except (TypeError, ValueError):
            raise TypeError(
                f"{name}: expected a real numeric array-like (a list of numbers or a numpy "
                f"array), got {type(value).__name__} that numpy cannot convert to float"
            ) from None
    if np.iscomplexobj(arr):
        raise TypeError(f"{name}: must be real, got a complex array")
    if not (np.issubdtype(arr.dtype, np.number) or arr.dtype == np.bool_):
        raise TypeError(f"{name}: expected a real numeric array-like, got dtype {arr.dtype}")
    arr = np.asarray(arr, dtype=np.float64)
    if arr.ndim and not (arr.flags.c_contiguous or arr.flags.f_contiguous):
        # A strided view (a zero-stride broadcast, a reversed or stepped slice): a compact
        # copy, which the compiled functions take.
        arr = np.ascontiguousarray(arr)
    if ndim is not None:
        allowed = (ndim,) if isinstance(ndim, int) else ndim
        if arr.ndim not in allowed:
            want = " or ".join(f"{d}-D" for d in allowed)
            raise ValueError(f"{name}: must be {want}, got an array of shape {arr.shape}")
    return arr


def error_renamed(err: Exception, names: dict[str, str]) -> Exception:
    """``err`` with its leading argument name replaced by the caller's spelling (e.g. the
    C++ ``contact`` of ``with_residual_flexibility`` as ``residual_flexibility`` of
    ``from_modes``); unchanged if it names none of ``names``."""
    text = str(err)
    for old, new in names.items():
        if text.startswith(old + ":"):
            return type(err)(new + text[len(old):])
    return err


def as_scalar(value, name: str) -> float:
    """A real number (Python or numpy scalar), or TypeError naming the argument."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        if isinstance(value, np.ndarray) and value.ndim == 0 and np.isrealobj(value):
            return float(value)
        raise TypeError(f"{name}: expected a real number, got {type(value).__name__}")
    return float(value)


def as_count(value, name: str) -> int:
    """A whole number, or TypeError naming the argument."""
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise TypeError(f"{name}: expected an integer, got {type(value).__name__}")
    return int(value)


def per_mode(value, count: int, name: str = "damping") -> np.ndarray:
    """A scalar broadcast to ``count`` entries, or a 1-D array of ``count`` entries."""
    arr = as_float_array(value, name, ndim=(0, 1))
    if arr.ndim == 0:
        return np.full(count, float(arr))
    if arr.shape[0] != count:
        raise ValueError(
            f"{name}: has length {arr.shape[0]} but must be a scalar or have length {count} "
            "(one value per mode)"
        )
    return arr


def times(value, name: str = "t") -> np.ndarray:
    """A non-empty 1-D array of times (finiteness is checked in C++)."""
    arr = as_float_array(value, name, ndim=(0, 1))
    arr = np.atleast_1d(arr)
    if arr.size == 0:
        raise ValueError(f"{name}: must be a non-empty 1-D array of times")
    return arr


def _freeze(value):
    """``value`` made read-only in place: an ndarray, or a scipy.sparse matrix's arrays."""
    if isinstance(value, np.ndarray):
        value.flags.writeable = False
    else:
        for name in ("data", "indices", "indptr"):
            arr = getattr(value, name, None)
            if isinstance(arr, np.ndarray):
                arr.flags.writeable = False
    return value


class ArrayView:
    """A read-only array property of a wrapper around a compiled object (``self._impl``):
    the compiled attribute of the same name, which the bindings return as a read-only
    view of the C++ data (``reference_internal``: the view keeps the object alive, as
    ``ImpactResult``'s arrays do), made once per wrapper and kept in its ``_views`` dict.
    Every access returns the same array (``m.omega is m.omega``) and nothing is copied;
    ``np.array(m.omega)`` is a writable copy. An attribute computed on access (e.g.
    ``frequency_hz``) or converted (a scipy.sparse matrix) is made once and frozen."""

    def __init__(self, doc: str | None = None) -> None:
        self.__doc__ = doc

    def __set_name__(self, owner, name: str) -> None:
        self.name = name

    def __get__(self, obj, owner=None):
        if obj is None:
            return self
        views = obj._views
        try:
            return views[self.name]
        except KeyError:
            return views.setdefault(self.name, _freeze(getattr(obj._impl, self.name)))
