"""The command line: python -m modalcpp sweep."""

import numpy as np
import pandas as pd
import pytest

import sweep_helpers as h
from modalcpp.__main__ import main, parse_values

ARGS = ["sweep", "--speed-kmh", "100:160:2", "--angle-mrad", "10,40", "--half-length-mm", "200",
        "--position-mm", "250", "--t-end", "0.015", "--dt", "5e-6", "--quiet"]


def test_sweep_command_writes_the_table_and_a_figure_per_pair_and_resumes(tmp_path, capsys):
    assert main(ARGS + ["--threads", "2", "--out", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "4 cases: 4 computed, 0 from the store, 0 failed" in out
    table = pd.read_csv(tmp_path / "results.csv", keep_default_na=False)
    assert list(table.columns) == ["speed_kmh", "angle_mrad", "half_length_mm", "position_mm",
                                   "peak_force", "peak_time", "min_force", "contact_loss_time",
                                   "p2_force", "status", "error", "wall_time"]
    assert table[["speed_kmh", "angle_mrad"]].values.tolist() == [
        [100.0, 10.0], [100.0, 40.0], [160.0, 10.0], [160.0, 40.0]]
    assert (table.half_length_mm == 200.0).all() and (table.position_mm == 250.0).all()
    assert (table.status == "ok").all()
    # Each row against the independent numpy/scipy model of the same case (lengths in m
    # there: 200 mm, 250 mm), not against the code under test.
    for row in table.itertuples():
        ref = h.reference_metrics(row.speed_kmh, row.angle_mrad, half_length=0.2,
                                  position=0.25, t_end=0.015, dt=5e-6)
        assert row.peak_force == pytest.approx(ref["peak_force"], rel=h.REFERENCE_RTOL)
        assert row.p2_force == pytest.approx(ref["p2_force"], rel=h.REFERENCE_RTOL)
        assert row.contact_loss_time == pytest.approx(ref["contact_loss_time"], abs=5e-6)
    assert (tmp_path / "peak_force_vs_speed_kmh_by_angle_mrad.png").stat().st_size > 1000
    assert not (tmp_path / "peak_force_vs_half_length_mm_by_position_mm.png").exists()
    assert main(ARGS + ["--out", str(tmp_path)]) == 0
    assert "4 cases: 0 computed, 4 from the store" in capsys.readouterr().out
    # A pool of worker processes gives the same table.
    assert main(ARGS + ["--processes", "2", "--out", str(tmp_path / "pool")]) == 0
    pooled = pd.read_csv(tmp_path / "pool" / "results.csv", keep_default_na=False)
    pd.testing.assert_frame_equal(pooled.drop(columns="wall_time"),
                                  table.drop(columns="wall_time"), check_exact=True)


def test_one_swept_parameter_gives_one_figure_and_failures_are_reported(tmp_path, capsys):
    assert main(["sweep", "--angle-mrad", "10,20", "--joint", "none", "--t-end", "0.002",
                 "--method", "cvode", "--out", str(tmp_path), "--quiet"]) == 0
    assert (tmp_path / "peak_force_vs_angle_mrad.png").stat().st_size > 1000
    assert main(["sweep", "--speed-kmh=-10,100", "--t-end", "0.002", "--dt", "1e-5",
                 "--out", str(tmp_path / "bad"), "--quiet"]) == 0
    out = capsys.readouterr().out
    assert "1 failed" in out and "first failure: ValueError: speed:" in out


def test_parse_values():
    assert parse_values("40:200:5", "--x") == [40.0, 80.0, 120.0, 160.0, 200.0]
    assert parse_values("5,10,20", "--x") == [5.0, 10.0, 20.0]
    assert parse_values("7", "--x") == [7.0]
    for bad in ("1:2", "1:2:0", "a,b", "1:2:x"):
        with pytest.raises(ValueError, match="^--x: "):
            parse_values(bad, "--x")


def test_bad_sweep_arguments_exit_with_one_line(tmp_path, capsys):
    for argv, message in (([ "--speed-kmh", "1:2"], "error: --speed-kmh: '1:2' is not"),
                          (["--threads", "0"], "error: --threads: must be >= 1"),
                          (["--processes", "0"], "error: --processes: must be >= 1"),
                          (["--workers", "2"], "error: --workers: renamed to --threads"),
                          (["--half-length", "0.2"],
                           "error: --half-length: renamed to --half-length-mm"),
                          (["--position", "0.25"], "error: --position: renamed to --position-mm")):
        with pytest.raises(SystemExit) as e:
            main(["sweep", *argv, "--out", str(tmp_path), "--quiet"])
        assert e.value.code == 2
        assert message in capsys.readouterr().err
    with pytest.raises(SystemExit):
        main(["sweep", "--threads", "2", "--scheduler", "tcp://127.0.0.1:1", "--out", str(tmp_path)])
    assert "not allowed with argument" in capsys.readouterr().err
