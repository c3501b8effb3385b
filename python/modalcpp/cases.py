"""Ready-made impact cases (the paper's Example 3 and variations), for the command line
and the figures. Every number here is a documented default, not a fitted result."""

from __future__ import annotations

from dataclasses import asdict, dataclass

from .excitation import DippedJoint, Excitation, GapJoint, StepJoint, WheelFlat
from .impact import ImpactModel
from .track import LumpedTrack, TwoLayerTrack
from .wheel import HertzContact, ModalWheel

JOINTS = ("dipped", "step", "gap", "flat", "none")

#: The numeric fields of ImpactCase a study can sweep, with axis labels and units.
PARAMETER_LABELS = {
    "speed_kmh": "speed (km/h)",
    "angle_mrad": "total dip angle (mrad)",
    "half_length": "dip half-length (m)",
    "height_mm": "step height (mm)",
    "width_mm": "gap width (mm)",
    "flat_length_mm": "flat length (mm)",
    "position": "joint position (m)",
    "load": "static wheel load (N)",
    "c_h": "Hertz constant (N/m^1.5)",
}


@dataclass
class ImpactCase:
    """One impact simulation set-up. Defaults: the paper's Example 3 (representative
    wheel, UIC60 on medium pads, c_h 9.41e10 N/m^1.5, W = 100 kN, 120 km/h, a parabolic
    dipped joint of total angle 20 mrad and half-length 0.5 m)."""

    speed_kmh: float = 120.0
    joint: str = "dipped"          # dipped | step | gap | flat | none
    angle_mrad: float = 20.0       # dipped: total dip angle
    half_length: float = 0.5       # dipped: m
    shape: str = "parabolic"       # dipped: parabolic | straight
    height_mm: float = 1.0         # step: + up, - down
    width_mm: float = 20.0         # gap
    flat_length_mm: float = 50.0   # flat: chord
    rounded: bool = False          # flat
    position: float | None = None  # m; default: reached after the wheel has settled
    load: float = 1e5              # N
    c_h: float = 9.41e10           # N/m^1.5
    track: str = "uic60_medium"    # uic60_medium | lumped
    wheel_radius: float = 0.46     # m
    t_end: float | None = None     # s; default: until 0.4 m past the joint

    @property
    def speed(self) -> float:
        return self.speed_kmh / 3.6

    def joint_position(self) -> float:
        if self.position is not None:
            return self.position
        return (self.half_length if self.joint == "dipped" else 0.0) + 0.1

    def duration(self) -> float:
        return self.t_end if self.t_end is not None else (self.joint_position() + 0.4) / self.speed

    def excitation(self) -> Excitation:
        x = self.joint_position()
        R = self.wheel_radius
        if self.joint == "dipped":
            return DippedJoint(self.angle_mrad * 1e-3, self.half_length, x, self.shape, R)
        if self.joint == "step":
            return StepJoint(self.height_mm * 1e-3, x, R)
        if self.joint == "gap":
            return GapJoint(self.width_mm * 1e-3, x, R)
        if self.joint == "flat":
            return WheelFlat(self.flat_length_mm * 1e-3, x, self.rounded, R)
        if self.joint == "none":
            return Excitation()
        raise ValueError(f"joint: must be one of {', '.join(JOINTS)}, got {self.joint!r}")

    def track_model(self):
        if self.track == "uic60_medium":
            return TwoLayerTrack.uic60_medium()
        if self.track == "lumped":  # Jenkins' British equivalent track (P2 values)
            return LumpedTrack(245.0, 1.5e8, 5.51e4)
        raise ValueError(f"track: must be 'uic60_medium' or 'lumped', got {self.track!r}")

    def model(self) -> ImpactModel:
        return ImpactModel(ModalWheel.representative(), self.track_model(), HertzContact(self.c_h),
                           self.excitation(), load=self.load, speed=self.speed)

    def as_dict(self) -> dict:
        d = asdict(self)
        d["position"] = self.joint_position()
        d["t_end"] = self.duration()
        return d
