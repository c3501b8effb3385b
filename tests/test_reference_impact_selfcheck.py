"""Self-checks of the independent numpy/scipy reference (reference_impact.py).

Pure numpy/scipy: nothing from modalcpp is imported.  Closed forms used here are written
out again in this file (not taken from the module) so that a wrong formula in the
reference shows up as a disagreement.
"""
import functools
import math
import os
import sys

import numpy as np
import pytest
from scipy.optimize import brentq

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import reference_impact as ri  # noqa: E402

W = 1e5
CH = 9.41e10
R = 0.46
V = 120 / 3.6
TRACK = dict(m_r=39.8, k_p=5.81e8, c_p=7.35e4, m_s=362.0, k_b=1.72e8, c_b=2.33e5)


# ----------------------------------------------------------------------------- cached runs
@functools.lru_cache(maxsize=None)
def default_run(method, **kw):
    return ri.simulate(0.03, method=method, excitation=ri.default_excitation(), **kw)


def run(method, **kw):
    return default_run(method, **kw)


@functools.lru_cache(maxsize=None)
def reference_run():
    """DOP853 at rtol 1e-12: the yardstick for the other integrators."""
    return ri.simulate(0.03, method="DOP853", rtol=1e-12, dt=1e-6, excitation=ri.default_excitation())


@functools.lru_cache(maxsize=None)
def v_trajectory():
    return ri.v_dip_trajectory(0.02, 0.5, 0.6, R)


# ----------------------------------------------------------------------------- closed forms
def rational_track_receptance(w, m_r, k_p, c_p, m_s, k_b, c_b):
    """Rational receptance of the equivalent track, its coefficients expanded by hand from
    the two-mass equations of motion (rail on pad over sleeper on ballast)."""
    s = 1j * w
    a4 = m_r * m_s
    a3 = m_r * (c_p + c_b) + m_s * c_p
    a2 = m_r * (k_p + k_b) + m_s * k_p + c_p * c_b
    a1 = c_p * k_b + c_b * k_p
    a0 = k_p * k_b
    b2, b1, b0 = m_s, c_p + c_b, k_p + k_b
    return (b2 * s ** 2 + b1 * s + b0) / (a4 * s ** 4 + a3 * s ** 3 + a2 * s ** 2 + a1 * s + a0)


def polyline_envelope(x, vertices, R):
    """Exact upper envelope of circles of radius R over a polyline extended flat at both
    ends: max of the offset lines (foot inside the segment) and the vertex arcs."""
    x = np.atleast_1d(np.asarray(x, dtype=float))
    best = np.full(x.shape, -np.inf)
    vx = [v[0] for v in vertices]
    vz = [v[1] for v in vertices]
    segs = [(-np.inf, vz[0], vx[0], vz[0])]
    segs += [(vx[i], vz[i], vx[i + 1], vz[i + 1]) for i in range(len(vx) - 1)]
    segs += [(vx[-1], vz[-1], np.inf, vz[-1])]
    for xa, za, xb, zb in segs:
        s = 0.0 if not np.isfinite(xa) or not np.isfinite(xb) else (zb - za) / (xb - xa)
        alpha = math.atan(s)
        foot = x + R * math.sin(alpha)         # contact point of the circle on that line
        zref, xref = (za, xa) if np.isfinite(xa) else (zb, xb)
        h = zref + s * (x - xref) + R / math.cos(alpha)   # line offset vertically by R/cos
        ok = (foot >= xa) & (foot <= xb)
        best = np.where(ok, np.maximum(best, h), best)
    for xv, zv in vertices:
        u = x - xv
        arc = np.where(np.abs(u) <= R, zv + np.sqrt(np.maximum(R * R - u * u, 0.0)), -np.inf)
        best = np.maximum(best, arc)
    return best


def parabola_offset_h(x, total_angle, L, xj, R):
    """h(x) for the parabolic dip from its offset curve X(xi) = xi - R s/sqrt(1+s^2),
    H(xi) = z(xi) + R/sqrt(1+s^2), solved for xi on each concave piece (brentq)."""
    d = total_angle * L / 4.0

    def z(xi):
        u = abs(xi - xj)
        return -d * (1 - u / L) ** 2 if u <= L else 0.0

    def zp(xi):
        u = xi - xj
        return 2 * d / L * (1 - abs(u) / L) * math.copysign(1.0, u) if abs(u) <= L else 0.0

    def X(xi):
        s = zp(xi)
        return xi - R * s / math.sqrt(1 + s * s)

    def H(xi):
        s = zp(xi)
        return z(xi) + R / math.sqrt(1 + s * s)

    cands = []
    for a, b in ((xj - L, xj - 1e-15), (xj + 1e-15, xj + L)):
        fa, fb = X(a) - x, X(b) - x
        if fa <= 0 <= fb:
            xi = brentq(lambda t: X(t) - x, a, b, xtol=1e-16, rtol=4 * np.finfo(float).eps, maxiter=200)
            cands.append((H(xi), xi))
    if x <= xj - L or x >= xj + L:
        cands.append((R, x))   # flat part directly below (z = 0 <= 0 elsewhere)
    for xv in (xj - L, xj + L):   # (C1 vertices: never better, but valid candidates)
        if abs(x - xv) <= R:
            cands.append((z(xv) + math.sqrt(R * R - (x - xv) ** 2), xv))
    return max(cands)


# ----------------------------------------------------------------------------- data
def test_default_wheel_table():
    om, ph, ze = ri.default_wheel()
    assert om.shape == ph.shape == ze.shape == (13,)
    assert om[0] == 0.0 and ph[0] == pytest.approx(1 / math.sqrt(600.0), rel=1e-15) and ze[0] == 0
    f = [1150, 1560, 1980, 2380, 2700, 3050, 3390, 3700, 4010, 4320, 4640, 4950]
    m = [320, 250, 180, 140, 220, 120, 160, 110, 200, 130, 170, 150]
    np.testing.assert_allclose(om[1:] / (2 * np.pi), f, rtol=1e-14)
    np.testing.assert_allclose(1 / ph[1:] ** 2, m, rtol=1e-13)
    np.testing.assert_array_equal(ze[1:], [1e-2, 1e-3] + [1e-4] * 10)


def test_two_layer_track_matches_rational_receptance_and_statics():
    tr = ri.two_layer_track(**TRACK)
    w = 2 * np.pi * np.geomspace(1, 8000, 200)
    np.testing.assert_allclose(ri.track_receptance(tr, w), rational_track_receptance(w, **TRACK),
                               rtol=1e-11)
    xs = ri.track_static(tr, W)
    assert xs[0] == pytest.approx(W / TRACK["k_b"] + W / TRACK["k_p"], rel=1e-13)
    assert xs[2] == pytest.approx(W / TRACK["k_b"], rel=1e-13)
    assert abs(xs[1]) < 1e-20 and abs(xs[3]) < 1e-20
    # a different parameter set as well (all arguments are honoured)
    other = dict(m_r=30.0, k_p=3.5e8, c_p=4e4, m_s=162.0, k_b=5e7, c_b=8e4)
    np.testing.assert_allclose(ri.track_receptance(ri.two_layer_track(**other), w),
                               rational_track_receptance(w, **other), rtol=1e-11)


def test_lumped_track_receptance():
    m, k, c = 245.0, 1.5e8, 5.51e4
    w = 2 * np.pi * np.geomspace(1, 5000, 50)
    np.testing.assert_allclose(ri.track_receptance(ri.lumped_track(m, k, c), w),
                               1 / (k - m * w ** 2 + 1j * c * w), rtol=1e-12)


def test_linearised_coupled_transfer_matches_receptances():
    """Assembly check (signs, coupling): the linearised state space r -> f_c equals
    -1 / (alpha_W + alpha_R + 1/k_H) with eq. (26) and the rational track receptance."""
    model = ri.assemble(ri.default_wheel(), ri.two_layer_track(**TRACK), W, CH)
    kH = 1.5 * CH ** (2 / 3) * W ** (1 / 3)
    assert kH == pytest.approx(1.44e9, rel=3e-3)          # linearised Hertz stiffness at W
    Alin = model.A + kH * np.outer(model.h, model.cvec)
    n = Alin.shape[0]
    om, ph, ze = ri.default_wheel()
    for fhz in np.geomspace(5, 6000, 60):
        w = 2 * np.pi * fhz
        Hss = kH * model.cvec @ np.linalg.solve(1j * w * np.eye(n) - Alin, -kH * model.h) - kH
        aW = np.sum(ph ** 2 / (om ** 2 - w ** 2 + 2j * ze * om * w))
        aR = rational_track_receptance(w, **TRACK)
        Hcf = -1.0 / (aW + aR + 1.0 / kH)
        assert abs(Hss - Hcf) <= 1e-9 * abs(Hcf), fhz


def test_initial_state_static_values():
    model = ri.assemble()
    s0 = ri.initial_state(model, ri.level_rail(), V, 0.0)
    delta0 = (W / CH) ** (2 / 3)
    assert delta0 == pytest.approx(0.104e-3, rel=5e-3)     # Hertz: (W / c_h)^(2/3) = 0.104 mm
    xr0 = W / TRACK["k_b"] + W / TRACK["k_p"]
    assert s0[0] * (1 / math.sqrt(600)) == pytest.approx(xr0 + delta0, rel=1e-14)
    assert np.all(s0[1:26] == 0.0)
    np.testing.assert_allclose(s0[26:], [xr0, 0, W / TRACK["k_b"], 0], rtol=1e-14, atol=1e-30)


# ----------------------------------------------------------------------------- level rail
def test_level_rail_force_stays_at_static_load():
    res = ri.simulate(0.05, method="rk4", dt=1e-6, excitation=ri.level_rail())
    assert res["time"][-1] == pytest.approx(0.05) and res["time"].size == 50001
    dev = np.max(np.abs(res["force"] / W - 1))
    print(f"\nlevel rail rk4 dt=1e-6, 0.05 s: max |f/W - 1| = {dev:.2e}, wall {res['wall_time']:.2f} s")
    assert dev < 1e-9
    res2 = ri.simulate(0.05, method="DOP853", rtol=1e-10, excitation=ri.level_rail(), dt=1e-5)
    assert np.max(np.abs(res2["force"] / W - 1)) < 1e-9
    # the 1e-9 check is sensitive: a 1e-12 m error in the rail's static deflection breaks it
    model = ri.assemble()
    s0 = ri.initial_state(model, ri.level_rail(), V, 0.0)
    s0[26] += 1e-12
    bad = ri.simulate(0.005, method="DOP853", rtol=1e-10, excitation=ri.level_rail(), dt=1e-5,
                      state0=s0)
    assert np.max(np.abs(bad["force"] / W - 1)) > 1e-9


# ----------------------------------------------------------------------------- envelope
def test_v_dip_trajectory_closed_form():
    exc = v_trajectory()
    ang, L, xj = 0.02, 0.5, 0.6
    d = ang * L / 2
    verts = [(xj - L, 0.0), (xj, -d), (xj + L, 0.0)]
    rng = np.random.default_rng(1)
    x = np.concatenate([rng.uniform(-0.5, 1.7, 3000), xj + np.linspace(-1e-3, 1e-3, 201),
                        np.linspace(xj - L - 0.01, xj - L + 0.01, 101),
                        np.linspace(xj + L - 0.01, xj + L + 0.01, 101)])
    r_cf = R - polyline_envelope(x, verts, R)
    err = np.max(np.abs(exc.r(x) - r_cf))
    err_brute = np.max(np.abs(exc.r_brute(x[:600])[0] - r_cf[:600]))
    print(f"\nV dip: max |r - closed form| interpolant {err:.2e} m, brute force {err_brute:.2e} m")
    assert err < 1e-10
    assert err_brute < 1e-12
    # kink at the bottom, and the flank lines offset vertically by R / cos(alpha) there
    assert exc.kinks == pytest.approx((xj,), abs=1e-12)
    alpha = math.atan(d / L)
    xx = xj + np.linspace(-0.2, 0.2, 41)
    line = -d * (1 - np.abs(xx - xj) / L) + R / math.cos(alpha)
    np.testing.assert_allclose(exc.r(xx), R - line, rtol=0, atol=1e-10)
    sl = exc.slope(np.array([xj - 1e-9, xj + 1e-9]))
    np.testing.assert_allclose(sl, [d / L, -d / L], rtol=1e-9)


@pytest.mark.parametrize("seed", range(6))
def test_v_dip_brute_force_random_geometry(seed):
    """Brute-force envelope (no interpolation) against the polyline closed form for random
    dip angles, lengths and evaluation points (including points beyond the domain)."""
    rng = np.random.default_rng(100 + seed)
    ang = rng.uniform(0.005, 0.06)
    L = rng.uniform(0.1, 1.0)
    xj = rng.uniform(-1.0, 1.0)
    exc = ri.v_dip_trajectory(ang, L, xj, R, dx=0.05)       # coarse grid: brute force only
    d = ang * L / 2
    x = xj + np.concatenate([rng.uniform(-1.5, 1.5, 40) * (L + R),
                             rng.uniform(-1, 1, 10) * R * math.sin(math.atan(d / L)),
                             [0.0, -L, L]])
    r_cf = R - polyline_envelope(x, [(xj - L, 0.0), (xj, -d), (xj + L, 0.0)], R)
    np.testing.assert_allclose(exc.r_brute(x)[0], r_cf, rtol=0, atol=1e-12)
    assert abs(exc.kinks[0] - xj) < 1e-12


def test_parabolic_dip_trajectory_closed_form():
    exc = ri.default_excitation()
    ang, L, xj = 0.02, 0.5, 0.6
    # bottom value (the kink) from the offset curve of the parabola
    h_bot, xi_bot = parabola_offset_h(xj, ang, L, xj, R)
    r_bot = R - h_bot
    print(f"\nparabolic dip: r(bottom) closed form {r_bot:.15e} m, reference {exc.r(np.array([xj]))[0]:.15e}")
    assert abs(exc.r(np.array([xj]))[0] - r_bot) < 1e-11
    assert abs(exc.r_scalar(xj) - r_bot) < 1e-11
    assert exc.kinks == pytest.approx((xj,), abs=1e-12)
    # the whole curve
    rng = np.random.default_rng(2)
    x = np.concatenate([rng.uniform(-0.4, 1.6, 400), xj + np.linspace(-2e-3, 2e-3, 41)])
    cf = np.array([parabola_offset_h(v, ang, L, xj, R) for v in x])
    err = np.max(np.abs(exc.r(x) - (R - cf[:, 0])))
    print(f"parabolic dip: max |r - offset-curve closed form| = {err:.2e} m")
    assert err < 1e-10
    # slopes: dr/dx = -z'(xi*) (envelope theorem), one-sided at the kink
    zp = lambda xi: 2 * (ang * L / 4) / L * (1 - abs(xi - xj) / L) * math.copysign(1, xi - xj) \
        if abs(xi - xj) <= L else 0.0
    np.testing.assert_allclose(exc.slope(x), [-zp(xi) for xi in cf[:, 1]], rtol=0, atol=1e-10)
    jump = exc.slope(np.array([xj + 1e-13]))[0] - exc.slope(np.array([xj - 1e-13]))[0]
    assert jump == pytest.approx(-2 * abs(zp(xi_bot)), rel=1e-9)
    # vertical velocity jump ~ 2 alpha V = 0.67 m/s (the kink's slope change times V), less because
    # the contact points sit a few mm up the flanks
    assert abs(jump) * V == pytest.approx(ang * V, rel=0.02)
    assert abs(jump) * V < ang * V


def test_fast_scalar_r_matches_vectorised():
    for exc in (ri.default_excitation(), v_trajectory()):
        x = np.concatenate([np.random.default_rng(3).uniform(-1, 2, 2000), [0.6, 0.1, 1.1]])
        np.testing.assert_allclose([exc.r_scalar(v) for v in x], exc.r(x), rtol=0, atol=1e-16)
    s = ri.sinusoid(2e-5, 0.07)
    x = np.linspace(0, 1, 50)
    np.testing.assert_allclose([s.r_scalar(v) for v in x], 2e-5 * np.sin(2 * np.pi * x / 0.07))
    np.testing.assert_allclose(s.slope(x), 2e-5 * 2 * np.pi / 0.07 * np.cos(2 * np.pi * x / 0.07))


# ----------------------------------------------------------------------------- integrators
def _rel_hist(a, b, peak):
    return np.max(np.abs(a - b)) / peak


def test_rk4_vs_dop853_default_case():
    r4 = run("rk4", dt=1e-6)
    dp = run("DOP853", rtol=1e-10)
    np.testing.assert_array_equal(r4["time"].size, dp["time"].size)
    np.testing.assert_allclose(r4["time"], dp["time"], rtol=0, atol=1e-15)
    rel = abs(r4["peak_force"] - dp["peak_force"]) / dp["peak_force"]
    hist = _rel_hist(r4["force"], dp["force"], dp["peak_force"])
    print(f"\nrk4(1e-6) vs DOP853(1e-10): peak rel {rel:.2e}, max history diff / peak {hist:.2e}")
    assert rel < 1e-6
    assert hist < 1e-6
    assert r4["peak_time"] == dp["peak_time"]


def test_rk4_is_fourth_order_through_the_kink():
    ref = reference_run()
    errs = []
    for dt in (4e-6, 2e-6):
        r = ri.simulate(0.03, method="rk4", dt=dt, excitation=ri.default_excitation())
        idx = np.rint(r["time"] / 1e-6).astype(int)
        errs.append(_rel_hist(r["force"], ref["force"][idx], ref["peak_force"]))
    ratio = errs[0] / errs[1]
    print(f"\nrk4 errors dt 4e-6, 2e-6: {errs[0]:.2e}, {errs[1]:.2e}, ratio {ratio:.1f}")
    assert 12 < ratio < 20


def test_rk4_kink_off_the_step_grid():
    """A kink inside a step is handled by splitting the step: same accuracy as on-grid
    (an unsplit step there costs about 3x the whole-run error at dt 2e-6)."""
    dt = 2e-6
    exc = ri.parabolic_dip_trajectory(0.02, 0.5, 0.6 + 0.37 * dt * V, R)
    assert 0.3 < (exc.kinks[0] / V / dt) % 1 < 0.45
    ref = ri.simulate(0.03, method="DOP853", rtol=1e-12, dt=dt, excitation=exc)
    r = ri.simulate(0.03, method="rk4", dt=dt, excitation=exc)
    off = _rel_hist(r["force"], ref["force"], ref["peak_force"])
    ref0 = reference_run()
    r0 = ri.simulate(0.03, method="rk4", dt=dt, excitation=ri.default_excitation())
    on = _rel_hist(r0["force"], ref0["force"][::2], ref0["peak_force"])
    print(f"\nrk4 dt 2e-6 error: kink on grid {on:.2e}, kink off grid {off:.2e}")
    assert off < 1.5 * on


@pytest.mark.parametrize("method,rtol,tol", [("BDF", 1e-8, 1e-5), ("LSODA", 1e-8, 1e-5),
                                             ("RK45", 1e-8, 1e-6), ("Radau", 1e-8, 1e-6)])
def test_scipy_methods_vs_dop853(method, rtol, tol):
    dp = run("DOP853", rtol=1e-10)
    other = run(method, rtol=rtol)
    rel = abs(other["peak_force"] - dp["peak_force"]) / dp["peak_force"]
    hist = _rel_hist(other["force"], dp["force"], dp["peak_force"])
    print(f"\n{method}(rtol {rtol:g}) vs DOP853(1e-10): peak rel {rel:.2e}, history {hist:.2e}, "
          f"nfev {other['nfev']}, wall {other['wall_time']:.2f} s")
    assert rel < tol
    assert hist < tol
    assert other["contact_lost"] == dp["contact_lost"]


def test_dop853_tolerance_convergence():
    """DOP853 at 1e-8 and 1e-10 approach the 1e-12 run (the yardstick is itself converged)."""
    ref = reference_run()
    e8 = _rel_hist(run("DOP853", rtol=1e-8)["force"], ref["force"], ref["peak_force"])
    e10 = _rel_hist(run("DOP853", rtol=1e-10)["force"], ref["force"], ref["peak_force"])
    assert e10 < e8 / 10 and e10 < 1e-8


def test_report_default_case():
    r4 = run("rk4", dt=1e-6)
    dp = run("DOP853", rtol=1e-10)
    print("\nDefault case: 20 mrad parabolic dip, L 0.5 m, joint at 0.6 m, 120 km/h, 30 ms")
    print(f"  kink time {dp['kink_times'][0] * 1e3:.6f} ms")
    rows = [("rk4 dt=1e-6", r4), ("DOP853 rtol=1e-10", dp)]
    for name, kw in (("RK45", dict(rtol=1e-8)), ("LSODA", dict(rtol=1e-8)),
                     ("BDF", dict(rtol=1e-8)), ("Radau", dict(rtol=1e-8))):
        rows.append((f"{name} rtol=1e-8", run(name, **kw)))
    for name, res in rows:
        print(f"  {name:18s} peak {res['peak_force']:.4f} N at {res['peak_time'] * 1e3:.3f} ms "
              f"(parabola-refined {res['peak_force_refined']:.4f} N at "
              f"{res['peak_time_refined'] * 1e3:.4f} ms); min {res['min_force']:.1f} N; "
              f"contact lost {res['contact_lost']}; nfev {res['nfev']}; wall {res['wall_time']:.2f} s")
    assert dp["kink_times"][0] == pytest.approx(0.018, rel=1e-12)
    # the maximum comes after the kink, is well above the static load, and no contact loss
    assert 0.018 < dp["peak_time"] < 0.022
    assert dp["peak_force"] > 2 * W
    assert not r4["contact_lost"] and not dp["contact_lost"] and dp["min_force"] > 0.2 * W
    # before the wheel reaches the dip (x < 0.1 m, t < 3 ms) the force is exactly static
    quiet = dp["time"] < 0.1 / V - 1e-5
    assert np.max(np.abs(dp["force"][quiet] / W - 1)) < 1e-9


def test_wheel_follows_the_dip_and_unloads_before_the_kink():
    """Physical direction of the excitation: in the dip (x 0.1..0.6 m, before the kink) the
    wheel goes down with r and the contact force drops below W by about the rigid wheel
    mass times the trajectory's downward acceleration (r'' = V^2 * curvature, quasi-static)."""
    dp = run("DOP853", rtol=1e-10)
    t = dp["time"]
    sel = (t > 0.005) & (t < 0.017)
    exc = ri.default_excitation()
    follow = dp["wheel"] - dp["wheel"][0] - dp["r"]
    assert dp["r"][sel].max() > 2e-3
    assert np.max(np.abs(follow[t < 0.018])) < 0.2e-3
    rtt = np.gradient(exc.slope(V * t), t) * V           # d2r/dt2 along the trajectory
    quasi_static = W - 600.0 * np.mean(rtt[sel])
    assert np.all(dp["force"][sel] < W)
    assert np.mean(dp["force"][sel]) == pytest.approx(quasi_static, rel=0.05)


def test_sinusoid_and_lumped_track_paths():
    """Other excitation/track paths: rk4 and DOP853 agree, the start slope sets the rigid
    velocity (x_w'(0) = V r'(0)), and the static state uses the lumped track's spring."""
    exc = ri.sinusoid(2e-5, 0.05)
    tr = ri.lumped_track(245.0, 1.5e8, 5.51e4)
    kw = dict(excitation=exc, track=tr, start=0.0)
    a = ri.simulate(0.01, method="rk4", dt=1e-6, **kw)
    b = ri.simulate(0.01, method="DOP853", rtol=1e-10, **kw)
    assert _rel_hist(a["force"], b["force"], b["peak_force"]) < 1e-6
    assert a["rail"][0] == pytest.approx(W / 1.5e8, rel=1e-14)
    model = ri.assemble(track=tr)
    s0 = ri.initial_state(model, exc, V, 0.0)
    om, ph, _ = ri.default_wheel()
    assert s0[13] * ph[0] == pytest.approx(V * 2e-5 * 2 * np.pi / 0.05, rel=1e-14)
    assert a["force"].max() > 1.05 * W and a["force"].min() < 0.95 * W
