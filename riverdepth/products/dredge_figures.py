"""Figures of the dredging products: the cut over the template in plan, the volume per reach along the river,
and cross-sections of the bed with the template's prisms (matplotlib, as :mod:`riverdepth.products.plots`)."""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..dredge import BAND_NAMES
from .plots import _km_axes, _pyplot, _save, _scale_bar

__all__ = ["plot_cut_thickness", "plot_reach_volumes", "plot_dredge_sections", "CATEGORY_COLOURS"]

#: one colour per category, also used by the report
CATEGORY_COLOURS = {"required": "#d7301f", "advance_maintenance": "#fc8d59", "allowable_overdepth": "#fdcc8a",
                    "non_pay": "#969696"}
_LABELS = {"required": "required (above the required depth)", "advance_maintenance": "advance maintenance",
           "allowable_overdepth": "allowable overdepth", "non_pay": "non-pay"}


def plot_cut_thickness(grid, centreline, template, layers: dict, path, *, title: str = "") -> None:
    """Plan of the thickness (m) of bed above the required-depth template, cell by cell, over the template's
    toes and tops of slope; cells without a bed surface are left blank (not zero)."""
    plt = _pyplot()
    # cell centres in channel coordinates
    d_req = template.depths(grid.chainage_m, grid.offset_m, bands=("required",))["required"]
    cut = np.where(np.isfinite(d_req), np.maximum(d_req - grid.bands["depth_cd_m"], 0.0), np.nan)
    cut = np.where(cut > 0, cut, np.nan)
    x, y = grid.xy()
    # only the block of cells holding a cut is drawn (all else is blank): the mesh of the whole raster
    # costs seconds to draw; one blank cell around keeps the block's cell edges where the full mesh has them
    rr, cc = np.nonzero(np.isfinite(cut))
    rr, cc = (rr, cc) if rr.size else (np.zeros(1, int), np.zeros(1, int))  # no cut: a blank corner
    r0, r1 = max(rr.min() - 1, 0), min(rr.max() + 2, cut.shape[0])
    c0, c1 = max(cc.min() - 1, 0), min(cc.max() + 2, cut.shape[1])
    x, y, cut = x[c0:c1], y[r0:r1], cut[r0:r1, c0:c1]
    reach = layers["template_reach"].total_bounds
    fig, ax = plt.subplots(figsize=(10, 7.5), constrained_layout=True)
    im = ax.pcolormesh(x, y, cut, cmap="YlOrRd", shading="nearest", vmin=0.0)
    for name, style in (("template_toe", {"color": "k", "lw": 0.9}), ("template_top", {"color": "k", "lw": 0.6,
                                                                                          "ls": "--"})):
        for geom in layers[name].geometry:
            gx, gy = geom.xy
            ax.plot(gx, gy, **style)
    ax.plot(centreline.x, centreline.y, color="0.5", lw=0.6)
    pad = 100.0
    ax.set_xlim(reach[0] - pad, reach[2] + pad)
    ax.set_ylim(reach[1] - pad, reach[3] + pad)
    _km_axes(ax)
    _scale_bar(ax)
    cb = fig.colorbar(im, ax=ax, shrink=0.8)
    cb.set_label("cut above the required depth (m)")
    ax.set_title(title or "cut above the required depth", fontsize=10)
    ax.plot([], [], color="k", lw=0.9, label="toe (required depth)")
    ax.plot([], [], color="k", lw=0.6, ls="--", label="top of slope")
    ax.legend(fontsize=8, loc="upper left")
    _save(fig, path)


def plot_reach_volumes(volumes: pd.DataFrame, path, *, title: str = "") -> None:
    """Volume per reach along the river by category (grid method, stacked, with its 95 % range), the other
    methods' required volume as markers, and each reach's covered share."""
    plt = _pyplot()
    reach = volumes[volumes.level == "reach"]
    grid = reach[reach.method == "grid"]
    fig, (ax, ax2) = plt.subplots(2, 1, figsize=(11, 6.5), sharex=True, height_ratios=(3, 1),
                                  constrained_layout=True)
    pieces = grid[grid.category == BAND_NAMES[0]].sort_values("from_chainage_m")
    mid = 0.5 * (pieces.from_chainage_m.to_numpy() + pieces.to_chainage_m.to_numpy()) / 1000.0
    width = 0.9 * (pieces.to_chainage_m.to_numpy() - pieces.from_chainage_m.to_numpy()) / 1000.0
    bottom = np.zeros(mid.size)
    for cat in [c for c in CATEGORY_COLOURS if c in set(grid.category)]:
        v = grid[grid.category == cat].set_index("piece").reindex(pieces.piece)
        vol = v.volume_m3.to_numpy(float)
        ax.bar(mid, vol, width, bottom=bottom, color=CATEGORY_COLOURS[cat], label=f"grid: {_LABELS[cat]}")
        if cat == BAND_NAMES[0]:
            lo, hi = v.volume_low_m3.to_numpy(float), v.volume_high_m3.to_numpy(float)
            ax.errorbar(mid, vol, yerr=[vol - lo, hi - vol], fmt="none", ecolor="k", lw=0.7, capsize=1.5,
                        label="grid required: 95 % range")
        bottom = bottom + np.nan_to_num(vol)
    for method, marker in (("tin", "o"), ("aea", "s")):
        m = reach[(reach.method == method) & (reach.category == BAND_NAMES[0])]
        if len(m):
            x = 0.5 * (m.from_chainage_m + m.to_chainage_m) / 1000.0
            ax.plot(x, m.volume_m3, marker, ms=3.5, mfc="none", color="k", label=f"{method.upper()}: required")
    ax.set_ylabel("volume (m³)")
    ax.legend(fontsize=8, ncol=2)
    ax.grid(alpha=0.3)
    ax.set_title(title or "dredge volume per reach", fontsize=10)
    ax2.bar(mid, pieces.surveyed_share, width, color="#2b8cbe", label="surveyed")
    ax2.bar(mid, pieces.interpolated_share, width, bottom=pieces.surveyed_share, color="#a6bddb",
            label="interpolated")
    ax2.set_ylim(0, 1.05)
    ax2.set_ylabel("footprint covered")
    ax2.set_xlabel("chainage (km from the mouth)")
    ax2.legend(fontsize=8, loc="lower right", ncol=2)
    ax2.grid(alpha=0.3)
    _save(fig, path)


def plot_dredge_sections(grid, centreline, template, shoals, path, *, count: int = 4, title: str = "") -> None:
    """Cross-sections (looking upstream, left bank on the left) of the gridded bed with the template's
    prisms: required depth, advance maintenance and allowable overdepth (the pay prism); at the largest
    shoals, else spread over the template."""
    plt = _pyplot()
    rows = template.rows
    if len(shoals):
        at = list(shoals.chainage_m.to_numpy(float)[:count])
    else:
        at = list(np.linspace(rows.from_chainage_m.iloc[0], rows.to_chainage_m.iloc[-1], count + 2)[1:-1])
    fig, axes = plt.subplots(len(at), 1, figsize=(10, 2.4 * len(at) + 0.6), squeeze=False, constrained_layout=True)
    for ax, s0 in zip(axes[:, 0], at):
        r = int(template.row_at([s0])[0])
        half = float(template.footprint_half_m()[r]) + 30.0
        a = float(rows.axis_offset_m.iloc[r])
        n = np.linspace(a - half, a + half, 401)
        s = np.full(n.size, s0)
        x, y = centreline.point_at(s, n)
        bed = grid.sample("depth_cd_m", x, y)
        d = {k: np.where(v >= 0, v, np.nan) for k, v in template.depths(s, n, row=r).items()}  # up to CD
        ax.fill_between(n, d["advance_maintenance"], d["allowable_overdepth"], color=CATEGORY_COLOURS[
            "allowable_overdepth"], label="allowable overdepth (paid)")
        ax.fill_between(n, d["required"], d["advance_maintenance"], color=CATEGORY_COLOURS["advance_maintenance"],
                        label="advance maintenance")
        ax.plot(n, d["required"], color=CATEGORY_COLOURS["required"], lw=1.4, label="required depth template")
        ax.plot(n, bed, color="k", lw=1.2, label="bed (gridded surface)")
        cut = np.where(bed < d["required"], bed, np.nan)
        ax.fill_between(n, cut, d["required"], where=np.isfinite(cut), color=CATEGORY_COLOURS["required"],
                        alpha=0.35, label="required cut")
        ax.invert_yaxis()
        ax.invert_xaxis()  # + offset is the left bank: looking upstream, left on the left
        ax.set_ylabel("depth below CD (m)")
        ax.set_title(f"km {s0 / 1000:.3f}", fontsize=9, loc="left")
        ax.grid(alpha=0.3)
    axes[-1, 0].set_xlabel("offset from the centreline (m, + left bank), looking upstream")
    axes[0, 0].legend(fontsize=7, ncol=3, loc="lower left")
    fig.suptitle(title or "cross-sections with the template", fontsize=10)
    _save(fig, path)
