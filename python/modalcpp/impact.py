"""The wheel/rail impact model (the paper's Example 3) and its results."""

from __future__ import annotations

import json
import pathlib
from typing import Literal

import numpy as np

from . import _core
from ._arrays import as_count, as_float_array, as_scalar
from .excitation import Excitation
from .track import TwoLayerTrack
from .wheel import HertzContact, ModalWheel


class ImpactResult:
    """Time histories of one simulation (s, N, m; displacements positive down).

    Attributes: ``time``, ``contact_force``, ``wheel_displacement`` and
    ``rail_displacement`` (at the contact point), ``excitation`` (r at the wheel),
    ``in_contact`` (bool), ``peak_force`` (N), ``peak_time`` (s),
    ``contact_loss_intervals`` ((k, 2) array of [t_loss, t_regain] in s), ``stats``
    (solver statistics: steps, rhs_evaluations, jacobian_evaluations, root_events,
    breakpoint_stops, wall_time, ...). Pickles with every array and statistic.
    """

    __slots__ = ("_impl",)

    def __init__(self, impl: _core.ImpactResult) -> None:
        self._impl = impl

    def __reduce__(self):
        return (ImpactResult, (self._impl,))

    time = property(lambda self: np.array(self._impl.time))
    contact_force = property(lambda self: np.array(self._impl.contact_force))
    wheel_displacement = property(lambda self: np.array(self._impl.wheel_displacement))
    rail_displacement = property(lambda self: np.array(self._impl.rail_displacement))
    excitation = property(lambda self: np.array(self._impl.excitation))
    in_contact = property(lambda self: np.array(self._impl.in_contact, dtype=bool))
    peak_force = property(lambda self: self._impl.peak_force)
    peak_time = property(lambda self: self._impl.peak_time)
    stats = property(lambda self: self._impl.stats)

    @property
    def contact_loss_intervals(self) -> np.ndarray:
        return np.asarray(self._impl.contact_loss_intervals, dtype=float).reshape(-1, 2)

    def spectrum(self, window: Literal["hann", "none"] = "hann") -> tuple[np.ndarray, np.ndarray]:
        """Single-sided amplitude spectrum of the force (mean removed): (frequency Hz,
        amplitude N). Needs a uniform time grid (simulate with ``output_dt``)."""
        return self._impl.spectrum_arrays(window)

    def low_pass_force(self, cutoff_hz: float = 100.0) -> np.ndarray:
        """The contact force (N) low-passed at ``cutoff_hz`` (Hz) without phase shift: a
        2nd-order Butterworth run forward and backward (gain |H|^2, -6 dB at the cut-off),
        with ``scipy.signal.filtfilt``'s default edges (odd extension of 9 samples, steady
        initial state). Needs a uniform time grid (simulate with ``output_dt``), at least
        10 samples and a cut-off below the Nyquist frequency."""
        return self._impl.low_pass_force(as_scalar(cutoff_hz, "cutoff_hz"))

    def low_pass_peak(self, cutoff_hz: float = 100.0) -> float:
        """The peak (N) of :meth:`low_pass_force`: at 100 Hz, a P2-type force (the
        low-frequency peak that loads the sleepers and ballast)."""
        return self._impl.low_pass_peak(as_scalar(cutoff_hz, "cutoff_hz"))

    def stats_dict(self) -> dict:
        s = self.stats
        keys = ("method", "steps", "rhs_evaluations", "jacobian_evaluations",
                "nonlinear_iterations", "nonlinear_convergence_failures", "error_test_failures",
                "root_events", "breakpoint_stops", "force_extrema", "last_order", "last_step",
                "wall_time")
        return {k: getattr(s, k) for k in keys}

    def summary(self) -> dict:
        """Peak force, contact loss and solver statistics as plain Python values."""
        return {
            "peak_force_N": float(self.peak_force),
            "peak_time_s": float(self.peak_time),
            "min_force_N": float(self.contact_force.min()),
            "contact_lost": bool(len(self.contact_loss_intervals) > 0),
            "contact_loss_intervals_s": self.contact_loss_intervals.tolist(),
            "samples": int(self.time.size),
            "stats": self.stats_dict(),
        }

    def save(self, directory: str | pathlib.Path, stem: str = "impact") -> dict[str, pathlib.Path]:
        """Write ``stem.csv``, ``stem.npz`` (time histories) and ``stem.json`` (summary)."""
        d = pathlib.Path(directory)
        d.mkdir(parents=True, exist_ok=True)
        cols = {
            "time_s": self.time, "contact_force_N": self.contact_force,
            "wheel_displacement_m": self.wheel_displacement,
            "rail_displacement_m": self.rail_displacement, "excitation_m": self.excitation,
            "in_contact": self.in_contact.astype(float),
        }
        paths = {"csv": d / f"{stem}.csv", "npz": d / f"{stem}.npz", "json": d / f"{stem}.json"}
        np.savetxt(paths["csv"], np.column_stack(list(cols.values())), delimiter=",",
                   header=",".join(cols), comments="", fmt="%.12e")
        np.savez(paths["npz"], **cols)
        paths["json"].write_text(json.dumps(self.summary(), indent=2))
        return paths

    def __repr__(self) -> str:
        return (f"ImpactResult(samples={self.time.size}, peak_force={self.peak_force:.6g} N at "
                f"{self.peak_time * 1e3:.4f} ms, contact_losses={len(self.contact_loss_intervals)}, "
                f"method={self.stats.method!r})")


class ImpactModel:
    """A modal wheel on a track through a Hertzian contact, excited by the relative
    displacement r(x) at the wheel position ``x = start + speed * t``.

    Parameters
    ----------
    wheel : ModalWheel (default: ``ModalWheel.representative()``)
    track : LumpedTrack, TwoLayerTrack or EquivalentTrack (default: ``TwoLayerTrack.uic60_medium()``)
    contact : HertzContact (default: c_h = 9.41e10 N/m^1.5)
    excitation : Excitation (default: level rail)
    load : static wheel load W (N), acting at the contact point as in the paper
    speed : m/s (default 120 km/h)
    start : rolling distance (m) of the wheel at t = 0

    The state starts in static equilibrium under W on the excitation at t = 0, the
    wheel's modal initial conditions by the paper's transform (so a level rail keeps the
    force at W).

    Pickles as its parts (wheel, track, contact, excitation, load, speed, start), so an
    unpickled model simulates bit for bit the same.
    """

    def __init__(self, wheel: _core.ModalWheel | None = None, track: _core.Track | None = None,
                 contact: _core.HertzContact | None = None,
                 excitation: _core.Excitation | None = None, load: float = 1e5,
                 speed: float = 120 / 3.6, start: float = 0.0) -> None:
        self.wheel = ModalWheel.representative() if wheel is None else wheel
        self.track = TwoLayerTrack.uic60_medium() if track is None else track
        self.contact = HertzContact() if contact is None else contact
        self.excitation = Excitation() if excitation is None else excitation
        for name, value, kind in (("wheel", self.wheel, _core.ModalWheel),
                                  ("track", self.track, _core.Track),
                                  ("contact", self.contact, _core.HertzContact),
                                  ("excitation", self.excitation, _core.Excitation)):
            if not isinstance(value, kind):
                raise TypeError(f"{name}: expected a modalcpp {kind.__name__}, got "
                                f"{type(value).__name__}")
        self._impl = _core.ImpactModel(self.wheel, self.track, self.contact, self.excitation,
                                       as_scalar(load, "load"), as_scalar(speed, "speed"),
                                       as_scalar(start, "start"))

    def __reduce__(self):
        return (ImpactModel, (self.wheel, self.track, self.contact, self.excitation, self.load,
                              self.speed, self.start))

    load = property(lambda self: self._impl.load)
    speed = property(lambda self: self._impl.speed)
    start = property(lambda self: self._impl.start)
    state_size = property(lambda self: self._impl.state_size)
    static_compression = property(lambda self: self._impl.static_compression)

    def simulate(self, t_end: float, method: Literal["rk4", "cvode"] = "rk4", *,
                 dt: float = 1e-6, output_dt: float | None = None,
                 variant: Literal["bdf", "adams"] = "bdf", rtol: float = 1e-8, atol=None,
                 max_num_steps: int = 100_000, max_order: int = 0,
                 split_at_breakpoints: bool = True,
                 initial_condition: str | np.ndarray = "paper_transform",
                 ) -> ImpactResult:
        """Integrate from t = 0 to ``t_end`` (s).

        ``method="rk4"``: classical fixed-step RK4 with step ``dt`` (s); steps are split at
        the excitation's breakpoints unless ``split_at_breakpoints=False``.
        ``method="cvode"``: SUNDIALS CVODE (``variant`` "bdf" or "adams") with Newton
        iterations, a dense linear solver and the analytic Jacobian, roots on the contact
        compression and stops at breakpoints; ``rtol``, ``atol`` (scalar, per-state vector
        or None for physical scales) and ``max_num_steps`` (CVODE's limit on steps per
        output interval) as in CVODE.
        ``output_dt``: record on a uniform grid (s); default every step. The GIL is
        released during the integration. Raises ``SolverError`` naming the CVODE flag.
        ``initial_condition``: "paper_transform" (the quiet start: the paper's P^T M
        transform of the static state), "rigid_only" (the paper's simplification: the
        rigid displacement only; the same unless the load acts away from the contact, as
        at the hub of an FE wheel), "zero_modal" (all wheel modal coordinates zero), or a
        full state vector of size ``state_size``.
        """
        t_end = as_scalar(t_end, "t_end")
        out = None if output_dt is None else as_scalar(output_dt, "output_dt")
        given = None
        if isinstance(initial_condition, str):
            ic = initial_condition
        else:
            ic = "paper_transform"
            given = as_float_array(initial_condition, "initial_condition", 1)
        if method == "rk4":
            res = self._impl.simulate_rk4(t_end, as_scalar(dt, "dt"), out,
                                          bool(split_at_breakpoints), ic, given)
        elif method == "cvode":
            if atol is not None:
                a = as_float_array(atol, "atol", (0, 1))
                atol = np.full(self.state_size, float(a)) if a.ndim == 0 else a
            res = self._impl.simulate_cvode(t_end, variant, as_scalar(rtol, "rtol"), atol,
                                            as_count(max_num_steps, "max_num_steps"), out,
                                            as_count(max_order, "max_order"), ic, given)
        else:
            raise ValueError(f"method: must be 'rk4' or 'cvode', got {method!r}")
        return ImpactResult(res)

    # building blocks, for integrator studies and tests
    def initial_state(self, initial_condition: str = "paper_transform") -> np.ndarray:
        """State at t = 0: [wheel modal displacements, their velocities, track states]."""
        return self._impl.initial_state(initial_condition)

    def rhs(self, t: float, state) -> np.ndarray:
        """Right-hand side f(t, state) of the first-order system."""
        return self._impl.rhs(as_scalar(t, "t"), as_float_array(state, "state", 1))

    def jacobian(self, t: float, state) -> np.ndarray:
        """Analytic Jacobian df/dstate (the one CVODE uses)."""
        return self._impl.jacobian(as_scalar(t, "t"), as_float_array(state, "state", 1))

    def breakpoint_times(self, t_end: float) -> np.ndarray:
        """Times (s) in (0, t_end) at which the wheel passes an excitation breakpoint."""
        return np.asarray(self._impl.breakpoint_times(as_scalar(t_end, "t_end")))

    def default_atol(self, rtol: float) -> np.ndarray:
        """The per-state absolute tolerances CVODE uses when ``atol=None``."""
        return self._impl.default_atol(as_scalar(rtol, "rtol"))

    def __repr__(self) -> str:
        return (f"ImpactModel(wheel={self.wheel!r}, track={self.track!r}, contact={self.contact!r}, "
                f"excitation={self.excitation!r}, load={self.load:g} N, speed={self.speed:.4g} m/s)")
