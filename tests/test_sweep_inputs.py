"""Sweep inputs that used to be accepted as nonsense (issue 24, item 8): an empty grid
dict ran one default case, a metric returning '1.5' or True became 1.5 or 1.0."""

import fractions

import numpy as np
import pytest

import modalcpp as mc
import store_helpers as s
import sweep_helpers as h


def run(grid, **kw):
    return mc.sweep(h.BASE, grid, t_end=s.T_END, dt=s.DT, progress=False, **kw)


def test_an_empty_grid_dict_is_refused_and_one_default_case_is_spelled_out():
    with pytest.raises(ValueError, match=r"^grid: an empty dict varies nothing; give name -> "
                                         r"values, or \[\{\}\] for one case"):
        run({})
    one = run([{}])
    assert len(one) == 1 and one.status.iloc[0] == "ok"
    direct = h.BASE.model().simulate(s.T_END, dt=s.DT, output_dt=s.DT)
    assert one.peak_force.iloc[0] == direct.peak_force
    empty = run({"angle_mrad": []})  # a name with no values: no cases, an empty table
    assert len(empty) == 0


NOT_REAL = {
    "str": "1.5",
    "bool": True,
    "numpy bool": np.bool_(False),
    "None": None,
    "list": [1.0],
    "1-d array": np.array([1.0]),
    "complex": 1.5 + 0j,
    "numpy complex": np.complex128(1.5),
    "bytes": b"1.5",
    "0-d bool array": np.array(True),
    "0-d str array": np.array("1.5"),
}


@pytest.mark.parametrize("name", list(NOT_REAL))
def test_a_metric_that_does_not_return_a_real_number_fails_its_case(name, tmp_path):
    value = NOT_REAL[name]
    df = run([{"angle_mrad": 20.0}], metrics={"m": lambda r: value})
    assert df.status.iloc[0] == "failed"
    assert df.error.iloc[0].startswith(f"TypeError: metrics: 'm' returned {type(value).__name__}")
    assert df.error.iloc[0].endswith("a metric must return a real number (int, float or a "
                                     "numpy real scalar)")
    assert np.isnan(df.m.iloc[0]) and np.isnan(df.peak_force.iloc[0])
    # stored and read back as the same failure
    stored = run([{"angle_mrad": 20.0}], metrics={"m": lambda r: value}, store=tmp_path / "s")
    again = run([{"angle_mrad": 20.0}], metrics={"m": lambda r: value}, store=tmp_path / "s")
    assert again.attrs["computed"] == 0 and again.error.iloc[0] == stored.error.iloc[0]


REAL = {
    "int": (2, 2.0),
    "float": (1.5, 1.5),
    "numpy float32": (np.float32(1.5), 1.5),
    "numpy int64": (np.int64(-3), -3.0),
    "0-d array": (np.array(2.5), 2.5),
    "fraction": (fractions.Fraction(3, 2), 1.5),
    "nan": (float("nan"), float("nan")),
}


@pytest.mark.parametrize("name", list(REAL))
def test_a_metric_returning_a_real_number_is_recorded_as_a_float(name):
    value, expected = REAL[name]
    df = run([{"angle_mrad": 20.0}], metrics={"m": lambda r: value})
    assert df.status.iloc[0] == "ok" and df.error.iloc[0] == ""
    got = df.m.iloc[0]
    assert type(got) in (float, np.float64)
    assert got == expected or (np.isnan(expected) and np.isnan(got))
