"""The accuracy studies through the Python API (numerics in C++; see cpp/tests/accuracy/test_accuracy.cpp)."""

import csv
import json
import re

import numpy as np
import pytest

import modalcpp as mc
from modalcpp.__main__ import main
from quoted import document


@pytest.fixture(scope="module")
def smooth_model():
    # contact never lost: 1 um roughness of 80 mm wavelength
    return mc.ImpactModel(excitation=mc.Excitation.harmonic(1e-6, 0.08))


@pytest.fixture(scope="module")
def dipped_model():
    return mc.ImpactModel(excitation=mc.DippedJoint(0.02, 0.5, 0.5))


def test_compare_with_itself_is_exactly_zero(dipped_model):
    r = dipped_model.simulate(0.02, dt=2e-6)
    c = mc.accuracy.compare(r, r)
    assert not c.interpolated
    assert c.force.max_abs == 0.0 and c.force.rms_abs == 0.0 and c.peak_force_relative == 0.0
    assert c.wheel_displacement.max_abs == 0.0 and c.rail_displacement.max_abs == 0.0


def test_compare_on_different_grids_interpolates_and_says_so(dipped_model):
    a = dipped_model.simulate(0.02, dt=1e-6)
    b = dipped_model.simulate(0.02, method="cvode", rtol=1e-9, output_dt=3e-6)
    c = mc.accuracy.compare(a, b)
    assert c.interpolated and "interpol" in c.note
    assert 0 < c.peak_force_relative < 1e-4


def test_smooth_case_rk4_order_is_four(smooth_model):
    dts = [1.6e-5, 8e-6, 4e-6, 2e-6]
    # The default reference (CVODE BDF, rtol 1e-12) cannot resolve errors of ~1e-11: the
    # study must say so rather than report a converged order.
    limited = mc.accuracy.convergence_study(smooth_model, 0.01, dts=dts)
    assert limited.reference_limited
    # A fine RK4 reference (checked at twice its step) resolves them.
    ref = mc.accuracy.make_reference(smooth_model, 0.01, 1.6e-5, method="rk4", dt=1.25e-7)
    study = mc.accuracy.convergence_study(smooth_model, 0.01, dts=dts, reference=ref)
    assert not study.reference_limited
    orders = [r.observed_order for r in study.rows[1:]]
    assert len(orders) >= 3
    assert all(abs(p - 4) < 0.3 for p in orders), orders


def test_dipped_case_finest_rk4_matches_the_cvode_reference(dipped_model):
    study = mc.accuracy.convergence_study(dipped_model, 0.02, dts=[4e-6, 2e-6, 1e-6])
    assert study.rows[-1].peak_force_error < 1e-6
    assert study.breakpoints_in_window == 1
    # The verdict states the finest run's numbers (3 significant digits) and the outcome
    # they imply.
    fin = study.rows[-1]
    m = re.match(r"^(converged|not converged): at dt = (\S+) s the relative peak-force error "
                 r"is (\S+) (<=|>) target (\S+) \(max force error (\S+)\), last observed "
                 r"order (\S+)", study.verdict)
    assert m, study.verdict
    assert (m[1] == "converged") == study.converged
    assert study.converged == (fin.peak_force_error <= study.accuracy and fin.observed_order > 0)
    for text, value in ((m[2], fin.dt), (m[3], fin.peak_force_error), (m[5], study.accuracy),
                        (m[6], fin.max_force_error), (m[7], fin.observed_order)):
        assert float(text) == pytest.approx(value, rel=5e-3), (text, value)
    assert (m[4] == "<=") == (fin.peak_force_error <= study.accuracy)


def test_cvode_error_falls_with_tolerance_on_smooth_case(smooth_model, dipped_model):
    """The README: with the default atol the achieved error tracks rtol, the peak force
    within 5.7 x rtol (the worst of the seven cases of docs/accuracy.md; measured here:
    0.002-0.07 x on the smooth case, 0.008-2.4 x on the dipped joint)."""
    assert "the peak force is within 5.7 x rtol" in document("README.md")
    study = mc.accuracy.tolerance_study(smooth_model, 0.01, rtols=[1e-5, 1e-6, 1e-7, 1e-8])
    errs = [r.peak_force_error for r in study.rows]
    assert all(b < a for a, b in zip(errs, errs[1:])), errs
    assert all(0 < r.peak_force_error <= 5.7 * r.rtol for r in study.rows), errs
    dipped = mc.accuracy.tolerance_study(dipped_model, 0.02, rtols=[1e-5, 1e-6, 1e-7, 1e-8])
    assert all(0 < r.peak_force_error <= 5.7 * r.rtol for r in dipped.rows), \
        [r.peak_force_error / r.rtol for r in dipped.rows]


def test_work_precision_and_recommendation(dipped_model):
    wp = mc.accuracy.work_precision(dipped_model, 0.02, dts=[8e-6, 4e-6], rtols=[1e-6, 1e-8],
                                    variants=["adams"])
    assert {p.method for p in wp.points} == {"rk4", "cvode-adams"}
    rec = wp.recommend(1e-3)
    assert rec.best.found and rec.text


@pytest.mark.parametrize(
    "call, pattern",
    [
        (lambda m: mc.accuracy.convergence_study(m, 0.01, dts=[]), "^dts:"),
        (lambda m: mc.accuracy.convergence_study(m, 0.01, dts=[1e-6, 2e-6]), "^dts:"),
        (lambda m: mc.accuracy.convergence_study(m, 0.01, dts=[0.02]), "^dts:"),
        (lambda m: mc.accuracy.tolerance_study(m, 0.01, rtols=[1e-16]), "^rtols:"),
        (lambda m: mc.accuracy.tolerance_study(m, 0.01, rtols=[0.5, 2.0]), "^rtols:"),
        (lambda m: mc.accuracy.tolerance_study(m, 0.01, rtols=[1e-6], variant="rk45"), "^variant:"),
    ],
)
def test_bad_arguments(smooth_model, call, pattern):
    with pytest.raises(ValueError, match=pattern):
        call(smooth_model)


def test_reference_from_another_model_is_refused(smooth_model, dipped_model):
    ref = mc.accuracy.make_reference(dipped_model, 0.01, 1e-5)
    with pytest.raises(ValueError, match="^reference: computed from a different model"):
        mc.accuracy.convergence_study(smooth_model, 0.01, dts=[1e-5, 5e-6], reference=ref)


def test_accuracy_command(tmp_path, capsys):
    assert main(["accuracy", "--t-end", "0.02", "--dts", "1.6e-5", "8e-6", "4e-6",
                 "--rtols", "1e-5", "1e-7", "--variants", "adams", "--out", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "target relative peak-force error" in out
    for name in ("convergence.csv", "tolerance.csv", "work_precision.csv", "accuracy.json",
                 "work_precision.png", "convergence.png"):
        assert (tmp_path / name).stat().st_size > 100, name
    data = json.loads((tmp_path / "accuracy.json").read_text())
    assert len(data["convergence"]["rows"]) == 3
    np.testing.assert_allclose([r["dt"] for r in data["convergence"]["rows"]], [1.6e-5, 8e-6, 4e-6])
    # simulate(accuracy=--target) with RK4 and each variant (the same C++ search as
    # model.simulate(accuracy=...)): setting, estimate <= target, error against the
    # study's reference within twice the estimate, cost.
    assert "simulate(accuracy=0.0001)" in out and "use simulate_to_accuracy" in out
    with (tmp_path / "target_runs.csv").open() as f:
        rows = list(csv.DictReader(f))
    assert [r["method"] for r in rows] == ["rk4", "cvode-adams"]
    for r in rows:
        assert r["reached"] == "True"
        assert float(r["error_estimate"]) <= 1e-4
        assert float(r["error_vs_reference"]) <= 2 * float(r["error_estimate"])
        assert int(r["rhs_evaluations"]) > 0
    assert float(rows[0]["dt"]) == pytest.approx(4e-6)  # first triple on the 1.6e-5 s grid
