"""CVODE's tolerances hold (issue 10): with the default atol, on the seven cases of the
tolerance table (tests/accuracy_target_cases.py), BDF and Adams, rtol 1e-4, 1e-6 and
1e-8, the peak force is within 10 x rtol of a converged RK4 reference's and the max over
the 10 us output grid of |F - F_ref|, divided by the peak, is <= 30 x rtol. BDF runs at
kBdfDefaultToleranceFactor x rtol then (SolverStats.cvode_rtol records it); without the
factor its force history misses the goal on four of the cases (40-63 x rtol at 1e-8),
which the last test shows, so the factor is needed, not decoration."""

import functools

import numpy as np
import pytest

from accuracy_target_cases import CASES, OUTPUT_DT, REFERENCE_DT, model_and_reference

RTOLS = (1e-4, 1e-6, 1e-8)
BDF_FACTOR = 0.25  # kBdfDefaultToleranceFactor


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


@pytest.mark.parametrize("rtol", RTOLS)
@pytest.mark.parametrize("variant", ["bdf", "adams"])
@pytest.mark.parametrize("case", list(CASES))
def test_default_atol_error_tracks_rtol(case, variant, rtol):
    peak_err, hist_err, r = errors(case, variant=variant, rtol=rtol)
    print(f"\n{case}, {variant} rtol {rtol:g}: peak error {peak_err / rtol:.3g} x rtol, "
          f"history {hist_err / rtol:.3g} x rtol, {r.stats.steps} steps")
    assert r.stats.cvode_rtol == pytest.approx(rtol * (BDF_FACTOR if variant == "bdf" else 1),
                                               rel=1e-15)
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
