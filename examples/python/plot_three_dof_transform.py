"""
The letter's Examples 1 and 2: one mode of a 3-dof chain
========================================================

The 3-dof chain of Wu's letter (m1 = m3 = 1 kg, m2 = 2 kg; k1 = k4 = 1 N/m, k2 = k3 =
2 N/m, fixed at both ends) starts at rest in position with the initial velocity
``Xdot0 = [1, 1, 0]`` m/s. Its exact response (all three modes) is compared with the
response of the first mode alone, whose initial velocity comes from the letter's
transform ``Ydot0 = P^T M Xdot0`` (Eq. 12), without damping (the letter's Fig. 2) and with
a modal damping ratio of 0.1 on every mode (Fig. 3). The unweighted least-squares fit of
the same velocity is drawn for comparison. See :doc:`/guide/modes` for the derivation.
"""

import matplotlib.pyplot as plt
import numpy as np

import modalcpp as mc

M, K = mc.examples.three_dof()  # kg, N/m
all_modes = mc.solve_modes(M, K)
first = mc.solve_modes(M, K, count=1)  # P is 3 x 1
v0 = np.array([1.0, 1.0, 0.0])  # m/s
t = np.linspace(0.0, 50.0, 2001)  # s

print("natural frequencies (rad/s):", np.round(all_modes.omega, 4))
print("P^T M v0:", first.to_modal(v0))
print("least squares:", first.to_modal(v0, method="least_squares"))

# %%
# Exact and one-mode responses
# ----------------------------
# ``free_response`` transforms the physical initial conditions with ``method`` and
# superposes the modes; each mode's damped free vibration is closed form.

fig, axes = plt.subplots(3, 2, sharex=True, figsize=(9, 7),
                         layout="constrained")
for column, damping in enumerate((0.0, 0.1)):
    exact = all_modes.free_response(t, v0=v0, damping=damping)  # (3, nt) m
    paper = first.free_response(t, v0=v0, damping=damping)
    fit = first.free_response(t, v0=v0, damping=damping,
                              method="least_squares")
    for mass, ax in enumerate(axes[:, column]):
        ax.plot(t, exact[mass], "k-", lw=1.2, label="exact (3 modes)")
        ax.plot(t, paper[mass], "C0:", lw=1.8,
                label=r"1 mode, $P^T M \dot X_0$ (Eq. 12)")
        ax.plot(t, fit[mass], "C1--", lw=0.9, label="1 mode, least squares")
        ax.set_ylabel(f"$x_{mass + 1}$ (m)")
        ax.grid(alpha=0.3)
    axes[0, column].set_title(
        f"Example {column + 1} (Fig. {column + 2}): damping {damping:g}")
    axes[-1, column].set_xlabel("time (s)")
handles, labels = axes[0, 0].get_legend_handles_labels()
fig.legend(handles, labels, loc="outside lower center", ncols=3)

# %%
# The error of one mode
# ---------------------
# Without damping the energy of the two modes left out is conserved, so the error does
# not decay; with damping it is dissipated and the one-mode response approaches the
# exact one. The root-mean-square error over the first and the last period of mode 1:

period = 2 * np.pi / all_modes.omega[0]
for damping in (0.0, 0.1):
    err = (first.free_response(t, v0=v0, damping=damping)
           - all_modes.free_response(t, v0=v0, damping=damping))
    rms_first = np.sqrt(np.mean(err[:, t <= period] ** 2, axis=1))
    rms_last = np.sqrt(np.mean(err[:, t >= t[-1] - period] ** 2, axis=1))
    print(f"damping {damping:g}: rms error (m), first period "
          f"{np.array2string(rms_first, precision=3)}, last period "
          f"{np.array2string(rms_last, precision=2)}")
