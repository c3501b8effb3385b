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
    breakpoint_stops, wall_time, ...), ``error_estimate`` (float: the estimated max over
    the output grid of |F - F_true| / peak force, for a run made with ``simulate(...,
    accuracy=...)``; None otherwise). The arrays are read-only views of the C++ result
    (no copy per access; copy with ``np.array(...)`` to modify). Pickles with every array
    and statistic.
    """

    __slots__ = ("_impl",)

    def __init__(self, impl: _core.ImpactResult) -> None:
        self._impl = impl

    def __reduce__(self):
        return (ImpactResult, (self._impl,))

    # Read-only views of the C++ result's arrays (no copy on access; each view keeps the
    # result alive). ``np.array(res.contact_force)`` gives a writable copy.
    time = property(lambda self: self._impl.time)
    contact_force = property(lambda self: self._impl.contact_force)
    wheel_displacement = property(lambda self: self._impl.wheel_displacement)
    rail_displacement = property(lambda self: self._impl.rail_displacement)
    excitation = property(lambda self: self._impl.excitation)
    in_contact = property(lambda self: self._impl.in_contact)
    peak_force = property(lambda self: self._impl.peak_force)
    peak_time = property(lambda self: self._impl.peak_time)
    stats = property(lambda self: self._impl.stats)
    error_estimate = property(lambda self: self._impl.error_estimate)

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
            "error_estimate": self.error_estimate,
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


class _Default:
    """A keyword's default that was not passed (so that ``simulate`` can tell an option
    given for the other method from one left alone). Behaves as its value."""

    __slots__ = ("value",)

    def __init__(self, value) -> None:
        self.value = value

    def __repr__(self) -> str:
        return repr(self.value)


class MultiWheelResult:
    """Time histories of a run with several wheels: ``time`` (s), ``contact_force``,
    ``wheel_displacement``, ``rail_displacement``, ``excitation`` (each (n_wheels, nt)),
    ``peak_force``, ``peak_time`` (per wheel), ``contact_loss_intervals`` (a list of
    (k, 2) arrays, one per wheel), ``stats``; :meth:`wheel` is one wheel's
    :class:`ImpactResult` (its spectrum, low-pass force, summary)."""

    __slots__ = ("_impl",)

    def __init__(self, impl: _core.MultiWheelResult) -> None:
        self._impl = impl

    def wheel(self, k: int) -> ImpactResult:
        return ImpactResult(self._impl.wheels[as_count(k, "k")])

    @property
    def wheel_count(self) -> int:
        return len(self._impl.wheels)

    def _stack(self, name: str) -> np.ndarray:
        return np.vstack([np.asarray(getattr(w, name)) for w in self._impl.wheels])

    time = property(lambda self: np.array(self._impl.wheels[0].time))
    contact_force = property(lambda self: self._stack("contact_force"))
    wheel_displacement = property(lambda self: self._stack("wheel_displacement"))
    rail_displacement = property(lambda self: self._stack("rail_displacement"))
    excitation = property(lambda self: self._stack("excitation"))
    in_contact = property(lambda self: self._stack("in_contact").astype(bool))
    peak_force = property(lambda self: np.array([w.peak_force for w in self._impl.wheels]))
    peak_time = property(lambda self: np.array([w.peak_time for w in self._impl.wheels]))
    stats = property(lambda self: self._impl.stats)

    @property
    def contact_loss_intervals(self) -> list[np.ndarray]:
        return [self.wheel(k).contact_loss_intervals for k in range(self.wheel_count)]

    def spectrum(self, window: Literal["hann", "none"] = "hann") -> tuple[np.ndarray, np.ndarray]:
        """Frequencies (Hz) and the force amplitude spectrum of every wheel (n_wheels, nf)."""
        parts = [self.wheel(k).spectrum(window) for k in range(self.wheel_count)]
        return parts[0][0], np.vstack([a for _, a in parts])

    def low_pass_peak(self, cutoff_hz: float = 100.0) -> np.ndarray:
        return np.array([self.wheel(k).low_pass_peak(cutoff_hz) for k in range(self.wheel_count)])

    def summary(self) -> dict:
        return {"wheels": [self.wheel(k).summary() for k in range(self.wheel_count)]}

    def __repr__(self) -> str:
        return (f"MultiWheelResult(wheels={self.wheel_count}, samples={self.time.size}, "
                f"peak_force={np.array2string(self.peak_force, precision=6)} N)")


class MultiWheelImpactModel:
    """Several wheels on one moving modal track (:class:`ImpactModel` with lists builds
    it): wheel k at rail position ``excitation_origin + start + offsets[k] + speed t``
    with its own Hertz contact, load and excitation (seen at its own position), the
    wheels coupled through the rail's modes; quiet start under all the loads together.
    RK4 and CVODE (a rank-n_wheels Woodbury update in the Newton solve)."""

    def __init__(self, wheel=None, track=None, contact=None, excitation=None, load=1e5,
                 speed: float = 120 / 3.6, start: float = 0.0, offsets=None) -> None:
        wheels = _as_list(ModalWheel.representative() if wheel is None else wheel)
        n = _wheel_count(wheel, load, offsets, excitation)
        _check_multi_wheel_track(track, wheel, load, offsets, excitation)
        if len(wheels) == 1:
            wheels = wheels * n
        loads = [as_scalar(w, "load") for w in _as_list(load)]
        if len(loads) == 1:
            loads = loads * n
        exc = _as_list(Excitation() if excitation is None else excitation)
        if offsets is None:
            raise ValueError("offsets: give each wheel's position relative to the first (m), "
                             "e.g. [0.0, -2.5] for a bogie")
        offs = [as_scalar(o, "offsets") for o in _as_list(offsets)]
        for name, seq, kind in (("wheel", wheels, _core.ModalWheel),
                                ("excitation", exc, _core.Excitation)):
            for v in seq:
                if not isinstance(v, kind):
                    raise TypeError(f"{name}: expected a modalcpp {kind.__name__} (or a list "
                                    f"of them), got {type(v).__name__}")
        self.wheels, self.loads, self.offsets, self.excitations = wheels, loads, offs, exc
        self.track = track
        self.contact = HertzContact() if contact is None else contact
        self._impl = _core.MultiWheelModel(wheels, track, self.contact, exc, loads, offs,
                                           as_scalar(speed, "speed"), as_scalar(start, "start"))

    speed = property(lambda self: self._impl.speed)
    start = property(lambda self: self._impl.start)
    wheel_count = property(lambda self: self._impl.wheel_count)
    state_size = property(lambda self: self._impl.state_size)

    def __reduce__(self):
        return (ImpactModel, (self.wheels, self.track, self.contact, self.excitations,
                              self.loads, self.speed, self.start, self.offsets))

    def simulate(self, t_end: float, method: Literal["rk4", "cvode"] = "rk4", *,
                 dt: float = _Default(1e-6), output_dt: float | None = None,
                 split_at_breakpoints: bool = _Default(True),
                 check_stability: bool = _Default(True),
                 variant: Literal["bdf", "adams"] = _Default("bdf"),
                 rtol: float = _Default(1e-8), atol=_Default(None),
                 max_num_steps: int = _Default(100_000),
                 max_order: int = _Default(0)) -> MultiWheelResult:
        """From the quiet start to ``t_end`` (s). ``method="rk4"``: stage by stage, split
        at every wheel's node crossings and excitation breakpoints (options as
        :meth:`ImpactModel.simulate`). ``method="cvode"``: CVODE with the Newton systems
        solved by a rank-n_wheels Woodbury update (O(n) per solve), stops at breakpoints
        and at each wheel's contact roots; ``output_dt`` is required."""
        if method not in ("rk4", "cvode"):
            raise ValueError(f"method: must be 'rk4' or 'cvode', got {method!r}")
        _check_method_options(method, {
            "dt": dt, "split_at_breakpoints": split_at_breakpoints,
            "check_stability": check_stability, "variant": variant, "rtol": rtol,
            "atol": atol, "max_num_steps": max_num_steps, "max_order": max_order})
        out = None if output_dt is None else as_scalar(output_dt, "output_dt")
        t_end = as_scalar(t_end, "t_end")
        if method == "rk4":
            return MultiWheelResult(self._impl.simulate_rk4(
                t_end, as_scalar(_value(dt), "dt"), out, bool(_value(split_at_breakpoints)),
                bool(_value(check_stability))))
        a = _value(atol)
        if a is not None:
            a = as_float_array(a, "atol", (0, 1))
            a = np.full(self.state_size, float(a)) if a.ndim == 0 else a
        return MultiWheelResult(self._impl.simulate_cvode(
            t_end, _value(variant), as_scalar(_value(rtol), "rtol"), a,
            as_count(_value(max_num_steps), "max_num_steps"), out,
            as_count(_value(max_order), "max_order")))

    def jacobian(self, t: float, state) -> np.ndarray:
        """Analytic Jacobian df/dstate (the one CVODE uses)."""
        return self._impl.jacobian(as_scalar(t, "t"), as_float_array(state, "state", 1))

    def initial_state(self) -> np.ndarray:
        return self._impl.initial_state()

    def rhs(self, t: float, state) -> np.ndarray:
        return self._impl.rhs(as_scalar(t, "t"), as_float_array(state, "state", 1))

    def contact_forces(self, t: float, state) -> np.ndarray:
        """Each wheel's contact force (N) at (t, state)."""
        return self._impl.contact_forces(as_scalar(t, "t"), as_float_array(state, "state", 1))

    def __repr__(self) -> str:
        return (f"MultiWheelImpactModel(wheels={self.wheel_count}, offsets={self.offsets}, "
                f"loads={self.loads}, speed={self.speed:.4g} m/s)")


_RK4_ONLY = ("dt", "split_at_breakpoints", "check_stability")
_CVODE_ONLY = ("variant", "rtol", "atol", "max_num_steps", "max_order", "linear_solver",
               "vector_ops")
# Chosen by simulate(accuracy=...), so not to be given with it.
_NOT_WITH_ACCURACY = ("dt", "rtol", "atol", "check_stability")


def _check_method_options(method: str, given: dict) -> None:
    """TypeError naming the first option passed that belongs to the other method."""
    other, mine = (_CVODE_ONLY, "rk4") if method == "rk4" else (_RK4_ONLY, "cvode")
    for name in other:
        if name in given and not isinstance(given[name], _Default):
            owner = "cvode" if mine == "rk4" else "rk4"
            raise TypeError(f"{name}: applies to method={owner!r} only, not to "
                            f"method={mine!r}; drop it or use method={owner!r}")


def _check_accuracy_options(given: dict) -> None:
    """TypeError naming the first option passed that accuracy= chooses itself."""
    for name in _NOT_WITH_ACCURACY:
        if not isinstance(given[name], _Default):
            raise TypeError(f"{name}: cannot be combined with accuracy= (the accuracy target "
                            f"chooses the step or tolerance and checks it); drop {name} or "
                            f"accuracy")
    for name in ("linear_solver", "vector_ops"):
        if name in given and not isinstance(given[name], _Default):
            raise TypeError(f"{name}: cannot be combined with accuracy= (its runs use the "
                            f"default solver); drop {name} or accuracy")


def _value(x):
    return x.value if isinstance(x, _Default) else x


def _as_list(value) -> list:
    return list(value) if isinstance(value, (list, tuple)) else [value]


def _wheel_count(wheel, load, offsets, excitation) -> int:
    n = 1
    for v in (wheel, load, offsets):
        if isinstance(v, (list, tuple, np.ndarray)):
            n = max(n, len(v))
    if isinstance(excitation, (list, tuple)):
        n = max(n, len(excitation))
    return n


def _check_multi_wheel_track(track, wheel, load, offsets, excitation) -> None:
    """Several wheels need a moving modal track: the error names the argument that asked
    for several wheels (and the track, when one was given)."""
    if isinstance(track, _core.ModalTrack):
        return
    name, count = next((nm, len(v)) for nm, v in (("wheel", wheel), ("load", load),
                                                  ("offsets", offsets),
                                                  ("excitation", excitation))
                       if isinstance(v, (list, tuple, np.ndarray)) and len(v) > 1)
    need = ("several wheels need a moving modal track (e.g. "
            "DiscreteSupportTrack().modal_track()), since they couple through its modes")
    if track is None:
        raise ValueError(f"{name}: has {count} entries (one per wheel), but {need}; pass "
                         f"track=... or a single {name} for one wheel")
    raise TypeError(f"track: {need}, got {type(track).__name__} ({name} has {count} "
                    f"entries, one per wheel); give a single {name} for one wheel")


def _single(value, name: str):
    """The element of a list of one (a single wheel given as lists)."""
    if isinstance(value, (list, tuple, np.ndarray)):
        if len(value) != 1:
            raise ValueError(f"{name}: give one per wheel, got {len(value)}")
        return value[0]
    return value


class ImpactModel:
    """A modal wheel on a track through a Hertzian contact, excited by the relative
    displacement r(x) at the wheel position ``x = start + speed * t``.

    Parameters
    ----------
    wheel : ModalWheel (default: ``ModalWheel.representative()``)
    track : LumpedTrack, TwoLayerTrack or EquivalentTrack (default: ``TwoLayerTrack.uic60_medium()``)
    contact : HertzContact (default: c_h = 9.41e10 N/m^1.5)
    excitation : Excitation (default: level rail)
    load : static wheel load W (N), acting at the contact point as in the paper; range of
        validity [1, 1e6] N
    speed : m/s (default 120 km/h); range of validity (0, 200] m/s
    start : rolling distance (m) of the wheel at t = 0; within +-1e6 m

    The state starts in static equilibrium under W on the excitation at t = 0, the
    wheel's modal initial conditions by the paper's transform (so a level rail keeps the
    force at W).

    Pickles as its parts (wheel, track, contact, excitation, load, speed, start), so an
    unpickled model simulates bit for bit the same.

    Several wheels on one moving modal track: ``wheel=[w1, w2, ...]``,
    ``load=[W1, W2, ...]`` (or one for all), ``offsets=[0.0, -2.5, ...]`` (m, each wheel's
    position relative to the first along the direction of travel, trailing wheels
    negative) and ``excitation`` one for all (each wheel sees it at its own position) or
    one per wheel (a wheel flat belongs to one wheel) give a
    :class:`MultiWheelImpactModel`. A single wheel given as lists of one is this model.
    """

    def __new__(cls, wheel=None, track=None, contact=None, excitation=None, load=1e5,
                speed=120 / 3.6, start=0.0, offsets=None):
        # Several wheels (lists of more than one wheel, load or offset): the multi-wheel
        # model on a moving modal track.
        if cls is ImpactModel and _wheel_count(wheel, load, offsets, excitation) > 1:
            return MultiWheelImpactModel(wheel, track, contact, excitation, load, speed, start,
                                         offsets)
        return super().__new__(cls)

    def __init__(self, wheel: _core.ModalWheel | None = None, track: _core.Track | None = None,
                 contact: _core.HertzContact | None = None,
                 excitation: _core.Excitation | None = None, load: float = 1e5,
                 speed: float = 120 / 3.6, start: float = 0.0, offsets=None) -> None:
        # A single wheel given as lists of one is exactly the single-wheel model.
        wheel, load, excitation = (_single(wheel, "wheel"), _single(load, "load"),
                                   _single(excitation, "excitation"))
        if offsets is not None and [float(o) for o in _as_list(offsets)] != [0.0]:
            raise ValueError("offsets: must be [0.0] for a single wheel (the offsets are the "
                             f"wheels' positions relative to the first), got {offsets!r}")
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
    has_residual_flexibility = property(
        lambda self: self._impl.has_residual_flexibility,
        doc="whether a residual flexibility (wheel or track) acts in series with the contact")

    def residual_flexibility(self, t: float = 0.0) -> float:
        """The series flexibility (m/N) at time ``t`` (s): the wheel's r_cc plus the modal
        track's residual at the contact point x_c(t); 0 without residual flexibilities."""
        return self._impl.residual_flexibility(as_scalar(t, "t"))

    @property
    def rk4_stability_limit(self) -> _core.Rk4StabilityLimit:
        """The RK4 stability limit of the model linearised about its static state
        (``.dt`` in s, ``.frequency`` in Hz, ``.eigenvalue``, ``.wheel_participation``
        and ``.description`` of the mode that sets it): the eigenvalues of
        ``jacobian(0, initial_state())`` (wheel modes, track states and the linearised
        Hertz stiffness ``contact.linear_stiffness(load)``) against the RK4 stability
        polynomial. ``simulate(method="rk4")`` refuses a larger ``dt``."""
        return self._impl.rk4_stability_limit

    def simulate(self, t_end: float, method: Literal["rk4", "cvode"] = "rk4", *,
                 dt: float = _Default(1e-6), output_dt: float | None = None,
                 variant: Literal["bdf", "adams"] = _Default("bdf"),
                 rtol: float = _Default(1e-8), atol=_Default(None),
                 max_num_steps: int = _Default(100_000), max_order: int = _Default(0),
                 split_at_breakpoints: bool = _Default(True),
                 check_stability: bool = _Default(True),
                 initial_condition: str | np.ndarray = "paper_transform",
                 accuracy: float | None = None,
                 linear_solver: Literal["structured", "dense", "sundials_dense"] = _Default(
                     "structured"),
                 vector_ops: Literal["modalcpp", "sundials"] = _Default("modalcpp"),
                 ) -> ImpactResult:
        """Integrate from t = 0 to ``t_end`` (s).

        ``method="rk4"``: classical fixed-step RK4 with step ``dt`` (s, default 1e-6);
        steps are split at the excitation's breakpoints unless
        ``split_at_breakpoints=False``. A ``dt`` beyond ``rk4_stability_limit`` raises
        ValueError naming the limit and the mode that sets it, unless
        ``check_stability=False``; either way a run that diverges (non-finite state or a
        contact force beyond 1000 x the load) raises ``SolverError`` (flag
        "RK4_DIVERGED").
        ``method="cvode"``: SUNDIALS CVODE (``variant`` "bdf" (default) or "adams") with
        Newton iterations and the analytic Jacobian, roots on the contact compression and
        stops at breakpoints; ``rtol`` (default 1e-8), ``atol`` (scalar, per-state vector
        or None (default): ``default_atol`` of the physical scales, with BDF then run at
        rtol / 4, never below 1e-9; ``res.stats.cvode_rtol`` says what CVODE got),
        ``max_num_steps`` (default 100000, CVODE's limit on steps per output interval)
        and ``max_order`` (default 0: CVODE's) as in CVODE. ``linear_solver``:
        "structured" (default: the Newton systems solved by their block-plus-rank-one
        structure, O(n)), "dense" (Eigen's LU of the n x n Newton matrix) or
        "sundials_dense" (SUNDIALS' dense solver: the reference); ``vector_ops``:
        "modalcpp" (default: its own serial kernels, bit-identical) or "sundials" (the
        library's serial N_Vector). These change round-off and speed, not the method.
        An option of the other method (``rtol`` with RK4, ``dt`` with CVODE, ...) raises
        TypeError naming it.
        ``output_dt``: record on a uniform grid (s); default every step. Output beyond
        2 GB (samples x 48 bytes) is refused (ValueError naming output_dt). The GIL is
        released during the integration; Ctrl-C stops it (KeyboardInterrupt within about
        0.05 s). Raises ``SolverError`` naming the CVODE flag.
        ``initial_condition``: "paper_transform" (the quiet start: the paper's P^T M
        transform of the static state), "rigid_only" (the paper's simplification: the
        rigid displacement only; the same unless the load acts away from the contact, as
        at the hub of an FE wheel), "zero_modal" (all wheel modal coordinates zero), or a
        full state vector of size ``state_size``.
        ``accuracy``: a target for the contact force, the max over the output grid of
        |F - F_true| divided by the peak force (e.g. 1e-4). The step (RK4) or the
        tolerance (CVODE, default atol) is chosen to meet it and checked by further runs
        (RK4: Richardson from the steps dt, 2 dt and 4 dt, returning the run at dt; CVODE:
        rtol and rtol / 10, returning the tighter run); ``res.error_estimate`` then holds
        the estimate, <= accuracy, or ``SolverError`` says what was reached (at most two
        refinements, at most 5e7 right-hand-side evaluations in all; use
        ``mc.accuracy.simulate_to_accuracy`` to change these or see every run's cost).
        ``output_dt`` defaults to min(1e-5 s, t_end / 100) then. ``dt``, ``rtol``,
        ``atol`` and ``check_stability`` cannot be given with it (TypeError).
        """
        if method not in ("rk4", "cvode"):
            raise ValueError(f"method: must be 'rk4' or 'cvode', got {method!r}")
        _check_method_options(method, {
            "dt": dt, "split_at_breakpoints": split_at_breakpoints,
            "check_stability": check_stability, "variant": variant, "rtol": rtol,
            "atol": atol, "max_num_steps": max_num_steps, "max_order": max_order,
            "linear_solver": linear_solver, "vector_ops": vector_ops})
        if accuracy is not None:
            _check_accuracy_options({"dt": dt, "rtol": rtol, "atol": atol,
                                     "check_stability": check_stability,
                                     "linear_solver": linear_solver,
                                     "vector_ops": vector_ops})
        dt, split_at_breakpoints, check_stability = (
            _value(dt), _value(split_at_breakpoints), _value(check_stability))
        variant, rtol, atol = _value(variant), _value(rtol), _value(atol)
        max_num_steps, max_order = _value(max_num_steps), _value(max_order)
        t_end = as_scalar(t_end, "t_end")
        out = None if output_dt is None else as_scalar(output_dt, "output_dt")
        given = None
        if isinstance(initial_condition, str):
            ic = initial_condition
        else:
            ic = "paper_transform"
            given = as_float_array(initial_condition, "initial_condition", 1)
            if given.size != self.state_size or not np.isfinite(given).all():
                raise ValueError(f"initial_condition: a state vector must hold {self.state_size} "
                                 f"finite values (state_size), got {given.size}"
                                 + ("" if given.size != self.state_size else
                                    " with NaN or infinity"))
        if accuracy is not None:
            run = _core.accuracy.run_to_accuracy(
                self._impl, t_end, as_scalar(accuracy, "accuracy"), method, out, variant,
                as_count(max_num_steps, "max_num_steps"), as_count(max_order, "max_order"),
                bool(split_at_breakpoints), ic, given)
            res = run.result
        elif method == "rk4":
            res = self._impl.simulate_rk4(t_end, as_scalar(dt, "dt"), out,
                                          bool(split_at_breakpoints), ic, given,
                                          bool(check_stability))
        else:
            if atol is not None:
                a = as_float_array(atol, "atol", (0, 1))
                atol = np.full(self.state_size, float(a)) if a.ndim == 0 else a
            res = self._impl.simulate_cvode(t_end, variant, as_scalar(rtol, "rtol"), atol,
                                            as_count(max_num_steps, "max_num_steps"), out,
                                            as_count(max_order, "max_order"), ic, given,
                                            _value(linear_solver), _value(vector_ops))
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

    def compression(self, t: float, state) -> float:
        """The Hertz compression delta (m) at time ``t`` of ``state`` (with a residual
        flexibility: the solution of the series equation)."""
        return self._impl.compression(as_scalar(t, "t"), as_float_array(state, "state", 1))

    def breakpoint_times(self, t_end: float) -> np.ndarray:
        """Times (s) in (0, t_end) at which the wheel passes an excitation breakpoint."""
        return np.asarray(self._impl.breakpoint_times(as_scalar(t_end, "t_end")))

    def default_atol(self, rtol: float) -> np.ndarray:
        """The per-state absolute tolerances CVODE uses when ``atol=None``."""
        return self._impl.default_atol(as_scalar(rtol, "rtol"))

    def __repr__(self) -> str:
        return (f"ImpactModel(wheel={self.wheel!r}, track={self.track!r}, contact={self.contact!r}, "
                f"excitation={self.excitation!r}, load={self.load:g} N, speed={self.speed:.4g} m/s)")
