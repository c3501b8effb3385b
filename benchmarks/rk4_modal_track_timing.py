"""CPU time per RK4 step on the default moving modal track, with the element-interior
corrections (the default since issue 25) against the same modes and residual band without
them (the model before), interleaved in one process (a ratio, so the machine's load
cancels as far as it can; the load average is printed).

    python benchmarks/rk4_modal_track_timing.py [--repeats 7] [--t-end 0.01]

Level rail and the default dipped joint, dt = 1 us, output every 10 us.
"""

from __future__ import annotations

import argparse
import os
import time

import numpy as np

import modalcpp as mc


def band_only(t: mc.ModalTrack) -> mc.ModalTrack:
    return mc.ModalTrack(t.omega, t.damping, t.rail_shapes, t.element_length, t.shear_parameter,
                         t.excitation_origin, t.end_margin, t.residual_band)


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--repeats", type=int, default=7)
    p.add_argument("--t-end", type=float, default=0.01)
    args = p.parse_args()
    print(f"load average {os.getloadavg()}")
    after = mc.DiscreteSupportTrack().modal_track(5000.0)
    before = band_only(after)
    case = mc.ImpactCase()
    cases = {
        "level rail": lambda trk: mc.ImpactModel(track=trk, speed=case.speed),
        "dipped joint": lambda trk: mc.ImpactModel(mc.ModalWheel.representative(), trk,
                                                   mc.HertzContact(case.c_h), case.excitation(),
                                                   load=case.load, speed=case.speed),
    }
    steps = args.t_end / 1e-6
    for name, build in cases.items():
        models = {"before": build(before), "after": build(after)}
        times = {k: [] for k in models}
        for _ in range(args.repeats):
            for k, m in models.items():
                t0 = time.process_time()
                m.simulate(args.t_end, "rk4", dt=1e-6, output_dt=1e-5)
                times[k].append((time.process_time() - t0) / steps)
        b, a = np.median(times["before"]), np.median(times["after"])
        print(f"{name}: before {b * 1e6:.3f} us/step, after {a * 1e6:.3f} us/step, "
              f"ratio {a / b:.3f} (median of {args.repeats}, {after.mode_count} modes)")
    print(f"load average {os.getloadavg()}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
