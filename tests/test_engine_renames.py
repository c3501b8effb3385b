"""The renames of issue 19 in the engine (impact, integrate, accuracy): the new names work,
the old keyword spellings are refused with a TypeError naming the new one, renamed
attributes are gone."""

import pytest

import modalcpp as mc
from modalcpp.__main__ import main


@pytest.fixture(scope="module")
def model():
    return mc.ImpactModel(excitation=mc.DippedJoint(0.02, 0.5, 0.6))


def test_series_flexibility_replaces_the_model_method_residual_flexibility(model):
    assert model.series_flexibility(0.0) == 0.0
    assert not hasattr(model, "residual_flexibility")
    w = mc.ModalWheel.representative().with_residual_flexibility(1e-10, 0.4e-10)
    m = mc.ImpactModel(w)
    assert m.series_flexibility() == w.residual_flexibility == pytest.approx(1e-10)


def test_the_stability_limit_names_its_frequency_in_hz(model):
    lim = model.rk4_stability_limit
    assert 4950 < lim.frequency_hz < 5000 and not hasattr(lim, "frequency")


def test_the_accuracy_target_is_accuracy_everywhere(model):
    with pytest.raises(TypeError, match="^target: renamed to accuracy"):
        mc.accuracy.convergence_study(model, 0.01, dts=[1e-5, 5e-6], target=1e-6)
    with pytest.raises(TypeError, match="^target: renamed to accuracy"):
        mc.accuracy.recommend(model, target=1e-4, t_end=0.01)
    with pytest.raises(TypeError, match="^wp: renamed to model"):
        mc.accuracy.recommend(wp=model, accuracy=1e-4, t_end=0.01)
    with pytest.raises(TypeError, match="^accuracy: required"):
        mc.accuracy.recommend(model, t_end=0.01)
    wp = mc.accuracy.work_precision(model, 0.01, dts=[1e-5, 5e-6], rtols=[1e-6],
                                    variants=["adams"])
    with pytest.raises(TypeError, match="^model: got a work-precision study"):
        mc.accuracy.recommend(wp, 1e-3, t_end=0.01)
    rec = wp.recommend(1e-3)
    assert rec.accuracy == 1e-3 and not hasattr(rec, "target")
    assert isinstance(rec.reference_resolves_accuracy, bool)
    study = mc.accuracy.convergence_study(model, 0.01, dts=[1e-5, 5e-6], accuracy=1e-3,
                                          reference=wp.reference)
    assert study.accuracy == 1e-3 and not hasattr(study, "target")


def test_the_accuracy_command_takes_accuracy_and_names_it_for_target(capsys):
    with pytest.raises(SystemExit):
        main(["accuracy", "--target", "1e-4"])
    assert "--target: renamed to --accuracy" in capsys.readouterr().err
