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
    fig.tight_layout()
    path = pathlib.Path(path)
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path
