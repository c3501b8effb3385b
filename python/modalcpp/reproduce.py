"""``python -m modalcpp reproduce``: the paper's figures and a JSON summary."""

from __future__ import annotations

import json
import pathlib

import numpy as np

from . import figures, paper


def _jsonable(value):
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, (np.floating, np.integer)):
        return value.item()
    return value


def reproduce(out: str | pathlib.Path) -> dict:
    """Write fig2_undamped.png, fig3_damped.png and summary.json into ``out``."""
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
    (out / "summary.json").write_text(json.dumps(summary, indent=2))
    return summary
