"""Module-level factories for the sweep tests (picklable: process pools and Dask workers
import this module by name), and a study script that tests/test_sweep_resume.py runs in
a subprocess and kills.

    python sweep_helpers.py STORE    # runs SLOW_GRID serially into STORE
"""

import sys

import numpy as np

import modalcpp as mc

#: A short case: the dip is passed within 15 ms at 60-160 km/h.
BASE = mc.ImpactCase(half_length_mm=200.0, position_mm=250.0)
T_END, DT = 0.015, 5e-6

#: 16 cases of ~0.1 s each (300 000 RK4 steps), for the interruption tests.
SLOW_BASE = mc.ImpactCase(half_length_mm=200.0, position_mm=250.0)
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


#: How closely modalcpp's RK4 (an affine map per step, exact for the linear wheel and
#: track) and the reference's classical RK4 agree on a dipped joint's peak and P2 forces
#: at the sweep tests' 4-5 us steps (the two schemes differ at O(dt^4)). Measured on the
#: six cases of tests/test_sweep.py at 5 us: peaks (both refined between samples) within
#: 3.1e-8, P2 within 2.6e-9, minimum forces within 5e-8 of the peak, peak times within
#: 7e-9 s; the default case at 4 us within 5.5e-9.
REFERENCE_RTOL = 1e-7


def reference_run(speed_kmh, angle_mrad, half_length=0.2, position=0.25, t_end=T_END, dt=DT):
    """A dipped-joint case in the independent numpy/scipy model (tests/reference_impact.py,
    which never calls the engine): classical RK4 at ``dt`` on the default two-layer track
    (its six stored constants, the model's input), the representative wheel from the
    reference's own table, W = 100 kN, c_h = 9.41e10. Lengths in m, as the model takes
    them."""
    import reference_impact as ri

    t = mc.TwoLayerTrack.uic60_medium()
    track = ri.two_layer_track(t.rail_mass, t.pad_stiffness, t.pad_damping, t.sleeper_mass,
                               t.ballast_stiffness, t.ballast_damping)
    exc = ri.parabolic_dip_trajectory(angle_mrad * 1e-3, half_length, position)
    return ri.simulate(t_end, "rk4", dt=dt, speed=speed_kmh / 3.6, excitation=exc, track=track)


def reference_metrics(speed_kmh, angle_mrad, **kw) -> dict:
    """The sweep's metrics of one case, from :func:`reference_run`: the peak force (N) and
    its time (s), both refined between samples by a parabola (as modalcpp refines its
    peak), the minimum force (N), the time out of contact (s, on the output grid: samples
    with no compression times the step) and the P2 force (N, scipy.signal.filtfilt of a
    2nd-order Butterworth at 100 Hz, the definition DEFAULT_METRICS quotes)."""
    from scipy import signal

    r = reference_run(speed_kmh, angle_mrad, **kw)
    step = r["time"][1] - r["time"][0]
    b, a = signal.butter(2, 100.0 / (0.5 / step))
    return {"peak_force": r["peak_force_refined"], "peak_time": r["peak_time_refined"],
            "min_force": r["min_force"],
            "contact_loss_time": float(np.sum(r["delta"] <= 0.0) * step),
            "p2_force": float(signal.filtfilt(b, a, r["force"]).max())}


def reference_peak(**kw) -> float:
    """The peak force (N) of :func:`reference_run`, refined between samples."""
    return reference_run(**kw)["peak_force_refined"]


def run_slow_study(store, executor=None, progress=False):
    return mc.sweep(SLOW_BASE, SLOW_GRID, executor=executor, store=store, progress=progress,
                    **SLOW_OPTIONS)


if __name__ == "__main__":
    run_slow_study(sys.argv[1])
