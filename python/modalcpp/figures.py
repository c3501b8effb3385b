"""Figures (matplotlib, optional: ``pip install modalcpp[plot]``)."""

from __future__ import annotations

import pathlib


def _pyplot():
    try:
        import matplotlib
    except ImportError as exc:  # pragma: no cover - depends on the environment
        raise ImportError(
            "modalcpp figures need matplotlib: pip install 'modalcpp[plot]'"
        ) from exc
    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    return plt


def save(fig, path) -> pathlib.Path:
    """Write ``fig`` to ``path`` (PNG at 120 dpi) and close it."""
    import matplotlib.pyplot as plt

    path = pathlib.Path(path)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def three_dof_figure(study: dict, path: str | pathlib.Path, title: str) -> pathlib.Path:
    """The paper's Fig. 2/3: one panel per mass, exact solid, approximation dotted."""
    plt = _pyplot()
    fig, axes = plt.subplots(3, 1, figsize=(7, 7.5), sharex=True)
    t = study["t"]
    for i, ax in enumerate(axes):
        ax.plot(t, study["exact"][i], "-", color="k", lw=1.2, label="exact (all modes)")
        ax.plot(t, study["approx"][i], ":", color="C3", lw=1.8,
                label=f"approximation ({study['kept_modes']} mode, Eq. 12)")
        ax.set_ylabel(f"$x_{i + 1}$ (m)")
        ax.grid(alpha=0.3)
    axes[0].legend(loc="upper right", fontsize=8)
    axes[0].set_title(title)
    axes[-1].set_xlabel("time (s)")
    return save(fig, path)


def wheel_receptance_figure(wheel, path, max_frequency_hz: float = 5000.0) -> pathlib.Path:
    """The paper's Fig. 5: magnitude of the radial point receptance at the contact point,
    10 Hz to ``max_frequency_hz`` (Hz).

    Parameters
    ----------
    wheel : ModalWheel
        The wheel.
    path : str or path
        Where to write the figure.
    max_frequency_hz : float
        Top of the plot (Hz).

    Returns
    -------
    pathlib.Path
    """
    import numpy as np

    plt = _pyplot()
    f = np.linspace(10.0, max_frequency_hz, 4000)
    h = np.abs(wheel.receptance(f))
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.semilogy(f, h, color="k", lw=1)
    flexible = wheel.omega[~wheel.is_rigid] / (2 * np.pi)
    for fn in flexible:
        ax.axvline(fn, color="C0", lw=0.5, alpha=0.4)
    ax.set_xlabel("frequency (Hz)")
    ax.set_ylabel("|receptance| (m/N)")
    ax.set_title("Radial point receptance of the representative wheel at the contact point")
    ax.set_xlim(0, max_frequency_hz)
    ax.grid(alpha=0.3, which="both")
    return save(fig, path)


def joint_trajectory_figure(joint, path, wheel_radius: float = 0.46) -> pathlib.Path:
    """The paper's Fig. 6: the rail surface of the joint and the wheel-centre trajectory.

    Parameters
    ----------
    joint : DippedJoint
        The joint.
    path : str or path
        Where to write the figure.
    wheel_radius : float
        Wheel radius (m).

    Returns
    -------
    pathlib.Path
    """
    import numpy as np

    plt = _pyplot()
    x0, L = joint.position, joint.half_length
    x = np.linspace(x0 - 1.5 * L, x0 + 1.5 * L, 3001)
    z = joint.surface(x)
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.plot(x, z * 1e3, color="0.4", lw=1.2, label="rail surface z(x)")
    ax.plot(x, -joint.r(x) * 1e3, color="C3", lw=1.5, label="wheel-centre trajectory -r(x)")
    for b in joint.breakpoints:
        ax.axvline(b, color="k", lw=0.5, ls="--")
    ax.set_xlabel("distance along the rail (m)")
    ax.set_ylabel("vertical position (mm, up)")
    ax.set_title(f"{joint.shape} dipped joint, total angle {joint.total_angle * 1e3:g} mrad, "
                 f"half-length {L:g} m, R = {wheel_radius:g} m")
    ax.legend(loc="upper right", fontsize=8)
    ax.grid(alpha=0.3)
    return save(fig, path)


def impact_force_figure(result, path, title: str = "") -> pathlib.Path:
    """The paper's Fig. 7: contact force against time, and its amplitude spectrum."""
    plt = _pyplot()
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(7, 7))
    a1.plot(result.time * 1e3, result.contact_force / 1e3, color="k", lw=0.8)
    a1.axhline(result.contact_force[0] / 1e3, color="0.6", lw=0.6, ls=":")
    for t0, t1 in result.contact_loss_intervals:
        a1.axvspan(t0 * 1e3, t1 * 1e3, color="C3", alpha=0.2)
    a1.set_xlabel("time (ms)")
    a1.set_ylabel("contact force (kN)")
    a1.set_title(title or "Wheel/rail contact force", fontsize=10)
    a1.grid(alpha=0.3)
    f, amp = result.spectrum()
    keep = (f > 0) & (f <= 6000)
    a2.semilogy(f[keep], amp[keep], color="k", lw=0.8)
    a2.set_xlabel("frequency (Hz)")
    a2.set_ylabel("force amplitude (N)")
    a2.grid(alpha=0.3, which="both")
    return save(fig, path)


def discrete_track_receptance_figure(track, modal, path, reference=None) -> pathlib.Path:
    """Point receptance of a discretely supported rail at mid-span and above a sleeper:
    the direct FE solution (hysteretic damping) and the modal track, with the pinned-pinned
    estimate; ``reference`` (a track with ``.receptance(f)``) is drawn for comparison."""
    import numpy as np

    from .track import pinned_pinned_frequency_hz

    plt = _pyplot()
    f = np.linspace(20.0, 3000.0, 1200)
    mid = modal.excitation_origin
    above = mid + 0.5 * track.spacing
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for x, label, color in ((mid, "mid-span", "C3"), (above, "above a sleeper", "C0")):
        ax.semilogy(f, np.abs(track.receptance(f, x=x)), color=color, lw=1.2,
                    label=f"{label}: FE, direct")
        ax.semilogy(f, np.abs(modal.receptance(f, x=x)), color=color, lw=0.8, ls="--",
                    label=f"{label}: {modal.mode_count} modes")
    if reference is not None:
        ax.semilogy(f, np.abs(reference.receptance(f)), color="0.5", lw=0.8, ls=":",
                    label="two-layer equivalent track")
    f_pp = pinned_pinned_frequency_hz(spacing=track.spacing)
    ax.axvline(f_pp, color="k", lw=0.6, ls=":")
    ax.text(f_pp, ax.get_ylim()[1], " pinned-pinned estimate", fontsize=7, va="top")
    ax.set_xlabel("frequency (Hz)")
    ax.set_ylabel("|receptance| (m/N)")
    ax.set_title(f"UIC60 on discrete supports at {track.spacing:g} m ({track.bays} bays)")
    ax.legend(loc="upper right", fontsize=7)
    ax.grid(alpha=0.3, which="both")
    return save(fig, path)


def sleeper_passing_figure(runs: dict, spacing: float, path) -> pathlib.Path:
    """Contact force on a level rail over discrete supports: history and amplitude spectrum
    for each speed (``runs``: speed in m/s -> ImpactResult), V/d marked.

    Parameters
    ----------
    runs : dict
        Speed (m/s) -> ImpactResult.
    spacing : float
        Sleeper spacing d (m).
    path : str or path
        Where to write the figure.

    Returns
    -------
    pathlib.Path
    """
    plt = _pyplot()
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(7, 7))
    for (v, res), color in zip(sorted(runs.items()), ("C0", "C3", "C2")):
        a1.plot(res.time * 1e3, res.contact_force / 1e3, color=color, lw=0.8, label=f"{v:g} m/s")
        f, amp = res.spectrum()
        keep = (f > 0) & (f <= 600)
        a2.semilogy(f[keep], amp[keep], color=color, lw=0.8, label=f"{v:g} m/s")
        a2.axvline(v / spacing, color=color, lw=0.6, ls=":")
    a1.set_xlabel("time (ms)")
    a1.set_ylabel("contact force (kN)")
    a1.set_title("Level rail on discrete supports: sleeper-passing excitation", fontsize=10)
    a1.legend(loc="upper right", fontsize=8)
    a1.grid(alpha=0.3)
    a2.set_xlabel("frequency (Hz); dotted: V / d")
    a2.set_ylabel("force amplitude (N)")
    a2.legend(loc="upper right", fontsize=8)
    a2.grid(alpha=0.3, which="both")
    return save(fig, path)


def bogie_figure(pair, single, spacing: float, path) -> pathlib.Path:
    """Two wheels ``spacing`` (m) apart on the discrete track over a dipped joint: the
    contact force of the leading and the trailing wheel (``pair``, a MultiWheelResult)
    and of the trailing wheel alone (``single``, an ImpactResult on the same rail
    positions), and the trailing wheel's difference from it.

    Parameters
    ----------
    pair : MultiWheelResult
        The two wheels' run.
    single : ImpactResult
        The trailing wheel alone.
    spacing : float
        Wheel spacing (m).
    path : str or path
        Where to write the figure.

    Returns
    -------
    pathlib.Path
    """
    plt = _pyplot()
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(7, 7), sharex=True)
    t = pair.time * 1e3
    a1.plot(t, pair.contact_force[0] / 1e3, color="C0", lw=0.8, label="leading wheel")
    a1.plot(t, pair.contact_force[1] / 1e3, color="C3", lw=0.8, label="trailing wheel")
    a1.plot(single.time * 1e3, single.contact_force / 1e3, color="k", lw=0.6, ls="--",
            label="trailing wheel alone")
    a1.set_ylabel("contact force (kN)")
    a1.set_title(f"Bogie, wheels {spacing:g} m apart, dipped joint on the discrete track",
                 fontsize=10)
    a1.legend(loc="upper right", fontsize=8)
    a1.grid(alpha=0.3)
    a2.plot(t, (pair.contact_force[1] - single.contact_force) / 1e3, color="C3", lw=0.8)
    a2.set_xlabel("time (ms)")
    a2.set_ylabel("trailing - alone (kN)")
    a2.grid(alpha=0.3)
    return save(fig, path)


def sweep_figure(table, x: str, by: str | None, path, labels: dict[str, str]) -> pathlib.Path:
    """Peak contact force of a study (a :func:`modalcpp.sweep` table) against parameter
    ``x``, one line per value of ``by`` (or one line if None); with more swept parameters
    each point is the largest peak over them. Failed cases are left out."""
    plt = _pyplot()
    ok = table[table["status"] == "ok"]
    fig, ax = plt.subplots(figsize=(7, 4.5))
    keys = [by, x] if by is not None else [x]
    peaks = ok.groupby(keys)["peak_force"].max()
    groups = peaks.groupby(level=0) if by is not None else [(None, peaks)]
    for value, part in groups:
        xs = part.index.get_level_values(-1)
        label = None if by is None else f"{value:g}"
        ax.plot(xs, part.to_numpy() / 1e3, "o-", label=label)
    ax.set_xlabel(labels.get(x, x))
    ax.set_ylabel("peak contact force (kN)")
    swept = [c for c in labels if c in table and c not in keys and table[c].nunique() > 1]
    title = "peak contact force"
    if swept:
        title += f" (largest over {', '.join(swept)})"
    ax.set_title(title)
    if by is not None:
        ax.legend(loc="upper left", title=labels.get(by, by), fontsize=8)
    ax.grid(True, alpha=0.3)
    return save(fig, path)


def impact_noise_figure(roughness: dict, limit, power, path) -> pathlib.Path:
    """Impact and rolling noise of the default case: the equivalent roughness of a dipped
    joint at several speeds (``roughness``: km/h -> a RoughnessSpectrum, dB re 1 um) against
    the ISO 3095 limit (``limit``: wavelengths m, levels dB), and the rail and wheel sound
    power spectra (``power``: label -> a SoundPower)."""
    import numpy as np

    plt = _pyplot()
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(12, 4.8))
    for i, (kmh, r) in enumerate(roughness.items()):
        a1.semilogx(np.asarray(r.wavelength) * 1e3, r.level_db, "o-", ms=3, color=f"C{i}",
                    label=f"{kmh:g} km/h")
    lam, lev = limit
    a1.semilogx(np.asarray(lam) * 1e3, lev, "k--", label="ISO 3095:2013 limit")
    a1.invert_xaxis()
    a1.set_xlabel("wavelength (mm)")
    a1.set_ylabel("equivalent roughness (dB re 1 um, per 100 m)")
    a1.set_title("20 mrad dipped joint: equivalent roughness", fontsize=10)
    a1.legend(fontsize=8, loc="lower left")
    a1.grid(alpha=0.3, which="both")
    for i, (label, p) in enumerate(power.items()):
        f = p.bands.nominal_hz
        a2.semilogx(f, p.rail_db, "-", color=f"C{i}", label=f"rail, {label} ({p.rail_total_dba:.1f} dB(A))")
        a2.semilogx(f, p.wheel_db, "--", color=f"C{i}", label=f"wheel, {label} ({p.wheel_total_dba:.1f} dB(A))")
    a2.set_xlabel("frequency (Hz, one-third-octave bands)")
    a2.set_ylabel("sound power (dB re 1e-12 W)")
    a2.set_title("Default case, 120 km/h: sound power of rail and wheel", fontsize=10)
    a2.legend(fontsize=7, loc="lower center")
    a2.grid(alpha=0.3, which="both")
    return save(fig, path)
