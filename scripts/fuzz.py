"""Fuzz modalcpp with a larger budget than tests/test_fuzz.py and print the table of
outcomes (tries per outcome class, per kind of case and in all), the CPU time per kind and
every failing case (crash, hang, silent acceptance, bad result) with its parameters.

    .venv/bin/python scripts/fuzz.py                 # 10x test_fuzz.BASE_BUDGET
    .venv/bin/python scripts/fuzz.py --scale 3 --seed 7 --timeout 60
    .venv/bin/python scripts/fuzz.py --kinds simulate,sweep --scale 20

Not part of the default test run. Exit status 1 if any case failed. The cases, the
outcome classes and the documented ranges are those of tests/fuzz_harness.py.
"""

from __future__ import annotations

import argparse
import os
import pathlib
import random
import sys
import time

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent / "tests"))

import fuzz_harness as fh  # noqa: E402
from hypothesis import HealthCheck, Phase, given, settings  # noqa: E402
from hypothesis import seed as hypothesis_seed  # noqa: E402

from test_fuzz import BASE_BUDGET as BUDGET  # noqa: E402


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scale", type=float, default=10.0,
                    help="cases per kind, as a multiple of test_fuzz.BASE_BUDGET (default 10; "
                         "the test suite runs 0.4)")
    ap.add_argument("--seed", type=int, default=None, help="random seed (default: random)")
    ap.add_argument("--timeout", type=float, default=60.0,
                    help="seconds before a case counts as a hang (default 60)")
    ap.add_argument("--kinds", default="", help="comma-separated kinds (default: all)")
    ap.add_argument("--others", type=int, default=10,
                    help="print up to this many 'other error' cases (default 10)")
    args = ap.parse_args(argv)
    seed = random.randrange(2**32) if args.seed is None else args.seed
    kinds = [k for k in args.kinds.split(",") if k] or sorted(BUDGET)
    h = fh.Harness(timeout=args.timeout)
    cpu = {}
    load = os.getloadavg()
    wall0 = time.perf_counter()
    try:
        for name in kinds:
            n = max(1, int(round(BUDGET[name] * args.scale)))
            c0 = h._child_cpu()

            @hypothesis_seed(seed)
            @settings(max_examples=n, deadline=None, database=None,
                      phases=(Phase.explicit, Phase.generate),
                      suppress_health_check=list(HealthCheck))
            @given(params=fh.case_strategy(name))
            def run(params):
                h.run(name, params)

            run()
            h._stop(kill=False)  # collect the worker's CPU time
            cpu[name] = h._child_cpu() - c0
            print(f"{name}: {sum(h.by_kind.get(name, {}).values())} cases, "
                  f"{cpu[name]:.1f} s CPU in the worker", flush=True)
    finally:
        h.close()
    wall = time.perf_counter() - wall0
    print()
    print(f"seed {seed}, scale {args.scale}, timeout {args.timeout} s; load average at start "
          f"{load[0]:.1f} {load[1]:.1f} {load[2]:.1f}; wall {wall:.0f} s, worker CPU "
          f"{sum(cpu.values()):.0f} s")
    print(h.table())
    for kind_name, outcome, params, why in h.failures:
        print(f"\n{outcome} [{kind_name}]: {params!r}\n    {why}")
    for kind_name, params, why in h.others[:args.others]:
        print(f"\nother error [{kind_name}]: {params!r}\n    {why}")
    return 1 if h.failures else 0


if __name__ == "__main__":
    sys.exit(main())
