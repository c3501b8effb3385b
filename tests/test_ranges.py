"""Issue 24, items 1 and 8: physical ranges checked at construction (in C++, the same
words in Python), positions far from the origin, errors that name the argument the user
passed, a short modal track's default start, and the sweep's empty grids and non-numeric
metrics. The ranges are the documentation's numbers written out again here."""

from __future__ import annotations

import inspect
import re
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import modalcpp as mc

W = mc.ModalWheel.representative()


def raises(fn, exc, name):
    """The call raises ``exc`` whose message starts with ``name:``; returns the message."""
    with pytest.raises(exc) as info:
        fn()
    msg = str(info.value)
    assert msg.startswith(name + ":"), msg
    return msg


# ------------------------------------------------------------------ ranges
# (callable of one value, parameter name, lo, hi, the range as the message prints it)
RANGE_CASES = [
    (lambda v: mc.ModalWheel(v, [1000.0], [100.0], 1e-3), "mass", 1.0, 1e5, "[1, 100000] kg"),
    (lambda v: mc.ModalWheel(600.0, [v], [100.0], 1e-3), "frequencies_hz", 1.0, 1e5,
     "[1, 100000] Hz"),
    (lambda v: mc.ModalWheel(600.0, [1e3], [v], 1e-3), "modal_masses", 1e-2, 1e12,
     "[0.01, 1e+12] kg"),
    (lambda v: mc.ModalWheel(600.0, [1e3], [100.0], v), "damping", 0.0, 1.0, "[0, 1]"),
    (lambda v: mc.HertzContact(v), "c_h", 1e8, 1e13, "[1e+08, 1e+13] N/m^1.5"),
    (lambda v: mc.LumpedTrack(v, 1.5e8, 5e4), "mass", 1.0, 1e5, "[1, 100000] kg"),
    (lambda v: mc.LumpedTrack(245.0, v, 5e4), "stiffness", 1e5, 1e12, "[100000, 1e+12] N/m"),
    (lambda v: mc.LumpedTrack(245.0, 1.5e8, v), "damping", 0.0, 1e8, "[0, 1e+08] N s/m"),
    (lambda v: mc.TwoLayerTrack(40, 5e8, 7e4, v, 1.7e8, 2e5), "sleeper_mass", 1.0, 1e5,
     "[1, 100000] kg"),
    (lambda v: mc.DippedJoint(v, 0.5, 1.0), "total_angle", 0.0, 0.1, "[0, 0.1] rad"),
    (lambda v: mc.DippedJoint(0.02, v, 1.0), "half_length", 0.01, 10.0, "[0.01, 10] m"),
    (lambda v: mc.DippedJoint(0.02, 0.5, v), "position", -1e6, 1e6, "[-1e+06, 1e+06] m"),
    (lambda v: mc.DippedJoint(0.02, 0.5, 1.0, wheel_radius=v), "wheel_radius", 0.05, 2.0,
     "[0.05, 2] m"),
    (lambda v: mc.StepJoint(v, 1.0), "height", -0.03, 0.03, "[-0.03, 0.03] m"),
    (lambda v: mc.StepJoint(1e-3, v), "position", -1e6, 1e6, "[-1e+06, 1e+06] m"),
    (lambda v: mc.GapJoint(v, 1.0), "width", 1e-4, 0.46, "[0.0001, 0.46] m"),
    (lambda v: mc.WheelFlat(v, 1.0), "length", 1e-4, 0.46, "[0.0001, 0.46] m"),
    (lambda v: mc.WheelFlat(0.05, v, rounded=True), "position", -1e6, 1e6,
     "[-1e+06, 1e+06] m"),
    (lambda v: mc.Excitation.harmonic(v, 0.1), "amplitude", -0.1, 0.1, "[-0.1, 0.1] m"),
    (lambda v: mc.Excitation.harmonic(1e-5, v), "wavelength", 1e-12, 1e4, "[1e-12, 10000] m"),
    (lambda v: mc.Excitation.harmonic(1e-5, 0.1, v), "phase", -1e3, 1e3, "[-1000, 1000] rad"),
    (lambda v: mc.Excitation.from_rail_profile([0.0, 0.5, 1.0], [0.0, v, 0.0]), "z", -1.0, 1.0,
     "[-1, 1] m"),
    (lambda v: mc.Excitation.from_trajectory([0.0, 0.5, 1.0], [0.0, v, 0.0]), "r", -10.0, 10.0,
     "[-10, 10] m"),
    (lambda v: mc.Excitation.from_trajectory([0.0, 1.0, v], [0.0, 1e-4, 0.0]), "x", 2.0, 1e6,
     "[-1e+06, 1e+06] m"),
    (lambda v: mc.ImpactModel(load=v), "load", 1.0, 1e6, "[1, 1e+06] N"),
    (lambda v: mc.ImpactModel(speed=v), "speed", 5e-324, 200.0, "(0, 200] m/s"),
    (lambda v: mc.ImpactModel(start=v), "start", -1e6, 1e6, "[-1e+06, 1e+06] m"),
]


@pytest.mark.parametrize("make, name, lo, hi, text", RANGE_CASES,
                         ids=[f"{c[1]}-{i}" for i, c in enumerate(RANGE_CASES)])
def test_each_range_accepts_its_bounds_and_refuses_beyond(make, name, lo, hi, text):
    make(lo)
    make(hi)
    for bad in (hi + abs(hi) * 1e-6 + 1e-12, lo - abs(lo) * 1e-6 - 1e-12):
        if name == "x" and bad < hi:  # the trajectory's x must also increase: skip
            continue
        msg = raises(lambda: make(bad), ValueError, name)
        assert text in msg, msg
        assert "got" in msg, msg
    for bad in (np.nan, np.inf):
        raises(lambda: make(bad), ValueError, name)


def test_the_issues_accepted_nonsense_is_refused():
    raises(lambda: mc.ImpactModel(speed=1e6), ValueError, "speed")
    raises(lambda: mc.WheelFlat(0.92, 1.0), ValueError, "length")  # the chord = the diameter
    raises(lambda: mc.DippedJoint(3.0, 0.5, 1.0), ValueError, "total_angle")  # 3 rad
    raises(lambda: mc.Excitation.from_rail_profile([0.0, 0.5, 1.0], [0.0, 1000.0, 0.0]),
           ValueError, "z")  # a 1000 m spike
    # The CVODE-spin reproducer's 1e-300 kg wheel is refused before any run.
    raises(lambda: mc.ModalWheel(1e-300, [263.59334876990408], [704.86664674433121], 1e-6),
           ValueError, "mass")


def test_modal_wheel_from_modes_ranges():
    phi0 = 1 / np.sqrt(600.0)
    mc.ModalWheel.from_modes([0.0, 2 * np.pi], [phi0, 10.0], [0.0, 1.0])
    msg = raises(lambda: mc.ModalWheel.from_modes([0.0, 1e-3], [phi0, 0.1], 0.0),
                 ValueError, "omega")
    assert "set rigid-body modes to exactly 0" in msg
    raises(lambda: mc.ModalWheel.from_modes([0.0, 1e4], [phi0, 11.0], 0.0), ValueError,
           "contact_shapes")
    msg = raises(lambda: mc.ModalWheel.from_modes([0.0], [2.0], 0.0), ValueError,
                 "contact_shapes")
    assert "0.25 kg" in msg  # the rigid-body mass 1 / phi^2 it gives


def test_two_layer_fit_of_a_non_track_names_the_receptance():
    f = np.geomspace(20, 2000, 30)
    h = mc.TwoLayerTrack.uic60_medium().receptance(f)
    mc.TwoLayerTrack.fit(f, h)
    # A receptance 1e12 times too large (mm/N typed as m/N, and more): no track fits it
    # inside the ranges.
    raises(lambda: mc.TwoLayerTrack.fit(f, h * 1e12), ValueError, "receptance")


def test_equivalent_track_must_be_stable():
    mc.EquivalentTrack([1.5e8, 5.51e4, 245.0], [1.0])
    msg = raises(lambda: mc.EquivalentTrack([1.5e8, -5.51e4, 245.0], [1.0]), ValueError, "a")
    assert "unstable" in msg


def test_equivalent_track_with_a_subnormal_coefficient_does_not_hang():
    """Found by the fuzz suite: a = [-5e-324, 1, 0.0148] gave an infinite entry in the
    companion form and the balancing loop never ended. Run in a process of its own with a
    timeout, so that a regression fails instead of hanging pytest."""
    code = """
        import modalcpp as mc
        for a in ([-5e-324, 1.0, 0.014848359748869945], [5e-324, 1.0, 0.0148],
                  [0.0525, 3.49e6, 1.7e5, -1.7976931348623157e308]):
            try:
                mc.EquivalentTrack(a, [1.0])
            except ValueError as e:
                assert str(e).startswith("a:"), e
            else:
                raise SystemExit(f"accepted {a}")
        print("ok")
    """
    out = _run_isolated(code)
    assert out.returncode == 0 and out.stdout.strip() == "ok", (out.returncode, out.stderr)


def test_rail_and_support_ranges():
    r = mc.RailProperties.uic60()
    r.density = 1e6
    raises(lambda: mc.DiscreteSupportTrack(rail=r, bays=8), ValueError, "rail.density")
    s = mc.SupportProperties.medium_pads()
    s.sleeper_mass = 1e-300
    raises(lambda: mc.DiscreteSupportTrack(support=s, bays=8), ValueError,
           "support.sleeper_mass")


def test_defaults_lie_inside_the_ranges():
    mc.ImpactModel()
    mc.ImpactModel(excitation=mc.DippedJoint(0.02, 0.5, 0.6))
    for case in ("dipped", "step", "gap", "flat", "none"):
        mc.ImpactCase(joint=case).model()
    mc.ImpactCase(track="lumped").model()
    mc.DiscreteSupportTrack(bays=8, elements_per_bay=2)
    mc.HertzContact()
    mc.WheelFlat(0.05, 1.0, rounded=True, repeat=True)


# ------------------------------------------------------------------ far from the origin
def _run_isolated(code: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-c", textwrap.dedent(code)], capture_output=True,
                          text=True, timeout=120)


def test_the_segfaulting_positions_raise_instead():
    """The issue's segfaults (rc 139), each in its own process so a regression cannot take
    pytest down."""
    code = """
        import modalcpp as mc
        for make in (lambda: mc.StepJoint(1e-3, 1e16), lambda: mc.DippedJoint(0.02, 0.5, 1e16),
                     lambda: mc.GapJoint(0.02, 1e16),
                     lambda: mc.WheelFlat(0.05, 1e16, rounded=True),
                     lambda: mc.DippedJoint(0.02, 0.5, 0.6) + mc.StepJoint(1e-3, 1e16)):
            try:
                make()
            except ValueError as e:
                assert str(e).startswith("position:"), e
            else:
                raise SystemExit("accepted")
        print("ok")
    """
    out = _run_isolated(code)
    assert out.returncode == 0 and out.stdout.strip() == "ok", (out.returncode, out.stderr)


@pytest.mark.parametrize("make", [
    lambda p: mc.DippedJoint(0.02, 0.5, p),
    lambda p: mc.DippedJoint(0.03, 0.3, p, shape="straight"),
    lambda p: mc.StepJoint(2e-3, p),
    lambda p: mc.StepJoint(-2e-3, p),
    lambda p: mc.GapJoint(0.03, p),
    lambda p: mc.WheelFlat(0.05, p),
    lambda p: mc.WheelFlat(0.05, p, rounded=True),
    lambda p: mc.WheelFlat(0.05, p, repeat=True),
    lambda p: mc.DippedJoint(0.02, 0.5, p) + mc.WheelFlat(0.03, p, rounded=True),
], ids=["dip", "V", "step-up", "step-down", "gap", "flat", "rounded", "repeat", "sum"])
def test_shape_at_the_largest_allowed_position_equals_the_shape_at_zero(make):
    # Offsets that are multiples of 2^-20 m: p + u is exact for |p| <= 1e6 (spacing 2^-33
    # m), so both evaluations see the same u. Tolerance 1e-15 m in r (the same arithmetic
    # in the feature's own coordinates), 1e-10 m for the breakpoints (p + b rounds to the
    # spacing of doubles at 1e6 m).
    u = np.arange(-2**20, 2**20 + 1, 997) * 2.0**-20
    for p in (1e6, -1e6):
        at0, far = make(0.0), make(p)
        r0, rp = at0.r(u), far.r(p + u)
        assert np.max(np.abs(rp - r0)) <= 1e-15, (p, np.max(np.abs(rp - r0)))
        assert np.max(np.abs(far.slope(p + u) - at0.slope(u))) <= 1e-12
        # As sets within 1e-10 m (two breakpoints 1e-15 m apart at 0 are one at 1e6 m).
        bp, b0 = far.breakpoints - p, at0.breakpoints
        assert bp.size and b0.size
        assert np.max(np.min(np.abs(bp[:, None] - b0[None, :]), axis=1)) <= 1e-10
        assert np.max(np.min(np.abs(b0[:, None] - bp[None, :]), axis=1)) <= 1e-10
        assert np.max(np.abs(r0)) > 1e-6  # the feature is inside the window


def test_the_dip_keeps_its_peak_far_away():
    # The issue: 0.002477 at 1e8 m, 0.0 at 5e15 m (and 1e8 is now refused).
    peak0 = mc.DippedJoint(0.02, 0.5, 0.0).r(0.0)
    for p in (1e3, 1e5, 1e6):
        assert mc.DippedJoint(0.02, 0.5, p).r(p) == pytest.approx(peak0, abs=1e-15)
    raises(lambda: mc.DippedJoint(0.02, 0.5, 1e8), ValueError, "position")


def test_a_huge_wheel_radius_is_refused_not_minus_infinity():
    raises(lambda: mc.StepJoint(1e-3, 0.1, 1e300), ValueError, "wheel_radius")


# ------------------------------------------------------------------ names
def test_errors_name_the_argument_the_user_passed():
    raises(lambda: mc.ModalWheel.from_modes(W.omega, W.contact_shapes, W.damping,
                                            residual_flexibility=-1e-9),
           ValueError, "residual_flexibility")
    raises(lambda: mc.ModalWheel.from_modes(W.omega, W.contact_shapes, W.damping,
                                            residual_flexibility=1e-10,
                                            load_residual_flexibility=1.0),
           ValueError, "load_residual_flexibility")
    m = mc.ImpactModel()
    msg = raises(lambda: m.simulate(1e-4, initial_condition=np.zeros(3)), ValueError,
                 "initial_condition")
    assert str(m.state_size) in msg
    raises(lambda: m.simulate(1e-4, "cvode", initial_condition=np.full(m.state_size, np.nan)),
           ValueError, "initial_condition")
    raises(lambda: mc.ModalWheel(5e-324, [1000.0], [100.0], 1e-3), ValueError, "mass")
    raises(lambda: mc.TwoLayerTrack(40, 5e8, 7e4, 1e-300, 1.7e8, 2e5), ValueError,
           "sleeper_mass")
    # A two-element load on a two-layer track: the track (and the load) are named, not
    # offsets.
    msg = raises(lambda: mc.ImpactModel(track=mc.TwoLayerTrack.uic60_medium(),
                                        load=[1e5, 1e5]), TypeError, "track")
    assert "load has 2 entries" in msg
    raises(lambda: mc.ImpactModel(load=[1e5, 1e5]), ValueError, "load")
    # A ragged list and a zero-stride view.
    msg = raises(lambda: mc.solve_modes([[1.0, 0.0], [0.0]], np.eye(2)), ValueError, "M")
    assert "ragged" in msg
    M = np.broadcast_to(np.eye(3)[0], (3, 3))  # strides (0, 8): rows alias each other
    raises(lambda: mc.solve_modes(M, np.eye(3)), ValueError, "M")  # not symmetric: named
    modes = mc.solve_modes(np.broadcast_to(2.0, (1, 1)), np.broadcast_to(8.0, (1, 1)))
    assert modes.omega[0] == pytest.approx(2.0)
    f = np.broadcast_to(1000.0, (2,))
    assert mc.ModalWheel(600.0, f, [100.0, 200.0], 1e-3).mode_count == 3
    rev = np.array([3.0, 2.0, 1.0])[::-1]
    assert np.array_equal(mc.Excitation.from_trajectory(rev, [0.0, 1e-4, 0.0]).r(rev),
                          [0.0, 1e-4, 0.0])


# ------------------------------------------------------------------ the short modal track
def test_a_short_modal_track_runs_its_own_default_start():
    mt = mc.DiscreteSupportTrack(bays=10, elements_per_bay=6).modal_track(2000.0)
    assert mt.excitation_origin == pytest.approx(2.1)  # bay 3: beyond the 1.8 m margin
    m = mc.ImpactModel(track=mt, excitation=mc.DippedJoint(0.02, 0.2, 0.3), speed=30.0)
    res = m.simulate(0.02, dt=2e-6)
    assert res.peak_force > 1e5
    too_short = mc.DiscreteSupportTrack(bays=6, elements_per_bay=6).modal_track(2000.0)
    msg = raises(lambda: mc.ImpactModel(track=too_short, speed=30.0), ValueError, "track")
    assert "7 bays" in msg


# ------------------------------------------------------------------ sweep inputs
def test_sweep_refuses_non_numeric_metrics():
    case = mc.ImpactCase(joint="step", position_mm=10.0)
    for value in ("1.5", True, None, np.array([1.0, 2.0])):
        df = mc.sweep(case, {"load": [1e5]}, t_end=2e-4, progress=False, dt=2e-6,
                      metrics={"extra": lambda r, v=value: v})
        assert df["status"][0] == "failed"
        assert df["error"][0].startswith("TypeError: metrics: 'extra' returned"), df["error"][0]
    df = mc.sweep(case, {"load": [1e5]}, t_end=2e-4, progress=False, dt=2e-6,
                  metrics={"extra": lambda r: np.float32(1.5)})
    assert df["status"][0] == "ok" and df["extra"][0] == 1.5


# ------------------------------------------------------------------ documentation
DOCUMENTED = {
    mc.ModalWheel: ["[1, 1e5] kg", "[1, 1e5] Hz", "[1e-2, 1e12] kg", "[0, 1]"],
    mc.ModalWheel.from_modes: ["[2 pi, 2 pi 1e5] rad/s", "<= 10 m/sqrt(kg)", "[0, 1e-6] m/N"],
    mc.HertzContact: ["[1e8, 1e13]"],
    mc.LumpedTrack: ["[1, 1e5] kg", "[1e5, 1e12] N/m", "[0, 1e8]"],
    mc.TwoLayerTrack: ["[1, 1e5] kg", "[1e5, 1e12] N/m", "[0, 1e8] N s/m"],
    mc.EquivalentTrack: ["stable"],
    mc.ModalTrack: ["[2 pi 0.1, 2 pi 1e5] rad/s", "[1e-4, 10] m"],
    mc.DiscreteSupportTrack: ["[1e9, 1e12] Pa", "[500, 2e4] kg/m^3", "[0.1, 5] m"],
    mc.DippedJoint: ["[0, 0.1] rad", "[0.01, 10] m", "1e6 m", "[0.05, 2] m"],
    mc.StepJoint: ["0.03 m", "1e6 m"],
    mc.GapJoint: ["[1e-4, wheel_radius] m"],
    mc.WheelFlat: ["[1e-4, wheel_radius] m"],
    mc.Excitation.harmonic: ["0.1 m", "[1e-12, 1e4] m", "1e3 rad"],
    mc.Excitation.from_rail_profile: ["1e6 m", "<= 1 m"],
    mc.Excitation.from_trajectory: ["1e6 m", "<= 10 m", "[0, pi] rad"],
    mc.ImpactModel: ["[1, 1e6] N", "(0, 200] m/s", "1e6 m"],
    mc.acoustics.hertz_patch: ["[0.05, 2] m", "[0.01, 100] m", "[1, 1e6] N",
                               "[1e9, 1e12] Pa"],
    mc.acoustics.cylinder_radiation_efficiency: ["(0, 1e6]", "[0, 60]"],
    mc.acoustics.rail_radiation_ratio: ["(0, 1e6] Hz", "[1e-3, 10] m", "[0.1, 10] kg/m^3",
                                        "[100, 2000] m/s"],
}


@pytest.mark.parametrize("obj", list(DOCUMENTED), ids=lambda o: o.__qualname__)
def test_docstrings_state_the_ranges(obj):
    doc = re.sub(r"\s+", " ", inspect.getdoc(obj) or "")
    for text in DOCUMENTED[obj]:
        assert text in doc, f"{obj.__qualname__}: {text!r} not in its docstring"
