"""Instructions per RK4 step on the default moving modal track, counted by callgrind:
the track with the element-interior corrections (the default since issue 25) against the
same modes and residual band without them (the model before), on a level rail and over
the default dipped joint.

    python benchmarks/rk4_modal_instructions.py [--steps 10000]

Instruction counts are what this shared machine can measure to a fraction of a per cent
(timings swing by tens of per cent with the other builds). Each variant runs in its own
process under ``valgrind --tool=callgrind`` twice, with n and 2n steps of dt = 1 us
(the set-up, a pickled track loaded from a temporary file, cancels in the difference;
PYTHONHASHSEED=0 makes the interpreter's own count repeat);
per step = (I(2n) - I(n)) / n. Needs valgrind.
"""

from __future__ import annotations

import argparse
import os
import pickle
import re
import subprocess
import sys
import tempfile

import modalcpp as mc

DT = 1e-6


def band_only(t: mc.ModalTrack) -> mc.ModalTrack:
    return mc.ModalTrack(t.omega, t.damping, t.rail_shapes, t.element_length, t.shear_parameter,
                         t.excitation_origin, t.end_margin, t.residual_band)


def child(path: str, variant: str, case: str, steps: int) -> None:
    with open(path, "rb") as f:
        track = pickle.load(f)
    if variant == "before":
        track = band_only(track)
    kw = {} if case == "level" else {"excitation": mc.DippedJoint(0.02, 0.5, 0.6)}
    model = mc.ImpactModel(mc.ModalWheel.representative(), track, speed=120 / 3.6, **kw)
    # (check_stability=False: the stability limit's eigenvalues would dominate the count.)
    model.simulate(steps * DT, "rk4", dt=DT, output_dt=100 * DT, check_stability=False)


def instructions(path: str, variant: str, case: str, steps: int) -> int:
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "cg.out")
        subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}",
                        sys.executable, __file__, "--child", path, variant, case, str(steps)],
                       check=True, capture_output=True,
                       env={**os.environ, "PYTHONHASHSEED": "0"})
        with open(out) as f:
            text = f.read()
    return int(re.search(r"^summary:\s+(\d+)", text, re.M).group(1))


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--steps", type=int, default=10000)
    p.add_argument("--child", nargs=4, help=argparse.SUPPRESS)
    args = p.parse_args()
    if args.child:
        child(args.child[0], args.child[1], args.child[2], int(args.child[3]))
        return 0
    track = mc.DiscreteSupportTrack().modal_track(5000.0)
    print(f"{track!r}: {track.mode_count} modes; load average {os.getloadavg()}")
    with tempfile.NamedTemporaryFile(suffix=".pkl", delete=False) as f:
        pickle.dump(track, f)
        path = f.name
    try:
        n = args.steps
        for case in ("level", "dipped joint"):
            per = {}
            for variant in ("before", "after"):
                a = instructions(path, variant, case, n)
                b = instructions(path, variant, case, 2 * n)
                per[variant] = (b - a) / n
            print(f"{case}: {per['before']:.0f} instructions per step before, "
                  f"{per['after']:.0f} after: ratio {per['after'] / per['before']:.4f}")
    finally:
        os.unlink(path)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
