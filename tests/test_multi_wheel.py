"""Several wheels on one moving modal track (issue 14): the quiet start under all the loads,
a list of one is the single-wheel model bit for bit (its results shaped (1, nt)), a wheel
far behind sees the single-wheel joint impact, the wheels couple through the rail, bad
input. Parity with one wheel: tests/test_multi_wheel_parity.py."""

import pickle

import numpy as np
import pytest

import modalcpp as mc

W = 1e5
V = 120 / 3.6


@pytest.fixture(scope="module")
def track():
    # 60 bays (36 m); the first wheel 25.5 m along, so that a wheel 20 m behind fits.
    t = mc.DiscreteSupportTrack(bays=60, elements_per_bay=12)
    return t.modal_track(3000.0, excitation_origin=25.5)


def test_list_of_one_is_the_single_wheel_model_bit_for_bit(track):
    w = mc.ModalWheel.representative()
    e = mc.DippedJoint(0.02, 0.5, 0.6)
    a = mc.ImpactModel([w], track, excitation=[e], load=[W], offsets=[0.0], speed=V)
    b = mc.ImpactModel(w, track, excitation=e, load=W, speed=V)
    assert isinstance(a, mc.ImpactModel)
    ra, rb = a.simulate(0.004, dt=2e-6), b.simulate(0.004, dt=2e-6)
    assert ra.contact_force.shape == (1, rb.time.size)
    np.testing.assert_array_equal(ra.contact_force[0], rb.contact_force)


def test_quiet_start_under_all_loads(track):
    """A level-rail run slow enough (1 nm/s) that the rail deflection under the moving
    wheels does not change (no sleeper passing): every wheel keeps its load
    to 1e-9 W from the quiet start; the rail carries all the loads together."""
    loads = [W, 0.8 * W, 1.2 * W]
    m = mc.ImpactModel([mc.ModalWheel.representative()] * 3, track, load=loads,
                       offsets=[0.0, -2.5, -5.0], speed=1e-9)
    assert isinstance(m, mc.MultiWheelImpactModel) and m.wheel_count == 3
    s0 = m.initial_state()
    np.testing.assert_allclose(m.contact_forces(0.0, s0), loads, rtol=1e-12)
    assert np.abs(m.rhs(0.0, s0)).max() < 1e-6
    res = m.simulate(0.002, dt=2e-6, output_dt=2e-5)
    assert res.contact_force.shape == (3, res.time.size)
    err = np.abs(res.contact_force - np.array(loads)[:, None]).max(axis=1)
    assert np.all(err < 1e-9 * W), err
    # The rail under each wheel: the FE static deflection under all three loads together
    # (independently, superposed sparse static solves; at 2.5 m a neighbour lifts the
    # rail a little, the beam-on-foundation influence line is negative there).
    fe = mc.DiscreteSupportTrack(bays=60, elements_per_bay=12)
    xs = [track.excitation_origin + o for o in (0.0, -2.5, -5.0)]
    X = sum(fe.static_deflection(x, w) for x, w in zip(xs, loads))
    for k, x in enumerate(xs):
        assert res.rail_displacement[k, 0] == pytest.approx(fe.load_vector(x) @ X, rel=2e-3)
    assert res.rail_displacement[0, 0] < fe.static_flexibility(xs[0]) * W


def test_a_wheel_20_m_behind_sees_the_single_wheel_joint_impact(track):
    """Beyond the track's decay length the wheels do not feel each other: the trailing
    wheel's joint impact equals the single wheel's to within 1 % of the peak."""
    e = mc.DippedJoint(0.02, 0.5, 0.6)
    near = mc.ModalTrack(track.omega, track.damping, track.rail_shapes, track.element_length,
                         track.shear_parameter, 5.5, track.end_margin, track.residual_band)
    # start = 20 m: the trailing wheel (offset -20 m) at the excitation's x = 0, rail
    # position 5.5 m, 0.6 m before the joint; the leading one at 25.5 m on level rail.
    m = mc.ImpactModel([mc.ModalWheel.representative()] * 2, near, excitation=e, load=[W, W],
                       offsets=[0.0, -20.0], speed=V, start=20.0)
    res = m.simulate(0.03, dt=1e-6, output_dt=1e-5)
    ref = mc.ImpactModel(mc.ModalWheel.representative(), near, excitation=e, load=W,
                         speed=V).simulate(0.03, dt=1e-6, output_dt=1e-5)
    assert res.peak_force[1] > 1.5 * W
    dev = np.abs(res.contact_force[1] - ref.contact_force).max()
    assert dev < 0.01 * ref.peak_force, dev / ref.peak_force
    assert res.peak_force[1] == pytest.approx(ref.peak_force, rel=0.01)
    # The leading wheel, on level rail far from the joint, stays near its load.
    assert np.abs(res.contact_force[0] - W).max() < 0.1 * W


def test_bogie_wheels_couple_through_the_rail(track):
    """At 2.5 m the trailing wheel's joint impact differs from a single wheel's: the
    wheels couple through the rail's modes."""
    e = mc.DippedJoint(0.02, 0.5, 0.6)
    # start = 2.5 m: the trailing wheel at the excitation's x = 0 (rail position 25.5 m),
    # the leading one 2.5 m ahead, past the joint.
    m = mc.ImpactModel([mc.ModalWheel.representative()] * 2, track, excitation=e,
                       load=[W, W], offsets=[0.0, -2.5], speed=V, start=2.5)
    res = m.simulate(0.03, dt=1e-6, output_dt=1e-5)
    # The trailing wheel alone at the same rail position, seeing the same excitation.
    ref = mc.ImpactModel(mc.ModalWheel.representative(), track, excitation=e, load=W,
                         speed=V).simulate(0.03, dt=1e-6, output_dt=1e-5)
    assert res.peak_force[1] > 1.5 * W
    assert np.abs(res.contact_force[1] - ref.contact_force).max() > 1e-3 * ref.peak_force
    f, a = res.spectrum()
    assert a.shape == (2, f.size)
    assert res.wheel(1).peak_force == res.peak_force[1]
    # Pickles as its parts.
    m2 = pickle.loads(pickle.dumps(m))
    assert isinstance(m2, mc.MultiWheelImpactModel) and m2.offsets == [0.0, -2.5]


def test_bad_input(track):
    w = mc.ModalWheel.representative()
    with pytest.raises(ValueError, match="^offsets"):
        mc.ImpactModel([w, w], track, load=[W, W])
    with pytest.raises(ValueError, match="^offsets"):
        mc.ImpactModel([w, w], track, load=[W, W], offsets=[0.5, -2.5])
    with pytest.raises(TypeError, match="^track"):
        mc.ImpactModel([w, w], mc.TwoLayerTrack.uic60_medium(), offsets=[0.0, -2.5])
    with pytest.raises(ValueError, match="^load"):
        mc.ImpactModel([w, w, w], track, load=[W, W], offsets=[0.0, -2.5, -5.0])
    m = mc.ImpactModel([w, w], track, offsets=[0.0, -2.5])
    with pytest.raises(TypeError, match="dt"):
        m.simulate(0.01, "cvode", dt=1e-6, output_dt=1e-5)
    with pytest.raises(ValueError, match="^method"):
        m.simulate(0.01, "euler")
    with pytest.raises(ValueError, match="^offsets"):
        mc.ImpactModel(w, track, offsets=[1.0])
    with pytest.raises(ValueError, match="^t_end"):
        m.simulate(5.0, dt=1e-5)


def _pair(spacing):
    track = mc.DiscreteSupportTrack(bays=30, elements_per_bay=8).modal_track(2000.0)
    w = mc.ModalWheel.representative()
    return mc.ImpactModel([w, w], track, excitation=mc.DippedJoint(0.02, 0.5, 0.6),
                          load=[W, 0.9 * W], offsets=[0.0, -spacing], speed=V)


def test_sweep_reports_the_maximum_over_the_wheels_and_which_wheel():
    table = mc.sweep(_pair, {"spacing": [2.5]}, t_end=0.012, executor=None, progress=False,
                     dt=2e-6, output_dt=2e-6)
    row = table.iloc[0]
    assert row["status"] == "ok", row["error"]
    res = _pair(2.5).simulate(0.012, dt=2e-6, output_dt=2e-6)
    k = int(np.argmax(res.peak_force))
    assert row["peak_force"] == res.peak_force[k] and row["peak_wheel"] == k
    assert row["min_force"] == res.contact_force.min()
    assert row["p2_force"] == max(res.low_pass_peak(100.0))


def test_cvode_agrees_with_rk4_and_its_jacobian_with_finite_differences():
    m = _pair(2.5)
    r = m.simulate(0.012, dt=1e-6, output_dt=1e-5)
    c = m.simulate(0.012, "cvode", rtol=1e-9, output_dt=1e-5)
    assert c.contact_force.shape == r.contact_force.shape
    assert np.abs(c.contact_force - r.contact_force).max() < 1e-5 * r.peak_force.max()
    np.testing.assert_allclose(c.peak_force, r.peak_force, rtol=1e-5)
    # CVODE stops only at the excitation's kinks (the dip's bottom at 0.6 m is not reached
    # in 12 ms); the node crossings of the track's C1 shapes are stepped across.
    assert c.stats.breakpoint_stops == 0
    # The Jacobian (CVODE's) against central differences of the right-hand side.
    s = m.initial_state() * (1 + 1e-6 * np.sin(np.arange(m.state_size)))
    t = 0.0031
    J = m.jacobian(t, s)
    h = np.maximum(1e-7 * np.abs(s), 1e-12)
    for j in range(0, m.state_size, 7):
        e = np.zeros(m.state_size)
        e[j] = h[j]
        col = (m.rhs(t, s + e) - m.rhs(t, s - e)) / (2 * h[j])
        scale = np.maximum(np.abs(J).max(axis=1), 1.0)
        assert np.all(np.abs(J[:, j] - col) < 1e-5 * scale), j
