"""The spelling rules of docs/conventions.md, shared by every public function: renamed
keywords refused with a TypeError naming the new one, and quantities accepted in either
of two spellings (``omega`` / ``frequencies_hz``, ``max_omega`` / ``max_frequency_hz``)
given exactly once."""

from __future__ import annotations

import functools

import numpy as np

from . import _core
from ._arrays import as_scalar


def renamed(**old_to_new: str):
    """Decorator: calling with an old keyword raises ``TypeError("<old>: renamed to
    <new>")``. ``new`` is the new name, optionally followed by a short explanation.
    The wrapped function keeps its signature (``inspect.signature`` follows it) and lists
    the old names in ``__renamed__`` (for ``tests/test_api_convention.py``)."""

    def wrap(fn):
        @functools.wraps(fn)
        def checked(*args, **kwargs):
            for old in kwargs.keys() & old_to_new.keys():
                raise TypeError(f"{old}: renamed to {old_to_new[old]}")
            return fn(*args, **kwargs)

        checked.__renamed__ = {**getattr(fn, "__renamed__", {}), **old_to_new}
        return checked

    return wrap


def one_of(first: str, a, second: str, b, default=None):
    """The one of two spellings of a quantity that was given, as ``(name, value)``.

    Both given: ``TypeError`` naming both. Neither: ``(second, default)`` when a default
    is given (``default`` is in the second spelling's unit), else ``TypeError`` naming
    both."""
    if a is not None and b is not None:
        raise TypeError(f"{first}: give either {first} or {second}, not both")
    if a is not None:
        return first, a
    if b is not None:
        return second, b
    if default is not None:
        return second, default
    raise TypeError(f"{first}: give one of {first} and {second}")


def required(name: str, value):
    """``value``, or ``TypeError`` saying that ``name`` is required (for parameters that
    must follow an optional spelling pair in a signature)."""
    if value is None:
        raise TypeError(f"{name}: required, got None")
    return value


def band_limit(max_frequency_hz, max_omega, default_hz: float = 5000.0) -> _core.BandLimit:
    """The band's upper limit from the two spellings (at most one; neither: ``default_hz``
    Hz), as the compiled BandLimit (it checks the value and names the spelling).

    Parameters
    ----------
    max_frequency_hz : float or None
        The band's top (Hz).
    max_omega : float or None
        The band's top (rad/s).
    default_hz : float
        The top (Hz) when neither is given.

    Returns
    -------
    BandLimit

    Raises
    ------
    TypeError
        If both are given.

    Examples
    --------
    >>> band_limit(None, None).frequency_hz
    5000.0
    """
    name, value = one_of("max_omega", max_omega, "max_frequency_hz", max_frequency_hz,
                         default_hz)
    value = as_scalar(value, name)
    return (_core.BandLimit.max_omega(value) if name == "max_omega"
            else _core.BandLimit.max_frequency_hz(value))


def as_switch(value, name: str) -> bool:
    """A bool (Python or numpy), or TypeError naming the argument."""
    if not isinstance(value, (bool, np.bool_)):
        raise TypeError(f"{name}: expected True or False, got {type(value).__name__}")
    return bool(value)
