"""The sounding filters of a survey day (flags in :mod:`riverdepth.flags`).

Every sounding keeps its flags; nothing is dropped. Each filter is a pure function over numpy
arrays (a mask or integer flags out, the inputs untouched), usable on its own in a notebook; the pipeline
decides which filters run with which limits (``[qc]`` in survey.toml).
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..config import QcSettings, VesselSettings
from ..flags import REJECTING, Flag
from ..utc import seconds_since

__all__ = [
    "flag_soundings", "depth_gate", "multiple_echoes", "spikes", "stops",
    "speed_limits", "tilt", "beam_tilt_deg", "depth_rate", "steep_slope",
]


def flag_soundings(q: QcSettings, v: VesselSettings, sound: pd.DataFrame, beyond_centreline: np.ndarray,
                   time_flags: np.ndarray) -> np.ndarray:
    """Integer flags per ping from every filter, with the ``[qc]`` limits (before the tide stage).

    ``sound.depth_m`` is the corrected depth; the filters that look at the depth series (echoes, spikes,
    slopes) see only the pings no earlier filter has rejected (:data:`riverdepth.flags.REJECTING`).
    """
    time = sound.time.to_numpy()
    depth = sound.depth_m.to_numpy()
    flags = depth_gate(depth, q.min_depth_m, q.max_depth_m) | time_flags
    flags[np.isnat(time)] |= Flag.NO_TIME
    echo = multiple_echoes(time, depth, flags == 0, draft=v.transducer[2] - v.waterline_z,
                           window_s=q.multiple_echo_window_s, tolerance=q.multiple_echo_tolerance)
    flags[echo] |= Flag.MULTIPLE_ECHO
    heave_free = depth - np.nan_to_num(sound.heave_m.to_numpy())
    usable = (flags & REJECTING) == 0
    flags[spikes(time, heave_free, usable, window_s=q.spike_window_s, n_mad=q.spike_n_mad,
                 min_abs_m=q.spike_min_m)] |= Flag.SPIKE
    usable = (flags & REJECTING) == 0
    flags[steep_slope(time, heave_free, usable, latency_uncertainty_s=q.latency_uncertainty_s,
                      limit_m=q.steep_slope_limit_m)] |= Flag.STEEP_SLOPE
    flags[~sound.positioned.to_numpy()] |= Flag.NO_POSITION
    flags |= sound.gnss_flags.to_numpy()
    flags |= speed_limits(sound.speed_ms.to_numpy(), q.stop_speed_ms, q.max_speed_ms)
    flags[beyond_centreline] |= Flag.BEYOND_CENTRELINE
    return flags


def depth_gate(depth, min_depth: float, max_depth: float) -> np.ndarray:
    """Flags for empty/zero depths and depths outside the gate."""
    depth = np.asarray(depth, float)
    flags = np.zeros(depth.shape, np.int64)
    empty = ~np.isfinite(depth) | (depth <= 0)
    flags[empty] |= Flag.NO_DEPTH
    flags[~empty & ((depth < min_depth) | (depth > max_depth))] |= Flag.DEPTH_GATE
    return flags


def multiple_echoes(time, depth, usable, *, draft: float = 0.0, window_s: float = 20.0,
                    tolerance: float = 0.15, iterations: int = 3) -> np.ndarray:
    """Boolean mask of soundings that look like the 2nd/3rd echo of the local depth.

    A k-th echo travels k times between bed and surface, so its apparent depth below the transducer is
    about k·(d + draft) − draft. The local depth is a centred rolling lower quartile over ``window_s`` (robust while
    echoes fill up to three quarters of the window), recomputed without the echoes found so far.
    Pings without a time are never flagged here.
    """
    time = np.asarray(time, "datetime64[ns]")
    timed = np.flatnonzero(~np.isnat(time))
    order = timed[np.argsort(time[timed], kind="stable")]
    d = np.asarray(depth, float)[order]
    use = np.asarray(usable, bool)[order]
    found = np.zeros(d.shape, bool)
    index = pd.DatetimeIndex(time[order])
    tn, win = index.asi8, int(round(window_s * 1e9))

    def quartile(rows):
        series = pd.Series(np.where(use[rows] & ~found[rows], d[rows], np.nan), index=index[rows])
        return series.rolling(f"{window_s}s", center=True, min_periods=3).quantile(0.25).to_numpy()

    local = quartile(slice(None)).copy()  # writable (pandas hands out read-only views)
    for it in range(iterations):
        with np.errstate(divide="ignore", invalid="ignore"):  # a zero local depth + draft: no multiple there
            ratio = (d + draft) / (local + draft)
        new = use & ~found & ((np.abs(ratio - 2) < 2 * tolerance) | (np.abs(ratio - 3) < 3 * tolerance))
        found |= new
        if not new.any() or it + 1 == iterations:
            break
        # only the windows holding a new echo change: their quartile, from the samples around them
        centres = tn[new]
        rows = np.flatnonzero(_near(tn, centres, 2 * win))
        redo = _near(tn[rows], centres, win)
        local[rows[redo]] = quartile(rows)[redo]
    out = np.zeros(time.shape, bool)
    out[order] = found
    return out


def _near(tn: np.ndarray, centres: np.ndarray, radius: int) -> np.ndarray:
    """Mask of the sorted times ``tn`` (int ns) within ``radius`` ns of any of ``centres``.

    A centred rolling statistic at a sample depends only on the samples within half its window: after a
    few samples change, it is recomputed (exactly, on the same values) only near them.
    """
    lo = np.searchsorted(tn, centres - radius, "left")
    hi = np.searchsorted(tn, centres + radius, "right")
    edges = np.bincount(lo, minlength=tn.size + 1) - np.bincount(hi, minlength=tn.size + 1)
    return np.cumsum(edges[:-1]) > 0


def _time_order(time):
    """(indices of the timed samples in time order, their times as a DatetimeIndex)."""
    time = np.asarray(time, "datetime64[ns]")
    timed = np.flatnonzero(~np.isnat(time))
    order = timed[np.argsort(time[timed], kind="stable")]
    return order, pd.DatetimeIndex(time[order])


def spikes(time, depth, usable, *, window_s: float = 10.0, n_mad: float = 5.0, min_abs_m: float = 0.3,
           min_rel: float = 0.1, min_periods: int = 5, iterations: int = 2) -> np.ndarray:
    """Boolean mask of soundings that stand out from the bed along the track (fish, weed, noise).

    Robust and local: the bed is a centred rolling median over ``window_s`` of the usable soundings, its
    scale the rolling median of the absolute deviations from it (MAD, ×1.4826 for a normal σ). A sounding
    is a spike when ``|depth − median| > max(n_mad·1.4826·MAD, min_rel·median, min_abs_m)``: the MAD term
    adapts to rough beds and heave, the relative term to depth (a 20 % fish return is a spike at 3 m and at
    30 m), the absolute term keeps flat calm water from flagging centimetre noise. A burst shorter than
    half the window cannot move the median. ``iterations`` recomputes the median without the spikes found
    so far. Both sides are tested (shallow: fish and weed; deep: noise). Unusable pings and pings without a
    time, or with fewer than ``min_periods`` usable neighbours in the window, are never flagged. Heave
    widens the MAD: where it is known well (fixed GNSS), pass heave-free depths (depth − heave) to catch
    smaller spikes.

    >>> t = np.datetime64("2026-01-01", "ns") + np.arange(100) * np.timedelta64(200, "ms")
    >>> d = np.full(100, 8.0); d[50] = 4.0
    >>> np.flatnonzero(spikes(t, d, np.ones(100, bool))).tolist()
    [50]
    """
    order, index = _time_order(time)
    d = np.asarray(depth, float)[order]
    use = np.asarray(usable, bool)[order] & np.isfinite(d)
    found = np.zeros(d.shape, bool)
    win = int(round(window_s * 1e9))
    window = f"{win}ns"
    tn = index.asi8

    def med_mad(rows):
        values = np.where(use[rows] & ~found[rows], d[rows], np.nan)
        med = pd.Series(values, index=index[rows]).rolling(window, center=True, min_periods=min_periods).median()
        med = med.to_numpy()
        dev = pd.Series(np.abs(values - med), index=index[rows])
        return med, dev.rolling(window, center=True, min_periods=min_periods).median().to_numpy()

    med, mad = (a.copy() for a in med_mad(slice(None)))  # writable (pandas hands out read-only views)
    for it in range(max(1, iterations)):
        with np.errstate(invalid="ignore"):
            limit = np.fmax(np.fmax(n_mad * 1.4826 * mad, min_rel * np.abs(med)), min_abs_m)
            new = use & ~found & np.isfinite(med) & (np.abs(d - med) > limit)
        found |= new
        if not new.any() or it + 1 >= iterations:
            break
        # the median changes within half a window of a new spike, the MAD within a window: recompute both
        # within two windows, from the samples within four (see _near)
        centres = tn[new]
        rows = np.flatnonzero(_near(tn, centres, 4 * win))
        redo = _near(tn[rows], centres, 2 * win)
        m, a = med_mad(rows)
        med[rows[redo]], mad[rows[redo]] = m[redo], a[redo]
    out = np.zeros(np.shape(depth), bool)
    out[order] = found
    return out


def stops(speed_ms, stop_speed: float) -> np.ndarray:
    """Mask of samples where the boat is (nearly) stopped."""
    return np.asarray(speed_ms, float) < stop_speed


def speed_limits(speed_ms, min_speed: float, max_speed: float | None = None) -> np.ndarray:
    """Flags: ``STOPPED`` below ``min_speed``, ``SPEED`` above ``max_speed`` (None: no upper limit).

    A NaN speed (not positioned) gets neither: the positioning flags say why.
    """
    v = np.asarray(speed_ms, float)
    flags = np.zeros(v.shape, np.int64)
    with np.errstate(invalid="ignore"):
        flags[v < min_speed] |= Flag.STOPPED
        if max_speed is not None:
            flags[v > max_speed] |= Flag.SPEED
    return flags


def beam_tilt_deg(roll_deg, pitch_deg) -> np.ndarray:
    """Angle (degrees) between the transducer axis (vessel z) and the vertical: cos τ = cos φ · cos θ.

    Exact for the rotation R = Rz(ψ)·Ry(θ)·Rx(φ) of :mod:`riverdepth.position.motion`: the vessel z axis points down
    with component cos θ·cos φ.
    """
    r, p = np.radians(np.asarray(roll_deg, float)), np.radians(np.asarray(pitch_deg, float))
    return np.degrees(np.arccos(np.clip(np.cos(r) * np.cos(p), -1.0, 1.0)))


def tilt(roll_deg, pitch_deg, half_beam_deg: float, max_deg: float):
    """Depth factor and flags for a tilted single-beam transducer: ``(factor, flags)``.

    Model (flat bed, conical beam of half-angle α): the sounder reports the slant range to the nearest bed
    point inside its beam. With the beam axis tilted by τ (:func:`beam_tilt_deg`) up to α, the vertical is
    still inside the cone, so the nearest point is straight below and range = depth: factor 1. Beyond α
    the nearest point lies on the cone's edge nearest the vertical, at τ − α from it, so
    depth = range·cos(τ − α): ``factor = cos(τ − α)`` and ``TILT_CORRECTED``. Beyond ``max_deg`` the
    flat-bed assumption is not trusted: ``TILT`` (rejecting; the factor is still given). The horizontal
    shift of the bed point (range·sin(τ − α), towards the low side) is not applied. NaN attitude → factor
    1 and no flag.
    """
    tau = beam_tilt_deg(roll_deg, pitch_deg)
    with np.errstate(invalid="ignore"):
        over = tau > half_beam_deg
        factor = np.where(over, np.cos(np.radians(tau - half_beam_deg)), 1.0)
        flags = np.zeros(np.shape(tau), np.int64)
        flags[over] |= Flag.TILT_CORRECTED
        flags[tau > max_deg] |= Flag.TILT
    return factor, flags


def depth_rate(time, depth, usable, *, window_s: float = 5.0, min_samples: int = 5) -> np.ndarray:
    """Rate of change of depth (m/s) at every ping: least-squares slope over the usable pings in a centred window.

    NaN where the window holds fewer than ``min_samples`` usable pings or the ping has no time. Window sums
    by cumulative sums over the time-sorted series: O(n).
    """
    order, _ = _time_order(time)
    out = np.full(np.shape(depth), np.nan)
    if order.size == 0:
        return out
    t_all = np.asarray(time, "datetime64[ns]")[order]
    ts = seconds_since(t_all, t_all[0])
    d = np.asarray(depth, float)[order]
    use = np.asarray(usable, bool)[order] & np.isfinite(d)
    tu, du = ts[use], d[use]
    if tu.size == 0:
        return out
    c = [np.r_[0.0, np.cumsum(a)] for a in (np.ones_like(tu), tu, du, tu * tu, tu * du)]
    lo = np.searchsorted(tu, ts - window_s / 2, "left")
    hi = np.searchsorted(tu, ts + window_s / 2, "right")
    n, st, sd, stt, std = (a[hi] - a[lo] for a in c)
    with np.errstate(invalid="ignore", divide="ignore"):
        var = stt - st * st / n
        rate = (std - st * sd / n) / var
    rate[(n < min_samples) | ~(var > 1e-9 * np.maximum(n, 1))] = np.nan
    out[order] = rate
    return out


def steep_slope(time, depth, usable, *, latency_uncertainty_s: float, limit_m: float,
                window_s: float = 5.0) -> np.ndarray:
    """Mask of latency-sensitive soundings: ``|d depth/dt| × latency_uncertainty_s > limit_m``.

    A sounder latency wrong by δt puts each depth where the boat was δt earlier or later; on a bed whose
    depth under the moving boat changes at rate r the depth error is r·δt (the boat speed is already in r:
    bed slope × speed). Uses :func:`depth_rate` over ``window_s``.
    """
    rate = depth_rate(time, depth, usable, window_s=window_s)
    with np.errstate(invalid="ignore"):
        return np.abs(rate) * abs(latency_uncertainty_s) > limit_m
