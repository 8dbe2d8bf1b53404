"""Positions over short GNSS gaps, carried forward from the last speed and course."""

from __future__ import annotations

import numpy as np

from ..utc import seconds_since

__all__ = ["dead_reckon"]


def dead_reckon(t_src, x, y, speed_ms, course_deg, t_query, max_bridge_s: float):
    """Positions at ``t_query`` carried forward from the last source sample by its speed and course.

    For each query, the last source sample at or before it (``t_src`` sorted) with a finite position,
    speed and course gives ``x + v·Δt·sin(course)``, ``y + v·Δt·cos(course)`` (course over ground,
    clockwise from grid north; a heading only if there is no course — crab angle is then an error).
    Returns ``(x, y, ok)``; ``ok`` is False (and x, y NaN) where Δt exceeds ``max_bridge_s``, before the
    first sample, or for NaT queries. A query at a sample's own time gets that sample (Δt = 0).
    """
    ts = np.asarray(t_src, "datetime64[ns]")
    tq = np.asarray(t_query, "datetime64[ns]")
    x, y, v, c = (np.asarray(a, float) for a in (x, y, speed_ms, course_deg))
    good = np.isfinite(x) & np.isfinite(y) & np.isfinite(v) & np.isfinite(c) & ~np.isnat(ts)
    xo, yo = np.full(tq.shape, np.nan), np.full(tq.shape, np.nan)
    ok = np.zeros(tq.shape, bool)
    if not good.any():
        return xo, yo, ok
    tg = ts[good]
    k = np.searchsorted(tg, tq, "right") - 1
    dt = np.where(k >= 0, seconds_since(tq, tg[np.maximum(k, 0)]), np.inf)
    ok = (k >= 0) & ~np.isnat(tq) & (dt <= max_bridge_s)
    kk = np.maximum(k, 0)
    rad = np.radians(c[good][kk])
    step = v[good][kk] * np.where(ok, dt, 0.0)
    xo = np.where(ok, x[good][kk] + step * np.sin(rad), np.nan)
    yo = np.where(ok, y[good][kk] + step * np.cos(rad), np.nan)
    return xo, yo, ok
