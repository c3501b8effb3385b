"""Ready-made impact cases (the paper's Example 3 and variations), for the command line
and the figures. Every number here is a documented default, not a fitted result."""

from __future__ import annotations

from dataclasses import asdict, dataclass

from .excitation import DippedJoint, Excitation, GapJoint, StepJoint, WheelFlat
from ._spelling import renamed
from .impact import ImpactModel
from .track import LumpedTrack, TwoLayerTrack
from .wheel import HertzContact, ModalWheel

JOINTS = ("dipped", "step", "gap", "flat", "none")

#: The numeric fields of ImpactCase a study can sweep, with axis labels and units.
PARAMETER_LABELS = {
    "speed_kmh": "speed (km/h)",
    "angle_mrad": "total dip angle (mrad)",
    "half_length_mm": "dip half-length (mm)",
    "height_mm": "step height (mm)",
    "width_mm": "gap width (mm)",
    "flat_length_mm": "flat length (mm)",
    "position_mm": "joint position (mm)",
    "load": "static wheel load (N)",
    "c_h": "Hertz constant (N/m^1.5)",
}

#: Fields renamed in 0.2.0 (all of a case's lengths are in mm): old name -> new name.
RENAMED_FIELDS = {
    "half_length": "half_length_mm",
    "position": "position_mm",
    "wheel_radius": "wheel_radius_mm",
}


@dataclass
class ImpactCase:
    """One impact simulation set-up, in the units a person types: speed in km/h, angles in
    mrad, every length in mm, the load in N, times in s. Defaults: the paper's Example 3
    (representative wheel, UIC60 on medium pads, c_h 9.41e10 N/m^1.5, W = 100 kN,
    120 km/h, a parabolic dipped joint of total angle 20 mrad and half-length 500 mm,
    wheel radius 460 mm).

    :meth:`model` builds the :class:`ImpactModel` in SI units (m, m/s, rad).

    Parameters
    ----------
    speed_kmh : float
        Train speed (km/h).
    joint : {"dipped", "step", "gap", "flat", "none"}
        The excitation.
    angle_mrad : float
        Dipped joint: total dip angle (mrad).
    half_length_mm : float
        Dipped joint: length bent down each side (mm).
    shape : {"parabolic", "straight"}
        Dipped joint: the rail ends' shape.
    height_mm : float
        Step: height (mm), + up, - down.
    width_mm : float
        Gap: width (mm).
    flat_length_mm : float
        Wheel flat: chord length (mm).
    rounded : bool
        Wheel flat: worn (rounded) instead of new.
    position_mm : float, optional
        Joint position (mm); default after the wheel has settled
        (:meth:`joint_position_mm`).
    load : float
        Static wheel load (N).
    c_h : float
        Hertz constant (N/m^1.5).
    track : {"uic60_medium", "lumped"}
        The track model.
    wheel_radius_mm : float
        Wheel radius (mm).
    t_end : float, optional
        Simulated time (s); default until 0.4 m past the joint (:meth:`duration`).

    Examples
    --------
    >>> case = mc.ImpactCase(speed_kmh=108.0, angle_mrad=20.0)
    >>> case.speed, case.joint_position_mm(), round(case.duration(), 4)
    (30.0, 600.0, 0.0333)
    >>> case.model().speed
    30.0
    """

    speed_kmh: float = 120.0
    joint: str = "dipped"          # dipped | step | gap | flat | none
    angle_mrad: float = 20.0       # dipped: total dip angle
    half_length_mm: float = 500.0  # dipped: length bent down each side
    shape: str = "parabolic"       # dipped: parabolic | straight
    height_mm: float = 1.0         # step: + up, - down
    width_mm: float = 20.0         # gap
    flat_length_mm: float = 50.0   # flat: chord
    rounded: bool = False          # flat
    position_mm: float | None = None  # joint position; default: after the wheel has settled
    load: float = 1e5              # N
    c_h: float = 9.41e10           # N/m^1.5
    track: str = "uic60_medium"    # uic60_medium | lumped
    wheel_radius_mm: float = 460.0
    t_end: float | None = None     # s; default: until 0.4 m past the joint

    @property
    def speed(self) -> float:
        """The speed in m/s (SI, for the model).

        Examples
        --------
        >>> mc.ImpactCase(speed_kmh=36.0).speed
        10.0
        """
        return self.speed_kmh / 3.6

    def joint_position_mm(self) -> float:
        """The joint's position along the rail (mm): ``position_mm``, or by default
        100 mm past the dip's half-length (dipped) or 100 mm (other joints).

        Returns
        -------
        float
            Position (mm).

        Examples
        --------
        >>> mc.ImpactCase(joint="step").joint_position_mm()
        100.0
        """
        if self.position_mm is not None:
            return self.position_mm
        return (self.half_length_mm if self.joint == "dipped" else 0.0) + 100.0

    def duration(self) -> float:
        """The simulated time: ``t_end``, or until the wheel is 0.4 m past the joint.

        Returns
        -------
        float
            Duration (s).

        Examples
        --------
        >>> mc.ImpactCase(t_end=0.01).duration()
        0.01
        """
        return (self.t_end if self.t_end is not None
                else (self.joint_position_mm() * 1e-3 + 0.4) / self.speed)

    def excitation(self) -> Excitation:
        """The joint as an :class:`Excitation` (SI: m, rad).

        Returns
        -------
        Excitation

        Raises
        ------
        ValueError
            If ``joint`` is not one of the known joints.

        Examples
        --------
        >>> mc.ImpactCase(joint="flat").excitation()
        WheelFlat(length=0.05, position=0.1, rounded=False, repeat=False)
        """
        x = self.joint_position_mm() * 1e-3
        R = self.wheel_radius_mm * 1e-3
        if self.joint == "dipped":
            return DippedJoint(self.angle_mrad * 1e-3, self.half_length_mm * 1e-3, x, self.shape, R)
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
        """The track: the default two-layer fit, or the lumped track of the P2 formula.

        Returns
        -------
        TwoLayerTrack or LumpedTrack

        Raises
        ------
        ValueError
            If ``track`` is unknown.

        Examples
        --------
        >>> mc.ImpactCase(track="lumped").track_model()
        LumpedTrack(mass=245.0, stiffness=1.5e+08, damping=5.51e+04)
        """
        if self.track == "uic60_medium":
            return TwoLayerTrack.uic60_medium()
        if self.track == "lumped":
            # The equivalent track of the P2 formula, typical British values (H.H. Jenkins
            # et al., Railway Engineering Journal 3 (1974) 2-16): 245 kg, 150 MN/m, 55.1 kN s/m.
            return LumpedTrack(245.0, 1.5e8, 5.51e4)
        raise ValueError(f"track: must be 'uic60_medium' or 'lumped', got {self.track!r}")

    def model(self) -> ImpactModel:
        """The :class:`ImpactModel` of this case (SI units).

        Returns
        -------
        ImpactModel

        Examples
        --------
        >>> mc.ImpactCase(load=5e4).model().load
        50000.0
        """
        return ImpactModel(ModalWheel.representative(), self.track_model(), HertzContact(self.c_h),
                           self.excitation(), load=self.load, speed=self.speed)

    def as_dict(self) -> dict:
        """The fields, with the joint position and the duration filled in.

        Returns
        -------
        dict

        Examples
        --------
        >>> mc.ImpactCase().as_dict()["position_mm"]
        600.0
        """
        d = asdict(self)
        d["position_mm"] = self.joint_position_mm()
        d["t_end"] = self.duration()
        return d


ImpactCase.__init__ = renamed(**{
    old: f"{new} (all of a case's lengths are in mm)" for old, new in RENAMED_FIELDS.items()
})(ImpactCase.__init__)
