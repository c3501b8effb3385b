"""``python -m modalcpp reproduce``: the paper's figures and a JSON summary."""

from __future__ import annotations

import json
import pathlib

import numpy as np

from . import figures, paper
from .cases import ImpactCase


def _jsonable(value):
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, (np.floating, np.integer)):
        return value.item()
    return value


def reproduce(out: str | pathlib.Path, method: str = "rk4") -> dict:
    """Write fig2_undamped.png, fig3_damped.png (Examples 1-2), fig5_wheel_receptance.png,
    fig6_joint_trajectory.png, fig7_impact_force.png (Example 3) and summary.json."""
    out = pathlib.Path(out)
    out.mkdir(parents=True, exist_ok=True)
    summary: dict = {}
    for key, zeta, name, title in (
        ("example1", 0.0, "fig2_undamped.png", "Example 1: undamped 3-dof, unit velocities at m1, m2"),
        ("example2", 0.1, "fig3_damped.png", "Example 2: modal damping ratio 0.1"),
    ):
        s = paper.three_dof_study(damping=zeta)
        figures.three_dof_figure(s, out / name, title)
        summary[key] = {
            k: _jsonable(s[k])
            for k in ("omega", "damping", "kept_modes", "period", "rms_error",
                      "rms_error_first_cycle", "rms_error_last_cycle", "max_abs_error")
        }
        summary[key]["figure"] = name
        summary[key]["t_end"] = float(s["t"][-1])

    case = ImpactCase()
    model = case.model()
    figures.wheel_receptance_figure(model.wheel, out / "fig5_wheel_receptance.png")
    figures.joint_trajectory_figure(model.excitation, out / "fig6_joint_trajectory.png")
    runs = {
        "rk4": model.simulate(case.duration(), "rk4", dt=1e-6, output_dt=1e-6),
        "cvode": model.simulate(case.duration(), "cvode", rtol=1e-10, output_dt=1e-6),
    }
    main = runs[method]
    figures.impact_force_figure(
        main, out / "fig7_impact_force.png",
        f"Representative wheel over a {case.angle_mrad:g} mrad {case.shape} dipped joint at "
        f"{case.speed_kmh:g} km/h ({main.stats.method})")
    summary["example3"] = {
        "case": case.as_dict(),
        "figure": "fig7_impact_force.png",
        "peak_force_N": main.peak_force,
        "peak_time_s": main.peak_time,
        "contact_loss_intervals_s": main.contact_loss_intervals.tolist(),
        "runs": {k: r.summary() for k, r in runs.items()},
        "rk4_vs_cvode_peak_relative_difference":
            abs(runs["rk4"].peak_force / runs["cvode"].peak_force - 1),
    }
    (out / "summary.json").write_text(json.dumps(summary, indent=2))
    return summary
