"""Chainage and offset of a table of points (read by :func:`riverdepth.io.vectors.read_points`) on a centreline."""

from __future__ import annotations

import numpy as np
from pyproj import CRS

from ..geodesy import Projector, transform_xy
from ..io.vectors import PointTable
from .line import Centreline

__all__ = ["locate_points"]


def locate_points(line: Centreline, table: PointTable, *, xy_crs=None, track: bool = False,
                  max_offset: float | None = None, **kwargs):
    """``table.frame`` with ``chainage_m``, ``offset_m`` (mm, in ``line.distance`` metres) and ``beyond`` added.

    Lat/lon points are projected to the line's CRS; x/y points are taken in ``xy_crs`` (default: the
    line's CRS). With ``track``, the rows are one track: in time order when the table has a time column,
    else in row order (see :meth:`Centreline.locate`; other keywords go there).
    """
    if table.kind == "latlon":
        x, y = Projector(line.crs).forward(table.x, table.y)
    elif xy_crs is not None and not CRS.from_user_input(xy_crs).equals(line.crs):
        x, y = transform_xy(table.x, table.y, xy_crs, line.crs)
    else:
        x, y = table.x, table.y
    if track:
        has_time = table.time_column is not None and not np.isnat(table.time).all()
        kwargs = {**kwargs, **({"time": table.time} if has_time else {"track": True})}
    chain, off, beyond = line.locate(np.asarray(x), np.asarray(y), max_offset=max_offset, **kwargs)
    out = table.frame.copy()
    out["chainage_m"] = np.round(chain, 3)
    out["offset_m"] = np.round(off, 3)
    out["beyond"] = beyond
    return out
