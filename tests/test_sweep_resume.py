"""A study killed with SIGKILL mid-way resumes from its store: only the missing cases are
computed and the table is the uninterrupted one."""

import os
import pathlib
import signal
import subprocess
import sys
import time

import pandas as pd

import modalcpp as mc
import sweep_helpers as h

TOTAL = len(h.SLOW_GRID["speed_kmh"]) * len(h.SLOW_GRID["angle_mrad"])


def test_sigkill_mid_study_then_resume_computes_only_the_missing_cases(tmp_path):
    store = tmp_path / "store"
    cases = store / "cases"
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(
        [str(pathlib.Path(mc.__file__).parents[1]), env.get("PYTHONPATH", "")])
    proc = subprocess.Popen([sys.executable, h.__file__, str(store)], env=env,
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    try:
        deadline = time.monotonic() + 120.0
        while len(list(cases.glob("*.json"))) < 3:
            assert proc.poll() is None, proc.stderr.read().decode()
            assert time.monotonic() < deadline, "the study stored no cases within 120 s"
            time.sleep(0.01)
        os.kill(proc.pid, signal.SIGKILL)
        assert proc.wait(timeout=30) == -signal.SIGKILL
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
        proc.stderr.close()
    stored = len(list(cases.glob("*.json")))
    assert 3 <= stored < TOTAL, stored  # killed mid-study

    resumed = h.run_slow_study(store)
    assert resumed.attrs["computed"] == TOTAL - stored
    assert len(list(cases.glob("*.json"))) == TOTAL
    uninterrupted = h.run_slow_study(None)
    assert uninterrupted.attrs["computed"] == TOTAL and (uninterrupted.status == "ok").all()
    pd.testing.assert_frame_equal(resumed.drop(columns="wall_time"),
                                  uninterrupted.drop(columns="wall_time"), check_exact=True)
