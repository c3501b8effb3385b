"""The default impact case (30 ms): modalcpp's C++ RK4 and CVODE against numpy/scipy.

    python benchmarks/bench_impact.py [--quick]

The numpy/scipy side is the independent reference model in tests/reference_impact.py
(same physics, same parameters): a numpy RK4 loop at the same dt and scipy's solve_ivp
(RK45, DOP853, LSODA, BDF at rtol 1e-8, analytic Jacobian for the implicit ones).
Ratios are scipy time / modalcpp time, measured in this process.

With scikit-sundae installed (``pip install scikit-sundae``, optional: the SUNDIALS
wrapper a Python user would pick) its CVODE runs the same reference model with a Python
right-hand side and analytic Jacobian, and the last table compares CVODE runs at equal
accuracy: the cheapest tolerance of each side whose peak force is within 1e-4.
"""

from __future__ import annotations

import argparse
import importlib.util
import math
import pathlib
import sys

import numpy as np
from _timing import best_time, machine

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "tests"))
import reference_impact as ref  # noqa: E402

import modalcpp as mc  # noqa: E402

TRACK = dict(rail_mass=39.8, pad_stiffness=5.81e8, pad_damping=7.35e4, sleeper_mass=362.0,
             ballast_stiffness=1.72e8, ballast_damping=2.33e5)
T_END = 0.03


def sundae_peak(rtol: float, ref_track, t_end: float = T_END) -> tuple[float, int]:
    """scikit-sundae's CVODE (BDF, dense, analytic Jacobian, the reference model's atol)
    on the default case, restarted at the excitation's kinks as modalcpp's CVODE is:
    (refined peak force on a 1 us grid, rhs evaluations)."""
    from sksundae.cvode import CVODE

    exc = ref.default_excitation()
    model = ref.assemble(track=ref_track)
    s0 = ref.initial_state(model, exc)
    A, cvec, hv, ch = model.A, model.cvec, model.h, model.c_h
    base = model.g * model.load
    rs, speed = exc.r_scalar, ref.SPEED_DEFAULT

    def rhs(t, y, yp):
        d = float(cvec @ y) - rs(speed * t)
        yp[:] = A @ y + base + hv * (ch * d * math.sqrt(d) if d > 0.0 else 0.0)

    def jac(t, y, yp, JJ):
        d = float(cvec @ y) - rs(speed * t)
        JJ[:, :] = A + np.outer(hv, cvec) * (1.5 * ch * math.sqrt(d) if d > 0.0 else 0.0)

    atol = ref._atol_vector(model, rtol)
    kinks = [x / speed for x in getattr(exc, "kinks", ()) if 0.0 < x / speed < t_end]
    bounds = [0.0, *kinks, t_end]
    times, states, nfev, s = [], [], 0, s0
    for ta, tb in zip(bounds[:-1], bounds[1:]):
        grid = np.arange(math.ceil(ta / 1e-6 - 1e-9), math.floor(tb / 1e-6 + 1e-9) + 1) * 1e-6
        tspan = np.unique(np.concatenate([[ta], grid, [tb]]))
        sol = CVODE(rhs, jacfn=jac, method="BDF", rtol=rtol, atol=atol,
                    max_num_steps=100000).solve(tspan, s)
        if not sol.success:
            raise RuntimeError(f"scikit-sundae CVODE failed: {sol.message}")
        times.append(sol.t)
        states.append(sol.y)
        nfev += int(sol.nfev)
        s = sol.y[-1].copy()
    t, y = np.concatenate(times), np.concatenate(states)
    d = np.maximum(y @ cvec - exc.r(speed * t), 0.0)
    return float(ref.peak(t, ch * d * np.sqrt(d))[1]), nfev


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--quick", action="store_true", help="skip the slow numpy RK4 loop")
    args = ap.parse_args(argv)
    print(f"machine: {machine()}")
    track = mc.TwoLayerTrack(**TRACK)
    model = mc.ImpactModel(mc.ModalWheel.representative(), track, mc.HertzContact(9.41e10),
                           mc.DippedJoint(0.02, 0.5, 0.6), load=1e5, speed=120 / 3.6)
    ref_track = ref.two_layer_track(*TRACK.values())

    truth = model.simulate(T_END, "cvode", rtol=1e-12, output_dt=1e-6).peak_force
    rows = []

    def add(name, fn, peak, nfev, steps=None):
        t = best_time(fn, repeat=3, min_time=0.0)
        rows.append((name, t, peak, nfev, steps))

    r = model.simulate(T_END, "rk4", dt=1e-6)
    add("modalcpp RK4 dt=1e-6", lambda: model.simulate(T_END, "rk4", dt=1e-6), r.peak_force,
        r.stats.rhs_evaluations, r.stats.steps)
    for variant in ("bdf", "adams"):
        r = model.simulate(T_END, "cvode", variant=variant, rtol=1e-8)
        add(f"modalcpp CVODE {variant} rtol=1e-8",
            lambda v=variant: model.simulate(T_END, "cvode", variant=v, rtol=1e-8),
            r.peak_force, r.stats.rhs_evaluations, r.stats.steps)
    if not args.quick:
        d = ref.simulate(T_END, method="rk4", dt=1e-6, track=ref_track)
        add("numpy RK4 loop dt=1e-6", lambda: ref.simulate(T_END, method="rk4", dt=1e-6, track=ref_track),
            d["peak_force"], d["nfev"])
    for method in ("RK45", "DOP853", "LSODA", "BDF"):
        d = ref.simulate(T_END, method=method, rtol=1e-8, track=ref_track)
        add(f"scipy {method} rtol=1e-8",
            lambda m=method: ref.simulate(T_END, method=m, rtol=1e-8, track=ref_track),
            d["peak_force"], d["nfev"])

    rk4_time, rk4_steps = rows[0][1], rows[0][4]
    print(f"default case: representative wheel, two-layer track, 20 mrad parabolic dip, "
          f"120 km/h, {T_END * 1e3:g} ms; reference peak (CVODE rtol 1e-12) {truth:.3f} N")
    print(f"{'run':<30} {'time (s)':>10} {'peak err':>10} {'rhs evals':>10} {'x modalcpp RK4':>15}")
    for name, t, peak, nfev, _ in rows:
        print(f"{name:<30} {t:>10.4f} {abs(peak / truth - 1):>10.1e} {nfev:>10d} {t / rk4_time:>15.1f}")
    print(f"\nmodalcpp RK4: {rk4_time / rk4_steps * 1e9:.0f} ns per step "
          f"({rk4_steps} steps, {model.state_size} states)")

    # Cheapest run of each side that reaches the peak force to 0.1 %.
    print("\ncheapest run within 0.1 % of the peak force, each side tuned (step or tolerance):")
    sweep = []
    for dt in (1e-6, 2e-6, 5e-6, 1e-5, 2e-5, 4e-5):
        try:
            r = model.simulate(T_END, "rk4", dt=dt)
        except ValueError:
            continue
        sweep.append((f"modalcpp RK4 dt={dt:g}", lambda d=dt: model.simulate(T_END, "rk4", dt=d), r.peak_force))
    for rtol in (1e-4, 1e-5, 1e-6, 1e-8):
        for variant in ("bdf", "adams"):
            r = model.simulate(T_END, "cvode", variant=variant, rtol=rtol)
            sweep.append((f"modalcpp CVODE {variant} rtol={rtol:g}",
                          lambda v=variant, t=rtol: model.simulate(T_END, "cvode", variant=v, rtol=t),
                          r.peak_force))
    for rtol in (1e-3, 1e-4, 1e-5, 1e-6):
        for method in ("RK45", "DOP853", "LSODA", "BDF"):
            d = ref.simulate(T_END, method=method, rtol=rtol, track=ref_track)
            sweep.append((f"scipy {method} rtol={rtol:g}",
                          lambda m=method, t=rtol: ref.simulate(T_END, method=m, rtol=t, track=ref_track),
                          d["peak_force"]))
    best = {}
    for name, fn, peak in sweep:
        if abs(peak / truth - 1) >= 1e-3:
            continue
        side = name.split()[0]
        t = best_time(fn, repeat=3, min_time=0.0)
        if side not in best or t < best[side][1]:
            best[side] = (name, t, abs(peak / truth - 1))
    for side, (name, t, err) in best.items():
        print(f"  {side:<9} {name:<32} {t:.4f} s  (peak error {err:.1e})")
    if "scipy" in best and "modalcpp" in best:
        print(f"  ratio scipy / modalcpp: {best['scipy'][1] / best['modalcpp'][1]:.0f}x")

    # CVODE against CVODE at equal accuracy (peak within 1e-4).
    print("\ncheapest CVODE run within 1e-4 of the peak force:")
    cvode = {}
    for rtol in (1e-3, 3e-4, 1e-4, 3e-5, 1e-5, 3e-6, 1e-6, 1e-7, 1e-8):
        for variant in ("bdf", "adams"):
            r = model.simulate(T_END, "cvode", variant=variant, rtol=rtol)
            if abs(r.peak_force / truth - 1) < 1e-4:
                t = best_time(lambda v=variant, x=rtol: model.simulate(T_END, "cvode", variant=v,
                                                                       rtol=x), repeat=5)
                if "modalcpp" not in cvode or t < cvode["modalcpp"][1]:
                    cvode["modalcpp"] = (f"modalcpp CVODE {variant} rtol={rtol:g}", t,
                                         abs(r.peak_force / truth - 1), r.stats.steps)
    if importlib.util.find_spec("sksundae") is None:
        print("  (scikit-sundae not installed: pip install scikit-sundae for its CVODE)")
    else:
        for rtol in (1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9):
            peak, _ = sundae_peak(rtol, ref_track)
            if abs(peak / truth - 1) < 1e-4:
                t = best_time(lambda x=rtol: sundae_peak(x, ref_track), repeat=3, min_time=0.0)
                cvode["scikit-sundae"] = (f"scikit-sundae CVODE bdf rtol={rtol:g}", t,
                                          abs(peak / truth - 1), None)
                break
    for side, (name, t, err, steps) in cvode.items():
        per_step = f", {t / steps * 1e6:.2f} us per step" if steps else ""
        print(f"  {side:<14} {name:<34} {t * 1e3:8.2f} ms  (peak error {err:.1e}{per_step})")
    if len(cvode) == 2:
        print(f"  ratio scikit-sundae / modalcpp: "
              f"{cvode['scikit-sundae'][1] / cvode['modalcpp'][1]:.0f}x")
    return 0


if __name__ == "__main__":
    sys.exit(main())
