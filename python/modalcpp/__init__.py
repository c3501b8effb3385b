"""modalcpp: modal superposition with the mass-weighted initial-condition transform
(``Y0 = P^T M X0``, ``Ydot0 = P^T M Xdot0``) and a wheel/rail impact engine.

The numerics are in C++ (Eigen, SUNDIALS CVODE); this package converts arguments,
adds figures, file formats and the command line ``python -m modalcpp``.
"""

from . import accuracy, examples
from ._core import SolverError, __version__
from .excitation import DippedJoint, Excitation, GapJoint, StepJoint, WheelFlat
from .impact import ImpactModel, ImpactResult
from .track import (
    EquivalentTrack,
    LumpedTrack,
    RailProperties,
    SupportProperties,
    TwoLayerTrack,
    infinite_rail_receptance,
)
from .wheel import HertzContact, ModalWheel
from .modes import (
    Modes,
    modal_forced_response,
    modal_free_response,
    solve_modes,
    weighted_distance,
)

__all__ = [
    "DippedJoint",
    "EquivalentTrack",
    "Excitation",
    "GapJoint",
    "HertzContact",
    "ImpactModel",
    "ImpactResult",
    "LumpedTrack",
    "ModalWheel",
    "Modes",
    "RailProperties",
    "SolverError",
    "StepJoint",
    "SupportProperties",
    "TwoLayerTrack",
    "WheelFlat",
    "__version__",
    "accuracy",
    "examples",
    "infinite_rail_receptance",
    "modal_forced_response",
    "modal_free_response",
    "solve_modes",
    "weighted_distance",
]
