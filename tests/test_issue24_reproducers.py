"""Issue 24's reproducers of items 1 and 8, one test each, written as the issue states
them: each gives a clear error (ValueError / TypeError whose message starts with the name
of the argument the caller passed) or a correct result. The reproducers that crashed the
process (rc 139) run in a process of their own, so that a regression fails the test
instead of taking pytest down.

(Item 2, the CVODE spin, is tests/test_integrator_bounds.py; items 3-7, the store and
pickling, are tests/test_store_*.py, tests/test_fuzz_store.py and tests/test_pickle*.py.)"""

from __future__ import annotations

import subprocess
import sys
import textwrap

import numpy as np
import pytest

import modalcpp as mc


def raises(fn, exc, name):
    """``fn()`` raises ``exc`` whose message starts with ``name:``; returns the message."""
    with pytest.raises(exc) as info:
        fn()
    msg = str(info.value)
    assert msg.startswith(name + ":"), msg
    return msg


def isolated(code: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-c", textwrap.dedent(code)], capture_output=True,
                          text=True, timeout=120)


# ------------------------------------------------------------------ item 1: segfaults
@pytest.mark.parametrize("expr", [
    "mc.StepJoint(1e-3, 1e16)",
    "mc.DippedJoint(0.02, 0.5, 1e16)",
    "mc.GapJoint(0.02, 1e16)",
    "mc.WheelFlat(0.05, 1e16, rounded=True)",
    "mc.DippedJoint(0.02, 0.5, 0.6) + mc.StepJoint(1e-3, 1e16)",
    "mc.WheelFlat(0.05, 0.3) + mc.GapJoint(0.02, 1e16)",
])
def test_item1_the_segfaulting_constructors_name_position(expr):
    """Before: the process died (rc 139). After: ValueError naming ``position`` and its
    range."""
    out = isolated(f"""
        import modalcpp as mc
        try:
            {expr}
        except ValueError as e:
            print(e)
        else:
            print("accepted")
    """)
    assert out.returncode == 0, (out.returncode, out.stderr[-2000:])
    assert out.stdout.startswith("position:"), out.stdout
    assert "[-1e+06, 1e+06] m" in out.stdout, out.stdout


def test_item1_the_dip_keeps_its_peak_wherever_it_is_allowed():
    """Before: DippedJoint(0.02, 0.5, p).r(p) was 0.002477 at p = 1e8, 0.001914 at 1e15,
    0.000625 at 3e15, 0.0 at 5e15 (the shape lost). After: the peak at p equals the peak
    at 0 within 1e-15 m up to |p| = 1e6 m (the truth: the same joint built at 0, where
    double precision loses nothing), and beyond that the position is refused."""
    peak0 = mc.DippedJoint(0.02, 0.5, 0.0).r(0.0)
    assert peak0 > 1e-3
    for p in (1.0, 1e3, 1e5, 1e6, -1e6):
        assert mc.DippedJoint(0.02, 0.5, p).r(p) == pytest.approx(peak0, rel=0, abs=1e-15)
    for p in (1e8, 1e15, 3e15, 5e15):
        raises(lambda p=p: mc.DippedJoint(0.02, 0.5, p), ValueError, "position")


def test_item1_a_huge_wheel_radius_is_refused_not_minus_infinity():
    """Before: StepJoint(1e-3, 0.1, 1e300).r(0) returned -inf. After: ValueError naming
    wheel_radius and its range [0.05, 2] m."""
    msg = raises(lambda: mc.StepJoint(1e-3, 0.1, 1e300), ValueError, "wheel_radius")
    assert "[0.05, 2] m" in msg
    # Inside the range: a finite value, 0 before the step (the wheel has not reached it).
    assert mc.StepJoint(1e-3, 0.1, 2.0).r(0.0) == 0.0


# ------------------------------------------------------------------ item 8: accepted nonsense
def test_item8_split_at_breakpoints_must_be_a_bool():
    """Before: simulate(split_at_breakpoints='no') ran as True. After: TypeError."""
    m = mc.ImpactModel()
    raises(lambda: m.simulate(1e-4, split_at_breakpoints="no"), TypeError,
           "split_at_breakpoints")


def test_item8_a_speed_of_1e6_is_refused():
    """Before: speed=1e6 m/s returned a result. After: ValueError naming speed, (0, 200]."""
    msg = raises(lambda: mc.ImpactModel(speed=1e6), ValueError, "speed")
    assert "(0, 200] m/s" in msg


def test_item8_a_flat_as_long_as_the_diameter_is_refused():
    """Before: WheelFlat(0.92) on a 0.46 m wheel gave r = 0.46 (the chord is the
    diameter). After: ValueError naming length, at most the wheel radius."""
    msg = raises(lambda: mc.WheelFlat(0.92, 1.0, wheel_radius=0.46), ValueError, "length")
    assert "0.46" in msg
    # At the bound: the drop is R (1 - cos 30 deg) (the chord l = R subtends 60 deg).
    R = 0.46
    flat = mc.WheelFlat(R, 0.0, wheel_radius=R)
    assert np.max(flat.r(np.linspace(-R, R, 20001))) == pytest.approx(
        R * (1 - np.cos(np.pi / 6)), rel=1e-6)


def test_item8_a_dip_of_3_rad_is_refused_at_construction():
    """Before: DippedJoint(3.0, ...) was accepted and only the run failed. After:
    ValueError naming total_angle, [0, 0.1] rad."""
    msg = raises(lambda: mc.DippedJoint(3.0, 0.5, 1.0), ValueError, "total_angle")
    assert "[0, 0.1] rad" in msg


def test_item8_a_rail_profile_with_a_1000_m_spike_is_refused():
    """Before: accepted. After: ValueError naming z (the heights), [-1, 1] m."""
    x = np.linspace(0.0, 1.0, 11)
    z = np.zeros(11)
    z[5] = 1000.0
    msg = raises(lambda: mc.Excitation.from_rail_profile(x, z), ValueError, "z")
    assert "[-1, 1] m" in msg


def test_item8_an_empty_sweep_grid_is_refused():
    """Before: grid {} ran one default case. After: ValueError naming grid ([{}] is the
    explicit spelling of one default case)."""
    case = mc.ImpactCase(joint="step", position_mm=10.0)
    raises(lambda: mc.sweep(case, {}, t_end=2e-4, progress=False, dt=2e-6), ValueError,
           "grid")


@pytest.mark.parametrize("value", ["1.5", True])
def test_item8_a_metric_returning_a_string_or_a_bool_fails_its_case(value):
    """Before: '1.5' or True became 1.5 or 1.0. After: the case fails with a TypeError
    naming metrics, the other metrics' columns NaN."""
    case = mc.ImpactCase(joint="step", position_mm=10.0)
    df = mc.sweep(case, {"load": [1e5]}, t_end=2e-4, progress=False, dt=2e-6,
                  metrics={"extra": lambda r, v=value: v})
    assert df["status"][0] == "failed"
    assert df["error"][0].startswith("TypeError: metrics: 'extra' returned"), df["error"][0]


# ------------------------------------------------------------------ item 8: wrong names
W = mc.ModalWheel.representative()


def test_item8_from_modes_negative_residual_names_residual_flexibility():
    """Before: ``contact: ...``. After: ``residual_flexibility: ...``."""
    raises(lambda: mc.ModalWheel.from_modes(W.omega, W.contact_shapes, W.damping,
                                            residual_flexibility=-1e-9),
           ValueError, "residual_flexibility")


def test_item8_a_bad_initial_condition_names_initial_condition():
    """Before: ``initial_state: ...``. After: ``initial_condition: ...`` (both methods)."""
    m = mc.ImpactModel()
    for method in ("rk4", "cvode"):
        msg = raises(lambda: m.simulate(1e-4, method, initial_condition=np.zeros(3)),
                     ValueError, "initial_condition")
        assert str(m.state_size) in msg


def test_item8_a_wheel_mass_of_5e_324_names_mass():
    """Before: ``J: contains NaN``. After: ``mass: ...`` with the range [1, 1e5] kg."""
    msg = raises(lambda: mc.ModalWheel(5e-324, [1000.0], [100.0], 1e-3), ValueError, "mass")
    assert "[1, 100000] kg" in msg


def test_item8_a_sleeper_mass_of_1e_300_names_sleeper_mass():
    """Before: ``track.A: ...`` (from ImpactModel). After: the track's own constructor
    names sleeper_mass."""
    raises(lambda: mc.TwoLayerTrack(28.0, 9.7e7, 7.1e4, 1e-300, 1e7, 6.5e5), ValueError,
           "sleeper_mass")


def test_item8_two_loads_on_a_two_layer_track_name_the_track():
    """Before: asked for offsets. After: TypeError naming track (and saying load has two
    entries); without a track, ValueError naming load."""
    msg = raises(lambda: mc.ImpactModel(track=mc.TwoLayerTrack.uic60_medium(),
                                        load=[1e5, 1e5]), TypeError, "track")
    assert "load has 2 entries" in msg
    raises(lambda: mc.ImpactModel(load=[1e5, 1e5]), ValueError, "load")


def test_item8_a_ragged_list_and_a_zero_stride_view_name_M():
    """Before: numpy's ragged-array error and pybind11's "incompatible function
    arguments". After: ``M: ...``; a zero-stride view of valid values is used as such."""
    msg = raises(lambda: mc.solve_modes([[1.0, 0.0], [0.0]], np.eye(2)), ValueError, "M")
    assert "ragged" in msg
    rows_alias = np.broadcast_to(np.eye(3)[0], (3, 3))  # strides (0, 8), not symmetric
    raises(lambda: mc.solve_modes(rows_alias, np.eye(3)), ValueError, "M")
    modes = mc.solve_modes(np.broadcast_to(2.0, (1, 1)), np.broadcast_to(8.0, (1, 1)))
    assert modes.omega[0] == pytest.approx(2.0)  # sqrt(8 / 2)


def test_item8_a_short_modal_track_runs_its_own_default_start():
    """Before: a 10-bay modal track refused its own default start (``start: moves the
    contact point ... outside [1.8, 4.2] m``). After: the default origin lies beyond the
    3-bay end margin and a run from it works; a track too short for any contact point is
    refused naming track."""
    mt = mc.DiscreteSupportTrack(bays=10, elements_per_bay=6).modal_track(2000.0)
    assert mt.excitation_origin == pytest.approx(2.1)
    res = mc.ImpactModel(track=mt, excitation=mc.DippedJoint(0.02, 0.2, 0.3),
                         speed=30.0).simulate(0.005, dt=2e-6)
    assert np.isfinite(res.contact_force).all() and res.peak_force > 1e5
    too_short = mc.DiscreteSupportTrack(bays=6, elements_per_bay=6).modal_track(2000.0)
    raises(lambda: mc.ImpactModel(track=too_short, speed=30.0), ValueError, "track")
