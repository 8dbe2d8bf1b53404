"""A measured or predicted water-level series at a gauge, interpolated to any time inside it.

Between samples the level is a cubic spline through each run of samples without a gap (linear if
``interpolation="linear"``); a gap longer than ``max_gap_s`` (default: 3 sampling intervals, the median
spacing) is never bridged: times in it get NaN. The series' high and low waters (for pairing with other
gauges along the river) are found by :func:`riverdepth.tide.sources.find_extremes`.

Default error (``sigma_m``): 0.02 m, a good tide gauge; give the series' own accuracy when known.
"""

from __future__ import annotations

import math

import numpy as np

from ..errors import TideError
from ..io.tides import TideSeries
from ..position.timebase import interp_at
from ..utc import to_ns, to_seconds
from .sources import DEFAULT_SIGMA_M, Events, GaugeSource, find_extremes

__all__ = ["SeriesSource"]


class SeriesSource(GaugeSource):
    """Water level from a time series (UTC ``datetime64`` times, metres; NaN = missing sample)."""

    method = "series"

    def __init__(self, name: str, times, levels_m, *, max_gap_s: float | None = None,
                 interpolation: str = "cubic", min_range_m: float = 0.05, double_low_water: bool = False, **kw):
        super().__init__(name, **kw)
        t = np.asarray(times, dtype="datetime64[ns]")
        h = np.asarray(levels_m, dtype=float)
        where = f"gauge {self.name!r}" + (f" ({self.source})" if self.source else "")
        if t.ndim != 1 or t.shape != h.shape:
            raise TideError(f"{where}: times and levels must be 1-D of equal length; got {t.shape} and {h.shape}")
        if np.isnat(t).any():
            raise TideError(f"{where}: {int(np.isnat(t).sum())} series time(s) are NaT; every sample needs a time")
        if t.size < 2 or not (np.diff(t) > np.timedelta64(0, "ns")).all():
            raise TideError(f"{where}: a series needs at least 2 samples in strictly increasing time")
        finite = np.isfinite(h)
        if finite.sum() < 2:
            raise TideError(f"{where}: the series has {int(finite.sum())} finite level(s); need at least 2")
        if interpolation not in ("cubic", "linear"):
            raise TideError(f"{where}: interpolation {interpolation!r}; expected 'cubic' or 'linear'")
        self._t_ns = t[finite]
        self._h = h[finite]
        self._ts = to_seconds(self._t_ns)
        step = float(np.median(np.diff(to_seconds(t))))
        self.step_s = step
        self.max_gap_s = float(max_gap_s) if max_gap_s is not None else 3.0 * step
        if not (math.isfinite(self.max_gap_s) and self.max_gap_s > 0):
            raise TideError(f"{where}: max_gap_s = {max_gap_s!r}; expected seconds > 0")
        self.interpolation = interpolation
        self.missing = int((~finite).sum())
        self._min_range_m = float(min_range_m)
        self._double_lw = bool(double_low_water)
        self._events: Events | None = None

    @classmethod
    def from_series(cls, s: TideSeries, **kw) -> "SeriesSource":
        kw.setdefault("latitude_deg", s.latitude_deg)
        kw.setdefault("longitude_deg", s.longitude_deg)
        kw.setdefault("datum", s.datum)
        kw.setdefault("source", s.source)
        return cls(s.name, s.times, s.levels_m, **kw)

    @property
    def series(self) -> tuple[np.ndarray, np.ndarray]:
        """The finite samples ``(times datetime64[ns], levels m)``."""
        return self._t_ns, self._h

    def _span_s(self):
        return float(self._ts[0]), float(self._ts[-1])

    def _default_sigma(self):
        return DEFAULT_SIGMA_M["series"]

    def _events_s(self, t0, t1):
        if self._events is None:
            self._events = find_extremes(self._ts, self._h, max_gap_s=self.max_gap_s, min_range_m=self._min_range_m,
                                         double_low_water=self._double_lw)
        return self._events

    def _level_s(self, t):
        t = np.asarray(t, float)
        out = np.full(t.shape, np.nan)
        ok = np.isfinite(t) & (t >= self._ts[0]) & (t <= self._ts[-1])
        if ok.any():
            val, good = interp_at(self._t_ns, self._h, to_ns(t[ok]), self.max_gap_s, method=self.interpolation)
            out[ok] = np.where(good, val, np.nan)
        return out
