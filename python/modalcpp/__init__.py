"""modalcpp: modal superposition with the mass-weighted initial-condition transform
(``Y0 = P^T M X0``, ``Ydot0 = P^T M Xdot0``) and a wheel/rail impact engine.

The numerics are in C++ (Eigen, SUNDIALS CVODE); this package converts arguments,
adds figures, file formats and the command line ``python -m modalcpp``.
"""

from . import examples
from ._core import SolverError, __version__
from .excitation import DippedJoint, Excitation, GapJoint, StepJoint, WheelFlat
from .modes import (
    Modes,
    modal_forced_response,
    modal_free_response,
    solve_modes,
    weighted_distance,
)

__all__ = [
    "DippedJoint",
    "Excitation",
    "GapJoint",
    "Modes",
    "SolverError",
    "StepJoint",
    "WheelFlat",
    "__version__",
    "examples",
    "modal_forced_response",
    "modal_free_response",
    "solve_modes",
    "weighted_distance",
]
