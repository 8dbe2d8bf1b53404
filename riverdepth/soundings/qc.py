"""Quality flags and the sounding filters of a survey day.

Every sounding keeps its flags; nothing is dropped. ``Flag`` values are stable (they are written to the
GeoPackage as integers), so new flags only ever take new bits. Each filter is a pure function over numpy
arrays (a mask or integer flags out, the inputs untouched), usable on its own in a notebook; the pipeline
decides which filters run with which limits (``[qc]`` in survey.toml).
"""

from __future__ import annotations

import enum

import numpy as np
import pandas as pd

from ..utc import seconds_since

__all__ = [
    "Flag", "REJECTING", "HEIGHT_REJECTING", "flag_names", "depth_gate", "multiple_echoes", "spikes", "stops",
    "speed_limits", "gnss_quality", "flags_at", "tilt", "beam_tilt_deg", "depth_rate", "steep_slope", "split_passes",
]


class Flag(enum.IntFlag):
    """Why a sounding is doubtful. 0 = accepted."""

    NO_DEPTH = 1           # sounder gave an empty or zero depth (dropout)
    DEPTH_GATE = 2         # depth outside qc.min_depth_m .. qc.max_depth_m
    MULTIPLE_ECHO = 4      # ≈ 2× or 3× the local depth: a second (or third) echo
    NO_POSITION = 8        # no GNSS within gnss.max_gap_s of the ping: cannot be positioned (→ rejected)
    STOPPED = 16           # speed over ground below qc.stop_speed_ms
    BEYOND_CENTRELINE = 32  # foot of the perpendicular beyond the ends of the centreline, or offset too large
    TIDE_HELD = 64         # beyond the end gauges: the nearest gauge's tide was held
    NO_TIDE = 128          # no tide for this place and time (outside the tables, or refused)
    NO_TIME = 256          # the ping has no usable time
    SPIKE = 512            # departs from the along-track rolling median by more than the robust threshold (fish, weed)
    GNSS_FLOAT = 1024      # positioned from a float (or PPP) GNSS solution: decimetre heights
    GNSS_DGPS = 2048       # positioned from a DGPS/SBAS solution: decimetre-to-metre positions, metre heights
    GNSS_SINGLE = 4096     # positioned from a single-point (or invalid/estimated/unknown) solution: metres
    GNSS_STD = 8192        # GNSS standard deviation, satellite count or HDOP beyond its limit
    SPEED = 16384          # speed over ground above qc.max_speed_ms
    TILT_CORRECTED = 32768  # beam tilted beyond its half-angle: depth corrected for the tilt
    TILT = 65536           # beam tilt beyond qc.max_tilt_deg: the correction is not trusted
    STEEP_SLOPE = 131072   # depth changes so fast that the latency uncertainty makes an error above the limit
    DEAD_RECKONED = 262144  # position bridged over a GNSS gap from the last speed and course
    TIME_SUSPECT = 524288  # the logger time was duplicated or out of order and had to be adjusted


#: Flags that make a sounding unusable for the products (others only qualify it).
REJECTING = (Flag.NO_DEPTH | Flag.DEPTH_GATE | Flag.MULTIPLE_ECHO | Flag.NO_POSITION | Flag.NO_TIDE | Flag.NO_TIME
             | Flag.SPIKE | Flag.TILT)

#: Flags that keep a sounding out of products built on its GNSS height (CD height, separation model).
HEIGHT_REJECTING = Flag.GNSS_FLOAT | Flag.GNSS_DGPS | Flag.GNSS_SINGLE | Flag.GNSS_STD | Flag.DEAD_RECKONED


def flag_names(flags) -> np.ndarray:
    """Readable ``"NO_DEPTH|STOPPED"`` strings for an integer flag array ('' when accepted)."""
    flags = np.asarray(flags, dtype=np.int64)
    out = np.full(flags.shape, "", dtype=object)
    for value in np.unique(flags):
        if value:
            out[flags == value] = "|".join(f.name for f in Flag if f & value)
    return out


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
    for _ in range(iterations):
        series = pd.Series(np.where(use & ~found, d, np.nan), index=index)
        local = series.rolling(f"{window_s}s", center=True, min_periods=3).quantile(0.25).to_numpy()
        ratio = (d + draft) / (local + draft)
        new = use & ~found & ((np.abs(ratio - 2) < 2 * tolerance) | (np.abs(ratio - 3) < 3 * tolerance))
        if not new.any():
            break
        found |= new
    out = np.zeros(time.shape, bool)
    out[order] = found
    return out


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
    window = f"{int(round(window_s * 1e9))}ns"
    for _ in range(max(1, iterations)):
        series = pd.Series(np.where(use & ~found, d, np.nan), index=index)
        med = series.rolling(window, center=True, min_periods=min_periods).median().to_numpy()
        dev = pd.Series(np.abs(series.to_numpy() - med), index=index)
        mad = dev.rolling(window, center=True, min_periods=min_periods).median().to_numpy()
        with np.errstate(invalid="ignore"):
            limit = np.fmax(np.fmax(n_mad * 1.4826 * mad, min_rel * np.abs(med)), min_abs_m)
            new = use & ~found & np.isfinite(med) & (np.abs(d - med) > limit)
        if not new.any():
            break
        found |= new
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


# RTKLIB Q (1 fix, 2 float, 3 SBAS, 4 DGPS, 5 single, 6 PPP) and NMEA GGA quality (0 invalid, 1 GPS SPS,
# 2 DGPS, 3 PPS, 4 RTK fixed, 5 RTK float, 6 estimated, 7 manual, 8 simulation, 9 SBAS in NMEA 4.1)
# → flag; codes not listed count as single (the weakest class).
_QUALITY = {
    "rtklib": {1: 0, 2: Flag.GNSS_FLOAT, 3: Flag.GNSS_DGPS, 4: Flag.GNSS_DGPS, 5: Flag.GNSS_SINGLE, 6: Flag.GNSS_FLOAT},
    "gga": {4: 0, 5: Flag.GNSS_FLOAT, 2: Flag.GNSS_DGPS, 9: Flag.GNSS_DGPS, 1: Flag.GNSS_SINGLE, 3: Flag.GNSS_SINGLE},
}


def gnss_quality(q, ns=None, sdu=None, *, sdn=None, sde=None, hdop=None, system: str = "rtklib",
                 min_sats: int | None = 5, max_sdu_m: float | None = 0.10, max_sdh_m: float | None = 0.10,
                 max_hdop: float | None = 4.0) -> np.ndarray:
    """Flags per GNSS epoch from its solution quality and its reported precision.

    ``q`` is the quality code of ``system``: ``"rtklib"`` (.pos column Q: 1 fixed → no flag, 2 float and
    6 PPP → ``GNSS_FLOAT``, 3 SBAS and 4 DGPS → ``GNSS_DGPS``, 5 single → ``GNSS_SINGLE``) or ``"gga"``
    (NMEA fix quality: 4 RTK fixed → no flag, 5 float → ``GNSS_FLOAT``, 2 and 9 → ``GNSS_DGPS``, 1 and 3 →
    ``GNSS_SINGLE``). Any other code (0 invalid, 6 estimated, 7 manual, 8 simulated, −1 empty) is
    ``GNSS_SINGLE``. ``GNSS_STD`` is set where fewer than ``min_sats`` satellites were used, the up
    standard deviation ``sdu`` exceeds ``max_sdu_m``, the horizontal one ``hypot(sdn, sde)`` exceeds
    ``max_sdh_m`` or ``hdop`` exceeds ``max_hdop``. A limit of None, or an input of None, skips that test;
    NaN values never flag.
    """
    if system not in _QUALITY:
        raise ValueError(f"system must be one of {', '.join(_QUALITY)}, got {system!r}")
    q = np.asarray(q, np.int64)
    table = _QUALITY[system]
    flags = np.full(q.shape, int(Flag.GNSS_SINGLE), np.int64)
    for code, flag in table.items():
        flags[q == code] = int(flag)
    with np.errstate(invalid="ignore"):
        std = np.zeros(q.shape, bool)
        if ns is not None and min_sats is not None:
            ns_ = np.asarray(ns, float)
            std |= ns_ < min_sats
        if sdu is not None and max_sdu_m is not None:
            std |= np.asarray(sdu, float) > max_sdu_m
        if sdn is not None and sde is not None and max_sdh_m is not None:
            std |= np.hypot(np.asarray(sdn, float), np.asarray(sde, float)) > max_sdh_m
        if hdop is not None and max_hdop is not None:
            std |= np.asarray(hdop, float) > max_hdop
    flags[std] |= Flag.GNSS_STD
    return flags


def flags_at(t_src, flags, t_query) -> np.ndarray:
    """Flags of the source samples a query time is interpolated from (e.g. GNSS epoch flags → pings).

    A query strictly between two samples gets the OR of both; one at a sample's exact time gets that
    sample's flags; one before the first or after the last sample gets the nearest end's. ``t_src`` must
    be sorted (NaT queries get 0).
    """
    t_src = np.asarray(t_src, "datetime64[ns]").astype(np.int64)
    tq = np.asarray(t_query, "datetime64[ns]")
    flags = np.asarray(flags, np.int64)
    out = np.zeros(tq.shape, np.int64)
    if t_src.size == 0:
        return out
    nat = np.isnat(tq)
    qi = tq.astype(np.int64)
    hi = np.clip(np.searchsorted(t_src, qi, "left"), 0, t_src.size - 1)
    lo = np.clip(np.searchsorted(t_src, qi, "right") - 1, 0, t_src.size - 1)
    out = flags[lo] | flags[hi]
    out[nat] = 0
    return out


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


def split_passes(t_s, chainage, moving, *, min_duration_s: float = 300.0, min_length_m: float = 500.0,
                 smooth_s: float = 60.0):
    """Pass number per sample (1, 2, …) and each pass's direction ('downstream'/'upstream').

    The direction is the sign of the chainage rate, smoothed over ``smooth_s``; a pass is a run of one
    direction among moving samples, stops inside it included. Runs shorter than ``min_duration_s`` or
    ``min_length_m`` of chainage (turns, manoeuvres, drifting) join the pass before them (the first such run
    joins the pass after it). Samples with no chainage get pass 0.
    """
    t_s, chainage = np.asarray(t_s, float), np.asarray(chainage, float)
    passes = np.zeros(t_s.size, np.int64)
    ok = np.isfinite(chainage) & np.isfinite(t_s)
    if ok.sum() < 2:
        return passes, {}
    tt, ss = t_s[ok], chainage[ok]
    lo = np.searchsorted(tt, tt - smooth_s / 2)
    hi = np.clip(np.searchsorted(tt, tt + smooth_s / 2, "right") - 1, 0, tt.size - 1)
    with np.errstate(invalid="ignore", divide="ignore"):
        rate = (ss[hi] - ss[lo]) / (tt[hi] - tt[lo])
    direction = np.sign(np.nan_to_num(rate))
    direction[~np.asarray(moving)[ok] | (direction == 0)] = 0
    # carry the last moving direction through stops, and back-fill the start
    idx = np.where(direction != 0, np.arange(direction.size), 0)
    np.maximum.accumulate(idx, out=idx)
    filled = direction[idx]
    if (filled == 0).all():
        filled[:] = 1
    filled[: np.flatnonzero(filled != 0)[0]] = filled[filled != 0][0]
    # runs of one direction; keep the substantial ones, merge the rest into a neighbour
    change = np.flatnonzero(np.diff(filled) != 0) + 1
    starts, ends = np.r_[0, change], np.r_[change, filled.size]
    duration = tt[ends - 1] - tt[starts]
    extent = np.array([np.ptp(ss[a:b]) for a, b in zip(starts, ends)])
    substantial = (duration >= min_duration_s) & (extent >= min_length_m)
    if not substantial.any():
        substantial[np.argmax(extent)] = True
    owner = np.where(substantial, np.arange(starts.size), -1)
    np.maximum.accumulate(owner, out=owner)              # short runs → the substantial run before them
    owner[owner < 0] = np.flatnonzero(substantial)[0]    # … or, at the start, the one after
    run_dir = filled[starts][owner]
    # consecutive substantial runs of the same direction (split only by a short run) are one pass
    new_pass = np.r_[True, run_dir[1:] != run_dir[:-1]]
    pass_of_run = np.cumsum(new_pass)
    passes[ok] = np.repeat(pass_of_run, ends - starts)
    directions = {int(p): ("upstream" if d > 0 else "downstream") for p, d in zip(pass_of_run[new_pass], run_dir[new_pass])}
    return passes, directions
