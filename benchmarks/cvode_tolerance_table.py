"""The CVODE tolerance table of docs/accuracy.md, measured: with the default atol, on the
seven cases of issue 10, the achieved error / rtol (peak force, and the max over the
10 us output grid of |F - F_ref| relative to the peak) and the steps, for BDF and Adams at
rtol 1e-4, 1e-6 and 1e-8; for BDF also without kBdfDefaultToleranceFactor (the same
tolerances passed explicitly, which CVODE then gets as given).

    python benchmarks/cvode_tolerance_table.py [--cases ...]

The cases and the converged RK4 reference are those of tests/test_cvode_tolerance.py.
"""

from __future__ import annotations

import argparse
import pathlib
import sys

from _timing import machine

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "tests"))
import accuracy_target_cases as cases  # noqa: E402
from test_cvode_tolerance import RTOLS, errors  # noqa: E402


def cell(case: str, rtol: float, **options) -> str:
    peak, hist, r = errors(case, rtol=rtol, **options)
    return f"{peak / rtol:.2g} / {hist / rtol:.3g} ({r.stats.steps:,})"


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--cases", nargs="+", default=list(cases.CASES), choices=list(cases.CASES))
    args = p.parse_args(argv)
    print(f"machine: {machine()}; output grid {cases.OUTPUT_DT:g} s; reference RK4 at "
          f"{cases.REFERENCE_DT:.3g} s\n")
    print("error / rtol: peak / history (steps)\n")
    print("| case | variant | " + " | ".join(f"rtol {r:g}" for r in RTOLS) + " |")
    print("|---|---|" + "---|" * len(RTOLS))
    for case in args.cases:
        model, _, _ = cases.model_and_reference(case)
        rows = [("BDF", dict(variant="bdf")), ("Adams", dict(variant="adams"))]
        for label, opts in rows:
            print(f"| {case} | {label} | " + " | ".join(cell(case, r, **opts) for r in RTOLS)
                  + " |", flush=True)
        print(f"| | BDF without the factor | " + " | ".join(
            cell(case, r, variant="bdf", atol=model.default_atol(r)) for r in RTOLS) + " |",
            flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
