"""The command line: python -m modalcpp sweep."""

import numpy as np
import pandas as pd
import pytest

import modalcpp as mc
from modalcpp.__main__ import main, parse_values

ARGS = ["sweep", "--speed-kmh", "100:160:2", "--angle-mrad", "10,40", "--half-length", "0.2",
        "--position", "0.25", "--t-end", "0.015", "--dt", "5e-6", "--quiet"]


def test_sweep_command_writes_the_table_and_a_figure_per_pair_and_resumes(tmp_path, capsys):
    assert main(ARGS + ["--workers", "2", "--out", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "4 cases: 4 computed, 0 from the store, 0 failed" in out
    table = pd.read_csv(tmp_path / "results.csv", keep_default_na=False)
    direct = mc.sweep(mc.ImpactCase(t_end=0.015),
                      {"speed_kmh": [100.0, 160.0], "angle_mrad": [10.0, 40.0],
                       "half_length": [0.2], "position": [0.25]},
                      t_end=None, dt=5e-6, progress=False)
    assert list(table.columns) == list(direct.columns)
    for col in ("speed_kmh", "angle_mrad", "peak_force", "p2_force", "contact_loss_time"):
        np.testing.assert_array_equal(table[col].to_numpy(), direct[col].to_numpy())
    assert (table.status == "ok").all()
    assert (tmp_path / "peak_force_vs_speed_kmh_by_angle_mrad.png").stat().st_size > 1000
    assert not (tmp_path / "peak_force_vs_half_length_by_position.png").exists()  # not swept
    assert main(ARGS + ["--out", str(tmp_path)]) == 0
    assert "4 cases: 0 computed, 4 from the store" in capsys.readouterr().out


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
                          (["--workers", "0"], "error: --workers: must be >= 1")):
        with pytest.raises(SystemExit) as e:
            main(["sweep", *argv, "--out", str(tmp_path), "--quiet"])
        assert e.value.code == 2
        assert message in capsys.readouterr().err
    with pytest.raises(SystemExit):
        main(["sweep", "--workers", "2", "--scheduler", "tcp://127.0.0.1:1", "--out", str(tmp_path)])
    assert "not allowed with argument" in capsys.readouterr().err
