"""mc.sweep hands the cases of a pool longest first (by simulated time) and still returns
the table in grid order, identical to the serial one."""

import concurrent.futures
import importlib

import pandas as pd

import modalcpp as mc
import sweep_helpers as h

sweep_module = importlib.import_module("modalcpp.sweep")

#: Slow cases last in the grid: 60 km/h needs 0.65 m / (60/3.6 m/s) = 39 ms with h.BASE
#: (joint at 0.25 m, 0.4 m past it), 160 km/h 15 ms.
GRID = {"speed_kmh": [160.0, 100.0, 60.0], "angle_mrad": [10.0, 30.0]}


def study(factory=h.BASE, t_end=None):
    return sweep_module._Study(factory, t_end, "rk4", {"dt": h.DT, "output_dt": h.DT}, {})


def test_longest_first_orders_by_simulated_time_with_ties_in_grid_order():
    cases, _ = sweep_module._cases(GRID)
    # speeds 160, 160, 100, 100, 60, 60 (km/h): the slowest pass takes longest
    assert sweep_module.longest_first(study(), cases, list(range(6))) == [4, 5, 2, 3, 0, 1]
    assert sweep_module.longest_first(study(), cases, [5, 0, 3]) == [5, 3, 0]
    # t_end in seconds: every case is as long, the grid order stays
    assert sweep_module.longest_first(study(t_end=0.01), cases, [0, 1, 2, 3]) == [0, 1, 2, 3]


def test_a_case_whose_length_cannot_be_known_goes_last():
    cases = [{"speed_kmh": 0.0}, {"speed_kmh": 100.0}, {"speed_kmh": 200.0}]
    assert sweep_module.longest_first(study(), cases, [0, 1, 2]) == [1, 2, 0]

    def t_end(stiffness, angle_mrad):
        if stiffness < 0:
            raise ValueError("stiffness: must be positive")
        return 1e-10 * stiffness

    cases = [{"stiffness": -1.0, "angle_mrad": 5.0}, {"stiffness": 1e8, "angle_mrad": 5.0},
             {"stiffness": 3e8, "angle_mrad": 5.0}]
    assert sweep_module.longest_first(study(h.lumped_model, t_end), cases, [0, 1, 2]) == [2, 1, 0]


class RecordingPool(concurrent.futures.ThreadPoolExecutor):
    """Two threads that remember the parameters of each case in the order submitted."""

    def __init__(self):
        super().__init__(2)
        self.submitted = []

    def submit(self, fn, study, params):
        self.submitted.append(params)
        return super().submit(fn, study, params)


def test_a_pool_gets_the_longest_cases_first_and_the_table_stays_in_grid_order():
    kw = dict(t_end=None, dt=h.DT, progress=False)
    serial = mc.sweep(h.BASE, GRID, **kw)
    with RecordingPool() as pool:
        threads = mc.sweep(h.BASE, GRID, executor=pool, **kw)
    assert [p["speed_kmh"] for p in pool.submitted] == [60.0, 60.0, 100.0, 100.0, 160.0, 160.0]
    assert [p["angle_mrad"] for p in pool.submitted] == [10.0, 30.0] * 3
    assert threads.speed_kmh.tolist() == [160.0, 160.0, 100.0, 100.0, 60.0, 60.0]
    pd.testing.assert_frame_equal(threads.drop(columns="wall_time"),
                                  serial.drop(columns="wall_time"), check_exact=True)
