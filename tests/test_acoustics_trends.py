"""The trends Wu & Thompson report, in coarse form (benchmarks/acoustics_trends.py runs
50-200 km/h in full): the A-weighted sound energy of one event (rail + wheel) of a 50 mm
flat rises about 20 log10 V, doubling the wheel load adds about 3 dB, and so does the
20 mrad dip of the default case. Every run ends 50 ms after the event: the
representative wheel's modes (damping 1e-4) ring far longer, so the record decides how
much of the ring-down counts and must be the same at every speed."""

import math

import numpy as np
import pytest

import modalcpp as mc

ac = mc.acoustics


def event_energy_dba(excitation, x_end, speed_kmh, load=1e5, per_length=100.0):
    """10 log10 of the A-weighted sound energy of the run (dB re 1e-12 J): the power
    averaged over per_length / V times that time. The run ends 50 ms after the wheel
    passes x_end (m) at every speed."""
    v = speed_kmh / 3.6
    model = mc.ImpactModel(excitation=excitation, speed=v, load=load)
    res = model.simulate(x_end / v + 0.05, dt=2e-6, output_dt=2e-6)
    sp = ac.impact_noise(res, model, f_min_hz=50.0, f_max_hz=10000.0, per_length=per_length,
                         accept_loss_of_contact=True)
    return sp.total_dba + 10 * math.log10(per_length / v)


def test_flat_noise_rises_about_20_log_v_and_doubling_the_load_adds_about_3_db():
    flat = lambda: mc.WheelFlat(0.05, 0.3)
    lo, hi = event_energy_dba(flat(), 0.35, 50.0), event_energy_dba(flat(), 0.35, 200.0)
    slope = (hi - lo) / math.log10(4.0)
    light = event_energy_dba(flat(), 0.35, 100.0, load=5e4)
    heavy = event_energy_dba(flat(), 0.35, 100.0, load=1e5)
    print(f"\nflat: {slope:.1f} dB per decade of speed; doubling the load {heavy - light:+.2f} dB")
    assert 15.0 < slope < 30.0
    assert 1.5 < heavy - light < 4.5


def test_joint_noise_rises_about_20_log_v():
    dip = lambda: mc.DippedJoint(0.02, 0.5, 0.6)
    lo, hi = event_energy_dba(dip(), 1.1, 50.0), event_energy_dba(dip(), 1.1, 200.0)
    slope = (hi - lo) / math.log10(4.0)
    print(f"\ndip: {slope:.1f} dB per decade of speed")
    assert 15.0 < slope < 30.0
