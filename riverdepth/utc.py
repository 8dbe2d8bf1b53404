"""Times as numbers: float seconds since an epoch and back (``datetime64[ns]``, UTC throughout).

Every conversion of a time to float seconds goes through :func:`seconds_since`: float64 seconds relative to
an epoch near the data keep microsecond resolution over decades, and NaT maps to NaN (and back).
"""

from __future__ import annotations

import numpy as np

__all__ = ["seconds_since", "to_seconds", "to_ns"]

_UNIX_EPOCH = np.datetime64(0, "ns")


def seconds_since(t, epoch) -> np.ndarray:
    """Float seconds of ``t`` since ``epoch`` (NaT → NaN); ``epoch`` may be an array broadcast against ``t``.

    >>> seconds_since(np.array(["2026-01-01T00:00:01.5", "NaT"], "datetime64[ns]"), np.datetime64("2026-01-01"))
    array([1.5, nan])
    """
    t = np.asarray(t, "datetime64[ns]")
    epoch = np.asarray(epoch, "datetime64[ns]")
    # integer nanoseconds / 1e9: what timedelta64 / timedelta64(1, "s") computes, without its slow loop
    with np.errstate(over="ignore"):
        out = np.subtract(t.view(np.int64), epoch.view(np.int64)) / 1e9
    nat = np.isnat(t) | np.isnat(epoch)
    if out.ndim == 0 or nat.shape != out.shape:
        return np.where(nat, np.nan, out)
    if nat.any():
        out[nat] = np.nan
    return out


def to_seconds(t) -> np.ndarray:
    """``datetime64`` → float seconds since 1970-01-01 (NaT → NaN)."""
    return seconds_since(t, _UNIX_EPOCH)


def to_ns(t_s) -> np.ndarray:
    """Float seconds since 1970-01-01 → ``datetime64[ns]`` (NaN → NaT)."""
    t = np.asarray(t_s, dtype=float)
    ok = np.isfinite(t)
    out = np.full(t.shape, np.datetime64("NaT"), dtype="datetime64[ns]")
    out[ok] = np.round(t[ok] * 1e9).astype(np.int64).astype("datetime64[ns]")
    return out
