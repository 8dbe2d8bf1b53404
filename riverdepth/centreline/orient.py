"""Which end of a centreline is the mouth, told by the tide: high water reaches the mouth first.

The gauges are anything with ``name``, ``longitude_deg``, ``latitude_deg`` and the extremes ``times``
(UTC ``datetime64``) and ``kinds`` (``"HW"`` for a high water) — a :class:`riverdepth.tide.sources.GaugeSource`
or a :class:`riverdepth.io.tides.Gauge`; this module does not import :mod:`riverdepth.tide`.
"""

from __future__ import annotations

import logging

import numpy as np

from ..geodesy import Projector
from .line import Centreline

__all__ = ["orient_by_tide"]

log = logging.getLogger(__name__)


def orient_by_tide(centreline: Centreline, gauges: list, projector: Projector) -> tuple[Centreline, bool]:
    """Reverse a fitted centreline if the tide reaches its far end first (chainage 0 must be the mouth).

    The tide travels upstream: high water comes later at the upstream gauge. Compares the two gauges
    farthest apart along the line by the median lag of their high waters.
    """
    if len(gauges) < 2:
        log.warning("fitted centreline: fewer than 2 gauges, so its direction (mouth first) is taken from the track")
        return centreline, False
    gx, gy = projector.forward([g.longitude_deg for g in gauges], [g.latitude_deg for g in gauges])
    s, _, _ = centreline.locate(gx, gy, extend=True)
    a, b = gauges[int(np.nanargmin(s))], gauges[int(np.nanargmax(s))]
    hw_a, hw_b = a.times[a.kinds == "HW"], b.times[b.kinds == "HW"]
    if not (len(hw_a) and len(hw_b)):
        return centreline, False
    lag = (hw_b[:, None] - hw_a[None, :]) / np.timedelta64(1, "h")
    nearest = lag[np.arange(lag.shape[0]), np.argmin(np.abs(lag), axis=1)]
    if np.median(nearest) < 0:
        log.info("fitted centreline reversed: high water reaches %s before %s, so %s is downstream", b.name, a.name, b.name)
        return centreline.reversed(), True
    return centreline, False
