"""CVODE's tolerance contract over run length (issue 23): with the default atol, the
history error (max |F - F_ref| on the 10 us grid over the reference peak) stays <= 30 x
rtol and the peak error <= 10 x rtol when the run goes on for 2x and 4x the shipped
window after the defect. Before the length rule (default_cvode_rtol(rtol, variant,
t_end)) these cells gave 34-92 x rtol (benchmarks/cvode_length_table.py prints all 72
cells); the reference is RK4 at 0.16 us (tests/cvode_length_cases.py).

Not here, because it does not hold: the 20 mm gap with Adams at rtol 1e-8 on 4x its
window gives 31 x rtol with the rule (92 x before). At that accuracy its history error is
erratic in the tolerance (11-33 x rtol for CVODE rtols 2.4e-9 ... 3e-9, the error of the
contact regain's timing), so the linear length budget has no margin there."""

import pytest

from cvode_length_cases import errors, t_end

# (case, n x window, variant, rtol): the cells over the contract before the rule, and
# one within it per variant.
CELLS = [
    ("gap 20 mm", 2, "adams", 1e-8),
    ("gap 20 mm", 4, "adams", 1e-6),
    ("50 mm flat, 80 km/h", 4, "adams", 1e-8),
    ("dipped joint 20 mrad", 4, "bdf", 1e-6),
    ("dipped joint 20 mrad", 4, "bdf", 1e-8),
    ("gap 20 mm", 4, "bdf", 1e-6),
    ("step down 1 mm", 2, "bdf", 1e-4),
]


@pytest.mark.parametrize("case, n, variant, rtol", CELLS)
def test_error_holds_on_long_runs(case, n, variant, rtol):
    peak, hist, r = errors(case, n, variant, rtol)
    assert peak <= 10 * rtol, f"peak error {peak / rtol:.3g} x rtol"
    assert hist <= 30 * rtol, f"history error {hist / rtol:.3g} x rtol"


@pytest.mark.parametrize("variant, length, factor", [("adams", 0.01, 1.0), ("bdf", 0.03, 0.25)])
def test_the_rtol_cvode_gets_scales_with_the_run_length(variant, length, factor):
    te = t_end("gap 20 mm", 4)  # 39 ms
    _, _, r = errors("gap 20 mm", 4, variant, 1e-6)
    assert r.stats.cvode_rtol == pytest.approx(1e-6 * factor * length / te, rel=1e-12)
