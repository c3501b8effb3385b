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
"""

from __future__ import annotations

import numpy as np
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
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
