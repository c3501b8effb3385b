"""The shipped impact cases run through every integrator path, reduced to SHA-256 digests of
their result arrays: the record that `tests/test_engine_bit_identical.py` compares the
engine against (issue 19: the integrators moved into their own module bit for bit).

`scripts/record_engine_baseline.py` wrote `tests/data/engine_baseline.json` with this module
on the commit before the refactor (branch `prep`, 9011a2b). The cases are built from
positional constructor arguments only, so that renamed keywords elsewhere do not change
what is built.

Which digits depend on the machine:
  * RK4 on a moving modal track runs its two hot loops in an AVX build when the CPU has
    AVX (chosen at run time); their sums are accumulated in 4 lanes instead of 2, so the
    round-off differs. These runs are keyed `avx` / `no-avx`.
  * The FE wheel's modes and the moving modal track's modes come from LAPACK through
    the system BLAS, whose kernels may also be chosen at run time for the CPU. Cases that
    use them are keyed by the CPU model as well.
Every digest is stored with the platform key it was recorded on; the test compares the
cases whose key matches the machine it runs on and skips (naming the key) the others.
"""

from __future__ import annotations

import hashlib
import pathlib
import platform

import numpy as np

import modalcpp as mc

ROOT = pathlib.Path(__file__).resolve().parents[1]
BASELINE = ROOT / "tests" / "data" / "engine_baseline.json"
FE_MODEL = ROOT / "examples" / "models" / "disc_wheel"
W = 1e5
V120 = 120 / 3.6


def cpu_flags() -> set[str]:
    try:
        text = pathlib.Path("/proc/cpuinfo").read_text()
    except OSError:
        return set()
    for line in text.splitlines():
        if line.startswith("flags"):
            return set(line.split(":", 1)[1].split())
    return set()


def cpu_model() -> str:
    try:
        text = pathlib.Path("/proc/cpuinfo").read_text()
    except OSError:
        return platform.processor() or platform.machine()
    for line in text.splitlines():
        if line.startswith("model name"):
            return line.split(":", 1)[1].strip()
    return platform.machine()


def platform_key(uses_modal_rk4: bool, uses_lapack: bool) -> str:
    """The part of the machine a case's digits depend on (see the module docstring)."""
    parts = [platform.machine()]
    if uses_modal_rk4:
        parts.append("avx" if "avx" in cpu_flags() else "no-avx")
    if uses_lapack:
        parts.append(cpu_model())
    return " | ".join(parts)


# ------------------------------------------------------------------ the cases
def _dip(position=0.6, shape="parabolic"):
    return mc.DippedJoint(0.02, 0.5, position, shape, 0.46)


def _two_layer(excitation, speed=V120):
    return mc.ImpactModel(mc.ModalWheel.representative(), mc.TwoLayerTrack.uic60_medium(),
                          mc.HertzContact(9.41e10), excitation, W, speed)


def _fe_wheel():
    from modalcpp.fe_wheel import load_fe_model

    M, K, dofs = load_fe_model(FE_MODEL)
    wheel = mc.ModalWheel.from_fe(M, K, dofs["contact"][0], dofs["hub"])
    return mc.ImpactModel(wheel, mc.TwoLayerTrack.uic60_medium(), mc.HertzContact(9.41e10),
                          _dip(), W, V120)


def _modal_track():
    return mc.DiscreteSupportTrack(bays=20, elements_per_bay=12).modal_track(3000.0)


def _on_modal_track():
    return mc.ImpactModel(mc.ModalWheel.representative(), _modal_track(),
                          mc.HertzContact(9.41e10), _dip(), W, V120)


def _bogie():
    track = mc.DiscreteSupportTrack(bays=30, elements_per_bay=8).modal_track(2000.0)
    w = mc.ModalWheel.representative()
    return mc.ImpactModel([w, w], track, mc.HertzContact(9.41e10), _dip(), [W, 0.9 * W],
                          V120, 0.0, [0.0, -2.5])


def _bogie_flat():
    """The leading wheel loses contact over a 50 mm flat at 80 km/h."""
    track = mc.DiscreteSupportTrack(bays=30, elements_per_bay=8).modal_track(2000.0)
    w = mc.ModalWheel.representative()
    return mc.ImpactModel([w, w], track, mc.HertzContact(9.41e10),
                          mc.WheelFlat(0.05, 0.1, False, 0.46), [W, W], 80 / 3.6, 0.0,
                          [0.0, -2.5])


# name -> (builder, t_end (s), uses the moving modal track's RK4 kernels, uses LAPACK modes)
MODELS = {
    "dipped": (lambda: _two_layer(_dip()), 0.025, False, False),
    "straight V": (lambda: _two_layer(_dip(shape="straight")), 0.025, False, False),
    "step down": (lambda: _two_layer(mc.StepJoint(-1e-3, 0.1, 0.46)), 0.012, False, False),
    "gap": (lambda: _two_layer(mc.GapJoint(0.02, 0.1, 0.46)), 0.012, False, False),
    "flat 80 km/h": (lambda: _two_layer(mc.WheelFlat(0.05, 0.1, False, 0.46), 80 / 3.6),
                     0.015, False, False),
    "FE wheel": (_fe_wheel, 0.025, False, True),
    "modal track": (_on_modal_track, 0.025, True, True),
    "bogie": (_bogie, 0.012, False, True),
    "bogie flat": (_bogie_flat, 0.012, False, True),
}

# (name, model, method, simulate options). Both recording modes, every linear solver and
# vector-kernel choice, the initial conditions, RK4 without splitting, runs to an
# accuracy target.
RUNS = [
    ("dipped rk4", "dipped", "rk4", {}),
    ("dipped rk4 output_dt", "dipped", "rk4", {"dt": 2e-6, "output_dt": 1e-5}),
    ("dipped rk4 unsplit", "dipped", "rk4", {"split_at_breakpoints": False}),
    ("dipped rk4 zero_modal", "dipped", "rk4", {"initial_condition": "zero_modal",
                                                 "dt": 1e-6, "output_dt": 1e-5}),
    ("dipped bdf", "dipped", "cvode", {}),
    ("dipped bdf output_dt", "dipped", "cvode", {"rtol": 1e-6, "output_dt": 1e-5}),
    ("dipped adams", "dipped", "cvode", {"variant": "adams"}),
    ("dipped bdf dense", "dipped", "cvode", {"rtol": 1e-7, "linear_solver": "dense"}),
    ("dipped bdf sundials", "dipped", "cvode", {"rtol": 1e-7, "linear_solver": "sundials_dense",
                                                "vector_ops": "sundials"}),
    ("dipped rk4 accuracy", "dipped", "rk4", {"accuracy": 1e-4}),
    ("dipped cvode accuracy", "dipped", "cvode", {"accuracy": 1e-4}),
    ("straight V rk4", "straight V", "rk4", {}),
    ("straight V bdf", "straight V", "cvode", {}),
    ("straight V adams", "straight V", "cvode", {"variant": "adams"}),
    ("step down rk4", "step down", "rk4", {}),
    ("step down bdf", "step down", "cvode", {}),
    ("step down adams", "step down", "cvode", {"variant": "adams"}),
    ("gap rk4", "gap", "rk4", {}),
    ("gap bdf", "gap", "cvode", {}),
    ("gap adams", "gap", "cvode", {"variant": "adams"}),
    ("flat rk4", "flat 80 km/h", "rk4", {}),
    ("flat bdf", "flat 80 km/h", "cvode", {}),
    ("flat adams", "flat 80 km/h", "cvode", {"variant": "adams"}),
    ("FE wheel rk4", "FE wheel", "rk4", {"dt": 5e-7, "output_dt": 1e-5}),
    ("FE wheel bdf", "FE wheel", "cvode", {}),
    ("FE wheel adams", "FE wheel", "cvode", {"variant": "adams"}),
    ("FE wheel rk4 rigid_only", "FE wheel", "rk4", {"dt": 5e-7, "output_dt": 1e-5,
                                                    "initial_condition": "rigid_only"}),
    ("modal track rk4", "modal track", "rk4", {"output_dt": 1e-5}),
    ("modal track bdf", "modal track", "cvode", {}),
    ("modal track adams", "modal track", "cvode", {"variant": "adams"}),
    ("modal track bdf dense", "modal track", "cvode", {"rtol": 1e-6, "output_dt": 1e-5,
                                                       "linear_solver": "dense"}),
    ("bogie rk4", "bogie", "rk4", {"dt": 2e-6, "output_dt": 1e-5}),
    ("bogie bdf", "bogie", "cvode", {"rtol": 1e-8, "output_dt": 1e-5}),
    ("bogie adams", "bogie", "cvode", {"variant": "adams", "rtol": 1e-7, "output_dt": 1e-5}),
    ("bogie flat rk4", "bogie flat", "rk4", {"dt": 1e-6}),
    ("bogie flat bdf", "bogie flat", "cvode", {"rtol": 1e-7, "output_dt": 1e-5}),
]


def run_key(model: str, method: str) -> str:
    _, _, modal_rk4, lapack = MODELS[model]
    return platform_key(modal_rk4 and method == "rk4", lapack)


def digest(a) -> str:
    a = np.ascontiguousarray(np.asarray(a))
    if a.dtype != np.bool_:
        a = a.astype("<f8", copy=False)
    return hashlib.sha256(a.tobytes()).hexdigest()


STAT_FIELDS = ("method", "steps", "rhs_evaluations", "jacobian_evaluations",
               "nonlinear_iterations", "nonlinear_convergence_failures", "error_test_failures",
               "root_events", "breakpoint_stops", "force_extrema", "last_order", "last_step",
               "cvode_rtol")


def record(res) -> dict:
    """The digests of one result (one wheel: ImpactResult; several: per wheel)."""
    def one(r):
        loss = np.asarray(r.contact_loss_intervals, dtype=float).reshape(-1, 2)
        out = {name: digest(getattr(r, name)) for name in
               ("time", "contact_force", "wheel_displacement", "rail_displacement",
                "excitation", "in_contact")}
        out["contact_loss_intervals"] = digest(loss)
        out["contact_losses"] = int(loss.shape[0])
        out["peak_force"] = float(r.peak_force).hex()
        out["peak_time"] = float(r.peak_time).hex()
        out["samples"] = int(np.asarray(r.time).size)
        est = r.error_estimate
        out["error_estimate"] = None if est is None else float(est).hex()
        return out

    stats = res.stats
    st = {}
    for f in STAT_FIELDS:
        v = getattr(stats, f)
        st[f] = float(v).hex() if isinstance(v, float) else v
    if hasattr(res, "wheel_count"):
        return {"wheels": [one(res.wheel(k)) for k in range(res.wheel_count)], "stats": st}
    return {"wheels": [one(res)], "stats": st}


def simulate(name: str):
    _, model_name, method, options = next(r for r in RUNS if r[0] == name)
    build, t_end, _, _ = MODELS[model_name]
    return build().simulate(t_end, method, **options)
