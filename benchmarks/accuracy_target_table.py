"""The accuracy-target table of docs/accuracy.md, measured: simulate(accuracy=...) on the
seven cases of issue 10 for each target and method, with the chosen setting, the error
estimate, the true error against a much finer RK4 reference and the cost.

    python benchmarks/accuracy_target_table.py [--targets 1e-3 1e-4 1e-6] [--cases ...]

The cases and the reference are those of tests/test_accuracy_target.py
(tests/accuracy_target_cases.py). Wall times are of the whole search (all runs) on this
machine, one run at a time.
"""

from __future__ import annotations

import argparse
import pathlib
import sys

from _timing import machine

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "tests"))
import accuracy_target_cases as cases  # noqa: E402


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--targets", type=float, nargs="+", default=list(cases.TARGETS))
    p.add_argument("--cases", nargs="+", default=list(cases.CASES), choices=list(cases.CASES))
    args = p.parse_args(argv)
    print(f"machine: {machine()}; output grid {cases.OUTPUT_DT:g} s; reference RK4 at "
          f"{cases.REFERENCE_DT:.3g} s\n")
    print("| case | target | method | chosen | estimate | true error | true / estimate "
          "| runs | rhs evaluations | wall time |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    worst = 0.0
    for case in args.cases:
        for target in args.targets:
            for method, variant in cases.METHODS:
                try:
                    r = cases.measure(case, target, method, variant)
                except Exception as e:  # noqa: BLE001 - reported in the table
                    print(f"| {case} | {target:g} | {method} {variant} | failed: {e} "
                          f"| | | | | | |")
                    continue
                chosen = (f"dt {r['dt']:.3g} s" if method == "rk4" else f"rtol {r['rtol']:.3g}")
                ratio = r["true_error"] / r["estimate"] if r["estimate"] > 0 else float("inf")
                worst = max(worst, ratio)
                print(f"| {case} | {target:g} | {r['method']} | {chosen} | {r['estimate']:.2e} "
                      f"| {r['true_error']:.2e} | {ratio:.2f} | {r['runs']} "
                      f"| {r['rhs_evaluations']:,} | {r['wall_time'] * 1e3:.1f} ms |", flush=True)
    print(f"\nworst true error / estimate: {worst:.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
