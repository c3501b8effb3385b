"""ImpactResult's arrays are read-only views of the C++ result: no copy on access, the
same memory on every access, alive after the result object is gone, and equal to a copy."""

import gc

import numpy as np
import pytest

import modalcpp as mc

ARRAYS = ("time", "contact_force", "wheel_displacement", "rail_displacement", "excitation",
          "in_contact")


@pytest.fixture(scope="module")
def result():
    return mc.ImpactModel(excitation=mc.DippedJoint(0.02, 0.5, 0.6)).simulate(2e-3, dt=1e-6)


@pytest.mark.parametrize("name", ARRAYS)
def test_every_access_returns_the_same_read_only_memory(result, name):
    a, b = getattr(result, name), getattr(result, name)
    assert a.ctypes.data == b.ctypes.data  # a view of one buffer, not a fresh copy
    assert not a.flags.writeable
    with pytest.raises(ValueError, match="read-only"):
        a[0] = a[1]
    assert a.shape == (len(result.time),)
    assert a.dtype == (bool if name == "in_contact" else np.float64)


def test_a_view_outlives_its_result_and_a_copy_is_writable():
    res = mc.ImpactModel(excitation=mc.DippedJoint(0.02, 0.5, 0.6)).simulate(2e-3, dt=1e-6)
    force, expected = res.contact_force, np.array(res.contact_force)
    del res
    gc.collect()
    for _ in range(3):  # reuse freed memory, were the view dangling
        mc.ImpactModel().simulate(2e-3, dt=1e-6)
    np.testing.assert_array_equal(force, expected)
    expected[0] = -1.0  # np.array(...) is an independent, writable copy
    assert force[0] != -1.0
