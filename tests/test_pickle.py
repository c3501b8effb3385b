"""Every model part pickles and unpickles to an identical simulation (bit for bit), as
process pools and Dask need."""

import pickle

import numpy as np
import pytest

import modalcpp as mc
from modalcpp import _core

T_END, DT = 0.01, 2e-6  # 0.33 m at 120 km/h


def roundtrip(obj):
    out = pickle.loads(pickle.dumps(obj, protocol=pickle.HIGHEST_PROTOCOL))
    assert type(out) is type(obj)
    assert out is not obj
    return out


def assert_same_run(a, b, **options):
    if options.get("method", "rk4") == "rk4":
        options.setdefault("dt", DT)
    ra = a.simulate(T_END, **options)
    rb = b.simulate(T_END, **options)
    np.testing.assert_array_equal(ra.contact_force, rb.contact_force)
    np.testing.assert_array_equal(ra.time, rb.time)
    np.testing.assert_array_equal(ra.wheel_displacement, rb.wheel_displacement)
    assert ra.peak_force == rb.peak_force
    return ra


# ------------------------------------------------------------------ excitations
def rail_profile():
    x = np.linspace(0.0, 0.4, 2001)
    z = -2e-4 * np.exp(-((x - 0.15) / 0.02) ** 2) + 1e-5 * np.sin(2 * np.pi * x / 0.031)
    return mc.Excitation.from_rail_profile(x, z, wheel_radius=0.45)


def trajectory(interpolation):
    x = np.linspace(0.0, 0.4, 81)
    r = 3e-4 * np.maximum(0.0, 1 - np.abs(x - 0.2) / 0.05) ** 2
    return mc.Excitation.from_trajectory(x, r, interpolation=interpolation)


EXCITATIONS = {
    "level": lambda: mc.Excitation(),
    "dipped": lambda: mc.DippedJoint(0.03, 0.1, 0.15, "straight", 0.44),
    "step": lambda: mc.StepJoint(-5e-4, 0.12, 0.45),
    "gap": lambda: mc.GapJoint(0.02, 0.12, 0.47),
    "flat": lambda: mc.WheelFlat(0.04, 0.1, rounded=True, wheel_radius=0.45),
    "flat_repeat": lambda: mc.WheelFlat(0.03, 0.05, repeat=True, wheel_radius=0.05),
    "harmonic": lambda: mc.Excitation.harmonic(2e-5, 0.05, 0.3),
    "rail_profile": rail_profile,
    "trajectory_linear": lambda: trajectory("linear"),
    "trajectory_cubic": lambda: trajectory("cubic"),
    "sum": lambda: mc.DippedJoint(0.02, 0.1, 0.15) + mc.Excitation.harmonic(1e-5, 0.03)
    + mc.StepJoint(1e-4, 0.25),
    "copy": lambda: mc.Excitation(mc.GapJoint(0.01, 0.1)),
}


@pytest.mark.parametrize("name", list(EXCITATIONS))
def test_excitation_roundtrip_gives_the_same_trajectory_and_simulation(name):
    e = EXCITATIONS[name]()
    e2 = roundtrip(e)
    x = np.linspace(-0.1, 0.5, 4001)
    np.testing.assert_array_equal(e2.r(x), e.r(x))
    np.testing.assert_array_equal(e2.slope(x), e.slope(x))
    np.testing.assert_array_equal(e2.breakpoints, e.breakpoints)
    np.testing.assert_array_equal(e2.breakpoints_between(0.0, 1.0), e.breakpoints_between(0.0, 1.0))
    assert repr(e2) == repr(e)
    public = {k: v for k, v in vars(e).items() if not k.startswith("_")}
    assert {k: v for k, v in vars(e2).items() if not k.startswith("_")} == public
    assert_same_run(mc.ImpactModel(excitation=e), mc.ImpactModel(excitation=e2))
    # the unpickled one pickles again
    np.testing.assert_array_equal(roundtrip(e2).r(x), e.r(x))


def test_an_excitation_without_a_recipe_refuses_pickling():
    bare = mc.Excitation(_core.Excitation.harmonic(1e-5, 0.1))
    with pytest.raises(pickle.PicklingError, match="^Excitation: cannot pickle"):
        pickle.dumps(bare)
    with pytest.raises(pickle.PicklingError, match="^Excitation: cannot pickle"):
        pickle.dumps(mc.DippedJoint(0.02, 0.1, 0.15) + _core.Excitation.harmonic(1e-5, 0.1))


def test_recipes_hold_copies_of_the_samples():
    x = np.linspace(0.0, 0.4, 101)
    r = 1e-4 * np.sin(x / 0.05)
    e = mc.Excitation.from_trajectory(x, r)
    r[:] = 0.0  # the caller changes its array afterwards
    np.testing.assert_array_equal(roundtrip(e).r(x), e.r(x))
    assert np.abs(e.r(x)).max() > 0


# ------------------------------------------------------------------ tracks, wheels, contact
@pytest.fixture(scope="module")
def discrete():
    return mc.DiscreteSupportTrack(bays=20, elements_per_bay=4)


def test_state_space_tracks_roundtrip():
    lumped = mc.LumpedTrack(245.0, 1.5e8, 5.51e4)
    two = mc.TwoLayerTrack(39.8, 5.81e8, 7.35e4, 362.0, 1.72e8, 2.33e5)
    for track, fields in ((lumped, ("mass", "stiffness", "damping")),
                          (two, ("rail_mass", "pad_stiffness", "pad_damping", "sleeper_mass",
                                 "ballast_stiffness", "ballast_damping")),
                          (two.equivalent(), ("a", "b")),
                          (mc.TwoLayerTrack.uic60_medium(), ("rail_mass", "ballast_damping"))):
        t2 = roundtrip(track)
        for f in fields:
            np.testing.assert_array_equal(getattr(t2, f), getattr(track, f))
        for m in ("A", "B", "C"):
            np.testing.assert_array_equal(getattr(t2.state_space, m), getattr(track.state_space, m))
        assert_same_run(mc.ImpactModel(track=track, excitation=mc.DippedJoint(0.02, 0.1, 0.15)),
                        mc.ImpactModel(track=t2, excitation=mc.DippedJoint(0.02, 0.1, 0.15)))


def test_discrete_support_track_and_its_properties_roundtrip(discrete):
    d2 = roundtrip(discrete)
    assert (d2.bays, d2.elements_per_bay, d2.spacing) == (discrete.bays, discrete.elements_per_bay,
                                                          discrete.spacing)
    assert (d2.mass != discrete.mass).nnz == 0 and (d2.stiffness != discrete.stiffness).nnz == 0
    rail = roundtrip(mc.RailProperties(2.0e11, 0.8e11, 7800.0, 7e-3, 3e-5, 0.4, 0.02))
    assert (rail.youngs_modulus, rail.loss_factor, rail.area) == (2.0e11, 0.02, 7e-3)
    support = roundtrip(mc.SupportProperties(3e8, 0.2, 150.0, 4e7, 0.9, 0.65))
    assert (support.pad_stiffness, support.sleeper_spacing, support.ballast_loss_factor) == \
        (3e8, 0.65, 0.9)


def test_modal_track_roundtrip(discrete):
    mt = discrete.modal_track(2000.0, excitation_origin=4.1)
    mt2 = roundtrip(mt)
    for f in ("omega", "damping", "rail_shapes", "element_length", "shear_parameter",
              "excitation_origin", "end_margin", "length", "mode_count", "residual_band",
              "has_residual_flexibility"):
        np.testing.assert_array_equal(getattr(mt2, f), getattr(mt, f))
    assert mt.has_residual_flexibility  # the default of modal_track
    off = roundtrip(discrete.modal_track(2000.0, include_residual=False))
    assert not off.has_residual_flexibility and off.residual_band.size == 0
    bare = roundtrip(_core.DiscreteSupportTrack.modal_track(
        discrete, _core.BandLimit.max_frequency_hz(2000.0), discrete.default_excitation_origin))
    assert isinstance(bare, _core.ModalTrack) and bare.mode_count == mt.mode_count
    e = mc.DippedJoint(0.02, 0.1, 0.15)
    assert_same_run(mc.ImpactModel(track=mt, excitation=e), mc.ImpactModel(track=mt2, excitation=e))


def test_wheels_and_contact_roundtrip():
    rep = mc.ModalWheel.representative()
    omega = np.array([0.0, 2 * np.pi * 1200.0, 2 * np.pi * 2600.0])
    phi = np.array([1 / np.sqrt(600.0), 0.06, -0.04])
    hub = mc.ModalWheel.from_modes(omega, phi, [0.0, 1e-3, 2e-4], load_shapes=[phi[0], 0.01, 0.02])
    residual = hub.with_residual_flexibility(1.1e-10, 0.3e-10)
    for wheel in (rep, mc.ModalWheel(500.0, [1000.0, 3000.0], [200.0, 100.0], 1e-3), hub,
                  residual):
        w2 = roundtrip(wheel)
        for f in ("omega", "contact_shapes", "damping", "load_shapes", "load_at_contact",
                  "residual_flexibility", "load_residual_flexibility",
                  "has_residual_flexibility"):
            np.testing.assert_array_equal(getattr(w2, f), getattr(wheel, f))
        assert_same_run(mc.ImpactModel(wheel=wheel, excitation=mc.StepJoint(2e-4, 0.1)),
                        mc.ImpactModel(wheel=w2, excitation=mc.StepJoint(2e-4, 0.1)))
    c = mc.HertzContact(8.7e10)
    assert roundtrip(c).c_h == c.c_h


# ------------------------------------------------------------------ model and result
def test_impact_model_roundtrip_simulates_identically_with_both_integrators():
    model = mc.ImpactModel(mc.ModalWheel.representative(), mc.LumpedTrack(245.0, 1.5e8, 5.51e4),
                           mc.HertzContact(9e10), mc.GapJoint(0.03, 0.1) + mc.Excitation.harmonic(
                               5e-6, 0.04), load=8e4, speed=25.0, start=0.01)
    m2 = roundtrip(model)
    assert (m2.load, m2.speed, m2.start, m2.state_size) == (model.load, model.speed, model.start,
                                                            model.state_size)
    assert repr(m2) == repr(model)
    assert_same_run(model, m2)
    assert_same_run(model, m2, method="cvode", rtol=1e-7, output_dt=1e-5)


@pytest.mark.parametrize("method", ["rk4", "cvode"])
def test_impact_result_roundtrip_keeps_every_field(method):
    model = mc.ImpactModel(excitation=mc.GapJoint(0.04, 0.1))  # loses contact
    step = {"dt": DT} if method == "rk4" else {}
    res = model.simulate(T_END, method, output_dt=1e-5, **step)
    assert len(res.contact_loss_intervals) > 0
    r2 = roundtrip(res)
    for f in ("time", "contact_force", "wheel_displacement", "rail_displacement", "excitation",
              "in_contact", "contact_loss_intervals"):
        np.testing.assert_array_equal(getattr(r2, f), getattr(res, f))
    assert r2.in_contact.dtype == bool
    assert (r2.peak_force, r2.peak_time) == (res.peak_force, res.peak_time)
    assert r2.stats_dict() == res.stats_dict()
    assert r2.low_pass_peak() == res.low_pass_peak()
