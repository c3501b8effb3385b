"""Relative-displacement excitations r(x): rail joints, wheel flats, roughness.

Sign convention: r > 0 when the wheel centre must go DOWN to stay in contact (a dip, a
flat); a rail profile z(x) is positive UP. x is the rolling distance along the rail (m).

Ranges of validity (ValueError naming the parameter, its value and the range): every
position (of a joint or flat, the samples ``x`` of a profile or trajectory) within
+-1e6 m (1000 km: double precision resolves x to 1.2e-10 m there; joints and flats are
evaluated relative to their own position, so they keep their shape everywhere in the
range); ``wheel_radius`` in [0.05, 2] m; profile heights ``z`` within +-1 m,
trajectory values ``r`` within +-10 m. Each class states its own.
"""

from __future__ import annotations

import operator
import pickle

import numpy as np

from . import _core
from ._arrays import as_float_array, as_scalar
from ._spelling import as_switch


class Excitation(_core.Excitation):
    """The wheel-centre trajectory ``r(x)`` (m) with its slope and breakpoints.

    ``Excitation()`` is a level rail. Build others with the class methods or the
    conveniences :class:`DippedJoint`, :class:`StepJoint`, :class:`GapJoint`,
    :class:`WheelFlat`; add them (``joint + roughness``).

    Pickling rebuilds the excitation from its recipe (the factory and its arguments, or
    the terms of a sum), so a pickled excitation gives the same r(x) bit for bit. An
    excitation copied from a bare ``_core.Excitation`` has no recipe and refuses pickling.

    Parameters
    ----------
    other : Excitation, optional
        An excitation to copy; default a level rail (r = 0).

    Examples
    --------
    >>> level = mc.Excitation()
    >>> level.r(1.0), level.breakpoints.size
    (0.0, 0)
    >>> dip = mc.DippedJoint(0.02, 0.5, 1.0) + mc.Excitation.harmonic(1e-5, 0.05)
    >>> dip.r(1.0) > 0
    True
    """

    def __init__(self, other: _core.Excitation | None = None) -> None:
        if other is None:
            super().__init__()
            self._recipe = (Excitation, ())
        else:
            super().__init__(other)
            self._recipe = (Excitation, (other,)) if isinstance(other, Excitation) else None

    @classmethod
    def _built(cls, impl: _core.Excitation, recipe: tuple | None) -> Excitation:
        out = Excitation(impl)
        out._recipe = recipe
        return out

    def __reduce__(self):
        recipe = getattr(self, "_recipe", None)
        if recipe is None:
            raise pickle.PicklingError(
                f"{type(self).__name__}: cannot pickle an excitation copied from a bare "
                "_core.Excitation (its recipe is unknown); build it with the Excitation "
                "factories, the joint and flat classes and sums of them")
        return recipe

    # ------------------------------------------------------------ factories
    @classmethod
    def from_rail_profile(cls, x, z, wheel_radius: float = 0.46) -> Excitation:
        """Trajectory of a rigid wheel of radius ``wheel_radius`` (m) over the rail surface
        ``z(x)`` (m, positive up; piecewise linear between samples, held at its end
        values): the exact upper envelope of circles ``h = max z(xi) + sqrt(R^2 - (x-xi)^2)``,
        ``r = R - h``. O(n); 10^5 samples take milliseconds. Ranges: ``|x|`` <= 1e6 m,
        ``|z|`` <= 1 m, ``wheel_radius`` in [0.05, 2] m.

        Parameters
        ----------
        x : array_like, shape (n,)
            Increasing positions along the rail (m).
        z : array_like, shape (n,)
            Rail surface heights (m, positive up).
        wheel_radius : float
            Wheel radius R (m).

        Returns
        -------
        Excitation

        Examples
        --------
        >>> x = np.linspace(0.0, 1.0, 101)
        >>> e = mc.Excitation.from_rail_profile(x, np.where(x > 0.5, -1e-4, 0.0))
        >>> round(e.r(0.9), 6)
        0.0001
        """
        args = (np.array(as_float_array(x, "x", 1)), np.array(as_float_array(z, "z", 1)),
                as_scalar(wheel_radius, "wheel_radius"))
        return cls._built(_core.Excitation.from_rail_profile(*args),
                          (Excitation.from_rail_profile, args))

    @classmethod
    def from_trajectory(cls, x, r, interpolation: str = "linear",
                        kink_tolerance: float = 1e-9) -> Excitation:
        """A trajectory r(x) (m) given by samples, held at its end values outside them.
        ``interpolation="linear"`` (kinks where the slope changes by more than
        ``kink_tolerance`` rad are breakpoints) or ``"cubic"`` (natural spline). Ranges:
        ``|x|`` <= 1e6 m, ``|r|`` <= 10 m, ``kink_tolerance`` in [0, pi] rad.

        Parameters
        ----------
        x : array_like, shape (n,)
            Increasing rolling distances (m).
        r : array_like, shape (n,)
            Trajectory (m, positive: the wheel centre goes down).
        interpolation : {"linear", "cubic"}
            Between the samples.
        kink_tolerance : float
            Slope change (rad) that makes a sample a breakpoint (linear only).

        Returns
        -------
        Excitation

        Examples
        --------
        >>> e = mc.Excitation.from_trajectory([0.0, 1.0, 2.0], [0.0, 1e-4, 0.0])
        >>> e.r(0.5), e.breakpoints.tolist()
        (5e-05, [0.0, 1.0, 2.0])
        """
        args = (np.array(as_float_array(x, "x", 1)), np.array(as_float_array(r, "r", 1)),
                interpolation, as_scalar(kink_tolerance, "kink_tolerance"))
        return cls._built(_core.Excitation.from_trajectory(*args),
                          (Excitation.from_trajectory, args))

    @classmethod
    def harmonic(cls, amplitude: float, wavelength: float, phase: float = 0.0) -> Excitation:
        """Smooth roughness ``r = amplitude sin(2 pi x / wavelength + phase)`` (m, m, rad).
        Ranges: ``|amplitude|`` <= 0.1 m, ``wavelength`` in [1e-12, 1e4] m (roughness is
        1 mm and longer; shorter waves serve a time-harmonic excitation V / f at a crawling
        speed), ``|phase|`` <= 1e3 rad.

        Parameters
        ----------
        amplitude : float
            Amplitude (m).
        wavelength : float
            Wavelength (m), > 0.
        phase : float
            Phase (rad).

        Returns
        -------
        Excitation

        Examples
        --------
        >>> round(mc.Excitation.harmonic(1e-5, 0.04).r(0.01), 12)
        1e-05
        """
        args = (as_scalar(amplitude, "amplitude"), as_scalar(wavelength, "wavelength"),
                as_scalar(phase, "phase"))
        return cls._built(_core.Excitation.harmonic(*args), (Excitation.harmonic, args))

    # ------------------------------------------------------------ evaluation
    def r(self, x):
        """The trajectory r (m) at rolling distance(s) ``x``.

        Parameters
        ----------
        x : float or array_like
            Rolling distance (m).

        Returns
        -------
        float or ndarray
            r (m): scalar in, float out; array in, array out.

        Examples
        --------
        >>> mc.Excitation().r([0.0, 1.0]).tolist()
        [0.0, 0.0]
        """
        arr = as_float_array(x, "x", (0, 1))
        out = self.r_array(np.atleast_1d(arr))
        return float(out[0]) if arr.ndim == 0 else out

    def slope(self, x):
        """The slope dr/dx at ``x``; the value right of a breakpoint at a breakpoint.

        Parameters
        ----------
        x : float or array_like
            Rolling distance (m).

        Returns
        -------
        float or ndarray
            Slope (dimensionless).

        Examples
        --------
        >>> mc.Excitation.from_trajectory([0.0, 1.0], [0.0, 1e-3]).slope(0.5)
        0.001
        """
        arr = as_float_array(x, "x", (0, 1))
        out = self.slope_array(np.atleast_1d(arr))
        return float(out[0]) if arr.ndim == 0 else out

    @property
    def breakpoints(self) -> np.ndarray:
        """Sorted positions x (m) of kinks and jumps (for a repeating flat: the occurrence
        nearest its position; see :meth:`breakpoints_between`)."""
        return np.asarray(self.breakpoints_all(), dtype=float)

    def breakpoints_between(self, x_min: float, x_max: float) -> np.ndarray:
        """Breakpoints with every occurrence of periodic terms in [x_min, x_max].

        Parameters
        ----------
        x_min, x_max : float
            Rolling distances (m).

        Returns
        -------
        ndarray
            Sorted positions (m).

        Examples
        --------
        >>> flat = mc.WheelFlat(0.05, 1.0, repeat=True)  # every 2 pi 0.46 m = 2.89 m
        >>> flat.breakpoints_between(0.0, 8.0).round(2)
        array([1.  , 3.89, 6.78])
        """
        return np.asarray(super().breakpoints_between(as_scalar(x_min, "x_min"),
                                                      as_scalar(x_max, "x_max")), dtype=float)

    def __add__(self, other: _core.Excitation) -> Excitation:
        if not isinstance(other, _core.Excitation):
            return NotImplemented
        recipe = (operator.add, (self, other)) if isinstance(other, Excitation) else None
        return Excitation._built(_core.Excitation.__add__(self, other), recipe)

    def __repr__(self) -> str:
        return f"{type(self).__name__}(breakpoints={len(self.breakpoints)})"


class DippedJoint(Excitation):
    """A dipped rail joint: the rail ends bent down over ``half_length`` (m) each side of
    ``position`` (m), total dip angle ``total_angle`` (rad, the change of rail slope).

    parabolic: ``z = -d (1 - |x - x_j| / L)^2``, ``d = total_angle L / 4``;
    straight: a V, ``z = -d (1 - |x - x_j| / L)``, ``d = total_angle L / 2``.

    Ranges: ``total_angle`` in [0, 0.1] rad (5-30 mrad are studied), ``half_length`` in
    [0.01, 10] m, ``|position|`` <= 1e6 m, ``wheel_radius`` in [0.05, 2] m.

    Parameters
    ----------
    total_angle : float
        Total dip angle (rad), the change of rail slope.
    half_length : float
        Length L (m) of each bent rail end.
    position : float
        Joint position x_j (m) along the rail.
    shape : {"parabolic", "straight"}
        The rail ends' shape.
    wheel_radius : float
        Wheel radius (m) for the trajectory over the surface.

    Examples
    --------
    >>> joint = mc.DippedJoint(0.02, 0.5, 1.0)
    >>> round(joint.surface(1.0) * 1e3, 3)  # depth d = total_angle L / 4, in mm
    -2.5
    """

    def __init__(self, total_angle: float, half_length: float, position: float,
                 shape: str = "parabolic", wheel_radius: float = 0.46) -> None:
        self.total_angle = as_scalar(total_angle, "total_angle")
        self.half_length = as_scalar(half_length, "half_length")
        self.position = as_scalar(position, "position")
        self.shape = shape
        self.wheel_radius = as_scalar(wheel_radius, "wheel_radius")
        super().__init__(_core.Excitation.dipped_joint(
            self.total_angle, self.half_length, self.position, shape, self.wheel_radius))

    def __reduce__(self):
        return (DippedJoint, (self.total_angle, self.half_length, self.position, self.shape,
                              self.wheel_radius))

    def surface(self, x) -> np.ndarray:
        """The rail surface ``z(x)`` (m, positive up) of the joint at positions ``x`` (m):
        the continuous shape the trajectory ``r`` is built from.

        Parameters
        ----------
        x : float or array_like
            Positions along the rail (m).

        Returns
        -------
        float or ndarray
            z (m, positive up).

        Examples
        --------
        >>> mc.DippedJoint(0.02, 0.5, 1.0).surface([0.75, 1.0]).round(6).tolist()
        [-0.000625, -0.0025]
        """
        xa = as_float_array(x, "x", (0, 1))
        z = _core.Excitation.dipped_joint_surface(self.total_angle, self.half_length,
                                                  self.position, self.shape,
                                                  np.atleast_1d(xa))
        return float(z[0]) if xa.ndim == 0 else z

    def __repr__(self) -> str:
        return (f"DippedJoint(total_angle={self.total_angle}, half_length={self.half_length}, "
                f"position={self.position}, shape={self.shape!r})")


class StepJoint(Excitation):
    """The rail surface steps by ``height`` (m; > 0 up, < 0 down) at ``position`` (m).

    Ranges: ``|height|`` <= 0.03 m (a step beyond the flange height derails rather than
    impacts), ``|position|`` <= 1e6 m, ``wheel_radius`` in [0.05, 2] m.

    Parameters
    ----------
    height : float
        Step height (m), > 0 up, < 0 down.
    position : float
        Step position (m) along the rail.
    wheel_radius : float
        Wheel radius (m).

    Examples
    --------
    >>> step = mc.StepJoint(-1e-3, 1.0)
    >>> round(step.r(2.0), 9)
    0.001
    """

    def __init__(self, height: float, position: float, wheel_radius: float = 0.46) -> None:
        self.height = as_scalar(height, "height")
        self.position = as_scalar(position, "position")
        self.wheel_radius = as_scalar(wheel_radius, "wheel_radius")
        super().__init__(_core.Excitation.step_joint(self.height, self.position,
                                                     self.wheel_radius))

    def __reduce__(self):
        return (StepJoint, (self.height, self.position, self.wheel_radius))

    def __repr__(self) -> str:
        return f"StepJoint(height={self.height}, position={self.position})"


class GapJoint(Excitation):
    """An open gap of ``width`` (m) centred at ``position`` (m), too deep to touch.

    Ranges: ``width`` in [1e-4, wheel_radius] m, ``|position|`` <= 1e6 m,
    ``wheel_radius`` in [0.05, 2] m.

    Parameters
    ----------
    width : float
        Gap width (m), < 2 ``wheel_radius``.
    position : float
        Gap centre (m) along the rail.
    wheel_radius : float
        Wheel radius R (m).

    Examples
    --------
    >>> gap = mc.GapJoint(0.01, 1.0)
    >>> gap.r(1.0) > 0
    True
    """

    def __init__(self, width: float, position: float, wheel_radius: float = 0.46) -> None:
        self.width = as_scalar(width, "width")
        self.position = as_scalar(position, "position")
        self.wheel_radius = as_scalar(wheel_radius, "wheel_radius")
        super().__init__(_core.Excitation.gap_joint(self.width, self.position,
                                                    self.wheel_radius))

    def __reduce__(self):
        return (GapJoint, (self.width, self.position, self.wheel_radius))

    def __repr__(self) -> str:
        return f"GapJoint(width={self.width}, position={self.position})"


class WheelFlat(Excitation):
    """A wheel flat of chord ``length`` (m) meeting the rail at rolling distance ``position``.

    New flat (``rounded=False``): exact chord geometry, depth ``R - sqrt(R^2 - l^2/4)``
    (0.68 mm for 50 mm on R = 0.46 m). Rounded: the worn cosine shape through the
    envelope (the wheel bridges its middle, so r stays below the flat's depth).
    ``repeat=True``: once per wheel revolution (2 pi R).

    Ranges: ``length`` in [1e-4, wheel_radius] m (the chord never reaches the diameter;
    flats over ~60-100 mm take a wheel out of service), ``|position|`` <= 1e6 m,
    ``wheel_radius`` in [0.05, 2] m.

    Parameters
    ----------
    length : float
        Chord length l (m).
    position : float
        Rolling distance (m) where the flat meets the rail.
    rounded : bool
        A worn (rounded) flat instead of a new one.
    wheel_radius : float
        Wheel radius R (m).
    repeat : bool
        Repeat once per wheel revolution.

    Examples
    --------
    >>> flat = mc.WheelFlat(0.05, 1.0)
    >>> round(flat.r(1.0) * 1e3, 2)  # the depth R - sqrt(R^2 - l^2 / 4), in mm
    0.68
    """

    def __init__(self, length: float, position: float, rounded: bool = False,
                 wheel_radius: float = 0.46, repeat: bool = False) -> None:
        self.length = as_scalar(length, "length")
        self.position = as_scalar(position, "position")
        self.rounded = as_switch(rounded, "rounded")
        self.repeat = as_switch(repeat, "repeat")
        self.wheel_radius = as_scalar(wheel_radius, "wheel_radius")
        super().__init__(_core.Excitation.wheel_flat(
            self.length, self.position, self.rounded, self.wheel_radius, self.repeat))

    def __reduce__(self):
        return (WheelFlat, (self.length, self.position, self.rounded, self.wheel_radius,
                            self.repeat))

    def __repr__(self) -> str:
        return (f"WheelFlat(length={self.length}, position={self.position}, "
                f"rounded={self.rounded}, repeat={self.repeat})")


def roughness_profile(wavelengths, levels_db, length: float, dx: float,
                      seed: int) -> tuple[np.ndarray, np.ndarray]:
    """A random rail surface ``(x, z)`` (m; z positive up) over ``[0, length]`` sampled
    every ``dx`` (``length / dx`` whole), whose one-third-octave band spectrum is
    ``levels_db`` (dB re 1 um, r.m.s. per band, as in EN 15610 and ISO 3095) at the band
    centre wavelengths ``wavelengths`` (m). Band k holds the wavenumbers between the
    geometric means of its centre and its neighbours' (for a one-third-octave series the
    standard edges ``2^(+-1/6) / lambda``). A random-phase sum: every wavenumber
    ``j / length`` inside a band carries a cosine of equal amplitude, phases from a
    Mersenne Twister (``std::mt19937_64``) seeded with ``seed``, so the band r.m.s. over
    the length is exact, ``z`` is periodic and the same seed gives the same profile. Feed
    it to :meth:`Excitation.from_rail_profile` so that the wheel filters the short
    wavelengths. No standard limit spectrum is shipped: pass the levels.

    Parameters
    ----------
    wavelengths : array_like, shape (nb,)
        One-third-octave band centre wavelengths (m).
    levels_db : array_like, shape (nb,)
        Band levels (dB re 1 um).
    length : float
        Profile length (m).
    dx : float
        Sample spacing (m); ``length / dx`` whole.
    seed : int
        Random seed, in [0, 2^64).

    Returns
    -------
    x, z : ndarray
        Positions (m) and heights (m, positive up).

    Raises
    ------
    TypeError
        If ``seed`` is not an integer.
    ValueError
        If a value is out of range.

    Examples
    --------
    >>> x, z = mc.roughness_profile([0.1, 0.08], [0.0, 0.0], 1.0, 1e-3, seed=1)
    >>> x.shape == z.shape
    True
    """
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)):
        raise TypeError(f"seed: must be an integer, got {type(seed).__name__}")
    if not 0 <= int(seed) < 2**64:
        raise ValueError(f"seed: must be in [0, 2^64), got {seed}")
    return _core.roughness_profile(as_float_array(wavelengths, "wavelengths", 1),
                                   as_float_array(levels_db, "levels_db", 1),
                                   as_scalar(length, "length"), as_scalar(dx, "dx"), int(seed))
