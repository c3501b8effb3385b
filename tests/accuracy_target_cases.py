"""The seven cases of issue 10 (the tolerance table of docs/accuracy.md), in short windows
around the impact, and the measurement of one run to an accuracy target against a much
finer RK4 reference. Shared by tests/test_accuracy_target.py and
scripts/accuracy_target_table.py (which prints the table of docs/accuracy.md)."""

from __future__ import annotations

import functools
import pathlib

import modalcpp as mc
from modalcpp.cases import ImpactCase
from modalcpp.fe_wheel import load_fe_model

OUTPUT_DT = 1e-5  # s, the common grid of every run
# The reference: RK4 at OUTPUT_DT / 64 = 1.6e-7 s (1/580 of the default case's stability
# limit 9.0e-5 s; issue 10 asks for 1/16 of the coarsest stable step, 5.6e-6 s, whose own
# error, ~1e-6, could not judge a 1e-6 target), self-checked against twice its step.
REFERENCE_DT = OUTPUT_DT / 64
FE_MODEL = pathlib.Path(__file__).parents[1] / "examples" / "models" / "disc_wheel"
DIP = dict(total_angle=0.02, half_length=0.5, position=0.6)  # bottom at 0.6 m (18 ms)


def _fe_wheel_model() -> mc.ImpactModel:
    M, K, dofs = load_fe_model(FE_MODEL)
    wheel = mc.ModalWheel.from_fe(M, K, dofs["contact"][0], load_dofs=dofs["hub"])
    return mc.ImpactModel(wheel, excitation=mc.DippedJoint(**DIP))


def _modal_track_model() -> mc.ImpactModel:
    track = mc.DiscreteSupportTrack(bays=20, elements_per_bay=12).modal_track(3000.0)
    return mc.ImpactModel(track=track, excitation=mc.DippedJoint(**DIP))


# name -> (model builder, t_end in s: through the impact and its first rebounds)
CASES = {
    "dipped joint 20 mrad": (lambda: ImpactCase().model(), 0.025),
    "straight V 20 mrad": (lambda: ImpactCase(shape="straight").model(), 0.025),
    "step down 1 mm": (lambda: ImpactCase(joint="step", height_mm=-1.0).model(), 0.012),
    "gap 20 mm": (lambda: ImpactCase(joint="gap", width_mm=20.0).model(), 0.012),
    "50 mm flat, 80 km/h": (lambda: ImpactCase(joint="flat", flat_length_mm=50.0,
                                               speed_kmh=80.0).model(), 0.015),
    "FE wheel, dipped joint": (_fe_wheel_model, 0.025),
    "modal track, dipped joint": (_modal_track_model, 0.025),
}

# (method, variant) of simulate_to_accuracy
METHODS = (("rk4", "bdf"), ("cvode", "bdf"), ("cvode", "adams"))
TARGETS = (1e-3, 1e-4, 1e-6)


@functools.lru_cache(maxsize=None)
def model_and_reference(case: str):
    build, t_end = CASES[case]
    model = build()
    ref = mc.accuracy.make_reference(model, t_end, OUTPUT_DT, method="rk4", dt=REFERENCE_DT)
    return model, t_end, ref


def measure(case: str, target: float, method: str, variant: str = "bdf") -> dict:
    """One run to the target, its estimate and its error against the reference."""
    model, t_end, ref = model_and_reference(case)
    run = mc.accuracy.simulate_to_accuracy(model, t_end, target, method,
                                           output_dt=OUTPUT_DT, variant=variant)
    true = mc.accuracy.compare(ref.result, run.result).force.max_rel
    return {"case": case, "target": target, "method": run.method, "dt": run.dt,
            "rtol": run.rtol, "estimate": run.error_estimate, "true_error": true,
            "reference_error": ref.estimated_max_force_error, "runs": len(run.trials),
            "estimates": run.estimates, "rhs_evaluations": run.rhs_evaluations,
            "wall_time": run.wall_time, "run": run}
