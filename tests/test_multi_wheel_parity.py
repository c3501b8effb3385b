"""Several wheels at parity with one (issue 19): a multi-wheel model is an ImpactModel with
the same simulate (every option, the same refusals), the result shapes of
docs/conventions.md, pickling, read-only views, and sweep's up-front option check."""

import pickle

import numpy as np
import pytest

import modalcpp as mc

W = 1e5
V = 120 / 3.6
T_END = 0.012


@pytest.fixture(scope="module")
def track():
    return mc.DiscreteSupportTrack(bays=30, elements_per_bay=8).modal_track(2000.0)


@pytest.fixture(scope="module")
def pair(track):
    w = mc.ModalWheel.representative()
    return mc.ImpactModel([w, w], track, excitation=mc.DippedJoint(0.02, 0.5, 0.6),
                          load=[W, 0.9 * W], offsets=[0.0, -2.5], speed=V)


@pytest.fixture(scope="module")
def single(track):
    return mc.ImpactModel(mc.ModalWheel.representative(), track,
                          excitation=mc.DippedJoint(0.02, 0.5, 0.6), load=W, speed=V)


def test_a_multi_wheel_model_is_an_impact_model_with_the_parts_of_every_model(pair, single):
    assert isinstance(pair, mc.ImpactModel) and isinstance(pair, mc.MultiWheelImpactModel)
    assert pair.wheel_count == 2 and single.wheel_count == 1
    for m, n in ((pair, 2), (single, 1)):
        assert len(m.wheels) == len(m.loads) == len(m.excitations) == len(m.offsets) == n
    assert pair.loads == [W, 0.9 * W] and pair.offsets == [0.0, -2.5]
    assert single.wheels == [single.wheel] and single.offsets == [0.0]
    with pytest.raises(AttributeError, match="per wheel"):
        pair.wheel
    # Per-wheel values of the model follow the shape rule too.
    assert pair.static_compression.shape == (2,)
    assert pair.series_flexibility(0.0).shape == (2,)
    assert pair.compression(0.0, pair.initial_state()).shape == (2,)
    np.testing.assert_allclose(pair.static_compression,
                               [(f / 9.41e10) ** (2 / 3) for f in (W, 0.9 * W)], rtol=1e-12)
    assert np.isscalar(single.static_compression)


def test_results_follow_the_shape_rule_and_a_list_of_one_is_the_single_model_bit_for_bit(
        track, single):
    w, e = mc.ModalWheel.representative(), mc.DippedJoint(0.02, 0.5, 0.6)
    one = mc.ImpactModel([w], track, excitation=[e], load=[W], offsets=[0.0], speed=V)
    assert isinstance(one, mc.MultiWheelImpactModel) and one.wheel_count == 1
    ra = one.simulate(0.004, dt=2e-6)
    rb = single.simulate(0.004, dt=2e-6)
    assert isinstance(ra, mc.MultiWheelResult) and isinstance(rb, mc.ImpactResult)
    assert ra.contact_force.shape == (1, rb.time.size) and rb.contact_force.shape == (rb.time.size,)
    assert ra.time.shape == rb.time.shape and ra.peak_force.shape == (1,)
    assert np.isscalar(rb.peak_force)
    np.testing.assert_array_equal(ra.contact_force[0], rb.contact_force)
    np.testing.assert_array_equal(ra.time, rb.time)
    assert ra.peak_force[0] == rb.peak_force
    # A list of one on any track (the single-wheel model underneath).
    lumped = mc.ImpactModel([w], mc.TwoLayerTrack.uic60_medium(), load=[W])
    assert lumped.simulate(0.002, dt=1e-6).contact_force.shape[0] == 1


def test_every_array_is_a_read_only_view_not_a_copy(pair):
    res = pair.simulate(T_END, dt=2e-6, output_dt=1e-5)
    for name in ("time", "contact_force", "wheel_displacement", "rail_displacement",
                 "excitation", "in_contact", "peak_force", "peak_time"):
        a = getattr(res, name)
        assert a is getattr(res, name), name
        assert np.shares_memory(a, getattr(res, name)) and not a.flags.writeable, name
        with pytest.raises(ValueError, match="read-only"):
            a[..., 0] = a[..., 0]
    assert res.contact_force.shape == (2, res.time.size)
    loss = res.contact_loss_intervals
    assert loss is res.contact_loss_intervals and isinstance(loss, tuple) and len(loss) == 2
    for a in loss:
        assert a.shape == (0, 2) and a.dtype == np.float64 and not a.flags.writeable
    one = pair.simulate(T_END, dt=2e-6, output_dt=1e-5).wheel(1)
    assert one.contact_force is one.contact_force
    assert one.contact_loss_intervals is one.contact_loss_intervals


def test_contact_loss_intervals_are_views_in_the_conventions_shape():
    """A 50 mm flat at 80 km/h lifts the wheel: the interval is a read-only (1, 2) view of
    the C++ result, the same object on every access, for one wheel and for each of two."""
    flat = mc.WheelFlat(0.05, 0.1, False, 0.46)
    res = mc.ImpactModel(excitation=flat, speed=80 / 3.6).simulate(0.012, dt=1e-6)
    loss = res.contact_loss_intervals
    assert loss.shape == (1, 2) and loss is res.contact_loss_intervals
    assert not loss.flags.writeable and np.shares_memory(loss, res.contact_loss_intervals)
    assert 0.075 / (80 / 3.6) < loss[0, 0] < 0.125 / (80 / 3.6)  # lifts off over the flat
    assert loss[0, 0] < loss[0, 1] < 0.012
    track = mc.DiscreteSupportTrack(bays=30, elements_per_bay=8).modal_track(2000.0)
    w = mc.ModalWheel.representative()
    pair = mc.ImpactModel([w, w], track, excitation=flat, load=[W, W], offsets=[0.0, -2.5],
                          speed=80 / 3.6)
    for method, kw in (("rk4", {"dt": 1e-6}), ("cvode", {"rtol": 1e-7})):
        r = pair.simulate(0.012, method, **kw)
        lead, trail = r.contact_loss_intervals
        assert lead.shape == (1, 2) and trail.shape == (0, 2), method
        assert not r.in_contact[0].all() and r.in_contact[1].all()
    # The two methods locate the loss alike (RK4 by interpolation between steps).
    a = pair.simulate(0.012, dt=1e-6).contact_loss_intervals[0]
    b = pair.simulate(0.012, "cvode", rtol=1e-9).contact_loss_intervals[0]
    np.testing.assert_allclose(a, b, atol=2e-6)


def test_every_result_pickles(pair, single):
    for res in (pair.simulate(T_END, dt=2e-6, output_dt=1e-5),
                pair.simulate(T_END, "cvode", rtol=1e-6, output_dt=1e-5),
                single.simulate(0.004, dt=2e-6)):
        back = pickle.loads(pickle.dumps(res))
        assert type(back) is type(res)
        for name in ("time", "contact_force", "wheel_displacement", "rail_displacement",
                     "excitation", "in_contact"):
            np.testing.assert_array_equal(getattr(back, name), getattr(res, name))
        np.testing.assert_array_equal(back.peak_force, res.peak_force)
        assert back.stats.steps == res.stats.steps and back.error_estimate == res.error_estimate
    core = pair.simulate(T_END, dt=2e-6, output_dt=1e-5)._impl
    assert pickle.loads(pickle.dumps(core)).contact_force.shape == core.contact_force.shape


def test_simulate_takes_every_option_of_one_wheel(pair):
    ref = pair.simulate(T_END, dt=1e-6, output_dt=1e-5)
    # CVODE against RK4; every linear solver and vector kernel: the same method (the dense
    # ones to the tolerance, their round-off changes CVODE's steps; over a shorter window:
    # a 178-state dense LU per Newton setup), the vector kernels bit for bit.
    s = pair.simulate(T_END, "cvode", rtol=1e-9, output_dt=1e-5)
    assert np.abs(s.contact_force - ref.contact_force).max() < 1e-5 * ref.peak_force.max()
    short = dict(rtol=1e-7, output_dt=1e-5)
    s7 = pair.simulate(0.004, "cvode", **short)
    v = pair.simulate(0.004, "cvode", vector_ops="sundials", **short)
    np.testing.assert_array_equal(v.contact_force, s7.contact_force)
    for solver in ("dense", "sundials_dense"):
        d = pair.simulate(0.004, "cvode", linear_solver=solver, **short)
        assert np.abs(d.contact_force - s7.contact_force).max() < 1e-5 * s7.peak_force.max()
    # Recording every CVODE step.
    e = pair.simulate(0.004, "cvode", rtol=1e-7)
    assert e.time.size > s7.time.size and e.contact_force.shape == (2, e.time.size)
    np.testing.assert_allclose(e.peak_force, s7.peak_force, rtol=1e-5)
    # Initial conditions: by name and as a state vector (the same run).
    z = pair.simulate(T_END, dt=1e-6, output_dt=1e-5, initial_condition="zero_modal")
    zv = pair.simulate(T_END, dt=1e-6, output_dt=1e-5,
                       initial_condition=pair.initial_state("zero_modal"))
    np.testing.assert_array_equal(z.contact_force, zv.contact_force)
    assert np.abs(z.contact_force - ref.contact_force).max() > 0.1 * W  # a wrong start
    r = pair.simulate(T_END, dt=1e-6, output_dt=1e-5, initial_condition="rigid_only")
    np.testing.assert_array_equal(r.contact_force, ref.contact_force)  # load at the contact
    # Steps split at the breakpoints (a step grid that does not hit them), or not.
    split = pair.simulate(T_END, dt=1.1e-6, output_dt=1.1e-5)
    nosplit = pair.simulate(T_END, dt=1.1e-6, output_dt=1.1e-5, split_at_breakpoints=False)
    assert nosplit.stats.breakpoint_stops == 0
    assert split.stats.breakpoint_stops == len(pair.breakpoint_times(T_END)) > 0


def test_accuracy_gives_an_honest_error_estimate_as_for_one_wheel(pair):
    """simulate(accuracy=1e-4) with several wheels: the estimate meets the target, and the
    error against a much finer RK4 run (independent of the estimate: 1/16 of the finest
    step of the search) is within twice the estimate, for RK4 and CVODE."""
    fine = pair.simulate(T_END, dt=1e-5 / 64, output_dt=1e-5)
    for method in ("rk4", "cvode"):
        res = pair.simulate(T_END, method, accuracy=1e-4, output_dt=1e-5)
        assert isinstance(res, mc.MultiWheelResult)
        est = res.error_estimate
        assert est is not None and 0 < est <= 1e-4, method
        true = max(np.abs(res.contact_force[k] - fine.contact_force[k]).max() / fine.peak_force[k]
                   for k in range(2))
        assert true <= 2 * est, (method, true, est)
        run = mc.accuracy.simulate_to_accuracy(pair, T_END, 1e-4, method, output_dt=1e-5)
        assert run.error_estimate == est and len(run.trials) >= 2


@pytest.mark.parametrize("options, error, pattern", [
    ({"split_at_breakpoints": "no"}, TypeError, "^split_at_breakpoints: expected a bool"),
    ({"check_stability": 1}, TypeError, "^check_stability: expected a bool"),
    ({"dt": "1e-6"}, TypeError, "^dt: expected a real number"),
    ({"dt": True}, TypeError, "^dt: expected a real number"),
    ({"output_dt": [1e-5]}, TypeError, "^output_dt: expected a real number"),
    ({"dt": -1e-6}, ValueError, "^dt: must be positive"),
    ({"rtol": 1e-8}, TypeError, "^rtol: applies to method='cvode' only"),
    ({"method": "cvode", "max_num_steps": 1.5}, TypeError, "^max_num_steps: expected an integer"),
    ({"method": "cvode", "max_order": True}, TypeError, "^max_order: expected an integer"),
    ({"method": "cvode", "variant": 1}, TypeError, "^variant: expected one of"),
    ({"method": "cvode", "variant": "rk45"}, ValueError, "^variant: must be"),
    ({"method": "cvode", "linear_solver": "lu"}, ValueError, "^linear_solver: must be"),
    ({"method": "cvode", "dt": 1e-6}, TypeError, "^dt: applies to method='rk4' only"),
    ({"accuracy": 1e-4, "dt": 1e-6}, TypeError, "^dt: cannot be combined with accuracy="),
    ({"accuracy": "high"}, TypeError, "^accuracy: expected a real number"),
    ({"initial_condition": "quiet"}, ValueError, "^initial_condition: must be"),
    ({"initial_condition": [0.0, 1.0]}, ValueError, "^initial_condition: .*size"),
    ({"method": "euler"}, ValueError, "^method: must be"),
    ({"atoll": 1.0}, TypeError, "unexpected keyword|atoll"),
])
def test_bad_options_are_refused_the_same_way_for_one_and_several_wheels(pair, single, options,
                                                                         error, pattern):
    options = dict(options)
    method = options.pop("method", "rk4")
    messages = []
    for model in (single, pair):
        with pytest.raises(error, match=pattern) as e:
            model.simulate(T_END, method, **options)
        messages.append(str(e.value))
    if error is TypeError or pattern.startswith("^dt: must"):
        assert messages[0] == messages[1]


def test_sweep_checks_the_options_before_any_case_runs(track):
    calls = []

    def factory(spacing):
        calls.append(spacing)
        w = mc.ModalWheel.representative()
        return mc.ImpactModel([w, w], track, load=[W, W], offsets=[0.0, -spacing], speed=V)

    for bad, error in (({"split_at_breakpoints": "no"}, TypeError),
                       ({"initial_conditions": "zero_modal"}, TypeError),
                       ({"rtol": 1e-6}, TypeError)):
        with pytest.raises(error):
            mc.sweep(factory, {"spacing": [2.5, 3.0]}, t_end=0.002, executor=None,
                     progress=False, **bad)
    assert calls == []
    table = mc.sweep(factory, {"spacing": [2.5]}, t_end=0.002, executor=None, progress=False,
                     dt=2e-6, output_dt=2e-6, initial_condition="paper_transform")
    assert (table["status"] == "ok").all(), table["error"].tolist()
