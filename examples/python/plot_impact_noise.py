"""
From impact to noise: equivalent roughness and sound power
==========================================================

``modalcpp.acoustics`` turns an impact force into noise by the hybrid method of Wu and
Thompson (J. Sound Vib. 251 (2002) and 267 (2003)): the contact force spectrum over the
linear model's total receptance (wheel, rail and linearised contact) gives an equivalent
roughness, in one-third-octave wavelength bands (dB re 1 um), and the same force drives a
frequency-domain model of the rail's and the wheel's sound power (dB re 1e-12 W), the
kind of model TWINS is. :doc:`/acoustics` gives every formula and its source.

Here the letter's dipped joint (20 mrad) at 80 and 120 km/h, the event spread over
100 m of track (``per_length=100``) to compare with the ISO 3095 limit roughness.
Coarse setting: RK4 at 4 us for the joint passed plus 20 ms.
"""

import matplotlib.pyplot as plt
import numpy as np

import modalcpp as mc

ac = mc.acoustics
joint = mc.DippedJoint(total_angle=0.02, half_length=0.5, position=0.6)
roughness, power = {}, {}
for kmh in (80.0, 120.0):
    model = mc.ImpactModel(excitation=joint, speed=kmh / 3.6)
    t_end = (0.6 + 0.5) / model.speed + 0.02  # s: the joint passed, then 20 ms
    res = model.simulate(t_end, "rk4", dt=4e-6, output_dt=4e-6)
    roughness[kmh] = ac.equivalent_roughness(res, model, per_length=100.0,
                                             accept_loss_of_contact=True)
    power[kmh] = ac.impact_noise(res, model, f_min_hz=50.0, f_max_hz=5000.0,
                                 per_length=100.0, accept_loss_of_contact=True)
    print(f"{kmh:g} km/h: peak {res.peak_force / 1e3:.1f} kN; sound power "
          f"rail {power[kmh].rail_total_dba:.1f} dB(A), wheel "
          f"{power[kmh].wheel_total_dba:.1f} dB(A), total "
          f"{power[kmh].total_dba:.1f} dB(A)")
limit = ac.iso3095_limit()

# %%
# Equivalent roughness and sound power
# ------------------------------------

fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.3), layout="constrained")
for k, kmh in enumerate(roughness):
    r = roughness[kmh]
    left.semilogx(np.asarray(r.wavelength) * 1e3, r.level_db, "o-", ms=3,
                  color=f"C{k}", label=f"{kmh:g} km/h")
    p = power[kmh]
    right.semilogx(p.bands.nominal_hz, p.rail_db, "-", color=f"C{k}",
                   label=f"rail, {kmh:g} km/h")
    right.semilogx(p.bands.nominal_hz, p.wheel_db, "--", color=f"C{k}",
                   label=f"wheel, {kmh:g} km/h")
left.semilogx(np.asarray(limit.wavelength) * 1e3, limit.level_db, "k--",
              label="ISO 3095 limit")
left.invert_xaxis()
left.set(xlabel="wavelength (mm)", ylabel="dB re 1 um (per 100 m)",
         title="equivalent roughness of the dip")
right.set(xlabel="frequency (Hz, one-third octaves)",
          ylabel="sound power (dB re 1e-12 W)", title="rail and wheel")
for ax in (left, right):
    ax.grid(alpha=0.3, which="both")
    ax.legend(loc="lower left", fontsize=8)
