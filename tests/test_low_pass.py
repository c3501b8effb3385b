"""ImpactResult.low_pass_force / low_pass_peak against scipy.signal.filtfilt and butter."""

import numpy as np
import pytest
from scipy import signal

import modalcpp as mc


@pytest.fixture(scope="module")
def joint_run():
    model = mc.ImpactModel(excitation=mc.DippedJoint(0.03, 0.3, 0.35))
    return model.simulate(0.03, dt=1e-6, output_dt=1e-5)


@pytest.mark.parametrize("cutoff", [100.0, 40.0, 2500.0])
def test_low_pass_force_equals_scipy_filtfilt_of_a_butterworth(joint_run, cutoff):
    b, a = signal.butter(2, cutoff, fs=1e5)
    expected = signal.filtfilt(b, a, joint_run.contact_force)
    got = joint_run.low_pass_force(cutoff)
    assert got.shape == expected.shape
    np.testing.assert_allclose(got, expected, rtol=0, atol=1e-9 * joint_run.peak_force)
    assert joint_run.low_pass_peak(cutoff) == got.max()


def test_the_p2_force_lies_between_the_load_and_the_peak(joint_run):
    p2 = joint_run.low_pass_peak()  # default cut-off 100 Hz
    assert p2 == joint_run.low_pass_peak(100.0)
    assert 1e5 < p2 < joint_run.peak_force


def test_low_pass_refuses_a_non_uniform_grid_and_a_bad_cutoff(joint_run):
    every_step = mc.ImpactModel(excitation=mc.DippedJoint(0.03, 0.3, 0.35)).simulate(
        0.002, method="cvode")
    with pytest.raises(ValueError, match="^time: is not a uniform grid.*simulate with output_dt"):
        every_step.low_pass_force(100.0)
    with pytest.raises(ValueError, match="^cutoff_hz: must be below the Nyquist"):
        joint_run.low_pass_force(6e4)
    with pytest.raises(ValueError, match="^cutoff_hz:"):
        joint_run.low_pass_peak(-1.0)
