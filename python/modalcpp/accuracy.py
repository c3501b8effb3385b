"""CVODE-versus-RK4 accuracy checks on your own impact models (the studies run in C++).

    comparison = mc.accuracy.compare(res_a, res_b)            # b against the reference a
    conv = mc.accuracy.convergence_study(model, t_end, dts=[8e-6, 4e-6, 2e-6, 1e-6])
    tol = mc.accuracy.tolerance_study(model, t_end, rtols=[1e-5, 1e-6, 1e-7, 1e-8])
    wp = mc.accuracy.work_precision(model, t_end, dts=..., rtols=...)
    wp.recommend(accuracy=1e-4).text                          # from the study's data
    mc.accuracy.recommend(model, 1e-4, t_end=t_end).text      # from runs to the target
    run = mc.accuracy.simulate_to_accuracy(model, t_end, 1e-4, method="rk4")  # run.result

The target is ``accuracy`` everywhere (a relative error).

Errors are relative: force errors are divided by the reference's peak force.
"""

from __future__ import annotations

import csv
import json
import math
import pathlib
from typing import Sequence

import numpy as np

from . import _core
from ._arrays import as_count, as_float_array, as_scalar
from .impact import ImpactModel, ImpactResult

_acc = _core.accuracy

DEFAULT_DTS = (1.6e-5, 8e-6, 4e-6, 2e-6, 1e-6)
DEFAULT_RTOLS = (1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10)


def _impl(model, several: bool = False):
    """The C++ model of ``model`` (with ``several``: a MultiWheelModel too)."""
    if isinstance(model, ImpactModel):
        impl = model._impl
    else:
        impl = model
    if isinstance(impl, _core.ImpactModel) or (several and isinstance(impl, _core.MultiWheelModel)):
        return impl
    if isinstance(impl, _core.MultiWheelModel):
        raise TypeError("model: this study takes a model of one wheel; for several wheels use "
                        "simulate(accuracy=...) or simulate_to_accuracy")
    raise TypeError(f"model: expected a modalcpp.ImpactModel, got {type(model).__name__}")


def _renamed(old: dict, new: str) -> None:
    """TypeError naming the new spelling when an old keyword was passed."""
    for name in old:
        raise TypeError(f"{name}: renamed to {new}")


def _result(res, name: str) -> _core.ImpactResult:
    if isinstance(res, ImpactResult):
        return res._impl
    if isinstance(res, _core.ImpactResult):
        return res
    raise TypeError(f"{name}: expected a modalcpp.ImpactResult, got {type(res).__name__}")


def _list(values, name: str) -> list[float]:
    return [float(v) for v in as_float_array(values, name, 1)]


def to_dict(obj):
    """A study, row or comparison as plain Python data (for JSON)."""
    if isinstance(obj, (list, tuple)):
        return [to_dict(v) for v in obj]
    if isinstance(obj, float):
        return None if math.isnan(obj) else obj
    if isinstance(obj, (int, str, bool)) or obj is None:
        return obj
    if isinstance(obj, _core.ImpactResult):
        return {"peak_force": obj.peak_force, "peak_time": obj.peak_time,
                "samples": int(len(obj.time)), "method": obj.stats.method}
    if isinstance(obj, np.ndarray):
        return obj.tolist()
    fields = [n for n in dir(obj) if not n.startswith("_") and not callable(getattr(obj, n))]
    return {n: to_dict(getattr(obj, n)) for n in fields}


# ---------------------------------------------------------------------------- API
def compare(a, b) -> _acc.Comparison:
    """Metrics of result ``b`` against the reference ``a`` (same model). Grids that differ
    are interpolated (``.interpolated`` and ``.note`` say so). Fields: ``force``,
    ``wheel_displacement``, ``rail_displacement`` (each with max/rms, absolute and
    relative), ``peak_force_relative``, ``peak_time_difference``, contact-loss counts and
    the largest difference of the loss/regain times.

    Parameters
    ----------
    a : ImpactResult
        The reference.
    b : ImpactResult
        The run compared with it.

    Returns
    -------
    Comparison
        Differences in N and m (relative ones dimensionless), peak-time difference (s).

    Examples
    --------
    >>> model = mc.ImpactModel(excitation=mc.DippedJoint(0.02, 0.5, 0.2), speed=30.0)
    >>> fine = model.simulate(0.01, dt=1e-6, output_dt=1e-5)
    >>> coarse = model.simulate(0.01, dt=5e-6, output_dt=1e-5)
    >>> mc.accuracy.compare(fine, fine).force.max_rel
    0.0
    >>> 0 < mc.accuracy.compare(fine, coarse).force.max_rel < 1e-3
    True
    """
    return _acc.compare(_result(a, "a"), _result(b, "b"))


def make_reference(model, t_end: float, output_dt: float, method: str = "cvode",
                   rtol: float = 1e-12, dt: float = 0.0) -> _acc.ReferenceRun:
    """A reference run (CVODE BDF at ``rtol``, checked by a second run at a looser tolerance,
    or RK4 at ``dt``) on a uniform grid of ``output_dt``, tagged with the model's fingerprint.

    Parameters
    ----------
    model : ImpactModel
        The model.
    t_end : float
        End time (s).
    output_dt : float
        Output grid spacing (s).
    method : {"cvode", "rk4"}
        The reference's method.
    rtol : float
        CVODE relative tolerance (dimensionless).
    dt : float
        RK4 step (s); 0: automatic.

    Returns
    -------
    ReferenceRun
    """
    return _acc.make_reference(_impl(model), as_scalar(t_end, "t_end"),
                               as_scalar(output_dt, "output_dt"), method, as_scalar(rtol, "rtol"),
                               as_scalar(dt, "dt"))


def as_reference(model, t_end: float, result, description: str = "user-supplied result"):
    """Use your own result (of this model) as the reference of a study.

    Parameters
    ----------
    model : ImpactModel
        The model.
    t_end : float
        End time (s).
    result : ImpactResult
        The run to use.
    description : str
        How it was made.

    Returns
    -------
    ReferenceRun
    """
    return _acc.as_reference(_impl(model), as_scalar(t_end, "t_end"), _result(result, "result"),
                             description)


def convergence_study(model, t_end: float, dts: Sequence[float] = DEFAULT_DTS, reference=None,
                      output_dt: float | None = None, accuracy: float = 1e-6,
                      split_at_breakpoints: bool = True, **renamed) -> _acc.ConvergenceStudy:
    """RK4 at the strictly decreasing steps ``dts`` (s) against a reference (default: CVODE
    BDF at rtol 1e-12, itself checked by a run at 1e-11). Rows give the relative errors,
    the observed order between successive steps and the cost; ``verdict`` says whether
    the finest step reaches ``accuracy`` (the target relative peak-force error;
    ``.accuracy`` on the study).

    Parameters
    ----------
    model : ImpactModel
        The model.
    t_end : float
        End time (s).
    dts : sequence of float
        RK4 steps (s), strictly decreasing.
    reference : ReferenceRun, optional
        Default: made here.
    output_dt : float, optional
        Output grid spacing (s).
    accuracy : float
        Target relative peak-force error (dimensionless).
    split_at_breakpoints : bool
        RK4 splits its steps at breakpoints.

    Returns
    -------
    ConvergenceStudy

    Raises
    ------
    TypeError
        For an unknown keyword or a non-bool ``split_at_breakpoints``.
    """
    _renamed({k: v for k, v in renamed.items() if k == "target"}, "accuracy")
    if renamed:
        raise TypeError(f"convergence_study: unexpected keyword {next(iter(renamed))!r}")
    if not isinstance(split_at_breakpoints, (bool, np.bool_)):
        raise TypeError(f"split_at_breakpoints: expected a bool (True or False), got "
                        f"{type(split_at_breakpoints).__name__}")
    return _acc.convergence_study(_impl(model), as_scalar(t_end, "t_end"), _list(dts, "dts"),
                                  reference, output_dt, as_scalar(accuracy, "accuracy"),
                                  bool(split_at_breakpoints))


def tolerance_study(model, t_end: float, rtols: Sequence[float] = DEFAULT_RTOLS,
                    variant: str = "bdf", reference=None,
                    output_dt: float | None = None, atol_scale: float = 1.0) -> _acc.ToleranceStudy:
    """CVODE at each relative tolerance against a reference (default: fine RK4): error,
    cost and the achieved-error to tolerance ratio. Each run uses
    ``atol = model.default_atol(rtol) * atol_scale``.

    Parameters
    ----------
    model : ImpactModel
        The model.
    t_end : float
        End time (s).
    rtols : sequence of float
        Relative tolerances (dimensionless).
    variant : {"bdf", "adams"}
        CVODE's method.
    reference : ReferenceRun, optional
        Default: fine RK4.
    output_dt : float, optional
        Output grid spacing (s).
    atol_scale : float
        Factor on the default atol (dimensionless).

    Returns
    -------
    ToleranceStudy
    """
    return _acc.tolerance_study(_impl(model), as_scalar(t_end, "t_end"), _list(rtols, "rtols"),
                                variant, reference, output_dt, as_scalar(atol_scale, "atol_scale"))


def work_precision(model, t_end: float, dts: Sequence[float] = DEFAULT_DTS,
                   rtols: Sequence[float] = DEFAULT_RTOLS, variants=("bdf", "adams"),
                   reference=None, output_dt: float | None = None,
                   atol_scale: float = 1.0) -> _acc.WorkPrecision:
    """RK4 steps and CVODE tolerances against one common reference: error, right-hand-side
    evaluations and wall time of every run.

    Parameters
    ----------
    model : ImpactModel
        The model.
    t_end : float
        End time (s).
    dts : sequence of float
        RK4 steps (s).
    rtols : sequence of float
        CVODE tolerances (dimensionless).
    variants : sequence of str
        CVODE variants.
    reference : ReferenceRun, optional
        Default: made here.
    output_dt : float, optional
        Output grid spacing (s).
    atol_scale : float
        Factor on the default atol (dimensionless).

    Returns
    -------
    WorkPrecision
    """
    return _acc.work_precision(_impl(model), as_scalar(t_end, "t_end"), _list(dts, "dts"),
                               _list(rtols, "rtols"), list(variants), reference, output_dt,
                               as_scalar(atol_scale, "atol_scale"))


def recommend(model=None, accuracy: float | None = None, *, t_end: float | None = None,
              output_dt: float | None = None, variants=("bdf", "adams"),
              cost: str = "rhs_evaluations", **renamed):
    """The RK4 step and the CVODE tolerance that reach ``accuracy`` on the force history
    (max over the output grid of ``|F - F_true|`` / peak) at the lowest cost
    (``"rhs_evaluations"`` or ``"wall_time"``), from runs to the target: the machinery of
    ``model.simulate(t_end, accuracy=...)`` (:func:`~modalcpp.accuracy.simulate_to_accuracy`) with RK4 and
    each CVODE variant of ``variants`` on the grid ``output_dt`` (s; default min(1e-5 s,
    t_end / 100)). ``.target_runs`` holds the runs that reached it (each with its
    ``result``, setting, estimate and cost), ``.failures`` says why the others did not.

    To read a recommendation from a work-precision study's data instead, use the
    study's own method, ``work_precision(...).recommend(accuracy, cost)``.

    Parameters
    ----------
    model : ImpactModel
        The model.
    accuracy : float
        Target relative force error (dimensionless).
    t_end : float
        End time (s).
    output_dt : float, optional
        Output grid spacing (s).
    variants : sequence of str
        CVODE variants to try.
    cost : {"rhs_evaluations", "wall_time"}
        What "cheapest" means.

    Returns
    -------
    Recommendation

    Raises
    ------
    TypeError
        If ``accuracy`` or ``t_end`` is missing, or ``model`` is a study.
    """
    _renamed({k: v for k, v in renamed.items() if k == "target"}, "accuracy")
    _renamed({k: v for k, v in renamed.items() if k == "wp"}, "model (a study: "
             "work_precision(...).recommend(accuracy))")
    if renamed:
        raise TypeError(f"recommend: unexpected keyword {next(iter(renamed))!r}")
    if accuracy is None:
        raise TypeError("accuracy: required (the target relative error of the force history)")
    if t_end is None:
        raise TypeError("t_end: required (s, the end time of the runs to the target)")
    if isinstance(model, _acc.WorkPrecision):
        raise TypeError("model: got a work-precision study; read its recommendation with "
                        "study.recommend(accuracy, cost)")
    return _acc.recommend(
        _impl(model), as_scalar(t_end, "t_end"), as_scalar(accuracy, "accuracy"),
        None if output_dt is None else as_scalar(output_dt, "output_dt"), list(variants), cost)


def simulate_to_accuracy(model, t_end: float, accuracy: float, method: str = "rk4", *,
                         output_dt: float | None = None, variant: str = "bdf",
                         max_refinements: int = 2, max_rhs_evaluations: float = 5e7,
                         safety: float = 0.5, check_factor: float = 10.0,
                         split_at_breakpoints: bool = True):
    """One run that meets ``accuracy`` on the force history (max over the output grid of
    ``|F - F_true|`` / peak), with its error estimate: what ``model.simulate(t_end, method,
    accuracy=...)`` does (the same C++ function), returning also the chosen setting
    (``dt`` or ``rtol`` and ``check_rtol``), the observed order (RK4), every run made
    (``trials``) and the total cost (``rhs_evaluations``, ``wall_time``); ``.result`` is
    the run (its ``error_estimate`` set). RK4 estimates by Richardson from the steps dt,
    2 dt, 4 dt; CVODE from rtol against rtol / ``check_factor``. The target is refined
    up to ``max_refinements`` times, the next setting aiming at ``safety`` x accuracy,
    within ``max_rhs_evaluations``; otherwise ``SolverError`` says what was reached.
    Several wheels: a ``MultiWheelTargetRun`` whose estimate is the largest over the
    wheels (each on its own peak); its ``.result`` is the C++ result (wrap it with
    ``modalcpp.MultiWheelResult`` for the per-wheel arrays), as ``.result`` of one wheel
    is a C++ ImpactResult.

    Parameters
    ----------
    model : ImpactModel
        The model.
    t_end : float
        End time (s).
    accuracy : float
        Target relative force error (dimensionless).
    method : {"rk4", "cvode"}
        The method.
    output_dt : float, optional
        Output grid spacing (s); default min(1e-5 s, t_end / 100).
    variant : {"bdf", "adams"}
        CVODE's method.
    max_refinements : int
        Refinements allowed.
    max_rhs_evaluations : float
        Budget of right-hand-side evaluations.
    safety : float
        The next setting aims at safety x accuracy (dimensionless).
    check_factor : float
        CVODE's check runs at rtol / check_factor (dimensionless).
    split_at_breakpoints : bool
        RK4 option.

    Returns
    -------
    TargetRun or MultiWheelTargetRun

    Raises
    ------
    SolverError
        If the target is not reached within the limits.

    Examples
    --------
    >>> model = mc.ImpactModel(excitation=mc.DippedJoint(0.02, 0.5, 0.2), speed=30.0)
    >>> run = mc.accuracy.simulate_to_accuracy(model, 0.01, 1e-3)
    >>> run.error_estimate <= 1e-3
    True
    """
    if not isinstance(split_at_breakpoints, (bool, np.bool_)):
        raise TypeError(f"split_at_breakpoints: expected a bool (True or False), got "
                        f"{type(split_at_breakpoints).__name__}")
    return _acc.run_to_accuracy(
        _impl(model, several=True), as_scalar(t_end, "t_end"), as_scalar(accuracy, "accuracy"),
        method,
        None if output_dt is None else as_scalar(output_dt, "output_dt"), variant,
        split_at_breakpoints=bool(split_at_breakpoints),
        max_refinements=as_count(max_refinements, "max_refinements"),
        max_rhs_evaluations=as_scalar(max_rhs_evaluations, "max_rhs_evaluations"),
        safety=as_scalar(safety, "safety"), check_factor=as_scalar(check_factor, "check_factor"))


# ---------------------------------------------------------------------------- output
def _write_csv(path: pathlib.Path, rows: list[dict]) -> None:
    keys = [k for k in rows[0] if not isinstance(rows[0][k], (dict, list))] if rows else []
    with path.open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys, extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow(r)


def write_tables(out: pathlib.Path, conv, tol_studies, wp) -> dict[str, pathlib.Path]:
    """CSV and JSON tables of the studies into ``out``."""
    out.mkdir(parents=True, exist_ok=True)
    paths = {}
    conv_rows = [to_dict(r) for r in conv.rows]
    _write_csv(out / "convergence.csv", conv_rows)
    paths["convergence.csv"] = out / "convergence.csv"
    tol_rows = []
    for study in tol_studies:
        for r in study.rows:
            d = to_dict(r)
            d["method"] = study.method
            tol_rows.append(d)
    _write_csv(out / "tolerance.csv", tol_rows)
    paths["tolerance.csv"] = out / "tolerance.csv"
    _write_csv(out / "work_precision.csv", [to_dict(p) for p in wp.points])
    paths["work_precision.csv"] = out / "work_precision.csv"
    (out / "accuracy.json").write_text(json.dumps(
        {"convergence": to_dict(conv), "tolerance": [to_dict(s) for s in tol_studies],
         "work_precision": to_dict(wp)}, indent=2))
    paths["accuracy.json"] = out / "accuracy.json"
    return paths


def work_precision_figure(wp, path) -> pathlib.Path:
    """Error against right-hand-side evaluations and against wall time, per method."""
    from .figures import _pyplot, save

    plt = _pyplot()
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.2), sharey=True)
    methods = sorted({p.method for p in wp.points if not p.failed})
    for k, method in enumerate(methods):
        pts = [p for p in wp.points if p.method == method and not p.failed and p.peak_force_error > 0]
        err = [p.peak_force_error for p in pts]
        for ax, cost in zip(axes, ([p.rhs_evaluations for p in pts], [p.wall_time for p in pts])):
            ax.loglog(cost, err, "o-", color=f"C{k}", label=method, ms=4)
    axes[0].set_xlabel("right-hand-side evaluations")
    axes[1].set_xlabel("wall time (s)")
    axes[0].set_ylabel("relative peak-force error")
    for ax in axes:
        ax.grid(alpha=0.3, which="both")
    axes[0].legend(loc="upper right", fontsize=8)
    fig.suptitle(f"Work-precision, {wp.t_end * 1e3:g} ms (reference: {wp.reference.description})",
                 fontsize=9)
    return save(fig, path)


def convergence_figure(conv, path) -> pathlib.Path:
    """RK4 errors against the step, with slope-4 guide."""
    from .figures import _pyplot, save

    plt = _pyplot()
    rows = [r for r in conv.rows if not r.failed]
    dt = np.array([r.dt for r in rows])
    fig, ax = plt.subplots(figsize=(6, 4.2))
    ax.loglog(dt, [r.peak_force_error for r in rows], "o-", label="peak force")
    ax.loglog(dt, [r.max_force_error for r in rows], "s-", label="max force difference")
    if len(rows):
        e0 = max(rows[0].max_force_error, 1e-300)
        ax.loglog(dt, e0 * (dt / dt[0]) ** 4, "k:", lw=1, label="slope 4")
    ax.set_xlabel("RK4 step dt (s)")
    ax.set_ylabel("relative error")
    ax.set_title("RK4 convergence against the CVODE reference", fontsize=10)
    ax.grid(alpha=0.3, which="both")
    ax.legend(loc="upper left", fontsize=8)
    return save(fig, path)
