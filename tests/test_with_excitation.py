"""ImpactModel.with_excitation (issue 23, short cases' set-up): a model derived with another
excitation simulates bit for bit as the model built from scratch with it, on a fixed-point
and on a moving modal track, with RK4 and CVODE; it keeps the base model's parts and
shares its stability limit; bad input is refused naming the argument."""

import pickle

import numpy as np
import pytest

import modalcpp as mc


@pytest.fixture(scope="module")
def modal_track():
    return mc.DiscreteSupportTrack(bays=20, elements_per_bay=12).modal_track(3000.0)


def _same(a, b):
    for name in ("time", "contact_force", "wheel_displacement", "rail_displacement",
                 "excitation"):
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name), err_msg=name)
    assert a.peak_force == b.peak_force


@pytest.mark.parametrize("track", ["two-layer", "modal"])
def test_derived_model_runs_as_a_fresh_one(track, modal_track):
    tr = mc.TwoLayerTrack.uic60_medium() if track == "two-layer" else modal_track
    base = mc.ImpactModel(track=tr, excitation=mc.DippedJoint(0.02, 0.5, 0.6))
    limit = base.rk4_stability_limit
    rng_cases = [mc.StepJoint(-1e-3, 0.1), mc.GapJoint(0.02, 0.1), mc.Excitation()]
    for exc in rng_cases:
        derived = base.with_excitation(exc)
        fresh = mc.ImpactModel(track=tr, excitation=exc)
        assert derived.excitation is exc and derived.track is base.track
        assert derived.rk4_stability_limit.dt == limit.dt == fresh.rk4_stability_limit.dt
        _same(derived.simulate(0.006, dt=2e-5), fresh.simulate(0.006, dt=2e-5))
        _same(derived.simulate(0.006, "cvode", rtol=1e-6),
              fresh.simulate(0.006, "cvode", rtol=1e-6))
    # The base model is unchanged.
    _same(base.simulate(0.006, dt=2e-5),
          mc.ImpactModel(track=tr, excitation=mc.DippedJoint(0.02, 0.5, 0.6)).simulate(
              0.006, dt=2e-5))


def test_derived_model_pickles_as_its_parts():
    derived = mc.ImpactModel().with_excitation(mc.StepJoint(-1e-3, 0.1))
    again = pickle.loads(pickle.dumps(derived))
    _same(again.simulate(0.005, dt=2e-5), derived.simulate(0.005, dt=2e-5))


def test_bad_input_is_refused():
    with pytest.raises(TypeError, match="^excitation:"):
        mc.ImpactModel().with_excitation(0.5)
    bogie = mc.ImpactModel(track=mc.DiscreteSupportTrack(bays=20).modal_track(3000.0),
                           load=[1e5, 1e5], offsets=[0.0, -2.5])
    with pytest.raises(TypeError, match="^with_excitation:"):
        bogie.with_excitation(mc.StepJoint(-1e-3, 0.1))
