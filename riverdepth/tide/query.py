"""What the ``riverdepth tide`` commands compute: the level at a place and time, a series, the day drawn
(:func:`riverdepth.products.plots.plot_tide_day`).

Each function takes a source from :func:`riverdepth.tide.load_tide_source` (a :class:`RiverTide` or a
single :class:`GaugeSource`) and plain arguments, and returns plain data; the CLI only prints it.
"""

from __future__ import annotations

import math
import re

import numpy as np

from ..errors import TideError
from ..geodesy import Projector, parse_lat_lon
from .halfwave import as_utc_ns
from .river import TideFlag
from .sources import GaugeSource

__all__ = ["Place", "resolve_place", "level_at", "series_between", "parse_step", "day_of", "flag_names"]

_STEP_UNITS = {"s": 1, "sec": 1, "second": 1, "seconds": 1, "min": 60, "m": 60, "minute": 60, "minutes": 60,
               "h": 3600, "hour": 3600, "hours": 3600}
MAX_ROWS = 5_000_000
#: the messages of a bad ``--at`` (see :func:`riverdepth.geodesy.parse_lat_lon`)
_AT_MESSAGES = {"bad_format": "{where} {value!r} is not LAT,LON in decimal degrees, e.g. --at=-0.5029,117.1544",
                "out_of_range": "{where} {value!r}: latitude must be in [-90, 90] and longitude in [-180, 360]"}


class Place:
    """Where a level is asked for: a chainage (m, NaN for a single gauge) and how it was given."""

    def __init__(self, chainage_m: float, text: str, offset_m: float = math.nan):
        self.chainage_m = chainage_m
        self.text = text
        self.offset_m = offset_m


def flag_names(flags: int) -> list[str]:
    return [f.name for f in TideFlag if f and int(flags) & f] or ["OK"]


def resolve_place(source, chainage_km=None, at=None, *, centreline=None) -> Place:
    """The chainage of ``--chainage-km KM`` or ``--at "LAT,LON"`` (located on the source's centreline)."""
    if isinstance(source, GaugeSource):
        return Place(math.nan, f"gauge {source.name}")
    if chainage_km is not None and at is not None:
        raise TideError("give either --chainage-km or --at, not both")
    if chainage_km is not None:
        if not math.isfinite(chainage_km):
            raise TideError(f"--chainage-km {chainage_km!r} must be a finite number of km")
        return Place(float(chainage_km) * 1000.0, f"chainage {chainage_km:.3f} km")
    if at is not None:
        lon, lat = parse_lat_lon(str(at), "--at", TideError, **_AT_MESSAGES)
        line = centreline if centreline is not None else source.centreline
        if line is None:
            raise TideError(f"--at needs the river centreline: put a centreline.csv in the tide-table directory "
                            f"{source.origin or ''} or give --centreline FILE".replace("  ", " "))
        x, y = Projector(line.crs).forward([lon], [lat])
        s, n, beyond = line.locate(x, y)
        if beyond[0]:
            raise TideError(f"--at {lat},{lon} lies beyond the ends of the centreline ({line.length / 1000:.1f} km)")
        return Place(float(s[0]), f"{lat:.5f},{lon:.5f} → chainage {s[0] / 1000:.3f} km, offset {n[0]:+.0f} m",
                     float(n[0]))
    if len(source.sources) == 1:
        return Place(float(source.chainages_m[0]), f"gauge {source.sources[0].name}")
    raise TideError(f"{source.origin or 'the tide source'} has {len(source.sources)} gauges: say where with "
                    "--chainage-km KM or --at LAT,LON")


def level_at(source, place: Place, time) -> dict:
    """Level, uncertainty and provenance at one place and time (a dict ready for printing or JSON)."""
    t = as_utc_ns(time, what="--time")
    if t.ndim != 0:
        raise TideError("--time must be one time, e.g. 2006-08-02T03:28:00Z")
    iso = np.datetime_as_string(t[()], unit="s") + "Z"
    if isinstance(source, GaugeSource):
        lev = float(source.level(t))
        unc = float(source.uncertainty(t))
        info = {"gauge": source.name, "method": source.method}
        flags = 0 if math.isfinite(lev) else int(TideFlag.OUTSIDE_TABLES)
        datum = source.datum
    else:
        r = source.level(place.chainage_m, t)
        lev, unc, flags = float(r.level_m), float(r.uncertainty_m), int(r.flags)
        ga, gb = int(r.gauge_a), int(r.gauge_b)
        gs = source.sources
        info = {"gauge_a": gs[ga].name if ga >= 0 else None, "gauge_b": gs[gb].name if gb >= 0 else None,
                "w": None if not math.isfinite(float(r.w)) else float(r.w),
                "methods": sorted({gs[i].method for i in (ga, gb) if i >= 0})}
        datum = gs[max(ga, 0)].datum
    out = {"time_utc": iso, "place": place.text, "level_m": lev if math.isfinite(lev) else None,
           "uncertainty_m": unc if math.isfinite(unc) else None, "flags": flag_names(flags), "datum": datum,
           **info}
    if math.isfinite(place.chainage_m) and not isinstance(source, GaugeSource):
        out["chainage_m"] = place.chainage_m
    if math.isfinite(place.offset_m):
        out["offset_m"] = place.offset_m
    return out


def parse_step(text: str) -> np.timedelta64:
    """``10min``, ``30s``, ``1h``, ``600`` (seconds) → timedelta64[ns] (> 0)."""
    m = re.fullmatch(r"\s*(\d+(?:\.\d*)?)\s*([a-zA-Z]*)\s*", str(text))
    if not m or (m.group(2) and m.group(2).lower() not in _STEP_UNITS):
        raise TideError(f"--step {text!r} is not a duration such as 10min, 30s or 1h")
    sec = float(m.group(1)) * _STEP_UNITS.get(m.group(2).lower() or "s", 1)
    if not sec > 0:
        raise TideError(f"--step {text!r} must be longer than zero")
    return np.timedelta64(int(round(sec * 1e9)), "ns")


def series_between(source, place: Place, start, end, step) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Times (start..end inclusive every step), levels and uncertainties at a place."""
    t0 = as_utc_ns(start, what="--start")[()]
    t1 = as_utc_ns(end, what="--end")[()]
    if not t1 >= t0:
        raise TideError(f"--end {end!r} is before --start {start!r}")
    n = int((t1 - t0) // step) + 1
    if n > MAX_ROWS:
        raise TideError(f"{n} rows from --start to --end every {step}; at most {MAX_ROWS} (use a longer --step)")
    t = t0 + np.arange(n) * step
    if isinstance(source, GaugeSource):
        return t, source.level(t), source.uncertainty(t)
    r = source.level(place.chainage_m, t)
    return t, r.level_m, r.uncertainty_m


def day_of(source, date) -> np.datetime64:
    if date is not None:
        try:
            return np.datetime64(str(date), "D")
        except ValueError:
            raise TideError(f"--date {date!r} is not a date such as 2006-08-02") from None
    span = source.span
    if np.isnat(span[0]):
        raise TideError("the source has no fixed span (a prediction or a constant): give --date")
    return np.datetime64(span[0], "D")
