"""mc.sweep: the table against direct simulations, executors giving identical tables,
failed cases recorded, the store (resume, refusal of another study), the progress bar,
bad arguments."""

import concurrent.futures
import dataclasses
import functools
import json
import multiprocessing
import pathlib

import numpy as np
import pandas as pd
import pytest

import modalcpp as mc
import sweep_helpers as h

GRID = {"speed_kmh": [100.0, 160.0], "angle_mrad": [10.0, 20.0, 40.0]}
COLUMNS = ["speed_kmh", "angle_mrad", "peak_force", "peak_time", "min_force",
           "contact_loss_time", "p2_force", "status", "error", "wall_time"]


def run(grid=GRID, **kw):
    kw.setdefault("progress", False)
    kw.setdefault("t_end", h.T_END)
    if kw.get("method", "rk4") == "rk4":
        kw.setdefault("dt", h.DT)
    return mc.sweep(h.BASE, grid, **kw)


def same_table(a, b):
    pd.testing.assert_frame_equal(a.drop(columns="wall_time"), b.drop(columns="wall_time"),
                                  check_exact=True)


@pytest.fixture(scope="module")
def serial():
    return run()


def test_rows_are_the_row_major_product_and_match_direct_simulations(serial):
    assert list(serial.columns) == COLUMNS
    assert serial[["speed_kmh", "angle_mrad"]].values.tolist() == [
        [100.0, 10.0], [100.0, 20.0], [100.0, 40.0], [160.0, 10.0], [160.0, 20.0], [160.0, 40.0]]
    assert (serial.status == "ok").all() and (serial.error == "").all()
    assert (serial.wall_time > 0).all() and serial.attrs["computed"] == 6
    for row in serial.itertuples():
        case = dataclasses.replace(h.BASE, speed_kmh=row.speed_kmh, angle_mrad=row.angle_mrad)
        res = case.model().simulate(h.T_END, dt=h.DT, output_dt=h.DT)
        assert row.peak_force == res.peak_force and row.peak_time == res.peak_time
        assert row.min_force == res.contact_force.min()
        loss = res.contact_loss_intervals
        assert row.contact_loss_time == pytest.approx(float(np.sum(loss[:, 1] - loss[:, 0])),
                                                      rel=0, abs=0)
        assert row.p2_force == res.low_pass_peak(100.0)
    # ... and every row against the independent numpy/scipy model (classical RK4 at the
    # same step, scipy's filtfilt for P2): not the code under test.
    for row in serial.itertuples():
        ref = h.reference_metrics(row.speed_kmh, row.angle_mrad)
        assert row.peak_force == pytest.approx(ref["peak_force"], rel=h.REFERENCE_RTOL)
        assert row.peak_time == pytest.approx(ref["peak_time"], abs=2e-8)
        assert row.p2_force == pytest.approx(ref["p2_force"], rel=h.REFERENCE_RTOL)
        assert row.min_force == pytest.approx(ref["min_force"],
                                              abs=2 * h.REFERENCE_RTOL * row.peak_force)
        # the reference counts whole samples out of contact; modalcpp locates the events
        assert row.contact_loss_time == pytest.approx(ref["contact_loss_time"], abs=h.DT)
    # the physics a maintenance study looks for: force rises with angle and speed; the
    # steep fast joints lose contact
    assert (np.diff(serial.peak_force.values[:3]) > 0).all()
    assert (serial.peak_force.values[3:] > serial.peak_force.values[:3]).all()
    assert serial.contact_loss_time.iloc[5] > 0 and serial.contact_loss_time.iloc[0] == 0
    assert (serial.p2_force < serial.peak_force).all() and (serial.p2_force > 1e5).all()


def test_list_of_cases_callable_factory_t_end_and_extra_metric():
    cases = [{"stiffness": 1.5e8, "angle_mrad": 20.0}, {"stiffness": 3e8, "angle_mrad": 5.0,
                                                        "speed": 40.0}]
    df = mc.sweep(h.lumped_model, cases, t_end=h.time_to_pass, dt=h.DT, progress=False,
                  metrics={"max_rail": h.max_rail_displacement})
    assert list(df.columns[:3]) == ["stiffness", "angle_mrad", "speed"]
    assert np.isnan(df.speed.iloc[0]) and df.speed.iloc[1] == 40.0
    assert list(df.columns[3:9]) == ["peak_force", "peak_time", "min_force",
                                     "contact_loss_time", "p2_force", "max_rail"]
    for row, params in zip(df.itertuples(), cases):
        res = h.lumped_model(**params).simulate(h.time_to_pass(**params), dt=h.DT, output_dt=h.DT)
        assert res.time[-1] == pytest.approx(h.time_to_pass(**params), abs=h.DT)
        assert row.peak_force == res.peak_force
        assert row.max_rail == res.rail_displacement.max()


def test_cvode_sweep_records_on_a_uniform_grid():
    df = run({"angle_mrad": [20.0]}, method="cvode", rtol=1e-8)
    res = dataclasses.replace(h.BASE, angle_mrad=20.0).model().simulate(
        h.T_END, "cvode", rtol=1e-8, output_dt=1e-5)
    assert df.status.iloc[0] == "ok"
    assert df.peak_force.iloc[0] == res.peak_force and df.p2_force.iloc[0] == res.low_pass_peak()


def test_threads_and_a_process_pool_give_the_serial_table(serial):
    same_table(run(executor=2), serial)
    with concurrent.futures.ThreadPoolExecutor(3) as pool:
        same_table(run(executor=pool), serial)
    ctx = multiprocessing.get_context("spawn")
    with concurrent.futures.ProcessPoolExecutor(2, mp_context=ctx) as pool:
        same_table(run(executor=pool), serial)


def test_a_failing_case_is_recorded_not_raised():
    cases = [{"joint": "dipped"}, {"joint": "bogus"}, {"joint": "step", "speed_kmh": -5.0}]
    df = run(cases, metrics={"one": lambda r: 1.0}, executor=2)
    assert df.status.tolist() == ["ok", "failed", "failed"]
    assert df.error.iloc[0] == "" and df.one.iloc[0] == 1.0
    assert df.error.iloc[1].startswith("ValueError: joint: must be one of dipped, step")
    assert df.error.iloc[2].startswith("ValueError: speed:")
    assert df[["peak_force", "p2_force", "one"]].iloc[1:].isna().all().all()
    direct = mc.sweep(h.BASE, [{"angle_mrad": 30.0}], t_end=h.T_END, dt=h.DT, progress=False,
                      metrics={"boom": lambda r: 1 / 0})
    assert direct.status.iloc[0] == "failed"
    assert direct.error.iloc[0] == "ZeroDivisionError: division by zero"


def test_store_resumes_and_computes_only_the_missing_cases(tmp_path, serial):
    first = run(store=tmp_path)
    same_table(first, serial)
    files = sorted((tmp_path / "cases").glob("*.json"))
    assert len(files) == 6 and first.attrs["computed"] == 6
    record = json.loads(files[4].read_text())
    assert record["params"] == {"speed_kmh": 160.0, "angle_mrad": 20.0}
    again = run(store=tmp_path)
    assert again.attrs["computed"] == 0
    pd.testing.assert_frame_equal(again, first, check_exact=True)  # wall_time too: stored
    files[1].unlink()
    files[4].unlink()
    (tmp_path / "cases" / ".000002.json.abc.tmp").write_text("{")  # a write cut short
    resumed = run(store=tmp_path)
    assert resumed.attrs["computed"] == 2
    same_table(resumed, serial)


def test_failed_cases_are_stored_too(tmp_path):
    cases = [{"joint": "bogus"}, {"joint": "none"}]
    first = run(cases, store=tmp_path)
    again = run(cases, store=tmp_path)
    assert again.attrs["computed"] == 0
    pd.testing.assert_frame_equal(again, first, check_exact=True)


def test_a_store_of_another_study_is_refused(tmp_path):
    run({"angle_mrad": [10.0, 20.0]}, store=tmp_path)
    with pytest.raises(ValueError, match=r"^store: .* holds a different study \(grid differ\)"):
        run({"angle_mrad": [10.0, 25.0]}, store=tmp_path)
    with pytest.raises(ValueError, match=r"^store: .*\(simulate_options differ\)"):
        mc.sweep(h.BASE, {"angle_mrad": [10.0, 20.0]}, t_end=h.T_END, dt=2 * h.DT,
                 store=tmp_path, progress=False)
    with pytest.raises(ValueError, match=r"^store: .*\(t_end differ\)"):
        run({"angle_mrad": [10.0, 20.0]}, store=tmp_path, t_end=0.02)
    with pytest.raises(ValueError, match=r"^store: .*\(factory differ\)"):
        mc.sweep(dataclasses.replace(h.BASE, load=9e4), {"angle_mrad": [10.0, 20.0]},
                 t_end=h.T_END, dt=h.DT, store=tmp_path, progress=False)
    with pytest.raises(ValueError, match=r"^store: .*\(metrics differ\)"):
        run({"angle_mrad": [10.0, 20.0]}, store=tmp_path,
            metrics={"rail": h.max_rail_displacement})
    assert run({"angle_mrad": [10.0, 20.0]}, store=tmp_path).attrs["computed"] == 0
    partial = functools.partial(h.lumped_model, 1.5e8)
    mc.sweep(partial, [{"angle_mrad": 10.0}], t_end=h.T_END, dt=h.DT, store=tmp_path / "p",
             progress=False)
    with pytest.raises(ValueError, match=r"^store: .*\(factory differ\)"):
        mc.sweep(functools.partial(h.lumped_model, 3e8), [{"angle_mrad": 10.0}],
                 t_end=h.T_END, dt=h.DT, store=tmp_path / "p", progress=False)
    (tmp_path / "manifest.json").write_text("not json")
    with pytest.raises(ValueError, match="^store: .* is not a modalcpp study manifest"):
        run({"angle_mrad": [10.0, 20.0]}, store=tmp_path)


def test_progress_bar_on_stderr_and_silence_without_it(capsys):
    run({"joint": ["dipped", "bogus"]}, progress=True)
    out, err = capsys.readouterr()
    assert out == ""
    assert "sweep" in err and "2/2" in err and "failed=1" in err
    run({"joint": ["dipped", "bogus"]}, progress=False)
    assert capsys.readouterr() == ("", "")


def test_empty_study_and_single_case():
    empty = run({"angle_mrad": []})
    assert len(empty) == 0 and list(empty.columns) == ["angle_mrad", *COLUMNS[2:]]
    one = run([{}])  # an empty dict is refused (tests/test_sweep_inputs.py)
    assert len(one) == 1 and one.status.iloc[0] == "ok" and list(one.columns) == COLUMNS[2:]


def test_bad_arguments_name_the_argument(tmp_path):
    bad = [
        (TypeError, "^grid:", dict(grid=[1, 2])),
        (TypeError, "^grid:", dict(grid={"angle_mrad": 20.0})),
        (TypeError, "^grid:", dict(grid="angle")),
        (ValueError, "^grid: 'bogus' not a field of ImpactCase", dict(grid={"bogus": [1]})),
        (ValueError, "^grid: parameter 'status'", dict(grid=[{"status": 1}],
                                                        factory=h.lumped_model)),
        (TypeError, "^grid: a object cannot be recorded", dict(grid={"angle_mrad": [object()]},
                                                               store=tmp_path / "s")),
        (TypeError, "^simulate_options: unknown option 'dtt'", dict(dtt=1e-6)),
        (ValueError, "^method:", dict(method="euler")),
        (ValueError, "^t_end:", dict(t_end=-1.0)),
        (TypeError, "^t_end:", dict(t_end="long")),
        (TypeError, "^t_end: None", dict(t_end=None, factory=h.lumped_model)),
        (ValueError, "^executor:", dict(executor=0)),
        (TypeError, "^executor:", dict(executor="threads")),
        (TypeError, "^factory:", dict(factory=42)),
        (ValueError, "^metrics: 'peak_force'", dict(metrics={"peak_force": max})),
        (TypeError, "^metrics: 'x'", dict(metrics={"x": 3})),
    ]
    for exc, match, kw in bad:
        args = dict(grid={"angle_mrad": [20.0]}, t_end=h.T_END, progress=False)
        args.update(kw)
        factory = args.pop("factory", h.BASE)
        grid = args.pop("grid")
        with pytest.raises(exc, match=match):
            mc.sweep(factory, grid, **args)
    with concurrent.futures.ProcessPoolExecutor(1) as pool:
        with pytest.raises(TypeError, match="^factory: a process pool needs a picklable"):
            mc.sweep(lambda **p: mc.ImpactModel(), [{}], t_end=h.T_END, executor=pool,
                     progress=False)


def test_impact_case_t_end_none_uses_each_case_duration():
    df = mc.sweep(h.BASE, {"speed_kmh": [100.0, 200.0]}, t_end=None, dt=1e-5, progress=False)
    assert (df.status == "ok").all()
    for row in df.itertuples():
        case = dataclasses.replace(h.BASE, speed_kmh=row.speed_kmh)
        res = case.model().simulate(case.duration(), dt=1e-5, output_dt=1e-5)
        assert row.peak_force == res.peak_force


def test_the_store_records_numpy_parameters_exactly(tmp_path):
    grid = {"speed_kmh": np.linspace(60.0, 160.0, 3), "angle_mrad": np.array([11.1])}
    a = run(grid, store=tmp_path)
    b = run(grid, store=tmp_path)
    assert b.attrs["computed"] == 0
    same_table(a, b)
    manifest = json.loads((pathlib.Path(tmp_path) / "manifest.json").read_text())
    assert manifest["grid"][1] == {"speed_kmh": 110.0, "angle_mrad": 11.1}
    assert manifest["method"] == "rk4" and manifest["simulate_options"]["output_dt"] == h.DT
