"""Quality flags and the sounding filters of a survey day.

Every sounding keeps its flags; nothing is dropped. ``Flag`` values are stable (they are written to the
GeoPackage as integers), so new flags only ever take new bits.
"""

from __future__ import annotations

import enum

import numpy as np
import pandas as pd

__all__ = ["Flag", "REJECTING", "flag_names", "depth_gate", "multiple_echoes", "stops", "split_passes"]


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


#: Flags that make a sounding unusable for the products (others only qualify it).
REJECTING = Flag.NO_DEPTH | Flag.DEPTH_GATE | Flag.MULTIPLE_ECHO | Flag.NO_POSITION | Flag.NO_TIDE | Flag.NO_TIME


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


def stops(speed_ms, stop_speed: float) -> np.ndarray:
    """Mask of samples where the boat is (nearly) stopped."""
    return np.asarray(speed_ms, float) < stop_speed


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
