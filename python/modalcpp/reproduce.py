"""``python -m modalcpp reproduce``: the paper's figures and a JSON summary."""

from __future__ import annotations

import json
import pathlib

import numpy as np

from . import figures, paper
from .cases import PARAMETER_LABELS, ImpactCase


def _jsonable(value):
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, (np.floating, np.integer)):
        return value.item()
    return value


def reproduce(out: str | pathlib.Path, method: str = "rk4",
              fe_model: str | pathlib.Path | None = "examples/models/disc_wheel") -> dict:
    """Write fig2_undamped.png, fig3_damped.png (Examples 1-2), fig5_wheel_receptance.png,
    fig6_joint_trajectory.png, fig7_impact_force.png (Example 3), the large-model figures
    fig8_discrete_track_receptance.png, fig9_sleeper_passing.png (the modal track on
    discrete supports) and, when the FE model folder ``fe_model`` exists (default: the
    shipped disc-wheel MODEL, relative to the working directory),
    fig10_fe_wheel_quiet_start.png; the study figure fig11_study_peak_force.png (peak force
    against speed for three dip angles on the default case, on two threads); and
    summary.json."""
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
    summary["discrete_track"] = _discrete_track(out, case)
    summary["fe_wheel"] = _fe_wheel(out, fe_model)
    summary["study"] = _study(out)
    summary["noise"] = _noise(out, case)
    (out / "summary.json").write_text(json.dumps(summary, indent=2))
    return summary


def _discrete_track(out: pathlib.Path, case: ImpactCase) -> dict:
    """UIC60 on discrete supports as a moving modal track: receptance, sleeper passing on a
    level rail and the default dipped joint (RK4) against the two-layer track."""
    from .impact import ImpactModel
    from .track import DiscreteSupportTrack, TwoLayerTrack, pinned_pinned_frequency_hz
    from .wheel import HertzContact, ModalWheel

    track = DiscreteSupportTrack()
    modal = track.modal_track(5000.0)
    figures.discrete_track_receptance_figure(track, modal, out / "fig8_discrete_track_receptance.png",
                                             reference=TwoLayerTrack.uic60_medium())
    f = np.arange(600.0, 1600.0, 1.0)
    mid = np.abs(modal.receptance(f))
    runs = {}
    for v in (30.0, 40.0):
        m = ImpactModel(ModalWheel.representative(), modal, HertzContact(case.c_h),
                        load=case.load, speed=v)
        runs[v] = m.simulate(0.12, "rk4", dt=5e-6, output_dt=5e-5)
    figures.sleeper_passing_figure(runs, track.spacing, out / "fig9_sleeper_passing.png")
    lines = {}
    for v, res in runs.items():
        fq, amp = res.spectrum()
        keep = (fq > 20) & (fq < 200)
        k = int(np.argmax(np.where(keep, amp, 0)))
        lines[f"{v:g} m/s"] = {"line_hz": float(fq[k]), "V_over_d_hz": v / track.spacing,
                               "amplitude_N": float(amp[k]),
                               "force_range_N": [float(res.contact_force.min()),
                                                 float(res.contact_force.max())]}
    dipped = ImpactModel(ModalWheel.representative(), modal, HertzContact(case.c_h),
                         case.excitation(), load=case.load, speed=case.speed)
    res = dipped.simulate(case.duration(), "rk4", dt=1e-6, output_dt=1e-6)
    bogie = _bogie(out, case, modal)
    return {"dofs": int(track.dof_count), "modes_up_to_5kHz": int(modal.mode_count),
            "bogie_2_5_m": bogie,
            "pinned_pinned_peak_hz": float(f[int(np.argmax(mid))]),
            "pinned_pinned_estimate_hz": pinned_pinned_frequency_hz(spacing=track.spacing),
            "level_rail_lines": lines,
            "dipped_joint_peak_force_N": res.peak_force, "dipped_joint_peak_time_s": res.peak_time,
            "figures": ["fig8_discrete_track_receptance.png", "fig9_sleeper_passing.png",
                        "fig12_bogie.png"]}


#: The bogie of fig12: wheel spacing (m).
BOGIE_SPACING = 2.5


def _bogie(out: pathlib.Path, case: ImpactCase, modal) -> dict:
    """Two representative wheels BOGIE_SPACING apart over the default dipped joint on the
    discrete modal track (RK4), against the trailing wheel alone on the same rail
    positions: the leading wheel's effect on the trailing wheel's impact."""
    from .impact import ImpactModel
    from .wheel import HertzContact, ModalWheel

    d = BOGIE_SPACING
    t_end = case.duration() + d / case.speed
    w = ModalWheel.representative()
    pair = ImpactModel([w, w], modal, HertzContact(case.c_h), case.excitation(),
                       load=[case.load, case.load], offsets=[0.0, -d], speed=case.speed)
    p = pair.simulate(t_end, dt=1e-6, output_dt=1e-6)
    alone = ImpactModel(w, modal, HertzContact(case.c_h), case.excitation(), load=case.load,
                        speed=case.speed, start=-d).simulate(t_end, dt=1e-6, output_dt=1e-6)
    figures.bogie_figure(p, alone, d, out / "fig12_bogie.png")
    diff = p.contact_force[1] - alone.contact_force
    return {"spacing_m": d, "figure": "fig12_bogie.png",
            "leading_peak_force_N": float(p.peak_force[0]),
            "trailing_peak_force_N": float(p.peak_force[1]),
            "trailing_alone_peak_force_N": float(alone.peak_force),
            "trailing_max_abs_difference_N": float(np.abs(diff).max()),
            "trailing_p2_force_N": float(p.wheel(1).low_pass_peak(100.0)),
            "trailing_alone_p2_force_N": float(alone.low_pass_peak(100.0))}


#: The study of fig11: speeds (km/h) by dip angles (mrad) on the default case; RK4 at
#: 4 us (about 1e-6 relative peak-force accuracy, docs/accuracy.md).
STUDY_GRID = {"angle_mrad": [10.0, 20.0, 30.0], "speed_kmh": [60.0, 90.0, 120.0, 150.0, 180.0]}


def _study(out: pathlib.Path) -> dict:
    """Peak force against speed for three dip angles (mc.sweep on two threads)."""
    from .sweep import sweep

    table = sweep(ImpactCase(), STUDY_GRID, t_end=None, dt=4e-6, executor=2, progress=False)
    figures.sweep_figure(table, "speed_kmh", "angle_mrad", out / "fig11_study_peak_force.png",
                         PARAMETER_LABELS)
    return {"figure": "fig11_study_peak_force.png", "grid": STUDY_GRID, "dt_s": 4e-6,
            "failed": int((table.status != "ok").sum()),
            "peak_force_N": table.pivot(index="angle_mrad", columns="speed_kmh",
                                        values="peak_force").values.tolist()}


def _noise(out: pathlib.Path, case: ImpactCase) -> dict:
    """fig13: the equivalent roughness of the default dip at 80, 120 and 160 km/h (per
    100 m) against the ISO 3095 limit, and the sound power of rail and wheel at 120 km/h:
    impact noise of the dip (per 100 m) and rolling noise of the ISO 3095 limit roughness."""
    from dataclasses import replace

    from . import acoustics as ac

    rough, totals = {}, {}
    for kmh in (80.0, 120.0, 160.0):
        c = replace(case, speed_kmh=kmh)
        model = c.model()
        res = model.simulate(c.duration() + 0.02, "rk4", dt=2e-6, output_dt=2e-6)
        rough[kmh] = ac.equivalent_roughness(res, model, per_length=100.0,
                                             accept_loss_of_contact=True)
        if kmh == 120.0:
            impact = ac.impact_noise(res, model, f_min_hz=50.0, f_max_hz=10000.0, per_length=100.0,
                                     accept_loss_of_contact=True)
            lam, lev = ac.iso3095_limit()
            rolling = ac.rolling_noise(model, lam, lev, f_min_hz=50.0, f_max_hz=10000.0)
    figures.impact_noise_figure(rough, ac.iso3095_limit(), {"dip, per 100 m": impact,
                                                            "rolling, ISO 3095 limit": rolling},
                                out / "fig13_impact_noise.png")
    for name, p in (("impact", impact), ("rolling", rolling)):
        totals[name] = {"rail_dBA": p.rail_total_dba, "wheel_dBA": p.wheel_total_dba,
                        "total_dBA": p.total_dba}
    return {"figure": "fig13_impact_noise.png", "sound_power_re_1e-12_W": totals,
            "equivalent_roughness_max_dB_re_1um": {k: float(np.max(r.level_db))
                                                   for k, r in rough.items()}}


def _fe_wheel(out: pathlib.Path, folder) -> dict:
    """The FE disc-wheel MODEL loaded at the hub: quiet start by transform (if found)."""
    from .quiet_start import disc_wheel_comparison_figure

    if folder is None or not (pathlib.Path(folder) / "mass.mtx").is_file():
        return {"skipped": f"no FE model folder at {folder} (run from the repository root)"}
    _, rows = disc_wheel_comparison_figure(folder, out / "fig10_fe_wheel_quiet_start.png")
    return {"figure": "fig10_fe_wheel_quiet_start.png",
            "max_force_error_N": {r.method: r.max_force_error for r in rows},
            "initial_compression_error_m": {r.method: r.initial_compression_error for r in rows}}
