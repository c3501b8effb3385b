"""CVODE's tolerances hold (issue 10): with the default atol, on the seven cases of the
tolerance table (tests/accuracy_target_cases.py), BDF and Adams, rtol 1e-4, 1e-6 and
1e-8, the peak force is within 10 x rtol of a converged RK4 reference's and the max over
the 10 us output grid of |F - F_ref|, divided by the peak, is <= 30 x rtol. BDF runs at
kBdfDefaultToleranceFactor x rtol then, and runs longer than kAdamsToleranceLength (Adams)
or kBdfToleranceLength (BDF) get that tolerance times length / t_end
(SolverStats.cvode_rtol records it); without the
factor its force history misses the goal on four of the cases (38-63 x rtol at 1e-8),
which the last test shows, so the factor is needed, not decoration."""

import functools
import re

import numpy as np
import pytest

import quoted
from accuracy_target_cases import CASES, OUTPUT_DT, REFERENCE_DT, model_and_reference

RTOLS = (1e-4, 1e-6, 1e-8)
BDF_FACTOR = 0.25  # kBdfDefaultToleranceFactor
# kBdfToleranceLength, kAdamsToleranceLength (s): longer runs get rtol x length / t_end
# (tests/test_cvode_length.py)
BDF_LENGTH, ADAMS_LENGTH = 0.03, 0.01


@functools.lru_cache(maxsize=None)
def reference_peak(case: str) -> float:
    """The reference's peak force, refined on its own 0.16 us step grid."""
    model, t_end, _ = model_and_reference(case)
    return model.simulate(t_end, dt=REFERENCE_DT).peak_force


def errors(case: str, **options):
    model, t_end, ref = model_and_reference(case)
    peak = reference_peak(case)
    r = model.simulate(t_end, "cvode", output_dt=OUTPUT_DT, **options)
    peak_err = abs(r.peak_force / peak - 1)
    hist_err = np.abs(r.contact_force - ref.result.contact_force).max() / peak
    return peak_err, hist_err, r


@functools.lru_cache(maxsize=None)
def cell(case: str, variant: str, rtol: float, explicit_atol: bool = False):
    """(peak error / rtol, history error / rtol, steps) of one cell of docs/accuracy.md's
    tolerance table; ``explicit_atol``: the row "BDF without the factor"."""
    options = {"variant": variant, "rtol": rtol}
    if explicit_atol:
        options["atol"] = model_and_reference(case)[0].default_atol(rtol)
    peak_err, hist_err, r = errors(case, **options)
    return peak_err / rtol, hist_err / rtol, r.stats.steps


ROWS = {"BDF": ("bdf", False), "Adams": ("adams", False), "BDF without the factor": ("bdf", True)}


def docs_table() -> dict:
    """docs/accuracy.md's tolerance table: (case, row label) -> its three cells."""
    lines = (quoted.ROOT / "docs" / "accuracy.md").read_text().splitlines()
    header = "| case | variant | " + " | ".join(f"rtol {r:g}" for r in RTOLS) + " |"
    start = lines.index(header)
    table, case = {}, None
    for line in lines[start + 2:]:
        if not line.startswith("|"):
            break
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        case = cells[0] or case
        table[(case, cells[1])] = cells[2:]
    return table


@pytest.mark.parametrize("rtol", RTOLS)
@pytest.mark.parametrize("variant", ["bdf", "adams"])
@pytest.mark.parametrize("case", list(CASES))
def test_default_atol_error_tracks_rtol(case, variant, rtol):
    cell(case, variant, rtol)  # run once, shared with the table test below
    peak_err, hist_err, r = errors(case, variant=variant, rtol=rtol)
    print(f"\n{case}, {variant} rtol {rtol:g}: peak error {peak_err / rtol:.3g} x rtol, "
          f"history {hist_err / rtol:.3g} x rtol, {r.stats.steps} steps")
    t_end = model_and_reference(case)[1]
    length = BDF_LENGTH if variant == "bdf" else ADAMS_LENGTH
    expected = rtol * (BDF_FACTOR if variant == "bdf" else 1) * min(1.0, length / t_end)
    assert r.stats.cvode_rtol == pytest.approx(max(expected, min(rtol, 1e-9)), rel=1e-15)
    assert peak_err <= 10 * rtol
    assert hist_err <= 30 * rtol


def test_the_reference_peak_is_converged():
    model, t_end, _ = model_and_reference("dipped joint 20 mrad")
    coarse = model.simulate(t_end, dt=2 * REFERENCE_DT).peak_force
    assert abs(coarse / reference_peak("dipped joint 20 mrad") - 1) < 1e-9


@pytest.mark.parametrize("case", ["50 mm flat, 80 km/h", "gap 20 mm"])
def test_an_explicit_atol_leaves_rtol_as_given(case):
    """The same tolerances passed explicitly: CVODE gets rtol itself, and BDF's history then
    misses the goal at rtol 1e-8 (measured 63 x and 40 x rtol)."""
    model, _, _ = model_and_reference(case)
    rtol = 1e-8
    _, hist_err, r = errors(case, variant="bdf", rtol=rtol, atol=model.default_atol(rtol))
    assert r.stats.cvode_rtol == rtol
    assert hist_err > 30 * rtol


@pytest.mark.parametrize("case", list(CASES))
def test_the_docs_tolerance_table_row_by_row(case):
    """docs/accuracy.md's table, every cell of the case's three rows: peak and history
    error / rtol to their quoted digits, CVODE's steps exactly (deterministic for one
    build; the quoted numbers come from benchmarks/cvode_tolerance_table.py)."""
    table = docs_table()
    for label, (variant, explicit) in ROWS.items():
        quoted_cells = table[(case, label)]
        assert len(quoted_cells) == len(RTOLS)
        for rtol, text in zip(RTOLS, quoted_cells):
            m = re.fullmatch(r"(\S+) / (\S+) \(([\d,]+)\)", text)
            assert m, text
            peak, hist, steps = cell(case, variant, rtol, explicit)
            got = f"{peak:.2g} / {hist:.3g} ({steps:,})"
            assert quoted.rounds_to(peak, m[1]) and quoted.rounds_to(hist, m[2]), \
                (case, label, rtol, got, text)
            assert steps == int(m[3].replace(",", "")), (case, label, rtol, got, text)


def test_the_quoted_worst_cases():
    """The worst cells docs/accuracy.md quotes: peak within 5.6 x rtol and
    history within 12 x rtol over both variants (BDF 5.6 x / 12.1 x, Adams 2.7 x / 5.9 x,
    Adams' runs over 10 ms at rtol x 10 ms / t_end); BDF without the factor misses the history goal on four cases (38-63 x rtol
    at 1e-8); the factor costs 1.3-4.3 times the steps at 1e-8."""
    worst = {}
    for variant in ("bdf", "adams"):
        cells = [cell(c, variant, r) for c in CASES for r in RTOLS]
        worst[variant] = (max(p for p, _, _ in cells), max(h for _, h, _ in cells))
    accuracy = quoted.document("accuracy.md")
    assert "worst: BDF 5.6 x / 12.1 x, Adams 2.7 x / 5.9 x" in accuracy
    for got, text in zip(worst["bdf"] + worst["adams"], ("5.6", "12.1", "2.7", "5.9")):
        assert quoted.rounds_to(got, text), (worst, text)
    quoted.assert_quoted(max(worst["bdf"][0], worst["adams"][0]), "5.6", "accuracy.md",
                         "the peak force is within 5.6 x rtol and the force history within "
                         "12 x rtol of a converged reference")
    assert quoted.rounds_to(max(worst["bdf"][1], worst["adams"][1]), "12")
    missed = sorted(cell(c, "bdf", 1e-8, True)[1] for c in CASES
                    if cell(c, "bdf", 1e-8, True)[1] > 30)
    assert len(missed) == 4
    assert "missed the goal on four cases (38-63 x rtol at 1e-8)" in accuracy
    assert quoted.rounds_to(missed[0], "38") and quoted.rounds_to(missed[-1], "63")
    ratios = [cell(c, "bdf", 1e-8)[2] / cell(c, "bdf", 1e-8, True)[2] for c in CASES]
    assert "BDF at rtol 1e-8 takes 1.3-4.3 times the steps" in accuracy
    assert quoted.rounds_to(min(ratios), "1.3") and quoted.rounds_to(max(ratios), "4.3")
