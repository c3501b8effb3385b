"""mc.sweep on a Dask LocalCluster (mc.local_cluster: 2 worker processes on loopback,
under mc.DASK_CONFIG): the serial table, and a complete identical table when a worker is
killed mid-study. The cluster is closed and every worker process is gone at the end."""

import os
import signal
import threading
import time

import dask
import distributed
import pandas as pd
import pytest

import modalcpp as mc
import sweep_helpers as h
from modalcpp.__main__ import main


def _alive(pid):
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    return True


@pytest.fixture(scope="module")
def client():
    pids = set()
    with mc.local_cluster(2, silence_logs=50) as c:
        c.pids = pids  # every worker pid seen, checked after the cluster is closed
        yield c
        pids.update(c.run(os.getpid).values())
    deadline = time.monotonic() + 30.0
    while any(_alive(p) for p in pids) and time.monotonic() < deadline:
        time.sleep(0.1)
    assert not [p for p in pids if _alive(p)], "worker processes left behind"


def test_local_cluster_runs_its_workers_under_the_sweep_configuration(client):
    assert isinstance(client, distributed.Client)
    assert len(client.scheduler_info()["workers"]) == 2
    for key, value in mc.DASK_CONFIG.items():
        on_workers = client.run(dask.config.get, key)
        assert on_workers and set(map(repr, on_workers.values())) == {repr(value)}, key
    assert all(n == 1 for n in client.nthreads().values())
    # the client's own process is left with Dask's defaults
    assert dask.config.get("distributed.worker.profile.enabled") is True


@pytest.mark.parametrize("n", [0, -1, 1.5, True, "2"])
def test_local_cluster_refuses_a_bad_number_of_workers(n):
    with pytest.raises(ValueError, match="n_workers: must be an int >= 1"):
        with mc.local_cluster(n):
            pass


def same_table(a, b):
    pd.testing.assert_frame_equal(a.drop(columns="wall_time"), b.drop(columns="wall_time"),
                                  check_exact=True)


def test_dask_gives_the_serial_table_with_failures_and_the_store(client, tmp_path):
    grid = [{"speed_kmh": 60.0, "angle_mrad": 10.0}, {"speed_kmh": 160.0, "angle_mrad": 30.0},
            {"joint": "bogus"}, {"speed_kmh": 100.0, "joint": "step"}]
    client.pids.update(client.run(os.getpid).values())
    serial = mc.sweep(h.BASE, grid, t_end=h.T_END, dt=h.DT, progress=False)
    dask = mc.sweep(h.BASE, grid, t_end=h.T_END, dt=h.DT, progress=False, executor=client,
                    store=tmp_path)
    same_table(dask, serial)
    assert dask.status.tolist() == ["ok", "ok", "failed", "ok"]
    assert dask.attrs["computed"] == 4
    again = mc.sweep(h.BASE, grid, t_end=h.T_END, dt=h.DT, progress=False, executor=client,
                     store=tmp_path)
    assert again.attrs["computed"] == 0
    # a callable factory and t_end are shipped to the workers too
    cases = [{"stiffness": 1.5e8, "angle_mrad": 20.0}, {"stiffness": 3e8, "angle_mrad": 5.0}]
    kw = dict(t_end=h.time_to_pass, dt=h.DT, progress=False,
              metrics={"max_rail": h.max_rail_displacement})
    same_table(mc.sweep(h.lumped_model, cases, executor=client, **kw),
               mc.sweep(h.lumped_model, cases, **kw))


def test_the_sweep_command_runs_on_a_scheduler_address(client, tmp_path, capsys):
    args = ["sweep", "--speed-kmh", "100,160", "--angle-mrad", "10", "--half-length-mm", "200",
            "--position-mm", "250", "--t-end", "0.015", "--dt", "5e-6", "--quiet", "--out",
            str(tmp_path)]
    assert main(args + ["--scheduler", client.scheduler.address]) == 0
    assert "2 cases: 2 computed" in capsys.readouterr().out
    on_dask = pd.read_csv(tmp_path / "results.csv")
    assert main(args + ["--out", str(tmp_path / "serial")]) == 0
    same_table(on_dask, pd.read_csv(tmp_path / "serial" / "results.csv"))


def test_a_worker_killed_mid_study_still_gives_the_complete_identical_table(client, tmp_path):
    pids = list(client.run(os.getpid).values())
    client.pids.update(pids)
    total = len(h.SLOW_GRID["speed_kmh"]) * len(h.SLOW_GRID["angle_mrad"])
    killed = {}

    def kill_one_worker_after_two_cases():
        deadline = time.monotonic() + 120.0
        while len(list((tmp_path / "cases").glob("*.json"))) < 2:
            if time.monotonic() > deadline:
                return
            time.sleep(0.01)
        killed["done_before"] = len(list((tmp_path / "cases").glob("*.json")))
        os.kill(pids[0], signal.SIGKILL)

    killer = threading.Thread(target=kill_one_worker_after_two_cases)
    killer.start()
    try:
        dask = h.run_slow_study(tmp_path, executor=client)
    finally:
        killer.join()
    assert 2 <= killed["done_before"] < total  # killed mid-study
    assert not _alive(pids[0]) or pids[0] not in client.run(os.getpid).values()
    assert dask.attrs["computed"] == total and (dask.status == "ok").all(), dask.error.tolist()
    same_table(dask, h.run_slow_study(None))


def test_dask_gets_the_study_once_and_the_longest_cases_first(client, monkeypatch):
    grid = {"speed_kmh": [160.0, 60.0, 100.0], "angle_mrad": [20.0]}
    kw = dict(t_end=None, dt=h.DT, progress=False)
    serial = mc.sweep(h.BASE, grid, **kw)
    calls = []
    real_map = client.map

    def recording_map(fn, studies, cases, **options):
        calls.append((list(studies), list(cases), list(options["key"])))
        return real_map(fn, studies, cases, **options)

    monkeypatch.setattr(client, "map", recording_map)
    same_table(mc.sweep(h.BASE, grid, executor=client, **kw), serial)
    (studies, cases, keys), = calls
    # one scattered copy of the study, a Future in every task
    assert len(studies) == 3 and all(s is studies[0] for s in studies)
    assert isinstance(studies[0], distributed.Future)
    assert [c["speed_kmh"] for c in cases] == [60.0, 100.0, 160.0]
    assert [k.rsplit("-", 1)[1] for k in keys] == ["1", "2", "0"]  # keys keep the grid index
    # a cluster with no worker yet cannot hold scattered data: the study goes with each task
    monkeypatch.setattr(client, "nthreads", lambda: {})
    same_table(mc.sweep(h.BASE, grid, executor=client, **kw), serial)
    assert not isinstance(calls[1][0][0], distributed.Future)
