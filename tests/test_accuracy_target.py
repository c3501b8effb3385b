"""simulate(accuracy=...): the estimate meets the target and is honest (issue 10: the true
error, against a much finer RK4 reference, is at most twice the estimate) on the seven
cases of the tolerance table, for targets 1e-3, 1e-4 and 1e-6, RK4 and CVODE (BDF,
Adams); an impossible target raises SolverError with what was reached; options that the
target chooses are refused; the estimate survives pickling. (The C++ function:
cpp/tests/accuracy/test_accuracy_target.cpp.)"""

import pickle

import numpy as np
import pytest

import modalcpp as mc
from accuracy_target_cases import (CASES, METHODS, OUTPUT_DT, TARGETS, measure,
                                   model_and_reference)


@pytest.mark.parametrize("case", list(CASES))
def test_reference_is_converged(case):
    _, _, ref = model_and_reference(case)
    # Its self-estimate (the difference from twice its step: the error of that run,
    # ~15 x its own) is far below the smallest target checked.
    assert ref.estimated_max_force_error < 0.05 * min(TARGETS)


def _slow_if_heavy(case, target, method):
    # CVODE at rtol ~1e-9 on the moving modal track: 5-10 s each (measured; the other
    # combinations take 1 ms to 0.6 s).
    heavy = case.startswith("modal track") and target < 1e-5 and method == "cvode"
    return [pytest.mark.slow] if heavy else []


@pytest.mark.parametrize("case, target, method, variant", [
    pytest.param(c, t, m, v, marks=_slow_if_heavy(c, t, m))
    for c in CASES for t in TARGETS for m, v in METHODS])
def test_estimate_meets_the_target_and_is_honest(case, target, method, variant):
    row = measure(case, target, method, variant)
    res = row["run"].result
    print(f"\n{case}, {row['method']}, target {target:g}: dt {row['dt']:.3g} rtol "
          f"{row['rtol']:.3g} estimate {row['estimate']:.3g} true {row['true_error']:.3g} "
          f"({row['runs']} runs, {row['rhs_evaluations']} rhs, {row['wall_time']:.2f} s)")
    assert res.error_estimate == row["estimate"] <= target
    assert row["true_error"] <= 2 * row["estimate"]
    assert row["method"] == res.stats.method


def test_simulate_with_accuracy_returns_the_estimated_run():
    model, t_end, _ = model_and_reference("dipped joint 20 mrad")
    res = model.simulate(t_end, accuracy=1e-4)
    run = mc.accuracy.simulate_to_accuracy(model, t_end, 1e-4)
    assert isinstance(res.error_estimate, float) and res.error_estimate <= 1e-4
    # The same C++ function: the same run, bit for bit.
    assert res.error_estimate == run.error_estimate
    np.testing.assert_array_equal(res.contact_force, run.result.contact_force)
    np.testing.assert_allclose(np.diff(res.time), OUTPUT_DT, rtol=1e-9)  # default grid
    cv = model.simulate(t_end, "cvode", variant="adams", accuracy=1e-4, output_dt=2e-5)
    assert cv.stats.method == "cvode-adams" and cv.error_estimate <= 1e-4
    np.testing.assert_allclose(np.diff(cv.time), 2e-5, rtol=1e-9)
    assert model.simulate(t_end, dt=2e-6).error_estimate is None
    back = pickle.loads(pickle.dumps(res))
    assert back.error_estimate == res.error_estimate
    assert back.summary()["error_estimate"] == res.error_estimate
    assert pickle.loads(pickle.dumps(model.simulate(0.001))).error_estimate is None


@pytest.mark.parametrize("method", ["rk4", "cvode"])
def test_an_impossible_target_raises_with_what_was_reached(method):
    model, t_end, _ = model_and_reference("dipped joint 20 mrad")
    with pytest.raises(mc.SolverError, match=r"^accuracy target 1e-14 not reached: the best "
                                             r"error estimate is \d"):
        model.simulate(t_end, method, accuracy=1e-14)


def test_the_cost_cap_and_refinements_are_reported():
    model, t_end, _ = model_and_reference("dipped joint 20 mrad")
    with pytest.raises(mc.SolverError, match="cost cap"):
        mc.accuracy.simulate_to_accuracy(model, t_end, 1e-6, max_rhs_evaluations=1e4)
    with pytest.raises(mc.SolverError, match="refinements"):
        mc.accuracy.simulate_to_accuracy(model, t_end, 1e-9, max_refinements=0)
    run = mc.accuracy.simulate_to_accuracy(model, t_end, 1e-6)
    assert run.rhs_evaluations == sum(t.rhs_evaluations for t in run.trials)
    assert run.estimates >= 1 and run.output_dt == OUTPUT_DT and "rk4 dt=" in run.description


@pytest.mark.parametrize(
    "kwargs, error, pattern",
    [
        (dict(dt=1e-6), TypeError, "^dt: cannot be combined with accuracy="),
        (dict(method="cvode", rtol=1e-6), TypeError, "^rtol: cannot be combined"),
        (dict(method="cvode", atol=1e-9), TypeError, "^atol: cannot be combined"),
        (dict(check_stability=False), TypeError, "^check_stability: cannot be combined"),
        (dict(method="rk4", variant="adams"), TypeError, "^variant:"),
        (dict(accuracy=0.0), ValueError, "^accuracy:"),
        (dict(accuracy=-1e-4), ValueError, "^accuracy:"),
        (dict(accuracy=float("nan")), ValueError, "^accuracy:"),
        (dict(accuracy=2.0), ValueError, "^accuracy:"),
        (dict(accuracy="tight"), TypeError, "^accuracy:"),
        (dict(output_dt=1.0), ValueError, "^output_dt:"),
    ],
)
def test_bad_options(kwargs, error, pattern):
    model = mc.ImpactModel()
    kw = {"accuracy": 1e-4, **kwargs}
    with pytest.raises(error, match=pattern):
        model.simulate(0.01, **kw)


def test_accuracy_function_bad_options():
    model = mc.ImpactModel()
    for kw, pattern in ((dict(max_refinements=-1), "^max_refinements:"),
                        (dict(max_rhs_evaluations=0.0), "^max_rhs_evaluations:"),
                        (dict(safety=0.0), "^safety:"), (dict(check_factor=200.0), "^check_factor:"),
                        (dict(method="euler"), "^method:")):
        with pytest.raises(ValueError, match=pattern):
            mc.accuracy.simulate_to_accuracy(model, 0.01, 1e-4, **kw)


def test_a_result_pickled_before_error_estimate_still_loads():
    impl = mc.ImpactModel().simulate(0.001)._impl
    state = impl.__getstate__()
    assert len(state) == 11 and state[10] is None
    old = mc._core.ImpactResult.__new__(mc._core.ImpactResult)
    old.__setstate__(state[:10])
    assert old.error_estimate is None and old.peak_force == impl.peak_force


def test_recommend_for_a_model_runs_the_same_machinery():
    model, t_end, _ = model_and_reference("step down 1 mm")
    rec = mc.accuracy.recommend(model, 1e-4, t_end=t_end, variants=["adams"])
    assert [r.method for r in rec.target_runs] == ["rk4", "cvode-adams"] and not rec.failures
    alone = model.simulate(t_end, "cvode", variant="adams", accuracy=1e-4)
    assert rec.target_runs[1].error_estimate == alone.error_estimate
    np.testing.assert_array_equal(rec.target_runs[1].result.contact_force, alone.contact_force)
    assert rec.best.rhs_evaluations == min(r.rhs_evaluations for r in rec.target_runs)
    assert "simulate_to_accuracy" in rec.text and rec.best.label in rec.text
    with pytest.raises(TypeError, match="^t_end:"):
        mc.accuracy.recommend(model, 1e-4)
