"""Excitations through the Python API, against brute-force numpy envelopes and closed forms."""

import numpy as np
import pytest

import modalcpp as mc

R = 0.46


def brute_envelope(xp, zp, x, radius=R, spacing=1e-5):
    """max over the piecewise-linear profile (held flat beyond its ends) of
    z(xi) + sqrt(R^2 - (x - xi)^2), by dense uniform sampling of xi (independent of the
    library's algorithm). The profile's vertices are among the samples, so the sampling
    error is second order: <= spacing^2 / (8 R) ~ 3e-11 m."""
    xs = np.union1d(np.arange(x.min() - radius, x.max() + radius + spacing, spacing), xp)
    zs = np.interp(xs, xp, zp)  # np.interp holds the end values
    out = np.empty_like(x)
    for k, xk in enumerate(x):
        lo, hi = np.searchsorted(xs, [xk - radius, xk + radius])
        d = xk - xs[lo:hi]
        out[k] = radius - np.max(zs[lo:hi] + np.sqrt(np.clip(radius**2 - d**2, 0, None)))
    return out


def test_level_rail():
    e = mc.Excitation()
    assert e.r(1.0) == 0.0
    np.testing.assert_array_equal(e.r([0.0, 2.0]), [0.0, 0.0])
    assert e.breakpoints.size == 0


def test_profile_envelope_matches_brute_force():
    rng = np.random.default_rng(4)
    xp = np.cumsum(rng.uniform(0.01, 0.05, 40))
    zp = 1e-3 * rng.standard_normal(40)
    e = mc.Excitation.from_rail_profile(xp, zp, R)
    x = np.linspace(xp[0] - 0.2, xp[-1] + 0.2, 300)
    np.testing.assert_allclose(e.r(x), brute_envelope(xp, zp, x), rtol=0, atol=1e-10)


def test_straight_v_closed_form():
    angle, L, xj = 0.02, 0.5, 1.0
    e = mc.DippedJoint(angle, L, xj, shape="straight")
    d = angle * L / 2
    slope = d / L
    alpha = np.arctan(slope)
    # On the flanks, away from the corner arcs, r = depth of the surface + offset correction.
    x = np.linspace(xj - 0.3, xj + 0.3, 61)
    z = -d * (1 - np.abs(x - xj) / L)
    expected = R - (z + R / np.cos(alpha))
    np.testing.assert_allclose(e.r(x), expected, atol=1e-13)
    # one kink at the bottom, slope jump = total angle (2 tan alpha)
    assert np.any(np.abs(e.breakpoints - xj) < 1e-12)
    jump = e.slope(xj + 1e-9) - e.slope(xj - 1e-9)
    assert jump == pytest.approx(-2 * slope, rel=1e-9) or jump == pytest.approx(2 * slope, rel=1e-9)


def test_parabolic_joint_is_smooth_but_at_the_bottom():
    e = mc.DippedJoint(0.02, 0.5, 1.0)
    bp = e.breakpoints
    assert bp.size == 1 and abs(bp[0] - 1.0) < 1e-3
    assert 0 < e.r(1.0) < 0.02 * 0.5 / 4 + 1e-12
    assert e.r(0.0) == 0.0 and e.r(2.0) == 0.0


@pytest.mark.parametrize("shape,depth", [("parabolic", 0.02 * 0.5 / 4), ("straight", 0.02 * 0.5 / 2)])
def test_dipped_joint_surface_is_the_profile_under_the_trajectory(shape, depth):
    e = mc.DippedJoint(0.02, 0.5, 1.0, shape=shape)
    x = np.linspace(0.0, 2.0, 2001)
    u = np.clip(1.0 - np.abs(x - 1.0) / 0.5, 0.0, None)
    z = -depth * (u**2 if shape == "parabolic" else u)
    np.testing.assert_allclose(e.surface(x), z, rtol=0, atol=1e-18)
    assert e.surface(1.0) == pytest.approx(-depth, abs=1e-18)
    # The wheel centre is never below the rail surface: r <= -z (equality at contact).
    assert np.all(e.r(x) <= -z + 1e-10)
    # ... and it meets it at the edges of the dip, where the rail is level again.
    assert e.r(0.2) == 0.0 and e.surface(0.2) == 0.0


def test_new_flat_depth_and_repeat():
    f = mc.WheelFlat(0.05, 1.0)
    assert f.r(1.0) == pytest.approx(R - np.sqrt(R**2 - 0.025**2), rel=1e-12)
    assert f.r(1.0) == pytest.approx(0.68e-3, abs=0.005e-3)
    rep = mc.WheelFlat(0.05, 1.0, repeat=True)
    circ = 2 * np.pi * R
    assert rep.r(1.0 + 2 * circ) == pytest.approx(f.r(1.0), rel=1e-9)
    assert rep.breakpoints_between(0.0, 1.0 + 2.5 * circ).size == 3


def test_step_up_is_an_arc_of_radius_r():
    h, xp = 0.002, 1.0
    e = mc.StepJoint(h, xp)
    x = np.linspace(xp - 0.03, xp - 0.001, 20)
    arc = R - (h + np.sqrt(R**2 - (x - xp) ** 2))
    on_arc = arc < 0  # where the corner circle is above the level
    np.testing.assert_allclose(e.r(x)[on_arc], arc[on_arc], atol=1e-14)
    assert e.r(xp + 1.0) == pytest.approx(-h)


def test_sum_and_trajectory():
    joint = mc.DippedJoint(0.01, 0.5, 1.0)
    rough = mc.Excitation.harmonic(1e-5, 0.05)
    total = joint + rough
    x = np.linspace(0, 2, 101)
    np.testing.assert_allclose(total.r(x), joint.r(x) + rough.r(x), atol=1e-16)
    assert isinstance(total, mc.Excitation)
    xs = np.linspace(0, 1, 11)
    lin = mc.Excitation.from_trajectory(xs, xs**2)
    assert lin.r(0.55) == pytest.approx(0.5 * (0.25 + 0.36))
    cub = mc.Excitation.from_trajectory(xs, np.sin(xs), interpolation="cubic")
    assert abs(cub.r(0.55) - np.sin(0.55)) < 1e-4


def test_large_profile_envelope_matches_brute_force_on_a_subset():
    # 100 001 vertices (0.1 mm apart): a dip with fine roughness. Correctness on a sample
    # of positions against the brute-force envelope (the speed is in benchmarks/).
    rng = np.random.default_rng(11)
    x = np.linspace(0.0, 10.0, 100_001)
    z = -1e-3 * np.exp(-((x - 5) / 0.3) ** 2) + 2e-6 * rng.standard_normal(x.size)
    e = mc.Excitation.from_rail_profile(x, z, R)
    xs = np.sort(np.concatenate([rng.uniform(0.5, 9.5, 25), 5.0 + rng.uniform(-0.4, 0.4, 15)]))
    np.testing.assert_allclose(e.r(xs), brute_envelope(x, z, xs), rtol=0, atol=1e-10)


@pytest.mark.parametrize(
    "make, exc, pattern",
    [
        (lambda: mc.Excitation.from_rail_profile([0, 1, 0.5], [0, 0, 0], R), ValueError, "^x:"),
        (lambda: mc.Excitation.from_rail_profile([0, 1, np.nan], [0, 0, 0], R), ValueError, "^x:"),
        (lambda: mc.Excitation.from_rail_profile([0, 1], [0, 0], -1.0), ValueError, "^wheel_radius:"),
        (lambda: mc.Excitation.from_rail_profile([0, 1], [0, np.nan], R), ValueError, "^z:"),
        (lambda: mc.Excitation.from_trajectory([0, 1], [0, 0], interpolation="quintic"),
         ValueError, "^interpolation:"),
        (lambda: mc.Excitation.harmonic(1e-5, 0.0), ValueError, "^wavelength:"),
        (lambda: mc.DippedJoint(-0.01, 0.5, 1.0), ValueError, "^total_angle:"),
        (lambda: mc.DippedJoint(0.01, 0.5, 1.0, shape="round"), ValueError, "^shape:"),
        (lambda: mc.DippedJoint("big", 0.5, 1.0), TypeError, "^total_angle:"),
        (lambda: mc.WheelFlat(-0.05, 1.0), ValueError, "^length:"),
        (lambda: mc.GapJoint(2.0, 1.0), ValueError, "^width:"),
    ],
)
def test_bad_input(make, exc, pattern):
    with pytest.raises(exc, match=pattern):
        make()
