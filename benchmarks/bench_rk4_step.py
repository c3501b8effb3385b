"""Time per RK4 step of modalcpp's C++ integrator (was a timing "test" in
cpp/tests/impact/test_rk4.cpp; speed is measured here, not asserted in tests).

    python benchmarks/bench_rk4_step.py

The default model (representative wheel, UIC60 two-layer track, 30 states) on a level rail
and over a dipped joint, RK4 at dt = 1e-6 s for 0.1 s, recorded every 1e-4 s. Baseline in
the same process: a numpy RK4 loop of the model's linear part x' = J x (J its Jacobian at
the static state, one dense matrix-vector product per stage). Printed: ns per step of each
and the ratio numpy / modalcpp.

Then the default moving modal track, ``DiscreteSupportTrack().modal_track(5000)`` with the
representative wheel, on a level rail and over the dipped joint (0.02 s), against the
default 30-state model in interleaved rounds (the machine is shared: each round times both,
and the ratio is taken per round). Printed: ns per step of each and the ratio modal track /
30 states (best and median over the rounds; issue 13's goal is <= 8).
"""

from __future__ import annotations

import numpy as np
from _timing import best_time, machine

import modalcpp as mc

DT, T_END = 1e-6, 0.1
T_MODAL, ROUNDS = 0.02, 7


def numpy_rk4_linear(jac: np.ndarray, x0: np.ndarray, steps: int) -> np.ndarray:
    x = x0.copy()
    h = DT
    for _ in range(steps):
        k1 = jac @ x
        k2 = jac @ (x + 0.5 * h * k1)
        k3 = jac @ (x + 0.5 * h * k2)
        k4 = jac @ (x + h * k3)
        x = x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return x


def main() -> int:
    print(f"machine: {machine()}")
    steps = round(T_END / DT)
    level = mc.ImpactModel()
    jac = level.jacobian(0.0, level.initial_state())
    x0 = np.full(level.state_size, 1e-6)
    n_np = 20_000
    t_np = best_time(lambda: numpy_rk4_linear(jac, x0, n_np), repeat=3) / n_np
    print(f"numpy RK4 loop (linear part, {level.state_size} states): {t_np * 1e9:.0f} ns/step")
    for name, model in (("level rail", level),
                        ("dipped joint", mc.ImpactModel(excitation=mc.DippedJoint(0.02, 0.5, 0.51235)))):
        t = best_time(lambda m=model: m.simulate(T_END, dt=DT, output_dt=1e-4), repeat=5) / steps
        print(f"modalcpp RK4, {name}: {t * 1e9:.1f} ns/step; numpy / modalcpp = {t_np / t:.0f}")
    modal_track_ratio(level)
    return 0


def modal_track_ratio(level: mc.ImpactModel) -> None:
    track = mc.DiscreteSupportTrack().modal_track(5000.0)
    steps = round(T_MODAL / DT)
    for name, excitation in (("level rail", None), ("dipped joint", mc.DippedJoint(0.02, 0.5, 0.51235))):
        kw = {} if excitation is None else {"excitation": excitation}
        modal = mc.ImpactModel(track=track, **kw)
        base = level if excitation is None else mc.ImpactModel(**kw)
        t_modal, t_base, ratios = [], [], []
        for _ in range(ROUNDS):
            tb = best_time(lambda m=base: m.simulate(T_MODAL, dt=DT, output_dt=1e-4), repeat=3) / steps
            tm = best_time(lambda m=modal: m.simulate(T_MODAL, dt=DT, output_dt=1e-4), repeat=1) / steps
            t_base.append(tb)
            t_modal.append(tm)
            ratios.append(tm / tb)
        print(f"modal track ({modal.state_size} states), {name}: {min(t_modal) * 1e9:.0f} ns/step, "
              f"30 states {min(t_base) * 1e9:.1f} ns/step; modal / 30 states = "
              f"{min(t_modal) / min(t_base):.1f} (best of each), {float(np.median(ratios)):.1f} "
              f"(median of {ROUNDS} rounds)")


if __name__ == "__main__":
    raise SystemExit(main())
