"""
A bogie: two wheels on one rail
===============================

An :class:`modalcpp.ImpactModel` built with a sequence of wheels runs them on one modal
track (:doc:`/guide/multi_wheel`): each wheel has its own Hertz contact and excitation at
its own position along the rail (``offsets``, m, negative behind the first), and the
wheels are coupled through the rail's modes. Here two representative wheels 2.5 m apart
roll at 120 km/h over a 20 mrad dipped joint on the discretely supported UIC60 track, and
the trailing wheel is compared with the same wheel running alone over the same rail
positions (``start=-2.5``).

Coarse setting: 30 bays and 12 elements per bay, modes to 3 kHz (the site's default is
61 bays, 48 elements per bay, 5 kHz), RK4 at 2 us.
"""

import matplotlib.pyplot as plt
import numpy as np

import modalcpp as mc

modal = mc.DiscreteSupportTrack(bays=30, elements_per_bay=12).modal_track(3000.0)
wheel = mc.ModalWheel.representative()
joint = mc.DippedJoint(total_angle=0.02, half_length=0.5, position=0.6)
speed, spacing = 120 / 3.6, 2.5  # m/s, m
t_end = (0.6 + 0.5 + spacing) / speed + 0.005  # s: both wheels past the joint

pair = mc.ImpactModel([wheel, wheel], modal, excitation=joint, load=[1e5, 1e5],
                      offsets=[0.0, -spacing], speed=speed)
both = pair.simulate(t_end, dt=2e-6, output_dt=2e-6)
alone = mc.ImpactModel(wheel, modal, excitation=joint, load=1e5, speed=speed,
                       start=-spacing).simulate(t_end, dt=2e-6, output_dt=2e-6)
print(f"contact_force shape {both.contact_force.shape}; peaks "
      f"{both.peak_force[0] / 1e3:.1f} and {both.peak_force[1] / 1e3:.1f} kN")
diff = both.contact_force[1] - alone.contact_force
print(f"trailing wheel alone: peak {alone.peak_force / 1e3:.1f} kN; "
      f"the leading wheel moves its force by up to {np.abs(diff).max() / 1e3:.1f} kN")

# %%
# Both wheels, and the trailing wheel alone
# -----------------------------------------

fig, (top, bottom) = plt.subplots(2, 1, figsize=(8, 6.5), sharex=True,
                                  layout="constrained")
t = both.time * 1e3
top.plot(t, both.contact_force[0] / 1e3, "C0-", lw=0.8, label="leading wheel")
top.plot(t, both.contact_force[1] / 1e3, "C3-", lw=0.8, label="trailing wheel")
top.plot(t, alone.contact_force / 1e3, "k--", lw=0.6, label="trailing wheel alone")
top.set(ylabel="contact force (kN)",
        title=f"two wheels {spacing:g} m apart over a dipped joint")
top.legend(loc="upper left")
bottom.plot(t, diff / 1e3, "C3-", lw=0.8)
bottom.set(xlabel="time (ms)", ylabel="trailing - alone (kN)")
for ax in (top, bottom):
    ax.grid(alpha=0.3)
