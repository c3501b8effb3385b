"""
CVODE against RK4: a work-precision study
=========================================

How much work does each integrator need for a given accuracy on the letter's impact case
(the representative wheel over a 20 mrad dipped joint at 120 km/h)? RK4 at four steps
and CVODE (BDF and Adams) at five relative tolerances are compared with one reference
(CVODE BDF at rtol 1e-12, itself checked by a run at 1e-11), by the relative error of the
peak force against the number of right-hand-side evaluations.

Coarse settings keep the example to a few seconds: 20 ms of the impact (the peak is at
19.2 ms) instead of 30 ms, RK4 steps from 16 us down to 2 us and tolerances from 1e-4 to
1e-8. ``python -m modalcpp accuracy`` runs the full study (:doc:`/accuracy`).
"""

import matplotlib.pyplot as plt

import modalcpp as mc

joint = mc.DippedJoint(total_angle=0.02, half_length=0.5, position=0.6)
model = mc.ImpactModel(excitation=joint)
t_end = 0.02  # s
reference = mc.accuracy.make_reference(model, t_end, output_dt=1e-5)
print("reference:", reference.description)
wp = mc.accuracy.work_precision(
    model, t_end, dts=[1.6e-5, 8e-6, 4e-6, 2e-6],
    rtols=[1e-4, 1e-5, 1e-6, 1e-7, 1e-8], reference=reference)
for p in wp.points:
    if p.method == "rk4":
        setting = f"dt = {p.dt:.1e} s"
    else:
        setting = f"rtol = {p.rtol:.0e}"
    print(f"{p.method:12s} {setting:16s} "
          f"peak error {p.peak_force_error:.2e}, "
          f"{p.rhs_evaluations:6d} rhs evaluations")

# %%
# Error against work
# ------------------
# RK4's error falls with the fourth power of the step. CVODE's tracks its tolerance
# (the default absolute tolerances scale with rtol, see :doc:`/accuracy`); Adams needs
# fewer evaluations than BDF on this non-stiff case.

fig, ax = plt.subplots(figsize=(7, 4.5), layout="constrained")
for k, method in enumerate(["rk4", "cvode-bdf", "cvode-adams"]):
    pts = [p for p in wp.points if p.method == method and not p.failed]
    ax.loglog([p.rhs_evaluations for p in pts],
              [p.peak_force_error for p in pts], "o-", color=f"C{k}",
              label=method)
ax.set(xlabel="right-hand-side evaluations", ylabel="relative peak-force error",
       title=f"work-precision, {t_end * 1e3:g} ms of the dipped-joint impact")
ax.grid(alpha=0.3, which="both")
ax.legend(loc="upper right")
