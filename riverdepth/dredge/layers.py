"""The template and the volumes as GIS layers (GeoDataFrames in the centreline's CRS), following bends.

Lines are traced with :meth:`Centreline.point_at` at constant offsets every ≤ 5 m of chainage
(:data:`~riverdepth.dredge.pieces.OUTLINE_STEP_M`):

- ``template_toe``: the toes of the bottom, n = a ± b (``side`` left/right; left = + offset facing upstream);
- ``template_top``: the **top of slope** of the required prism — where its side slope, rising from the toe at
  1 vertical per m horizontal, meets CD (depth 0): n = a ± (b + D·m);
- ``template_reach``: the footprint polygon of each row, |n − a| ≤ b + (D + AM + AO)·m.
"""

from __future__ import annotations

import geopandas as gpd
import numpy as np
import pandas as pd
import shapely

from .pieces import OUTLINE_STEP_M, piece_outline, reach_pieces
from .template import Template

__all__ = ["template_layers", "volume_polygons"]


def _offset_line(centreline, s0, s1, n):
    k = max(int(np.ceil((s1 - s0) / OUTLINE_STEP_M)), 1)
    s = np.linspace(s0, s1, k + 1)
    x, y = centreline.point_at(s, np.full(s.size, n), extend=True)
    return shapely.LineString(np.column_stack([x, y]))


def template_layers(template: Template, centreline) -> dict[str, gpd.GeoDataFrame]:
    """``template_toe``, ``template_top`` and ``template_reach`` layers (module docstring) with each row's
    template values as fields (``row`` = the template row number, 0-based)."""
    rows = template.rows
    a, b = template.col("axis_offset_m"), template.col("bottom_width_m") / 2
    top = template.top_half_m()
    toe_rows, top_rows, reach_rows = [], [], []
    for r in range(len(rows)):
        f, t = float(rows.from_chainage_m[r]), float(rows.to_chainage_m[r])
        base = {"row": r, **{c: float(rows[c][r]) for c in rows.columns}}
        for side, sign in (("left", 1.0), ("right", -1.0)):
            toe_rows.append({**base, "side": side, "offset_m": a[r] + sign * b[r],
                             "geometry": _offset_line(centreline, f, t, a[r] + sign * b[r])})
            top_rows.append({**base, "side": side, "offset_m": a[r] + sign * top[r],
                             "geometry": _offset_line(centreline, f, t, a[r] + sign * top[r])})
        ring = piece_outline(centreline, template, r, f, t)
        poly = shapely.make_valid(shapely.Polygon(ring))
        reach_rows.append({**base, "area_m2": float(poly.area), "geometry": poly})
    crs = centreline.crs
    return {"template_toe": gpd.GeoDataFrame(toe_rows, geometry="geometry", crs=crs),
            "template_top": gpd.GeoDataFrame(top_rows, geometry="geometry", crs=crs),
            "template_reach": gpd.GeoDataFrame(reach_rows, geometry="geometry", crs=crs)}


def volume_polygons(volumes: pd.DataFrame, template: Template, centreline, reach_m: float) -> gpd.GeoDataFrame:
    """One footprint polygon per piece (the ``reach`` level of ``volumes``) with its numbers as fields:
    ``<method>_<category>_m3``, ``<method>_<category>_low_m3``/``_high_m3``, and per method the coverage
    ``<method>_uncovered_share`` and ``<method>_coverage_ok``."""
    pieces = reach_pieces(template, reach_m)
    reach = volumes[volumes.level == "reach"]
    out = pieces.copy()
    for (method, cat), g in reach.groupby(["method", "category"], sort=False):
        g = g.set_index("piece")
        out[f"{method}_{cat}_m3"] = out.piece.map(g.volume_m3)
        out[f"{method}_{cat}_low_m3"] = out.piece.map(g.volume_low_m3)
        out[f"{method}_{cat}_high_m3"] = out.piece.map(g.volume_high_m3)
    for method, g in reach.groupby("method", sort=False):
        g = g.drop_duplicates("piece").set_index("piece")
        out[f"{method}_uncovered_share"] = out.piece.map(g.uncovered_share)
        out[f"{method}_coverage_ok"] = out.piece.map(g.coverage_ok).astype(bool)
    geoms = [shapely.make_valid(shapely.Polygon(piece_outline(centreline, template, int(p.row), p.from_chainage_m,
                                                              p.to_chainage_m))) for p in pieces.itertuples()]
    return gpd.GeoDataFrame(out, geometry=gpd.GeoSeries(geoms, crs=centreline.crs), crs=centreline.crs)
