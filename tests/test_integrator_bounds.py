"""Issue 24, reproducer 2: a CVODE run that spun forever in the root search (a wheel whose
scales overflow made the default absolute tolerances infinite; the unchecked states left
double precision and CVODE's root search never ends on a NaN) now ends with a clear
error, or a correct result, within a timeout; and the same bounds hold whatever the input
(max_num_steps, Ctrl-C). Each run is in its own process, so a hang fails the test instead
of the test session."""

import subprocess
import sys
import textwrap

import numpy as np
import pytest

import modalcpp as mc

REPRODUCER = textwrap.dedent("""
    import modalcpp as mc
    try:
        w = mc.ModalWheel(1e-300, [263.59334876990408], [704.86664674433121], 1e-6)
        tr = mc.TwoLayerTrack(28.072835944094539, 97062940.956119493, 71158.547743728879,
                              387.13058198006365, 1e7, 654919.40362355555)
        m = mc.ImpactModel(w, tr, mc.HertzContact(830897839019.51855),
              mc.DippedJoint(0.0097904220017524454, 1.0, 0.034899093439245951,
                             wheel_radius=0.3),
              load=121669.92008990519, speed=63.322242179891774)
    except ValueError as e:  # the wheel mass refused at construction (a range check)
        print("construction:", e)
        raise SystemExit(0)
    for kw in ({}, {"max_num_steps": 20000}, {"output_dt": 1e-6}):
        try:
            r = m.simulate(6.103515625e-05, "cvode", rtol=0.00059213427469410657, **kw)
        except (ValueError, mc.SolverError) as e:
            print("simulate:", type(e).__name__, e)
        else:
            import numpy as np
            assert np.all(np.isfinite(r.contact_force)), "a non-finite result"
            print("result:", r)
""")


def _run(code: str, timeout: float = 60.0) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=timeout)


def test_reproducer_2_ends_with_a_clear_error_in_time():
    proc = _run(REPRODUCER)
    assert proc.returncode == 0, proc.stderr
    lines = proc.stdout.strip().splitlines()
    assert lines, proc.stderr
    if lines[0].startswith("construction:"):
        return
    assert len(lines) == 3
    for line in lines:
        # The default tolerances of this model are not finite: refused, naming atol and
        # what to do.
        assert line.startswith("simulate: ValueError atol: the default absolute tolerance"), line
        assert "pass atol" in line


def test_useless_tolerances_on_a_sane_model_give_an_error_or_a_finite_result_in_time():
    """atol 1e300 (finite, positive: accepted) switches CVODE's error control off; the run
    must still end: a result or a SolverError."""
    code = textwrap.dedent("""
        import numpy as np, modalcpp as mc
        m = mc.ImpactModel(excitation=mc.DippedJoint(0.02, 0.5, 0.1))
        for method_kw in ({"variant": "bdf"}, {"variant": "adams"}):
            try:
                r = m.simulate(0.01, "cvode", atol=1e300, max_num_steps=5000, **method_kw)
            except mc.SolverError as e:
                print("error", e.flag)
            else:
                print("finite", bool(np.all(np.isfinite(r.contact_force))))
    """)
    proc = _run(code)
    assert proc.returncode == 0, proc.stderr
    for line in proc.stdout.split("\n"):
        if line:
            assert line.startswith("error ") or line == "finite True", line


def test_ctrl_c_stops_a_cvode_run_of_several_wheels():
    """SIGINT reaches a multi-wheel CVODE run (its loop polls the interrupt as one
    wheel's does) and raises KeyboardInterrupt within the interrupt period."""
    code = textwrap.dedent("""
        import os, signal, threading, time
        import modalcpp as mc
        track = mc.DiscreteSupportTrack(bays=30, elements_per_bay=8).modal_track(2000.0)
        w = mc.ModalWheel.representative()
        m = mc.ImpactModel([w, w], track, excitation=mc.DippedJoint(0.02, 0.5, 0.6),
                           load=[1e5, 1e5], offsets=[0.0, -2.5])
        threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT)).start()
        t0 = time.perf_counter()
        try:
            m.simulate(0.3, "cvode", rtol=1e-12, linear_solver="sundials_dense")
        except KeyboardInterrupt:
            print("interrupted after", time.perf_counter() - t0)
        else:
            print("finished after", time.perf_counter() - t0)
    """)
    proc = _run(code)
    assert proc.returncode == 0, proc.stderr
    out = proc.stdout.split()
    assert out[0] == "interrupted", proc.stdout
    assert float(out[-1]) < 5.0


def test_max_num_steps_bounds_a_run_of_several_wheels():
    track = mc.DiscreteSupportTrack(bays=30, elements_per_bay=8).modal_track(2000.0)
    w = mc.ModalWheel.representative()
    m = mc.ImpactModel([w, w], track, excitation=mc.DippedJoint(0.02, 0.5, 0.6),
                       load=[1e5, 1e5], offsets=[0.0, -2.5])
    with pytest.raises(mc.SolverError, match="CV_TOO_MUCH_WORK") as e:
        m.simulate(0.012, "cvode", max_num_steps=20, output_dt=1e-3)
    assert e.value.flag == "CV_TOO_MUCH_WORK" and "max_num_steps" in str(e.value)
    res = m.simulate(0.012, "cvode", max_num_steps=20000, output_dt=1e-3)
    assert np.all(np.isfinite(res.contact_force))


def _bisection(u: float, a: float) -> float:
    """The root s >= 0 of s^2 (1 + a s) = u by bisection (an independent solver)."""
    lo, hi = 0.0, np.sqrt(u)
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if mid * mid * (1.0 + a * mid) > u:
            hi = mid
        else:
            lo = mid
    return 0.5 * (lo + hi)


def test_the_series_contact_solve_is_bounded_for_extreme_inputs():
    """HertzContact.series_force (safeguarded Newton, at most 100 iterations) returns the
    root of delta + c c_h delta^1.5 = u, checked against bisection, for free compressions
    and flexibilities across many decades, and ends on non-finite input too."""
    ch = 9.41e10
    c = mc.HertzContact(ch)
    for u in (1e-30, 1e-12, 1e-6, 1e-3, 1.0, 1e3):
        for flex in (1e-20, 1e-13, 1e-9, 1e-5, 1.0, 1e10):
            f, delta = c.series_force(u, flex)
            assert np.isfinite(f) and f >= 0 and delta >= 0, (u, flex)
            s = _bisection(u, flex * ch)
            assert np.sqrt(delta) == pytest.approx(s, rel=1e-12), (u, flex)
            assert f == pytest.approx(ch * delta ** 1.5, rel=1e-13)
    for u in (np.inf, np.nan):
        f, _ = c.series_force(u, 1e-9)  # ends (bounded), whatever it returns
    assert c.series_force(-1e-3, 1e-9) == (0.0, -1e-3)
