"""The vehicle above the wheels (mc.Vehicle, ImpactModel(vehicle=...)): static loads by
hand, the quiet start of the whole system, result shapes, the soft-suspension limit
against the constant-load model, pickles, bad input."""

import pickle

import numpy as np
import pytest

import modalcpp as mc

G = 9.81


def rigid_wheel(mass=906.5):
    return mc.ModalWheel(mass, frequencies_hz=[], modal_masses=[], damping=[])


@pytest.fixture(scope="module")
def track():
    return mc.DiscreteSupportTrack(bays=24, elements_per_bay=6).modal_track(
        max_frequency_hz=1500.0, excitation_origin=8.7)


@pytest.fixture(scope="module")
def params():
    return mc.VehicleParameters.manchester_benchmark()


def test_manchester_benchmark_values_per_rail(params):
    # Iwnicki (1998), halved for one rail in masses and inertias.
    assert params.body_mass == 16000.0
    assert params.body_pitch_inertia == 985000.0
    assert params.bogie_mass == 1307.5
    assert params.bogie_pitch_inertia == 738.0
    assert params.primary_stiffness == 1.2e6 and params.primary_damping == 4e3
    assert params.secondary_stiffness == 4.3e5 and params.secondary_damping == 2e4
    assert params.bogie_semi_spacing == 9.5 and params.axle_semi_spacing == 1.28


def test_static_wheel_loads_by_hand(params):
    v = mc.Vehicle.full([rigid_wheel()] * 4, params)
    expected = (16000.0 / 4 + 1307.5 / 2 + 906.5) * G
    np.testing.assert_allclose(v.static_wheel_loads, expected, rtol=1e-12)
    assert v.static_wheel_loads.shape == (4,)
    np.testing.assert_allclose(v.offsets, [0.0, -2.56, -19.0, -21.56], atol=1e-12)
    assert v.weight == pytest.approx((16000 + 2 * 1307.5 + 4 * 906.5) * G, rel=1e-12)
    q = mc.Vehicle.quarter(rigid_wheel(500.0), 300.0, 4000.0, 1e6, 1e3, 2e5, 1e4)
    assert q.static_wheel_loads[0] == pytest.approx(4800.0 * G, rel=1e-12)
    b = mc.Vehicle.bogie([rigid_wheel()] * 2, params, body_load=8000.0 * G)
    assert b.static_wheel_loads[0] == pytest.approx(expected, rel=1e-12)
    assert b.dof_names == ["bogie bounce", "bogie pitch"]


def test_vehicle_model_quiet_start_and_shapes(track, params):
    b = mc.Vehicle.bogie([mc.ModalWheel.representative()] * 2, params, body_load=8000.0 * G)
    m = mc.ImpactModel(vehicle=b, track=track, excitation=mc.DippedJoint(0.02, 0.5, 0.4),
                       start=-0.2)
    assert isinstance(m, mc.VehicleImpactModel)
    s0 = m._impl.initial_state("paper_transform")
    np.testing.assert_allclose(m.contact_forces(0.0, s0), b.static_wheel_loads, rtol=1e-9)
    np.testing.assert_allclose(m.primary_forces(s0), b.static_primary_forces, rtol=1e-12)
    res = m.simulate(0.01, dt=2e-6, output_dt=1e-5)
    assert isinstance(res, mc.VehicleResult)
    nt = res.time.size
    assert res.contact_force.shape == (2, nt)
    assert res.primary_force.shape == (2, nt)
    assert res.secondary_force.shape == (0, nt)
    assert res.vehicle_displacement.shape == (2, nt)
    assert res.vehicle_acceleration.shape == (2, nt)
    assert res.peak_force.shape == res.min_force.shape == res.p2_force.shape == (2,)
    assert res.primary_force is res.primary_force
    assert m.loads == list(b.static_wheel_loads)


def test_soft_suspension_tends_to_the_constant_load_model(track, params):
    """k_p -> 0 (loads kept): the contact forces tend to the constant-load model's."""
    w = mc.ModalWheel.representative()
    e = mc.DippedJoint(0.02, 0.5, 0.4)
    devs = []
    for scale in (1.0, 1e-2, 1e-4):
        p = mc.VehicleParameters.manchester_benchmark()
        p.primary_stiffness *= scale
        p.primary_damping *= scale
        b = mc.Vehicle.bogie([w, w], p, body_load=8000.0 * G)
        veh = mc.ImpactModel(vehicle=b, track=track, excitation=e, start=-0.2)
        const = mc.ImpactModel([w, w], track, excitation=e, load=list(b.static_wheel_loads),
                               offsets=list(b.offsets), start=-0.2)
        a = veh.simulate(0.06, dt=2e-6, output_dt=1e-5)
        c = const.simulate(0.06, dt=2e-6, output_dt=1e-5)
        devs.append(np.abs(a.contact_force - c.contact_force).max() / c.peak_force.max())
    assert devs[0] > 1e-3
    assert devs[0] > devs[1] > devs[2]
    assert devs[2] < 5e-3


def test_pickles(track, params):
    v = mc.Vehicle.full([rigid_wheel()] * 4, params)
    v2 = pickle.loads(pickle.dumps(v))
    np.testing.assert_array_equal(v2.static_wheel_loads, v.static_wheel_loads)
    assert pickle.loads(pickle.dumps(params)).bogie_mass == params.bogie_mass
    b = mc.Vehicle.bogie([rigid_wheel()] * 2, params, body_load=8000.0 * G)
    m = mc.ImpactModel(vehicle=b, track=track, excitation=mc.GapJoint(0.02, 0.1))
    r = m.simulate(0.002, dt=2e-6, output_dt=1e-5)
    m2 = pickle.loads(pickle.dumps(m))
    r2 = m2.simulate(0.002, dt=2e-6, output_dt=1e-5)
    np.testing.assert_array_equal(r.contact_force, r2.contact_force)
    r3 = pickle.loads(pickle.dumps(r))
    np.testing.assert_array_equal(r3.primary_force, r.primary_force)
    assert isinstance(r3, mc.VehicleResult)


def test_bad_input_names_the_parameter(track, params):
    with pytest.raises(ValueError, match="^body_mass:"):
        mc.Vehicle.full([rigid_wheel()] * 4, mc.VehicleParameters(
            body_mass=0.0, body_pitch_inertia=1.0, bogie_mass=1.0, bogie_pitch_inertia=1.0,
            primary_stiffness=1.0, secondary_stiffness=1.0, bogie_semi_spacing=9.0,
            axle_semi_spacing=1.0))
    p = mc.VehicleParameters.manchester_benchmark()
    p.primary_stiffness = -1.0
    with pytest.raises(ValueError, match="^primary_stiffness:"):
        mc.Vehicle.bogie([rigid_wheel()] * 2, p, body_load=1e4)
    with pytest.raises(ValueError, match="^bogie_mass:"):
        mc.Vehicle.quarter(rigid_wheel(), -1.0, 100.0, 1e6, 0.0, 1e5, 0.0)
    full = mc.Vehicle.full([rigid_wheel()] * 4, params)
    with pytest.raises(ValueError, match="^vehicle:.*wheel 2"):
        mc.ImpactModel(vehicle=full, track=track)
    b = mc.Vehicle.bogie([rigid_wheel()] * 2, params, body_load=1e4)
    with pytest.raises(ValueError, match="^start:"):
        mc.ImpactModel(vehicle=b, track=track, start=50.0)
    with pytest.raises(TypeError, match="^load: not with vehicle="):
        mc.ImpactModel(vehicle=b, track=track, load=1e5)
    with pytest.raises(TypeError, match="^track:"):
        mc.ImpactModel(vehicle=b, track=mc.TwoLayerTrack.uic60_medium())
    with pytest.raises(TypeError, match="^vehicle:"):
        mc.ImpactModel(vehicle="bogie", track=track)
    with pytest.raises(ValueError, match="^accuracy:"):
        mc.ImpactModel(vehicle=b, track=track).simulate(0.001, accuracy=1e-3)
