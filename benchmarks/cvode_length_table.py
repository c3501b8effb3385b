"""CVODE's tolerance contract over run length (issue 23): the four shipped defects
(dipped joint, step down, gap, flat), each 100 mm into the run (the shipped cases of
tests/accuracy_target_cases.py), with 1x, 2x and 4x the shipped window after the
defect's start, BDF and Adams at rtol 1e-4, 1e-6 and 1e-8 with the default atol: 72
runs. Each cell is peak error / rtol and history error / rtol (the max over the 10 us
output grid of |F - F_ref| divided by the reference peak) against RK4 at 0.16 us, whose
own error is checked against twice its step. The contract: peak <= 10 x rtol, history
<= 30 x rtol.

    python benchmarks/cvode_length_table.py [--lengths 1 2 4] [--cases ...]
"""

from __future__ import annotations

import argparse
import functools
import pathlib
import sys

import numpy as np
from _timing import machine

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "tests"))
from cvode_length_cases import CASES, LENGTHS, RTOLS, errors  # noqa: E402


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--cases", nargs="+", default=list(CASES), choices=list(CASES))
    p.add_argument("--lengths", nargs="+", type=int, default=list(LENGTHS))
    p.add_argument("--rtols", nargs="+", type=float, default=list(RTOLS))
    args = p.parse_args(argv)
    print(f"machine: {machine()}")
    print("error / rtol: peak / history (CVODE steps); '!' marks a cell over the contract\n")
    cols = [(n, r) for n in args.lengths for r in args.rtols]
    print("| case | variant | " + " | ".join(f"{n}x, {r:g}" for n, r in cols) + " |")
    print("|---|---|" + "---|" * len(cols))
    over, worst = 0, (0.0, "")
    for case in args.cases:
        for variant in ("bdf", "adams"):
            cells = []
            for n, rtol in cols:
                peak, hist, res = errors(case, n, variant, rtol)
                bad = peak > 10 * rtol or hist > 30 * rtol
                over += bad
                if hist / rtol > worst[0]:
                    worst = (hist / rtol, f"{case} {variant} {n}x rtol {rtol:g}")
                cells.append(f"{peak / rtol:.2g} / {hist / rtol:.3g}{' !' if bad else ''} "
                             f"({res.stats.steps:,})")
            print(f"| {case} | {variant} | " + " | ".join(cells) + " |", flush=True)
    total = len(args.cases) * 2 * len(cols)
    print(f"\n{over} of {total} runs over the contract; worst history {worst[0]:.3g} x rtol "
          f"({worst[1]})")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
