"""The command line: python -m modalcpp reproduce / impact."""

import json
import re
import subprocess
import sys

import numpy as np
import pytest

import modalcpp as mc

from modalcpp.__main__ import build_parser, main
from quoted import assert_quoted, document, rounds_to, table_row
from sweep_helpers import REFERENCE_RTOL, reference_peak


def test_reproduce_writes_all_figures_and_summary(tmp_path):
    """`reproduce` writes every figure, and its summary gives the numbers the user guide
    and docs/large_models.md quote, each to its quoted digits (tests/quoted.py)."""
    assert main(["reproduce", "--out", str(tmp_path)]) == 0
    for name in ("fig2_undamped.png", "fig3_damped.png", "fig5_wheel_receptance.png",
                 "fig6_joint_trajectory.png", "fig7_impact_force.png", "summary.json"):
        assert (tmp_path / name).stat().st_size > 1000, name
    s = json.loads((tmp_path / "summary.json").read_text())
    np.testing.assert_allclose(s["example1"]["omega"], [0.66, 1.73, 2.14], atol=5e-3)
    for example, key in (("Example 2", "example2"), ("Example 1", "example1")):
        for part, k in (("first period", "rms_error_first_cycle"),
                        ("last period", "rms_error_last_cycle")):
            cells = table_row("guide/modes.md", f"{example}, {part}")
            assert all(rounds_to(v, c) for v, c in zip(s[key][k], cells)), (example, part)
    # Example 3, the default case: RK4 at 1 us, CVODE BDF at rtol 1e-10.
    e3 = s["example3"]
    sentence = "peak force 285.3 kN at 19.24 ms, no loss of contact"
    assert_quoted(e3["peak_force_N"] / 1e3, "285.3", "guide/impact.md", sentence)
    assert rounds_to(e3["peak_time_s"] * 1e3, "19.24")
    assert e3["contact_loss_intervals_s"] == []
    assert ("RK4 (dt = 1 us) and CVODE BDF (rtol 1e-10) agree to better than 1e-6 on the "
            "peak") in document("guide/impact.md")
    assert e3["rk4_vs_cvode_peak_relative_difference"] < 1e-6
    assert e3["runs"]["cvode"]["stats"]["breakpoint_stops"] >= 1
    # the large-model part: the modal track on discrete supports and the FE wheel
    for name in ("fig8_discrete_track_receptance.png", "fig9_sleeper_passing.png",
                 "fig10_fe_wheel_quiet_start.png"):
        assert (tmp_path / name).stat().st_size > 1000, name
    dt = s["discrete_track"]
    assert_quoted(dt["modes_up_to_5kHz"], "252", "large_models.md", "252 modes up to 5 kHz")
    assert rounds_to(dt["pinned_pinned_estimate_hz"], "1069")
    assert_quoted(dt["pinned_pinned_estimate_hz"], "1068.7", "large_models.md", "is 1068.7 Hz")
    assert_quoted(dt["pinned_pinned_peak_hz"], "1066", "large_models.md",
                  "the mid-span receptance peaks at 1066 Hz")
    assert_quoted(dt["dipped_joint_peak_force_N"] / 1e3, "276.3", "large_models.md",
                  "peak 276.3 kN on the default discrete track")
    for v, text in (("30 m/s", "50.0"), ("40 m/s", "66.7")):  # spectral resolution 1 / 0.12 s
        line = dt["level_rail_lines"][v]
        assert rounds_to(line["V_over_d_hz"], text)
        assert abs(line["line_hz"] - line["V_over_d_hz"]) <= 1 / 0.12
    for v, text in (("30 m/s", "50.0"), ("40 m/s", "66.7")):
        assert table_row("large_models.md", v)[:2] == [f"{text} Hz", f"{text} Hz"], v
    bogie = dt["bogie_2_5_m"]  # fig12: two wheels 2.5 m apart over the joint
    assert (tmp_path / bogie["figure"]).stat().st_size > 1000
    sentence = "moves the trailing wheel's force by up to 19.5 kN and its own joint peak by -0.20 %"
    assert_quoted(bogie["trailing_max_abs_difference_N"] / 1e3, "19.5", "guide/multi_wheel.md",
                  sentence)
    assert rounds_to(100 * (bogie["trailing_peak_force_N"] / bogie["trailing_alone_peak_force_N"]
                            - 1), "-0.20")
    st = s["study"]  # fig11: peak force against speed for three dip angles
    assert (tmp_path / st["figure"]).stat().st_size > 1000 and st["failed"] == 0
    peaks = np.array(st["peak_force_N"])
    assert peaks.shape == (3, 5)
    assert (np.diff(peaks, axis=0) > 0).all() and (np.diff(peaks, axis=1) > 0).all()
    assert st["grid"]["speed_kmh"][2] == 120.0
    assert_quoted(peaks[0, 2] / 1e3, "193", "guide/studies.md",
                  "at 120 km/h 193, 285 and 377 kN for 10, 20 and 30 mrad")
    assert rounds_to(peaks[1, 2] / 1e3, "285") and rounds_to(peaks[2, 2] / 1e3, "377")
    # The 20 mrad, 120 km/h cell against the independent numpy/scipy model (classical RK4
    # at the same 4 us step, tests/reference_impact.py).
    ref = reference_peak(speed_kmh=120.0, angle_mrad=20.0, half_length=0.5, position=0.6,
                         t_end=mc.ImpactCase().duration(), dt=4e-6)
    assert peaks[1, 2] == pytest.approx(ref, rel=REFERENCE_RTOL)
    fe = s["fe_wheel"]["max_force_error_N"]  # residual flexibility on (the default)
    assert fe["modal_equilibrium"] < 1e-6 * 1e5
    assert fe["mass"] < min(fe["least_squares"], fe["rigid_only"])


def test_impact_command_writes_history_and_prints_peak(tmp_path, capsys):
    assert main(["impact", "--speed-kmh", "80", "--angle-mrad", "10", "--t-end", "0.03",
                 "--method", "cvode", "--out", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "peak force" in out
    with np.load(tmp_path / "impact.npz") as npz:
        data = dict(npz)
    assert data["time_s"][-1] == pytest.approx(0.03)
    summary = json.loads((tmp_path / "impact.json").read_text())
    assert summary["case"]["speed_kmh"] == 80.0
    assert summary["peak_force_N"] == pytest.approx(data["contact_force_N"].max(), rel=1e-3)
    assert (tmp_path / "impact.csv").read_text().startswith("time_s,contact_force_N")
    assert (tmp_path / "impact_force.png").exists()
    assert summary["error_estimate"] is None


@pytest.mark.parametrize("method", ["rk4", "cvode"])
def test_impact_command_to_an_accuracy_target_reports_the_estimate(tmp_path, capsys, method):
    assert main(["impact", "--t-end", "0.02", "--method", method, "--accuracy", "1e-4",
                 "--output-dt", "1e-5", "--out", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    summary = json.loads((tmp_path / "impact.json").read_text())
    assert 0 < summary["error_estimate"] <= 1e-4
    assert f"estimated force-history error {summary['error_estimate']:.2e}" in out


# The unit each numeric option of `impact` must state in its help (None: dimensionless).
IMPACT_UNITS = {"--speed-kmh": "km/h", "--angle-mrad": "mrad", "--half-length-mm": "mm",
                "--height-mm": "mm", "--width-mm": "mm", "--flat-length-mm": "mm",
                "--position-mm": "mm", "--load": "N", "--c-h": "N/m^1.5", "--t-end": "s",
                "--dt": "s", "--output-dt": "s", "--rtol": None, "--accuracy": None}


def test_impact_help_gives_the_unit_of_each_option():
    parser = build_parser()._subparsers._group_actions[0].choices["impact"]
    numeric = {a.option_strings[-1]: a for a in parser._actions if a.type in (float, int)}
    # Every numeric option is listed (a new one must say its unit), and no stale entry.
    assert set(numeric) == set(IMPACT_UNITS)
    for option, unit in IMPACT_UNITS.items():
        if unit is None:
            continue
        # The unit as its own item of the help text: ", km/h" followed by a space, "(",
        # "," or the end (so "m" does not match inside "mm" or "mrad").
        assert re.search(rf", {re.escape(unit)}(?=[ ,(]|$)", numeric[option].help), \
            (option, unit, numeric[option].help)
    text = parser.format_help()
    assert "N/m^1.5" in text and "km/h" in text


def test_bad_option_value_is_one_clear_line(tmp_path):
    proc = subprocess.run([sys.executable, "-m", "modalcpp", "impact", "--speed-kmh", "-5",
                           "--out", str(tmp_path)], capture_output=True, text=True)
    assert proc.returncode == 2
    assert "speed:" in proc.stderr and "Traceback" not in proc.stderr
