"""A wheel from a free-free finite element model: its band of modes, the modal wheel of
the impact model, the static deformation under the axle load and the quiet start.

With the load at the hub (not at the contact point, as the paper simplifies), the wheel
is statically deformed at t = 0. :func:`quiet_start_comparison` starts the impact model
from that static state transformed into modal coordinates in four ways (see
``METHODS``) and measures the force disturbance on a level rail.

Needs scipy (sparse matrices; Matrix Market files through ``scipy.io``).
"""

from __future__ import annotations

import dataclasses
import numbers
import pathlib

import numpy as np

from . import _core
from ._arrays import as_float_array, as_scalar
from .fe_io import read_dof_map, read_matrix_market, resolve_dofs
from .sparse_modes import as_csc
from .wheel import ModalWheel

#: The transforms of the static state X0 into wheel modal displacements y0:
#: ``modal_equilibrium``: the exact equilibrium of the modal wheel (P^T M X_el on the
#: flexible modes, rigid part putting the modal contact point at x_w0; the default quiet
#: start of ImpactModel); ``mass``: the paper's y0 = P^T M X0 of the full static state;
#: ``least_squares``: (P^T P)^-1 P^T X0 (Code_Aster's unweighted fit); ``rigid_only``:
#: the paper's simplification (rigid displacement only, flexible modes zero).
METHODS = ("modal_equilibrium", "mass", "least_squares", "rigid_only")


def as_sparse(value, name: str):
    """``value`` (scipy.sparse or a dense 2-D array-like) as a square float64 CSC matrix."""
    out = as_csc(value, name)
    if out.shape[0] != out.shape[1]:
        raise ValueError(f"{name}: must be square, got shape {out.shape}")
    return out


def _dof_list(value, name: str, dofs: dict | None) -> list[int]:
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


class FeWheel:
    """A wheel given by its FE mass ``M`` (kg) and stiffness ``K`` (N/m), free-free.

    ``contact_dof``: the vertical (radial) DOF of the contact point (positive down); an
    index, or a name in ``dofs`` (a named-DOF map, e.g. from :func:`load_fe_model`).
    ``load_dof``: where the static load W acts (an int, a sequence of ints, e.g. the hub
    nodes, or None: at the contact point), shared by ``load_weights`` (summing to 1;
    default equal shares). The band: modes up to ``max_frequency_hz`` (Hz), by sparse
    shift-invert Lanczos with a Sturm-sequence check. ``damping``: modal damping ratio
    (scalar, or one per mode of the band, rigid modes included).
    """

    def __init__(self, M, K, contact_dof, load_dof=None, load_weights=None,
                 max_frequency_hz: float = 5000.0, damping=1e-3, dofs: dict | None = None) -> None:
        m = as_sparse(M, "M")
        k = as_sparse(K, "K")
        if m.shape != k.shape:
            raise ValueError(f"K: has shape {k.shape} but M has {m.shape}; they must match")
        loads = _dof_list(load_dof, "load_dof", dofs)
        contact = _dof_list(contact_dof, "contact_dof", dofs)
        if len(contact) != 1:
            raise ValueError(f"contact_dof: must select one DOF, got {len(contact)}")
        weights = (np.zeros(0) if load_weights is None
                   else as_float_array(load_weights, "load_weights", 1))
        z = np.atleast_1d(as_float_array(damping, "damping", (0, 1)))
        self._impl = _core.FeWheel(m, k, contact[0], loads, weights,
                                   as_scalar(max_frequency_hz, "max_frequency_hz"), z)

    dof = property(lambda self: self._impl.dof, doc="number of DOFs n")
    contact_dof = property(lambda self: self._impl.contact_dof)
    load_dofs = property(lambda self: list(self._impl.load_dofs))
    load_weights = property(lambda self: np.array(self._impl.load_weights))
    omega = property(lambda self: np.array(self._impl.omega), doc="rad/s, ascending")
    frequency_hz = property(lambda self: np.array(self._impl.frequency_hz), doc="Hz")
    shapes = property(lambda self: np.array(self._impl.shapes), doc="(n, m), P^T M P = I")
    is_rigid = property(lambda self: np.array(self._impl.is_rigid, dtype=bool))
    residuals = property(lambda self: np.array(self._impl.residuals))
    sturm_count = property(lambda self: self._impl.sturm_count)
    solve_log = property(lambda self: self._impl.solve_log)

    @property
    def mode_count(self) -> int:
        return int(self.omega.size)

    def modal_wheel(self) -> ModalWheel:
        """The modal wheel for :class:`modalcpp.ImpactModel`: contact shapes P(contact, :),
        load shapes (the weighted hub rows of P), damping."""
        return ModalWheel._wrap(self._impl.modal_wheel)

    def load_vector(self, load: float = 1e5) -> np.ndarray:
        """F (N): +W shared at the load DOFs, -W (the contact force, up) at the contact."""
        return np.array(self._impl.load_vector(as_scalar(load, "load")))

    def solve_static(self, load: float = 1e5):
        """The static solution: ``displacement`` (m), ``residual`` ||K x - F|| / ||F||,
        ``balance`` (rigid-mode imbalance of F, relative) and ``refinements``."""
        return self._impl.solve_static(as_scalar(load, "load"))

    def static_deformation(self, load: float = 1e5) -> np.ndarray:
        """X_el (m): the elastic deformation under W (at the load and the contact),
        relative to the rigid-body motion (M-orthogonal to the rigid modes)."""
        return np.array(self.solve_static(load).displacement)

    def static_state(self, x_w0: float, load: float = 1e5) -> np.ndarray:
        """X_el plus the rigid translation that puts the contact DOF at ``x_w0`` (m)."""
        return np.array(self._impl.static_state(as_scalar(x_w0, "x_w0"), as_scalar(load, "load")))

    def initial_modal(self, method: str = "modal_equilibrium", x_w0: float = 0.0,
                      load: float = 1e5) -> np.ndarray:
        """Wheel modal displacements of the static state by ``method`` (one of
        ``METHODS``)."""
        if not isinstance(method, str):
            raise TypeError(f"method: expected one of {METHODS}, got {type(method).__name__}")
        return np.array(self._impl.initial_modal(method, as_scalar(x_w0, "x_w0"),
                                                 as_scalar(load, "load")))

    def __repr__(self) -> str:
        return (f"FeWheel(dof={self.dof}, modes={self.mode_count}, "
                f"rigid={int(self.is_rigid.sum())}, loads={len(self.load_dofs)})")


def load_fe_model(folder) -> tuple:
    """Read an FE model folder: ``mass.mtx``, ``stiffness.mtx`` (Matrix Market) and
    ``dofs.json`` or ``dofs.csv`` (name -> DOF indices). Returns ``(M, K, dofs)``."""
    d = pathlib.Path(folder)
    names = [d / "dofs.json", d / "dofs.csv"]
    dof_file = next((f for f in names if f.is_file()), None)
    for f in (d / "mass.mtx", d / "stiffness.mtx", dof_file):
        if f is None or not f.is_file():
            raise ValueError(f"folder: {f or names[0]} does not exist (an FE model folder holds "
                             "mass.mtx, stiffness.mtx and dofs.json or dofs.csv)")
    return (read_matrix_market(d / "mass.mtx"), read_matrix_market(d / "stiffness.mtx"),
            read_dof_map(dof_file))


@dataclasses.dataclass
class QuietStartRow:
    """One start of the comparison: ``method``, ``initial_compression_error`` (m, delta(0)
    minus the static compression), ``max_force_error`` (N, max |f_c - W| over the run),
    ``rms_force_error`` (N), and the histories ``time`` (s) and ``force_error`` (N)."""

    method: str
    initial_compression_error: float
    max_force_error: float
    rms_force_error: float
    time: np.ndarray = dataclasses.field(repr=False)
    force_error: np.ndarray = dataclasses.field(repr=False)


def quiet_start_comparison(fe_wheel: FeWheel, load: float = 1e5, t_end: float = 0.03,
                           dt: float = 2e-6, speed: float = 30.0, track=None, contact=None,
                           methods=METHODS) -> list[QuietStartRow]:
    """Start an :class:`~modalcpp.ImpactModel` of ``fe_wheel`` on a level rail from the
    static state transformed by each of ``methods`` (wheel velocities zero, track at its
    static state under ``load`` (N)), integrate with RK4 (step ``dt``, s) to ``t_end`` (s)
    and measure the force disturbance. Track: ``TwoLayerTrack.uic60_medium()`` unless
    given; contact: ``HertzContact()`` unless given."""
    from .impact import ImpactModel

    if not isinstance(fe_wheel, FeWheel):
        raise TypeError(f"fe_wheel: expected a modalcpp FeWheel, got {type(fe_wheel).__name__}")
    W = as_scalar(load, "load")
    model = ImpactModel(fe_wheel.modal_wheel(), track, contact, load=W,
                        speed=as_scalar(speed, "speed"))
    base = model.initial_state("paper_transform")
    nw = fe_wheel.mode_count
    phi = np.array(model.wheel.contact_shapes)
    x_w0 = float(phi @ base[:nw])
    rows = []
    for method in methods:
        state = base.copy()
        state[:nw] = fe_wheel.initial_modal(method, x_w0, W)
        state[nw:2 * nw] = 0.0
        res = model.simulate(t_end, "rk4", dt=dt, initial_condition=state)
        err = res.contact_force - W
        rows.append(QuietStartRow(method, float(phi @ state[:nw] - x_w0),
                                  float(np.abs(err).max()), float(np.sqrt(np.mean(err**2))),
                                  res.time, err))
    return rows


def comparison_table(rows: list[QuietStartRow]) -> str:
    """The comparison as a Markdown table (um, kN)."""
    lines = ["| start | initial compression error (um) | max abs(f_c - W) (kN) | rms (kN) |",
             "|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r.method} | {r.initial_compression_error * 1e6:.3g} | "
                     f"{r.max_force_error / 1e3:.3g} | {r.rms_force_error / 1e3:.3g} |")
    return "\n".join(lines)


def quiet_start_figure(rows: list[QuietStartRow], path, title: str = "") -> pathlib.Path:
    """f_c(t) - W for each start, one panel per method (shared axes), saved to ``path``."""
    from .figures import _pyplot, save

    plt = _pyplot()
    fig, axes = plt.subplots(len(rows), 1, figsize=(7, 1.6 + 1.5 * len(rows)), sharex=True,
                             sharey=True, squeeze=False)
    for ax, r, color in zip(axes[:, 0], rows, ("k", "C0", "C1", "C3", "C2", "C4")):
        ax.plot(r.time * 1e3, r.force_error / 1e3, color=color, lw=0.7)
        ax.set_ylabel("$f_c - W$ (kN)")
        ax.set_title(f"{r.method}: max {r.max_force_error / 1e3:.3g} kN", fontsize=9)
        ax.grid(alpha=0.3)
    axes[-1, 0].set_xlabel("time (ms)")
    if title:
        fig.suptitle(title, fontsize=10)
    return save(fig, path)


def disc_wheel_comparison_figure(folder, path, t_end: float = 0.03) -> tuple:
    """Regenerate docs/figures/fe_wheel_quiet_start.png from the shipped model folder
    (examples/models/disc_wheel): FE wheel loaded at the hub (W = 100 kN), 5 kHz band,
    damping 1e-3, level UIC60 track. Returns (path, rows)."""
    M, K, dofs = load_fe_model(folder)
    wheel = FeWheel(M, K, dofs["contact"][0], dofs["hub"], max_frequency_hz=5000.0,
                    damping=1e-3)
    rows = quiet_start_comparison(wheel, t_end=t_end)
    out = quiet_start_figure(rows, path, title="Disc-wheel MODEL loaded at the hub, W = 100 kN,"
                             " level rail: quiet start by transform")
    return out, rows
