"""Figures (matplotlib imported lazily, Agg backend: works without a display)."""

from __future__ import annotations

import numpy as np

__all__ = ["plot_profile"]

_PASS_COLOURS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"]


def _pyplot():
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    return plt


def plot_profile(profile, gauges, path, *, title: str = "", cd_profile=None) -> None:
    """Depth below chart datum against chainage, one line per pass (median per bin, min–max band).

    With ``cd_profile`` a second panel shows the CD ellipsoidal height from the GNSS water surface per pass,
    the check that the tide correction worked (passes should agree).
    """
    plt = _pyplot()
    from .io.atomic import atomic_path

    rows = 2 if cd_profile is not None and len(cd_profile) else 1
    fig, axes = plt.subplots(rows, 1, figsize=(12, 4.2 * rows + 0.6), sharex=True, squeeze=False,
                             gridspec_kw={"height_ratios": [2.2, 1][:rows]})
    ax = axes[0, 0]
    for i, (name, grp) in enumerate(profile.groupby("group", sort=True)):
        c = _PASS_COLOURS[i % len(_PASS_COLOURS)]
        km = grp.chainage_m.to_numpy() / 1000
        ax.fill_between(km, grp.depth_cd_m_min, grp.depth_cd_m_max, color=c, alpha=0.15, lw=0)
        ax.plot(km, grp.depth_cd_m_median, color=c, lw=1.2, label=f"pass {name} (median per bin)")
    ax.invert_yaxis()
    ax.set_ylabel("depth below chart datum (m)")
    ax.axhline(0, color="0.3", lw=0.8)
    ax.grid(alpha=0.3)
    for g in gauges:
        for a in axes[:, 0]:
            a.axvline(g.chainage_m / 1000, color="0.5", ls=":", lw=1)
        ax.annotate(g.name, (g.chainage_m / 1000, 0), xytext=(3, -3), textcoords="offset points",
                    fontsize=8, color="0.3", va="top", rotation=90)
    ax.legend(loc="lower right", fontsize=9, framealpha=0.9)
    ax.set_title(title or "Depth below chart datum along the river", fontsize=11)
    if rows == 2:
        ax2 = axes[1, 0]
        for i, (name, grp) in enumerate(cd_profile.groupby("group", sort=True)):
            ax2.plot(grp.chainage_m / 1000, grp.cd_height_m_median, ".-", ms=3, lw=0.8,
                     color=_PASS_COLOURS[i % len(_PASS_COLOURS)], label=f"pass {name}")
        ax2.set_ylabel("CD height (m, ellipsoidal)")
        ax2.grid(alpha=0.3)
        ax2.legend(fontsize=8, loc="upper left")
        ax2.set_title("Chart datum from the GNSS water surface minus the modelled tide", fontsize=10)
    axes[-1, 0].set_xlabel("chainage from the mouth (km)")
    fig.tight_layout()
    with atomic_path(path, suffix=".png") as tmp:
        fig.savefig(tmp, dpi=130, format="png")
    plt.close(fig)
