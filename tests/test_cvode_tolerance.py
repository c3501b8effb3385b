"""CVODE's tolerances hold: with the default atol the achieved error tracks rtol on the
default dipped joint (issue 10's goal: peak force within 10 x rtol, force history within
30 x rtol of a converged RK4 reference, BDF and Adams, rtol 1e-4 ... 1e-8)."""

import numpy as np
import pytest

from modalcpp.cases import ImpactCase

OUTPUT_DT = 1e-5


@pytest.fixture(scope="module")
def reference():
    case = ImpactCase()
    model = case.model()
    t_end = round(case.duration() / OUTPUT_DT) * OUTPUT_DT
    # RK4 at 5e-7 s (1/180 of the 9e-5 s stability limit), checked against twice its step:
    # the difference bounds its error (order 4: error ~ difference / 15).
    ref = model.simulate(t_end, dt=5e-7, output_dt=OUTPUT_DT)
    check = model.simulate(t_end, dt=1e-6, output_dt=OUTPUT_DT)
    peak = model.simulate(t_end, dt=5e-7).peak_force  # refined on the 0.5 us step grid
    peak_check = model.simulate(t_end, dt=1e-6).peak_force
    assert np.abs(check.contact_force - ref.contact_force).max() / peak < 3e-8
    assert abs(peak_check / peak - 1) < 1e-8  # 3.7e-9 measured; goal at rtol 1e-8: 1e-7
    return model, t_end, ref, peak


@pytest.mark.parametrize("variant", ["bdf", "adams"])
@pytest.mark.parametrize("rtol", [1e-4, 1e-6, 1e-8])
def test_default_atol_error_tracks_rtol(reference, variant, rtol):
    model, t_end, ref, peak = reference
    r = model.simulate(t_end, "cvode", variant=variant, rtol=rtol, output_dt=OUTPUT_DT)
    peak_err = abs(r.peak_force / peak - 1)
    hist_err = np.abs(r.contact_force - ref.contact_force).max() / peak
    print(f"\n{variant} rtol {rtol:g}: peak error {peak_err / rtol:.3g} x rtol, history "
          f"{hist_err / rtol:.3g} x rtol, {r.stats.steps} steps")
    assert peak_err <= 10 * rtol
    assert hist_err <= 30 * rtol
