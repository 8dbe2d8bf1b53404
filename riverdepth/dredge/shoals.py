"""Shoals inside the template and the channel condition per reach and channel quarter.

**Shoal**: a connected region (4-connected: cells sharing an edge) of grid cells inside the template
footprint where the bed is shallower than the required template, ``z < d_req`` (z the bed's depth below CD,
d_req the required surface with its side slopes). Per shoal: least depth and its cell's x, y, chainage and
offset (ties: the first cell in raster order), area, and the volume above the required surface
Σ cell_area·(d_req − z). Shoals are **ranked by volume** (1 = largest; ties by the shallower least depth).

**Channel condition** (after USACE channel condition reports), per piece (template row cut every
``reach_m``, default 500 m) over the bottom width only (|n − a| ≤ b): the bottom width is split into four
quarters of w/4 by offset — from the left toe: ``left_outside`` (next to the left toe), ``left_inside``,
``right_inside``, ``right_outside`` (next to the right toe); left = + offset, facing upstream. For each:
the **controlling depth** = the least gridded depth below CD in it. **Available width** (Fraser River
style): per chainage bin of one cell, the share of the bottom width's covered cells whose depth ≥ the
required depth D; ``available_share`` is its mean over the bins, ``available_share_min`` the worst bin.
``covered_share`` says how much of the bottom width the grid covers (off-grid/NaN cells are not counted as
available or not).
"""

from __future__ import annotations

import geopandas as gpd
import numpy as np
import pandas as pd
import shapely
from rasterio.features import shapes
from scipy import ndimage

from .pieces import piece_lattice, reach_pieces
from .template import Template
from .volumes import _grid_values

__all__ = ["QUARTERS", "find_shoals", "channel_condition"]

#: channel quarters from the left toe to the right toe
QUARTERS = ("left_outside", "left_inside", "right_inside", "right_outside")
SHOAL_COLUMNS = ["shoal", "row", "least_depth_cd_m", "required_depth_m", "x", "y", "chainage_m", "offset_m", "cells",
                 "area_m2", "volume_m3"]


def find_shoals(grid, template: Template, *, min_area_m2: float = 0.0) -> gpd.GeoDataFrame:
    """Shoal polygons of ``grid`` inside ``template`` (module docstring), ranked by volume; those smaller
    than ``min_area_m2`` are left out. Uses the grid's own cell chainage/offset (``chainage_m``, ``offset_m``)."""
    z = grid.bands["depth_cd_m"].astype(float)
    s, n = grid.chainage_m, grid.offset_m
    d_req = template.depths(s, n, bands=("required",))["required"]
    with np.errstate(invalid="ignore"):
        mask = np.isfinite(z) & np.isfinite(d_req) & (z < d_req)
    labels, count = ndimage.label(mask)
    cell_area = abs(grid.transform.a * grid.transform.e)
    if count == 0:
        return gpd.GeoDataFrame({c: [] for c in SHOAL_COLUMNS}, geometry=gpd.GeoSeries([], crs=grid.crs), crs=grid.crs)
    flat = labels.ravel()
    idx = np.flatnonzero(flat)
    lab = flat[idx]
    zz = z.ravel()[idx]
    order = np.lexsort((idx, zz, lab))  # per label, shallowest first, then raster order
    first = order[np.r_[True, lab[order][1:] != lab[order][:-1]]]
    cells = np.bincount(lab, minlength=count + 1)[1:]
    vol = np.bincount(lab, weights=(d_req.ravel()[idx] - zz), minlength=count + 1)[1:] * cell_area
    xs, ys = grid.xy()
    rr, cc = np.unravel_index(idx[first], z.shape)
    rows = template.row_at(s[rr, cc])
    polys: dict[int, list] = {}
    for geom, value in shapes(labels.astype(np.int32), mask=labels > 0, transform=grid.transform, connectivity=4):
        polys.setdefault(int(value), []).append(shapely.geometry.shape(geom))
    df = pd.DataFrame({"label": lab[first], "row": rows, "least_depth_cd_m": zz[first],
                       "required_depth_m": template.col("required_depth_m")[rows], "x": xs[cc], "y": ys[rr],
                       "chainage_m": s[rr, cc], "offset_m": n[rr, cc], "cells": cells, "area_m2": cells * cell_area,
                       "volume_m3": vol})
    df = df[df.area_m2 >= min_area_m2]
    df = df.sort_values(["volume_m3", "least_depth_cd_m"], ascending=[False, True], kind="stable").reset_index(drop=True)
    df.insert(0, "shoal", np.arange(1, len(df) + 1))
    geoms = [shapely.union_all(polys[int(v)]) for v in df.label]
    return gpd.GeoDataFrame(df[SHOAL_COLUMNS], geometry=gpd.GeoSeries(geoms, crs=grid.crs), crs=grid.crs)


def channel_condition(grid, centreline, template: Template, *, reach_m: float = 500.0) -> pd.DataFrame:
    """Controlling depth per channel quarter and the available width share per piece (module docstring).

    Columns: ``piece, row, from_chainage_m, to_chainage_m, required_depth_m, controlling_depth_m`` (least of
    the bottom width), ``controlling_depth_<quarter>_m`` for each of :data:`QUARTERS`, ``available_share``,
    ``available_share_min``, ``covered_share``. Depths NaN where a quarter has no covered cell.
    """
    pieces = reach_pieces(template, reach_m)
    t = grid.transform
    cell = abs(t.a)
    axis, half_b = template.col("axis_offset_m"), template.col("bottom_width_m") / 2
    out = []
    for _, p in pieces.iterrows():
        r = int(p["row"])
        lat = piece_lattice(centreline, template, p, cell, origin=(t.c, t.f), half=half_b[r])
        v = _grid_values(grid, lat.x, lat.y, ("depth_cd_m", "coverage"))
        z = v["depth_cd_m"]
        ok = np.isfinite(z) & np.isin(v["coverage"], (1, 2))
        D = float(template.col("required_depth_m")[r])
        rec = {"piece": int(p["piece"]), "row": r, "from_chainage_m": float(p["from_chainage_m"]),
               "to_chainage_m": float(p["to_chainage_m"]), "required_depth_m": D,
               "controlling_depth_m": float(z[ok].min()) if ok.any() else np.nan}
        u = (axis[r] + half_b[r] - lat.n) / (half_b[r] / 2)  # 0 at the left toe … 4 at the right toe
        q = np.clip(np.floor(u), 0, 3).astype(int)
        for k, name in enumerate(QUARTERS):
            sel = ok & (q == k)
            rec[f"controlling_depth_{name}_m"] = float(z[sel].min()) if sel.any() else np.nan
        if ok.any():
            b = np.floor((lat.s[ok] - rec["from_chainage_m"]) / cell).astype(np.int64)
            tot = np.bincount(b)
            good = np.bincount(b, weights=(z[ok] >= D).astype(float), minlength=tot.size)
            share = good[tot > 0] / tot[tot > 0]
            rec["available_share"], rec["available_share_min"] = float(share.mean()), float(share.min())
        else:
            rec["available_share"] = rec["available_share_min"] = np.nan
        rec["covered_share"] = float(ok.mean()) if lat.size else 0.0
        out.append(rec)
    return pd.DataFrame(out)
