"""Passes of a survey day: runs up or down the river, found from the epochs' chainage, and the pass of each ping."""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..utc import seconds_since
from .qc import stops

__all__ = ["assign_passes", "area_passes", "split_passes", "AREA_PASS"]

#: the direction (and name) of the one pass of an area survey: no river, so no upstream or downstream
AREA_PASS = "area"


def assign_passes(epochs: pd.DataFrame, sound: pd.DataFrame, stop_speed_ms: float):
    """Pass of every epoch (column ``chainage_m`` needed) and ping, and each pass's direction.

    Returns ``(epoch_pass, ping_pass, ping_pass_name, directions)``: a ping belongs to the pass of the epoch
    just before it, unpositioned pings to pass 0 (name ''); names read ``"1 downstream"``.
    """
    moving = ~stops(np.nan_to_num(epochs.speed_ms.to_numpy()), stop_speed_ms)
    epoch_pass, directions = split_passes(seconds_since(epochs.time, epochs.time.iloc[0]),
                                          epochs.chainage_m.to_numpy(), moving)
    k = np.clip(np.searchsorted(epochs.time.to_numpy(), sound.time.to_numpy(), "right") - 1, 0, len(epochs) - 1)
    ping_pass = np.where(sound.positioned, epoch_pass[k], 0)
    u, inv = np.unique(ping_pass, return_inverse=True)  # a name per pass, not per ping
    names = np.array([f"{p} {directions.get(p, '')}".strip() if p else "" for p in u.tolist()], dtype=object)
    return epoch_pass, ping_pass, names[inv].tolist(), directions


def area_passes(epochs: pd.DataFrame, sound: pd.DataFrame, stop_speed_ms: float):
    """Passes of an area survey (no chainage): the whole day is one pass, ``"1 area"`` (its survey lines are
    what divides it); unpositioned pings get pass 0 (name ''). Same returns as :func:`assign_passes`."""
    del stop_speed_ms  # stops do not divide an area survey's one pass
    epoch_pass = np.where(np.isfinite(epochs.x.to_numpy(float)), 1, 0).astype(np.int64)
    positioned = sound.positioned.to_numpy(bool)
    ping_pass = np.where(positioned, 1, 0).astype(np.int64)
    names = np.where(positioned, f"1 {AREA_PASS}", "").tolist()
    return epoch_pass, ping_pass, names, {1: AREA_PASS}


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
