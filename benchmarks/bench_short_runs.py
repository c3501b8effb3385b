"""What a short run costs besides its integration: a 1 ms case of the default model (RK4,
dt 1 us, 1000 steps), as sweeps run thousands of them.

    python benchmarks/bench_short_runs.py

Per call, best of 5 rounds: ``ImpactModel.simulate`` from Python; the same call on the
C++ binding directly (``model._impl.simulate_rk4``, no Python argument handling); the
integration alone as the C++ side measures it (``stats.wall_time``); and the five result
arrays read once, as views (what ImpactResult does) and as copies (what it did before:
``np.array`` on every access), measured in this process; and building the case's model
(a sweep builds one per case), with the 20 mrad parabolic dip's exact wheel-profile
envelope.

Then (issue 23) the default case at 1e-4 peak accuracy: RK4 at dt = 2e-5 over 30 ms (1 500
steps), against scipy's RK45 at its cheapest rtol within 1e-4 of the peak (the reference
model of tests/reference_impact.py), interleaved rounds in this process; and the set-up of a
short case on a 20-bay modal track: the first ``simulate`` of a fresh model (which solves
the RK4 stability limit's eigenproblem) against that of a model derived with
``with_excitation`` (which shares it).
"""

from __future__ import annotations

import numpy as np
import pathlib
import sys
import time

from _timing import best_time, machine

import modalcpp as mc

T_END, DT = 1e-3, 1e-6
ARRAYS = ("time", "contact_force", "wheel_displacement", "rail_displacement", "excitation")


def main() -> int:
    print(machine())
    model = mc.ImpactModel(excitation=mc.DippedJoint(0.02, 0.5, 0.6))
    res = model.simulate(T_END, dt=DT)
    t_py = best_time(lambda: model.simulate(T_END, dt=DT))
    t_core = best_time(lambda: model._impl.simulate_rk4(T_END, DT, None, True,
                                                        "paper_transform", None, True))
    t_int = min(model.simulate(T_END, dt=DT).stats.wall_time for _ in range(20))
    t_views = best_time(lambda: [getattr(res, a) for a in ARRAYS])
    t_copies = best_time(lambda: [np.array(getattr(res._impl, a)) for a in ARRAYS])
    t_build = best_time(lambda: mc.ImpactModel(excitation=mc.DippedJoint(0.02, 0.5, 0.6)),
                        repeat=3)
    print(f"1 ms case ({res.stats.steps} RK4 steps, {len(res.time)} samples):")
    print(f"  ImpactModel.simulate (Python)     {t_py * 1e6:8.1f} us")
    print(f"  C++ binding called directly       {t_core * 1e6:8.1f} us  (Python wrapper: "
          f"{(t_py - t_core) * 1e6:.1f} us)")
    print(f"  integration alone (stats)         {t_int * 1e6:8.1f} us  (set-up, recording and "
          f"result outside it: {(t_core - t_int) * 1e6:.1f} us)")
    print(f"  reading 5 result arrays: views    {t_views * 1e6:8.2f} us, copies "
          f"{t_copies * 1e6:.2f} us ({t_copies / t_views:.1f}x)")
    print(f"  building the model (DippedJoint)  {t_build * 1e6:8.1f} us")
    short_accuracy_run()
    modal_track_setup()
    return 0


TRACK = dict(rail_mass=39.8, pad_stiffness=5.81e8, pad_damping=7.35e4, sleeper_mass=362.0,
             ballast_stiffness=1.72e8, ballast_damping=2.33e5)


def short_accuracy_run(rounds: int = 7) -> None:
    """The default case of bench_impact.py at 1e-4 peak accuracy: RK4 dt 2e-5 against
    scipy's RK45, interleaved rounds (best of each round's best), same process."""
    sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "tests"))
    import reference_impact as ref

    model = mc.ImpactModel(mc.ModalWheel.representative(), mc.TwoLayerTrack(**TRACK),
                           mc.HertzContact(9.41e10), mc.DippedJoint(0.02, 0.5, 0.6), load=1e5,
                           speed=120 / 3.6)
    ref_track = ref.two_layer_track(*TRACK.values())
    truth = model.simulate(0.03, "cvode", rtol=1e-12, output_dt=1e-6).peak_force
    r = model.simulate(0.03, dt=2e-5)
    rk4_err = abs(r.peak_force / truth - 1)
    scipy_rtol = None
    for rtol in (1e-4, 1e-5, 1e-6, 1e-7, 1e-8):
        if abs(ref.simulate(0.03, method="RK45", rtol=rtol, track=ref_track)["peak_force"]
               / truth - 1) < 1e-4:
            scipy_rtol = rtol
            break
    ours, theirs = [], []
    for _ in range(rounds):
        ours.append(best_time(lambda: model.simulate(0.03, dt=2e-5), repeat=3))
        theirs.append(best_time(lambda: ref.simulate(0.03, method="RK45", rtol=scipy_rtol,
                                                     track=ref_track), repeat=1, min_time=0.0))
    ratios = sorted(t / o for o, t in zip(ours, theirs))
    print(f"default case at 1e-4 peak accuracy (30 ms): modalcpp RK4 dt 2e-5 "
          f"({r.stats.steps} steps, peak error {rk4_err:.1e}) {min(ours) * 1e3:.3f} ms "
          f"({min(ours) / r.stats.steps * 1e9:.0f} ns per step); scipy RK45 rtol {scipy_rtol:g} "
          f"{min(theirs) * 1e3:.1f} ms; ratio per round: median {ratios[len(ratios) // 2]:.0f} x, "
          f"best-of-each {min(theirs) / min(ours):.0f} x")


def modal_track_setup(rounds: int = 5) -> None:
    """A 0.02 s case on a 20-bay modal track (3 kHz): the first simulate of a fresh model
    against that of a model derived from a built one with with_excitation."""
    track = mc.DiscreteSupportTrack(bays=20, elements_per_bay=12).modal_track(3000.0)
    base = mc.ImpactModel(track=track, excitation=mc.DippedJoint(0.02, 0.5, 0.6))
    base.rk4_stability_limit
    fresh_t, derived_t = [], []
    for k in range(rounds):
        exc = mc.StepJoint(-1e-3 * (1 + 0.1 * k), 0.1)
        t = time.perf_counter()
        mc.ImpactModel(track=track, excitation=exc).simulate(0.02, dt=2e-6)
        fresh_t.append(time.perf_counter() - t)
        t = time.perf_counter()
        base.with_excitation(exc).simulate(0.02, dt=2e-6)
        derived_t.append(time.perf_counter() - t)
    print(f"0.02 s case on a 20-bay modal track, first simulate (model built in it): fresh "
          f"model {min(fresh_t) * 1e3:.1f} ms, with_excitation {min(derived_t) * 1e3:.1f} ms "
          f"({min(fresh_t) / min(derived_t):.1f} x)")


if __name__ == "__main__":
    raise SystemExit(main())
