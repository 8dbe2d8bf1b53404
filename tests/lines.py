"""Centrelines with a known shape for the tests: a line whose heading is a given function of arc length."""

from __future__ import annotations

import numpy as np

from riverdepth.centreline.line import Centreline

CRS = "EPSG:32750"


def line_of_heading(heading_deg, s_max: float, ds: float, x0: float, y0: float, **kw) -> Centreline:
    """The polyline from (x0, y0) whose heading (degrees clockwise from grid north) at arc length s is
    ``heading_deg(s)``, with vertices every ``ds`` m up to ``s_max``."""
    s = np.arange(0.0, s_max + ds / 2, ds)
    head = np.radians(heading_deg(s))
    x = x0 + np.concatenate(([0.0], np.cumsum(np.sin(head[:-1]) * ds)))
    y = y0 + np.concatenate(([0.0], np.cumsum(np.cos(head[:-1]) * ds)))
    return Centreline(x, y, CRS, **kw)


def meander(s_max=12000.0, ds=5.0, x0=500000.0, y0=9900000.0) -> Centreline:
    """A meandering line whose heading is a sum of sinusoids of arc length (true centreline)."""
    return line_of_heading(lambda s: 30 + 40 * np.sin(2 * np.pi * s / 3000) + 20 * np.sin(2 * np.pi * s / 1300 + 1.0),
                           s_max, ds, x0, y0, name="truth")
