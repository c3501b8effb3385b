"""The run-length cases of issue 23 (CVODE's tolerances over any run): the four shipped
defects of tests/accuracy_target_cases.py, each starting 100 mm into the run, with n x the
shipped window after the defect's start (n = 1 is the shipped case), and the history and
peak errors of one CVODE run against a converged RK4 reference. Shared by
tests/test_cvode_length.py and benchmarks/cvode_length_table.py."""

from __future__ import annotations

import functools

import numpy as np

import modalcpp as mc
from accuracy_target_cases import CASES as SHIPPED, OUTPUT_DT, REFERENCE_DT
from modalcpp.cases import ImpactCase

# name -> (case, shipped t_end in s)
CASES = {
    "dipped joint 20 mrad": (ImpactCase(), SHIPPED["dipped joint 20 mrad"][1]),
    "step down 1 mm": (ImpactCase(joint="step", height_mm=-1.0), SHIPPED["step down 1 mm"][1]),
    "gap 20 mm": (ImpactCase(joint="gap", width_mm=20.0), SHIPPED["gap 20 mm"][1]),
    "50 mm flat, 80 km/h": (ImpactCase(joint="flat", flat_length_mm=50.0, speed_kmh=80.0),
                            SHIPPED["50 mm flat, 80 km/h"][1]),
}
LENGTHS = (1, 2, 4)
RTOLS = (1e-4, 1e-6, 1e-8)
DEFECT_START_M = 0.1  # every shipped defect begins 100 mm into the run


def t_end(case: str, n: int) -> float:
    """The run's end (s): the defect's start plus n x the shipped window after it."""
    c, shipped = CASES[case]
    t0 = DEFECT_START_M / c.speed
    return t0 + n * (shipped - t0)


@functools.lru_cache(maxsize=None)
def model_and_reference(case: str, n: int):
    model = CASES[case][0].model()
    te = t_end(case, n)
    ref = mc.accuracy.make_reference(model, te, OUTPUT_DT, method="rk4", dt=REFERENCE_DT)
    peak = model.simulate(te, dt=REFERENCE_DT).peak_force
    return model, te, ref, peak


def errors(case: str, n: int, variant: str, rtol: float, **options):
    """(peak error, history error, result) of CVODE with the default atol: the peak's
    relative error and max |F - F_ref| / F_ref peak on the 10 us grid."""
    model, te, ref, peak = model_and_reference(case, n)
    r = model.simulate(te, "cvode", variant=variant, rtol=rtol, output_dt=OUTPUT_DT, **options)
    return (abs(r.peak_force / peak - 1),
            float(np.abs(r.contact_force - ref.result.contact_force).max() / peak), r)
