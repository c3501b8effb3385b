"""Module-level factories for the sweep tests (picklable: process pools and Dask workers
import this module by name), and a study script that tests/test_sweep_resume.py runs in
a subprocess and kills.

    python sweep_helpers.py STORE    # runs SLOW_GRID serially into STORE
"""

import sys

import modalcpp as mc

#: A short case: the dip is passed within 15 ms at 60-160 km/h.
BASE = mc.ImpactCase(half_length=0.2, position=0.25)
T_END, DT = 0.015, 5e-6

#: 16 cases of ~0.1 s each (300 000 RK4 steps), for the interruption tests.
SLOW_BASE = mc.ImpactCase(half_length=0.2, position=0.25)
SLOW_GRID = {"speed_kmh": [80.0, 100.0, 120.0, 140.0], "angle_mrad": [10.0, 20.0, 30.0, 40.0]}
SLOW_OPTIONS = dict(t_end=0.03, dt=1e-7, output_dt=1e-6)


def lumped_model(stiffness, angle_mrad, speed=30.0):
    """A dipped joint on a lumped track of the given stiffness (N/m)."""
    return mc.ImpactModel(track=mc.LumpedTrack(245.0, stiffness, 5.51e4),
                          excitation=mc.DippedJoint(angle_mrad * 1e-3, 0.2, 0.25), speed=speed)


def time_to_pass(stiffness, angle_mrad, speed=30.0):
    """t_end(**params): until 0.2 m past the joint."""
    return 0.45 / speed


def max_rail_displacement(result):
    return float(result.rail_displacement.max())


def run_slow_study(store, executor=None, progress=False):
    return mc.sweep(SLOW_BASE, SLOW_GRID, executor=executor, store=store, progress=progress,
                    **SLOW_OPTIONS)


if __name__ == "__main__":
    run_slow_study(sys.argv[1])
