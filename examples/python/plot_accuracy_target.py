"""
A run to an accuracy target
===========================

``model.simulate(t_end, method, accuracy=...)`` chooses the RK4 step or the CVODE
tolerance for a target on the relative contact-force history error (the largest
``|F - F_true|`` over the output grid, over the peak force), checks it by further runs
(RK4: Richardson extrapolation from the steps dt, 2 dt and 4 dt; CVODE: rtol against
rtol / 10) and returns a run whose ``error_estimate`` meets the target, or raises
:class:`modalcpp.SolverError` saying what it reached.

Here the letter's impact case (20 mrad dipped joint at 120 km/h) is run to the targets
1e-4 and 1e-7 with RK4 and with CVODE (Adams), and each estimate is compared with the true
error against a reference (CVODE BDF at rtol 1e-12). Coarse setting: 20 ms of the impact
(the peak is at 19.2 ms) on an output grid of 10 us. On this short record RK4's first
trial step already meets both targets; CVODE's tolerance follows the target.
"""

import matplotlib.pyplot as plt
import numpy as np

import modalcpp as mc

joint = mc.DippedJoint(total_angle=0.02, half_length=0.5, position=0.6)
model = mc.ImpactModel(excitation=joint)
t_end, output_dt = 0.02, 1e-5  # s
reference = mc.accuracy.make_reference(model, t_end, output_dt=output_dt)
f_ref = np.asarray(reference.result.contact_force)

runs = {}
for accuracy in (1e-4, 1e-7):
    for method, options in (("rk4", {}), ("cvode", {"variant": "adams"})):
        res = model.simulate(t_end, method, accuracy=accuracy,
                             output_dt=output_dt, **options)
        true = np.abs(res.contact_force - f_ref).max() / np.abs(f_ref).max()
        runs[(accuracy, method)] = (res, true)
        print(f"target {accuracy:.0e}, {method:5s}: estimate "
              f"{res.error_estimate:.2e}, true error {true:.2e}, "
              f"{res.stats.rhs_evaluations} rhs evaluations")

# %%
# Estimate against truth
# ----------------------
# Each bar pair is one run: the estimate the run reports and its true error. Both stay
# below the target (the dashed lines).

fig, ax = plt.subplots(figsize=(7, 4), layout="constrained")
labels, estimates, trues = [], [], []
for (accuracy, method), (res, true) in runs.items():
    labels.append(f"{method}\n{accuracy:.0e}")
    estimates.append(res.error_estimate)
    trues.append(true)
pos = np.arange(len(labels))
ax.bar(pos - 0.2, estimates, 0.4, color="C0", label="error estimate")
ax.bar(pos + 0.2, trues, 0.4, color="C1", label="true error")
for accuracy in (1e-4, 1e-7):
    ax.axhline(accuracy, color="0.4", lw=0.8, ls="--")
ax.set_yscale("log")
ax.set_xticks(pos, labels)
ax.set(ylabel="relative force-history error", title="runs to an accuracy target")
ax.grid(alpha=0.3, axis="y", which="both")
ax.legend(loc="upper right")
