"""Continuity of chainage along a track: points must not jump to the other limb of a tight meander.

Where two limbs of a meander come closer than the river is wide, a boat near the bank of one limb can be
nearer the centreline of the other; taken point by point, its chainage would jump by the length of the loop
and back. Along a track the chainage can only change as fast as the boat can travel.

Algorithm (:func:`continuous_segments`), per track, with the points in time (or given) order:

1. Budget. ``u`` grows along the track: ``max_speed × time`` (m), or, without times, twice the distance
   travelled. Between points i and j the chainage may change by at most ``|u_j − u_i| + tolerance``.
2. Jumps and runs. Successive points whose nearest-segment chainages differ by more than that are a jump;
   jumps cut the track into runs that are each consistent.
3. Anchor. One run is trusted: the one with the largest budget span (time or distance) × clarity, the
   clarity being the median, over a sample of its points, of how much farther the nearest segment far
   along the line (another limb) is than their own. A run that jumped to the wrong limb is long only if
   the boat stayed long near the neck, and there it is never clearly on either limb.
4. Following. Walking forward from the anchor run (then backward), a run that is consistent with the last
   trusted point is trusted as it is. Otherwise its points are located again, in blocks of ``4 × tolerance``
   of budget, on the segments whose chainage the track can have reached from the last trusted point
   (``chainage ± (budget used + tolerance)``), each block continuing from the end of the one before.

Everything is numpy over blocks of points; the Python loops run over runs and blocks, not over points.
"""

from __future__ import annotations

import numpy as np

from ..errors import CentrelineError
from ..utc import seconds_since

__all__ = ["continuous_segments", "track_budget"]


def _as_seconds(time, shape, where="time") -> np.ndarray:
    t = np.asarray(time)
    try:
        t = np.broadcast_to(t, shape).ravel()
    except ValueError:
        raise CentrelineError(f"{where} has shape {np.shape(time)}; it must match the points' shape {shape}") from None
    if np.issubdtype(t.dtype, np.datetime64):
        t = t.astype("datetime64[ns]")
        nat = np.isnat(t)
        return seconds_since(t, t[~nat].min() if (~nat).any() else np.datetime64(0, "ns"))
    if not np.issubdtype(t.dtype, np.number):
        raise CentrelineError(f"{where} has dtype {t.dtype}; give datetime64 times or seconds")
    return t.astype(float)


def track_budget(px, py, t, code, max_speed: float):
    """Sorting order (by track, then time or given order), track starts and the budget ``u`` (metres)."""
    idx = np.arange(px.size)
    order = np.lexsort((idx, code)) if t is None else np.lexsort((idx, t, code))
    c = code[order]
    brk = np.ones(order.size, bool)
    brk[1:] = c[1:] != c[:-1]
    if t is not None:
        u = max_speed * t[order]
    else:
        step = 2.0 * np.hypot(np.diff(px[order]), np.diff(py[order]))
        step[brk[1:]] = 0.0
        u = np.concatenate(([0.0], np.cumsum(step)))
    return order, brk, u


def continuous_segments(line, qx, qy, seg, ok, shape, *, time=None, track=None, max_speed: float = 10.0,
                        tolerance: float = 25.0) -> np.ndarray:
    """Segments of local points ``qx``/``qy`` (``ok``: their positions in the flattened input) kept continuous.

    ``seg`` are the nearest segments; ``time`` / ``track`` as in :meth:`Centreline.locate`. Points without
    a time are left on their nearest segment. Returns the new segment per point.
    """
    if not (max_speed > 0 and tolerance >= 0):
        raise CentrelineError(f"locate: max_speed = {max_speed!r} m/s and tolerance = {tolerance!r} m; "
                              "use max_speed > 0 and tolerance >= 0")
    valid = np.ones(qx.size, bool)
    t = None
    if time is not None:
        t = _as_seconds(time, shape)[ok]
        valid &= np.isfinite(t)
    if track is None or track is True:
        code = np.zeros(qx.size, np.int64)
    else:
        try:
            raw = np.broadcast_to(np.asarray(track), shape).ravel()[ok]
        except ValueError:
            raise CentrelineError(f"track has shape {np.shape(track)}; it must match the points' shape {shape}") from None
        code = np.unique(raw, return_inverse=True)[1].ravel()
    sel = np.flatnonzero(valid)
    if sel.size < 2:
        return seg
    order, brk, u = track_budget(qx[sel], qy[sel], None if t is None else t[sel], code[sel], max_speed)
    pick = sel[order]
    new = _resolve(line, qx[pick], qy[pick], seg[pick].copy(), u, brk, tolerance)
    out = seg.copy()
    out[pick] = new
    return out


def _resolve(line, px, py, seg, u, brk, tol):
    s = line._grid_chainage(px, py, seg)
    jump = np.zeros(px.size, bool)
    jump[1:] = (np.abs(np.diff(s)) > np.diff(u) + tol) & ~brk[1:]
    if not jump.any():
        return seg
    starts = np.flatnonzero(brk)
    ends = np.append(starts[1:], px.size)
    for a, b in zip(starts, ends):  # per track
        cut = a + 1 + np.flatnonzero(jump[a + 1:b])
        if cut.size == 0:
            continue
        r0 = np.concatenate(([a], cut))
        r1 = np.concatenate((cut, [b]))
        score = (u[r1 - 1] - u[r0] + tol) * np.array([_margin(line, px, py, seg, s, a_, b_, tol)
                                                       for a_, b_ in zip(r0, r1)])
        anchor = int(np.argmax(score))
        ref = r1[anchor] - 1
        for r in range(anchor + 1, r0.size):  # forward
            ra, rb = r0[r], r1[r]
            if abs(s[ra] - s[ref]) <= u[ra] - u[ref] + tol:
                ref = rb - 1
            else:
                ref = _follow(line, px, py, seg, s, u, ra, rb, ref, tol, forward=True)
        ref = r0[anchor]
        for r in range(anchor - 1, -1, -1):  # backward
            ra, rb = r0[r], r1[r]
            if abs(s[rb - 1] - s[ref]) <= u[ref] - u[rb - 1] + tol:
                ref = ra
            else:
                ref = _follow(line, px, py, seg, s, u, ra, rb, ref, tol, forward=False)
    return seg


def _margin(line, px, py, seg, s, a: int, b: int, tol: float, sample: int = 32) -> float:
    """How clearly the points ``a..b-1`` lie on their own limb: median over a sample of (distance to the
    nearest segment of another limb) − (distance to their own segment).

    A segment is on another limb when it is more than twice as far away along the line as it is in
    space (plus ``tol``): a meander folded back on itself. Neighbouring segments of the same limb, even
    round a bend, are farther in space than half their distance along the line.
    """
    k = np.unique(np.linspace(a, b - 1, min(sample, b - a)).astype(np.int64))
    index = line.index
    d1 = np.sqrt(index._dist2(px[k], py[k], seg[k]))
    d2 = np.sqrt(index._dist2(px[k, None], py[k, None], np.arange(index.nseg)[None, :]))
    mid = 0.5 * (line._vc_grid[:-1] + line._vc_grid[1:])
    folded = np.abs(mid[None, :] - s[k, None]) > 2.0 * d2 + tol + 0.5 * line._seg_len[None, :]
    other = np.where(folded, d2, np.inf).min(axis=1)
    return float(np.median(np.minimum(other - d1, 1e9)))


def _follow(line, px, py, seg, s, u, ra, rb, ref, tol, *, forward: bool) -> int:
    """Locate points ``ra..rb-1`` again within reach of point ``ref``, block by block; returns the new ref."""
    block = max(4.0 * tol, 1.0)
    vc = line._vc_grid
    nseg = vc.size - 1
    index = line.index
    i = ra if forward else rb - 1
    while (i < rb) if forward else (i >= ra):
        if forward:
            j = ra + int(np.searchsorted(u[ra:rb], u[ref] + block, side="right"))
            lo_i, hi_i = i, min(max(j, i + 1), rb)
            used = u[hi_i - 1] - u[ref]
        else:
            j = ra + int(np.searchsorted(u[ra:rb], u[ref] - block, side="left"))
            lo_i, hi_i = max(min(j, i), ra), i + 1
            used = u[ref] - u[lo_i]
        half = used + tol
        lo = int(np.clip(np.searchsorted(vc, s[ref] - half, side="right") - 1, 0, nseg - 1))
        hi = int(np.clip(np.searchsorted(vc, s[ref] + half, side="right") - 1, 0, nseg - 1))
        seg[lo_i:hi_i] = index.nearest_in_range(px[lo_i:hi_i], py[lo_i:hi_i], lo, hi)
        s[lo_i:hi_i] = line._grid_chainage(px[lo_i:hi_i], py[lo_i:hi_i], seg[lo_i:hi_i])
        ref = hi_i - 1 if forward else lo_i
        i = hi_i if forward else lo_i - 1
    return ref
