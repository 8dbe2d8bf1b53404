"""Sine half-wave between one gauge's successive high and low waters (docs/architecture.md,
"Tide at one gauge").

Between extremes (t_i, h_i) and (t_i+1, h_i+1)::

    H(t) = m + a·sin(2π(t − t0)/T),  t0 = (t_i + t_i+1)/2,  T = 2(t_i+1 − t_i),
    m = (h_i + h_i+1)/2,  a = (h_i+1 − h_i)/2

The formula is written once, in :func:`sine_halfwave` (the tables' curve in :mod:`riverdepth.tide.sources`
and the baseline of the learned shapes in :mod:`riverdepth.tide.shape` call it too); the single-sequence
and per-row searches below only decide which pair of extremes a query time falls between. Times are UTC
``datetime64[ns]`` (or plain float seconds, when both the queries and the extremes are floats); heights
in metres.
"""

from __future__ import annotations

import datetime as _dt

import numpy as np
import pandas as pd

from ..errors import TideError
from ..io.tides import parse_utc
from ..utc import seconds_since

__all__ = ["halfwave_level", "halfwave_level_rows", "sine_halfwave", "as_utc_ns"]


def sine_halfwave(t, t_i, h_i, t_j, h_j, *, phase: bool = False):
    """The sine half-wave at times ``t`` between (t_i, h_i) and (t_j, h_j); float seconds, metres.

    All arguments broadcast against each other. This is the only implementation of the formula (its two
    halves, :func:`halfwave_sine` and :func:`halfwave_heights`, serve callers that share one sine between
    curves). With ``phase``, also :func:`sin2_pi_tau` (the tables' error shape).
    """
    m, a = halfwave_heights(h_i, h_j)
    sine = halfwave_sine(t, t_i, t_j)
    level = m + a * sine
    return (level, sin2_pi_tau(sine)) if phase else level


def halfwave_sine(t, t_i, t_j):
    """sin(2π(t − t0)/T), t0 = (t_i + t_j)/2, T = 2(t_j − t_i): −1 at t_i, +1 at t_j."""
    t0 = 0.5 * (t_i + t_j)
    period = 2.0 * (t_j - t_i)
    return np.sin(2.0 * np.pi * (t - t0) / period)


def halfwave_heights(h_i, h_j):
    """Mean level m = (h_i + h_j)/2 and amplitude a = (h_j − h_i)/2 of the half-wave."""
    return 0.5 * (h_i + h_j), 0.5 * (h_j - h_i)


def sin2_pi_tau(sine):
    """sin²(π·τ), τ = (t − t_i)/(t_j − t_i) the phase in [0, 1], from the half-wave's sine: its angle lies in
    [−π/2, π/2] between the extremes, so this is the angle's cos² = 1 − sine², without a second trigonometric
    call (and squared, as the tables' error needs it)."""
    return np.maximum(1.0 - sine * sine, 0.0)


# --------------------------------------------------------------------------------------------------
# time handling (shared with river.py)

def as_utc_ns(x, *, what: str = "time") -> np.ndarray:
    """Times → ``datetime64[ns]`` UTC array of the same shape (0-d for a scalar).

    Accepts ``datetime64`` (any unit), ISO 8601 strings (``Z``/offset/naive = UTC), ``datetime``
    (aware → converted to UTC; naive = UTC), pandas timestamps, and lists/arrays of these. Numbers are
    refused: a bare number has no unit.
    """
    if isinstance(x, str):
        return np.asarray(parse_utc(x, where=what))
    if isinstance(x, np.datetime64):
        return np.asarray(x.astype("datetime64[ns]"))
    arr = np.asarray(x) if not isinstance(x, _dt.datetime) else np.asarray(x, dtype=object)
    if arr.dtype.kind == "M":
        return arr.astype("datetime64[ns]", copy=False)
    if arr.dtype.kind in "biufc":
        raise TideError(f"{what}: got numbers ({arr.dtype}); expected datetime64, ISO 8601 strings such as "
                        "'2006-08-02T03:28:00Z' or datetime objects (UTC)")
    try:
        idx = pd.to_datetime(arr.ravel(), utc=True)
    except (ValueError, TypeError) as exc:
        raise TideError(f"{what}: cannot read as UTC times ({exc}); expected datetime64, ISO 8601 strings "
                        "such as '2006-08-02T03:28:00Z' or datetime objects") from None
    return np.asarray(idx.tz_localize(None).to_numpy(dtype="datetime64[ns]")).reshape(arr.shape)


# --------------------------------------------------------------------------------------------------
# float-seconds kernels (no validation; river.py calls these)

def _level_seq(t: np.ndarray, tx: np.ndarray, hx: np.ndarray) -> np.ndarray:
    """Half-wave level at float times ``t`` for one sorted extreme sequence; NaN outside [tx[0], tx[-1]]."""
    i = np.clip(np.searchsorted(tx, t, side="right") - 1, 0, tx.size - 2)
    out = sine_halfwave(t, tx[i], hx[i], tx[i + 1], hx[i + 1])
    inside = (t >= tx[0]) & (t <= tx[-1])  # NaN times compare False
    return np.where(inside, out, np.nan)


def _level_rows(t: np.ndarray, tr: np.ndarray, hr: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per-row half-wave: ``t`` (N,), rows ``tr``/``hr`` (N, K) sorted along K.

    Returns the level (N,), NaN outside each row's [first, last], and the index j (N,) of the left
    extreme used (clipped to 0..K-2), so callers can reject particular intervals.
    """
    k = tr.shape[1]
    j = np.clip((tr <= t[:, None]).sum(axis=1) - 1, 0, k - 2)  # comparison count = per-row searchsorted
    jj = j[:, None]
    t_i = np.take_along_axis(tr, jj, 1)[:, 0]
    t_j = np.take_along_axis(tr, jj + 1, 1)[:, 0]
    h_i = np.take_along_axis(hr, jj, 1)[:, 0]
    h_j = np.take_along_axis(hr, jj + 1, 1)[:, 0]
    out = sine_halfwave(t, t_i, h_i, t_j, h_j)
    inside = (t >= tr[:, 0]) & (t <= tr[:, -1])
    return np.where(inside, out, np.nan), j


# --------------------------------------------------------------------------------------------------
# public, validated entry points

def _to_float_times(t, t_ext, *, what: str):
    """Bring queries and extremes to float seconds on a common epoch (or keep them as floats)."""
    t_ext_arr = np.asarray(t_ext)
    if t_ext_arr.dtype.kind in "iuf":
        t_arr = np.asarray(t)
        if t_arr.dtype.kind not in "iuf":
            raise TideError(f"{what}: extremes are float seconds but the query times are {t_arr.dtype}; "
                            "give both as numbers or both as datetime64")
        return t_arr.astype(float), t_ext_arr.astype(float)
    ext_ns = as_utc_ns(t_ext, what=f"{what} extremes")
    epoch = np.min(ext_ns) if ext_ns.size else np.datetime64(0, "ns")
    t_ns = as_utc_ns(t, what=f"{what} times")
    return seconds_since(t_ns, epoch), seconds_since(ext_ns, epoch)


def halfwave_level(t, t_ext, h_ext) -> np.ndarray:
    """Tide level (m) at times ``t`` from one gauge's sorted high/low waters ``t_ext``, ``h_ext``.

    ``t``: datetime64 / ISO strings / datetimes (scalar or array), or float seconds when ``t_ext`` is
    float seconds too. Returns an array shaped like ``t``; NaN outside [t_ext[0], t_ext[-1]] and for NaT.

    >>> t = np.array(["2006-08-02T01:00", "2006-08-02T07:00"], "datetime64[ns]")
    >>> float(halfwave_level(np.datetime64("2006-08-02T04:00"), t, [1.5, 0.3]))  # mid-time → mean
    0.9
    """
    tq, tx = _to_float_times(t, t_ext, what="halfwave_level")
    hx = np.asarray(h_ext, dtype=float)
    if tx.ndim != 1 or hx.shape != tx.shape or tx.size < 2:
        raise TideError(f"halfwave_level: t_ext and h_ext must be 1-D of equal length >= 2; "
                        f"got shapes {tx.shape} and {hx.shape}")
    _check_increasing(tx, "halfwave_level: t_ext")
    if not np.all(np.isfinite(hx)):
        raise TideError(f"halfwave_level: h_ext holds non-finite heights at index "
                        f"{np.flatnonzero(~np.isfinite(hx)).tolist()}; every extreme needs a height")
    return _level_seq(tq.ravel(), tx, hx).reshape(tq.shape)


def halfwave_level_rows(t, t_ext_rows, h_ext_rows) -> np.ndarray:
    """Tide level (m) where each query point has its own extreme sequence (e.g. interpolated between gauges).

    ``t`` (N,); ``t_ext_rows``, ``h_ext_rows`` (N, K), times sorted along K (datetime64, or float seconds
    when ``t`` is float). Returns (N,), NaN where ``t`` is outside its row's [first, last].
    """
    tq, tr = _to_float_times(t, t_ext_rows, what="halfwave_level_rows")
    hr = np.asarray(h_ext_rows, dtype=float)
    tq = np.atleast_1d(tq)
    if tr.ndim != 2 or hr.shape != tr.shape or tr.shape[1] < 2 or tq.shape != (tr.shape[0],):
        raise TideError(f"halfwave_level_rows: need t (N,) and t_ext_rows, h_ext_rows (N, K>=2); "
                        f"got {tq.shape}, {tr.shape}, {hr.shape}")
    bad = ~(np.diff(tr, axis=1) > 0).all(axis=1)
    if bad.any():
        raise TideError(f"halfwave_level_rows: extreme times not strictly increasing in row(s) "
                        f"{np.flatnonzero(bad)[:10].tolist()}; sort each row and remove duplicates")
    return _level_rows(tq, tr, hr)[0]


def _check_increasing(tx: np.ndarray, what: str) -> None:
    d = np.diff(tx)
    bad = np.flatnonzero(~(d > 0))
    if bad.size:
        i = int(bad[0])
        raise TideError(f"{what}: extreme times must be strictly increasing; index {i} ({tx[i]}) is followed "
                        f"by {tx[i + 1]} (sort them and remove duplicates)")
