"""GPS time ↔ UTC with the leap-second table.

GPS time started equal to UTC at 1980-01-06T00:00:00 and has no leap seconds, so GPS − UTC grows by one
second at each UTC leap second: 18 s since 2017-01-01. Functions take a scalar or an array of
``datetime64`` (anything ``np.asarray(..., "datetime64[ns]")`` accepts) and return the same kind; NaT stays NaT.

The leap second itself (UTC 23:59:60) cannot be written in ``datetime64``: the GPS second that carries it
(e.g. GPS 2017-01-01T00:00:17) maps onto UTC 2017-01-01T00:00:00, as RTKLIB's ``gpst2utc`` does. Times
before the GPS epoch get offset 0.
"""

from __future__ import annotations

import numpy as np

__all__ = ["LEAP_SECONDS", "gps_minus_utc", "gps_to_utc", "utc_to_gps"]

#: UTC dates from which GPS − UTC took the given value (seconds). IERS Bulletin C; no leap second
#: has been announced after 2017-01-01.
LEAP_SECONDS: tuple[tuple[str, int], ...] = (
    ("1981-07-01", 1), ("1982-07-01", 2), ("1983-07-01", 3), ("1985-07-01", 4), ("1988-01-01", 5),
    ("1990-01-01", 6), ("1991-01-01", 7), ("1992-07-01", 8), ("1993-07-01", 9), ("1994-07-01", 10),
    ("1996-01-01", 11), ("1997-07-01", 12), ("1999-01-01", 13), ("2006-01-01", 14), ("2009-01-01", 15),
    ("2012-07-01", 16), ("2015-07-01", 17), ("2017-01-01", 18),
)

_SEC = np.timedelta64(1_000_000_000, "ns")
_STEP_UTC = np.array([np.datetime64(d, "ns") for d, _ in LEAP_SECONDS])
_OFFSET = np.array([0] + [n for _, n in LEAP_SECONDS], dtype=np.int64)
# The same steps expressed in GPS time: UTC midnight + the new offset.
_STEP_GPS = _STEP_UTC + _OFFSET[1:] * _SEC


def _as_ns(t):
    arr = np.asarray(t, dtype="datetime64[ns]")
    return arr, arr.ndim == 0


def gps_minus_utc(t_utc):
    """GPS − UTC in whole seconds (int64) at UTC time(s) ``t_utc``; 0 before 1981-07-01."""
    arr, scalar = _as_ns(t_utc)
    out = _OFFSET[np.searchsorted(_STEP_UTC, arr, side="right")]
    return int(out) if scalar else out


def gps_to_utc(t_gps):
    """Convert GPS time (``datetime64``) to UTC ``datetime64[ns]``; scalar in, scalar out."""
    arr, scalar = _as_ns(t_gps)
    out = arr - _OFFSET[np.searchsorted(_STEP_GPS, arr, side="right")] * _SEC
    return out[()] if scalar else out


def utc_to_gps(t_utc):
    """Convert UTC (``datetime64``) to GPS time ``datetime64[ns]``; scalar in, scalar out."""
    arr, scalar = _as_ns(t_utc)
    out = arr + _OFFSET[np.searchsorted(_STEP_UTC, arr, side="right")] * _SEC
    return out[()] if scalar else out
