"""
A wheel flat: loss of contact and the impact that follows
=========================================================

A flat of 50 mm length on the representative wheel (a chord cut into the running
surface, :class:`modalcpp.WheelFlat`) rolls at 50 km/h on the UIC60 equivalent track
under 100 kN. The wheel centre drops as the flat turns under it; at this speed the
wheel cannot follow, the contact opens, and the wheel lands on the rail with an impact
well above the static load.

CVODE locates the loss and the regain of contact by a root function on the compression;
``res.contact_loss_intervals`` lists them, ``(k, 2)`` in seconds. Coarse setting: rtol
1e-6 over 20 ms (the full revolution is not needed for one impact).
"""

import matplotlib.pyplot as plt

import modalcpp as mc

flat = mc.WheelFlat(length=0.05, position=0.1)  # m, m along the rail
model = mc.ImpactModel(excitation=flat, load=1e5, speed=50 / 3.6)
res = model.simulate(0.02, method="cvode", rtol=1e-6, output_dt=5e-6)
print(f"peak force {res.peak_force / 1e3:.1f} kN at {res.peak_time * 1e3:.2f} ms")
for t_loss, t_regain in res.contact_loss_intervals:
    print(f"contact lost at {t_loss * 1e3:.3f} ms, regained at "
          f"{t_regain * 1e3:.3f} ms ({(t_regain - t_loss) * 1e3:.3f} ms)")

# %%
# The force and the flat's trajectory
# -----------------------------------
# The upper panel shows the relative displacement ``r`` the flat imposes on the wheel
# centre (positive down, see :doc:`/guide/impact`), the lower the contact force with the
# interval out of contact shaded.

x = model.start + model.speed * res.time  # m, the contact point along the rail
fig, (top, bottom) = plt.subplots(2, 1, figsize=(8, 6), sharex=True,
                                  layout="constrained")
top.plot(res.time * 1e3, flat.r(x) * 1e3, "k-", lw=1)
top.set(ylabel="r (mm)", title="50 mm wheel flat at 50 km/h")
top.grid(alpha=0.3)
bottom.plot(res.time * 1e3, res.contact_force / 1e3, "C0-", lw=1)
for t_loss, t_regain in res.contact_loss_intervals:
    bottom.axvspan(t_loss * 1e3, t_regain * 1e3, color="C3", alpha=0.2,
                   label="loss of contact")
bottom.axhline(100, color="0.6", lw=0.8, ls="--")  # the static load, kN
bottom.set(xlabel="time (ms)", ylabel="contact force (kN)")
bottom.grid(alpha=0.3)
bottom.legend(loc="upper right")
