"""simulate(method="cvode", linear_solver=..., vector_ops=...): the structured Newton
solver, Eigen's dense LU and SUNDIALS' dense solver solve the same Newton systems (the
results agree to the tolerance); modalcpp's vector kernels give SUNDIALS' serial vector's numbers bit for bit; bad
names and options of the wrong method are refused."""

import numpy as np
import pytest

import modalcpp as mc
from modalcpp.cases import ImpactCase

T_END, OUTPUT_DT, RTOL = 0.025, 1e-5, 1e-7


@pytest.fixture(scope="module")
def model():
    return ImpactCase().model()


@pytest.fixture(scope="module")
def runs(model):
    return {(ls, vo): model.simulate(T_END, "cvode", rtol=RTOL, output_dt=OUTPUT_DT,
                                     linear_solver=ls, vector_ops=vo)
            for ls in ("structured", "dense", "sundials_dense")
            for vo in ("modalcpp", "sundials")}


@pytest.mark.parametrize("linear_solver", ["dense", "sundials_dense"])
def test_the_dense_solvers_agree_with_the_structured_one(runs, linear_solver):
    a, b = runs[("structured", "modalcpp")], runs[(linear_solver, "modalcpp")]
    peak = a.peak_force
    # Different round-off in the Newton solves changes CVODE's step sequence: the results
    # agree to the accuracy the tolerance gives (~10 rtol here, docs/accuracy.md), not bit
    # for bit.
    assert np.abs(a.contact_force - b.contact_force).max() / peak < 30 * RTOL
    assert not np.array_equal(a.contact_force, b.contact_force)  # the option took effect


@pytest.mark.parametrize("linear_solver", ["structured", "dense", "sundials_dense"])
def test_modalcpp_vector_kernels_are_bit_identical_to_sundials(runs, linear_solver):
    a, b = runs[(linear_solver, "modalcpp")], runs[(linear_solver, "sundials")]
    assert np.array_equal(a.contact_force, b.contact_force)
    assert a.stats.steps == b.stats.steps


def test_eigen_and_sundials_dense_lu_differ_in_round_off_only(runs):
    a, b = runs[("dense", "modalcpp")], runs[("sundials_dense", "modalcpp")]
    assert np.abs(a.contact_force - b.contact_force).max() / a.peak_force < 30 * RTOL


@pytest.mark.parametrize("name, value", [("linear_solver", "lu"), ("vector_ops", "openmp")])
def test_unknown_names_are_refused(model, name, value):
    with pytest.raises(ValueError, match=f"^{name}: must be"):
        model.simulate(0.001, "cvode", output_dt=1e-5, **{name: value})


@pytest.mark.parametrize("name, value", [("linear_solver", "dense"), ("vector_ops", "sundials")])
def test_solver_options_belong_to_cvode(model, name, value):
    with pytest.raises(TypeError, match=f"^{name}:"):
        model.simulate(0.001, "rk4", **{name: value})
    with pytest.raises(TypeError, match=f"^{name}: cannot be combined with accuracy="):
        model.simulate(0.001, "cvode", accuracy=1e-3, **{name: value})
