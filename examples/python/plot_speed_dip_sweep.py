"""
A study: peak force against speed and dip angle
===============================================

:func:`modalcpp.sweep` runs one simulation per case of a grid and returns a pandas
DataFrame, one row per case. Here the letter's impact case (the representative wheel on
the UIC60 equivalent track, 100 kN, a parabolic dipped joint of 0.5 m half length) is run
at five speeds and three total dip angles, 15 cases, on two threads (the C++ runs release
the GIL).

Coarse setting: RK4 at a step of 10 us (about 1e-4 relative peak-force accuracy on this
case, :doc:`/accuracy`) instead of the 4 us of ``python -m modalcpp reproduce``; each case
runs for its own duration (``t_end=None``: the joint passed plus 10 ms).
"""

import matplotlib.pyplot as plt

import modalcpp as mc

grid = {"angle_mrad": [10.0, 20.0, 30.0],
        "speed_kmh": [60.0, 90.0, 120.0, 150.0, 180.0]}
table = mc.sweep(mc.ImpactCase(), grid, t_end=None, dt=1e-5, executor=2,
                 progress=False)
print(table[["angle_mrad", "speed_kmh", "peak_force", "p2_force",
             "contact_loss_time", "status"]].to_string(index=False))

# %%
# The peak force and the P2 force
# -------------------------------
# The peak (the P1 force of the railway literature) grows with speed and dip angle; the
# P2 force (the peak of the force low-passed at 100 Hz) grows more slowly.

fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4), layout="constrained",
                                  sharey=True)
for k, angle in enumerate(grid["angle_mrad"]):
    rows = table[table.angle_mrad == angle]
    left.plot(rows.speed_kmh, rows.peak_force / 1e3, "o-", color=f"C{k}",
              label=f"{angle:g} mrad")
    right.plot(rows.speed_kmh, rows.p2_force / 1e3, "s--", color=f"C{k}",
               label=f"{angle:g} mrad")
left.set(xlabel="speed (km/h)", ylabel="force (kN)", title="peak force")
right.set(xlabel="speed (km/h)", title="P2 force (low-passed at 100 Hz)")
for ax in (left, right):
    ax.grid(alpha=0.3)
    ax.legend(loc="upper left")
