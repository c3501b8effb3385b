"""Record tests/data/engine_baseline.json: the digests of every run of
tests/engine_baseline.py on this machine (see that module for what the digests depend on).

Run it on the commit whose results are the reference (it was run on branch prep, 9011a2b,
before the integrators moved into cpp/src/integrate/), never to make a failing
tests/test_engine_bit_identical.py pass: a change of digits must be explained first.
Digests of other platforms already in the file are kept.

    .venv/bin/python scripts/record_engine_baseline.py
"""

from __future__ import annotations

import json
import subprocess
import sys
import pathlib

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "tests"))

import engine_baseline as eb  # noqa: E402


def main() -> int:
    data = json.loads(eb.BASELINE.read_text()) if eb.BASELINE.is_file() else {}
    commit = subprocess.run(["git", "rev-parse", "HEAD"], capture_output=True, text=True,
                            cwd=eb.ROOT).stdout.strip()
    runs = data.setdefault("runs", {})
    for name, model, method, _ in eb.RUNS:
        key = eb.run_key(model, method)
        runs.setdefault(name, {})[key] = eb.record(eb.simulate(name))
        print(f"{name:28s} {key}")
    data["recorded_on"] = commit
    eb.BASELINE.write_text(json.dumps(data, indent=1, sort_keys=True) + "\n")
    print(f"wrote {eb.BASELINE}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
