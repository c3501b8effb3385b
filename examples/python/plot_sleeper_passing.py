"""
Sleeper passing on a discretely supported track
===============================================

:class:`modalcpp.DiscreteSupportTrack` is a UIC60 Timoshenko rail on pad, sleeper and
ballast supports every 0.6 m; :meth:`~modalcpp.DiscreteSupportTrack.modal_track` gives its
modes up to a cut-off, with the contact point moving across the mode shapes during a run
(:doc:`/large_models`). On a level rail the wheel's force then oscillates at the
sleeper-passing frequency V / d, which a continuously supported track cannot show.

Coarse setting: 30 bays and 12 elements per bay, modes to 3 kHz (the site's default is
61 bays, 48 elements per bay, modes to 5 kHz), RK4 at 5 us over 60 ms.
"""

import matplotlib.pyplot as plt
import numpy as np

import modalcpp as mc

track = mc.DiscreteSupportTrack(bays=30, elements_per_bay=12)
modal = track.modal_track(max_frequency_hz=3000.0)
print(f"{track.dof_count} DOFs, {modal.mode_count} modes up to 3 kHz, "
      f"sleeper spacing {track.spacing} m")

runs = {}
for speed in (30.0, 40.0):  # m/s
    model = mc.ImpactModel(track=modal, speed=speed)  # a level rail
    runs[speed] = model.simulate(0.06, "rk4", dt=5e-6, output_dt=5e-5)
    f, amp = runs[speed].spectrum()
    band = (f > 20) & (f < 200)
    line = f[band][np.argmax(amp[band])]
    print(f"{speed:g} m/s: force {runs[speed].contact_force.min() / 1e3:.2f} to "
          f"{runs[speed].contact_force.max() / 1e3:.2f} kN, spectral line at "
          f"{line:.1f} Hz, V/d = {speed / track.spacing:.1f} Hz")

# %%
# The force and its spectrum
# --------------------------
# The dotted lines mark V / d: the line of each speed sits on it.

fig, (top, bottom) = plt.subplots(2, 1, figsize=(8, 6.5), layout="constrained")
for k, (speed, res) in enumerate(runs.items()):
    top.plot(res.time * 1e3, res.contact_force / 1e3, color=f"C{k}", lw=0.8,
             label=f"{speed:g} m/s")
    f, amp = res.spectrum()
    keep = (f > 0) & (f <= 400)
    bottom.semilogy(f[keep], amp[keep], color=f"C{k}", lw=0.8, label=f"{speed:g} m/s")
    bottom.axvline(speed / track.spacing, color=f"C{k}", lw=0.8, ls=":")
top.set(xlabel="time (ms)", ylabel="contact force (kN)",
        title="level rail on discrete supports")
bottom.set(xlabel="frequency (Hz); dotted: V / d", ylabel="amplitude (N)")
for ax in (top, bottom):
    ax.grid(alpha=0.3, which="both")
    ax.legend(loc="upper right")
