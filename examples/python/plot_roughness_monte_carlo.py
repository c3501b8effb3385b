"""
A roughness Monte Carlo: the spread of the force on a rough rail
================================================================

:func:`modalcpp.roughness_profile` draws a random rail surface whose one-third-octave band
spectrum (dB re 1 um, r.m.s. per band, as in EN 15610) is a given one: a random-phase sum,
so the same seed gives the same profile. Here the levels are the ISO 3095 limit spectrum
(:func:`modalcpp.acoustics.iso3095_limit`) raised by 10 dB (a rough rail), the profile is
passed to :meth:`modalcpp.Excitation.from_rail_profile` (the exact wheel-centre trajectory,
so the wheel filters the short wavelengths), and :func:`modalcpp.sweep` runs one case per
seed, a list of dicts as its grid.

Coarse setting: 16 seeds, 2 m of rail sampled every 1 mm, 100 km/h, RK4 at 5 us; a study
would take hundreds of seeds and a longer rail.
"""

import matplotlib.pyplot as plt
import numpy as np

import modalcpp as mc

limit = mc.acoustics.iso3095_limit()
LEVELS = np.asarray(limit.level_db) + 10.0  # dB re 1 um
SPEED = 100 / 3.6  # m/s


def rough_rail(seed):
    """The default impact model (representative wheel, UIC60 equivalent track, 100 kN)
    on a random rail of the given seed."""
    x, z = mc.roughness_profile(limit.wavelength, LEVELS, length=2.0, dx=1e-3,
                                seed=seed)
    return mc.ImpactModel(excitation=mc.Excitation.from_rail_profile(x, z),
                          speed=SPEED)


seeds = [{"seed": s} for s in range(16)]
table = mc.sweep(rough_rail, seeds, t_end=1.8 / SPEED, dt=5e-6, executor=2,
                 progress=False)
peaks = table.peak_force.to_numpy() / 1e3  # kN
print(f"{(table.status == 'ok').sum()} of {len(table)} cases ran")
print(f"peak force: mean {peaks.mean():.1f} kN, standard deviation "
      f"{peaks.std(ddof=1):.1f} kN, range {peaks.min():.1f} to {peaks.max():.1f} kN")
print(f"min force: lowest {table.min_force.min() / 1e3:.1f} kN; time out of contact "
      f"{table.contact_loss_time.max() * 1e3:.2f} ms at most")

# %%
# One sample and the spread
# -------------------------

model = rough_rail(0)
res = model.simulate(1.8 / SPEED, "rk4", dt=5e-6)
fig, (top, bottom) = plt.subplots(2, 1, figsize=(8, 6.5), layout="constrained")
top.plot(res.time * 1e3, res.contact_force / 1e3, "k-", lw=0.7)
top.axhline(100, color="0.6", lw=0.8, ls="--")
top.set(xlabel="time (ms)", ylabel="contact force (kN)",
        title="seed 0: ISO 3095 limit + 10 dB at 100 km/h")
top.grid(alpha=0.3)
bottom.hist(peaks, bins=8, color="C0", edgecolor="k")
bottom.axvline(peaks.mean(), color="C3", label="mean")
bottom.set(xlabel="peak force (kN)", ylabel="seeds",
           title=f"{len(peaks)} seeds: the spread of the peak force")
bottom.legend(loc="upper right")
bottom.grid(alpha=0.3)
