"""
The letter's Fig. 7: a wheel rolling over a dipped rail joint
=============================================================

The letter's Example 3: the representative wheel (600 kg and twelve radial modes from
1.15 to 4.95 kHz; representative values, not a measured wheel) rolls at 120 km/h over a
parabolic dipped joint of 20 mrad total angle on the UIC60 equivalent track, under a
static load of 100 kN, with a Hertzian contact that may lose contact. The run starts from
static equilibrium, the wheel's modal initial conditions from the letter's transform.

RK4 with a step of 1 us over 30 ms (30 000 steps, a few milliseconds) gives the force
history and its spectrum, whose troughs lie at the resonances of the wheel's modes.
"""

import matplotlib.pyplot as plt
import numpy as np

import modalcpp as mc

wheel = mc.ModalWheel.representative()
model = mc.ImpactModel(
    wheel=wheel,
    track=mc.TwoLayerTrack.uic60_medium(),
    contact=mc.HertzContact(c_h=9.41e10),  # N/m^1.5
    # total angle (rad), half length (m), position of the kink (m)
    excitation=mc.DippedJoint(total_angle=0.02, half_length=0.5,
                              position=0.6),
    load=1e5,  # N
    speed=120 / 3.6,  # m/s
)
res = model.simulate(0.03, method="rk4", dt=1e-6)
print(f"peak force {res.peak_force / 1e3:.1f} kN "
      f"at {res.peak_time * 1e3:.2f} ms; "
      f"{len(res.contact_loss_intervals)} loss(es) of contact; "
      f"{res.stats.steps} RK4 steps")

# %%
# CVODE (BDF, with a root function on the compression and stops at the joint's kinks)
# gives the same peak:

cvode = model.simulate(0.03, method="cvode", rtol=1e-8)
print(f"CVODE peak {cvode.peak_force / 1e3:.1f} kN, relative difference "
      f"{abs(cvode.peak_force / res.peak_force - 1):.1e}, "
      f"{cvode.stats.steps} steps")

# %%
# The force and its spectrum
# --------------------------

freq, amp = res.spectrum(window="hann")  # Hz, N
fig, (top, bottom) = plt.subplots(2, 1, figsize=(8, 6),
                                  layout="constrained")
top.plot(res.time * 1e3, res.contact_force / 1e3, "k-", lw=1)
top.axhline(1e5 / 1e3, color="0.6", lw=0.8, ls="--")  # the static load
top.set(xlabel="time (ms)", ylabel="contact force (kN)",
        title="20 mrad dipped joint at 120 km/h (Fig. 7)")
top.grid(alpha=0.3)
band = (freq > 0) & (freq <= 6000)
bottom.semilogy(freq[band], amp[band], "k-", lw=0.8)
flexible = ~np.asarray(wheel.is_rigid)
for f_hz in np.asarray(wheel.omega)[flexible] / (2 * np.pi):  # the flexible modes
    bottom.axvline(f_hz, color="C3", lw=0.6, alpha=0.5)
bottom.set(xlabel="frequency (Hz)", ylabel="amplitude (N)",
           title="spectrum (Hann window); red: the wheel's modes")
bottom.grid(alpha=0.3, which="both")
