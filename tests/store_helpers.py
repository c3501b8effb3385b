"""A small study for the store tests (a few ms per case), its clean table, and scripts the
tests run as separate processes:

    python store_helpers.py race STORE T_END GO_FILE READY_FILE   # waits for GO_FILE
    python store_helpers.py hold-tmp TARGET                      # leaves a .tmp, sleeps
"""

import json
import os
import pathlib
import sys
import time

import pandas as pd

import modalcpp as mc
import sweep_helpers as h

GRID = {"speed_kmh": [80.0, 120.0], "angle_mrad": [10.0, 25.0, 40.0]}
TOTAL = 6
T_END, DT = 0.012, 1e-5  # past the dip at every speed: six distinct peaks
#: Another study's end time (s), for the tests that mix two studies.
OTHER_T_END = 0.010
#: The exit status of a race process refused with the store's ValueError.
REFUSED = 3


def run(store, t_end=T_END, dt=DT, grid=GRID, **kw):
    kw.setdefault("progress", False)
    return mc.sweep(h.BASE, grid, t_end=t_end, dt=dt, store=store, **kw)


def same_table(a, b):
    """Equal tables but for wall_time (a recomputed case has its own), exactly."""
    pd.testing.assert_frame_equal(a.drop(columns="wall_time"), b.drop(columns="wall_time"),
                                  check_exact=True)


def table_text(df) -> str:
    """The table but wall_time as exact JSON text (floats by their repr)."""
    return json.dumps(df.drop(columns="wall_time").to_dict(orient="list"), sort_keys=True)


def case_files(store) -> list[pathlib.Path]:
    return sorted((pathlib.Path(store) / "cases").glob("*.json"))


def read(path) -> dict:
    return json.loads(pathlib.Path(path).read_text())


def _race(store, t_end, go, ready):
    pathlib.Path(ready).touch()
    deadline = time.monotonic() + 60.0
    while not os.path.exists(go):  # start together (both imported and waiting)
        if time.monotonic() > deadline:
            sys.exit(2)
    try:
        run(store, t_end=float(t_end))
    except ValueError as e:
        if str(e).startswith("store: "):
            print(e, file=sys.stderr)
            sys.exit(REFUSED)
        raise


def _hold_tmp(target):
    from modalcpp import study_store

    tmp = study_store._write_tmp(pathlib.Path(target), '{"cut": "short')
    print(tmp.name, flush=True)
    time.sleep(120.0)  # killed here, as if between the write and the rename


if __name__ == "__main__":
    {"race": _race, "hold-tmp": _hold_tmp}[sys.argv[1]](*sys.argv[2:])
