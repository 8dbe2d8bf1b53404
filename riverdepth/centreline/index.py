"""Nearest segment of a polyline for millions of points: a lazily refined grid pyramid over the segments.

Level 0 is a uniform grid over the line's bounding box plus a margin, with a few dozen cells. Each level
below splits every cell into 4 × 4 children (2 × 2 at the last step), down to cells the size of the
median segment. Every cell holds its *candidate list*: the segments that can be the nearest one for some
point in the cell.

Candidate rule (exact, conservative): with ``c`` the cell centre, ``r`` half its diagonal and ``d_c`` the
distance from ``c`` to the line, segment ``j`` is a candidate when ``dist(c, j) <= d_c + 2 r``. Proof: for a
point p in the cell, ``dist(p, nearest) <= d_c + r`` and ``dist(c, j) <= dist(p, j) + r``. A child's
candidates are a subset of its parent's (the same inequalities around the parent's centre), so children are
built by filtering the parent's list. Level 0 is built at once (brute force). The children of a cell are
built the first time points fall into them, if that is cheaper than testing those points against the
parent's longer list (counting the points still to come in the call); built cells are kept for later
calls — a lazy tree held in flat numpy arrays (``block[k][slot of the parent] → first child slot``).

A query point walks down the levels (integer shifts, no search) as far as cells are built, takes its
cell's candidates, and the nearest of them is found with dense numpy arithmetic on points grouped by
candidate count — no Python loop per point. Candidate lists are sorted by segment index and ``argmin``
keeps the first minimum, so exact ties go to the lowest segment index. Points outside the level-0 grid
(far from the line) fall back to ``shapely.STRtree.query_nearest``. Large calls run in 2 threads.

Coordinates are local metres (relative to the line's first vertex), as used by
:class:`riverdepth.centreline.line.Centreline`.
"""

from __future__ import annotations

import os
import threading
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import shapely

__all__ = ["SegmentIndex", "segment_dist2"]

_LEVEL0_CELLS = 64        # about this many cells at level 0 (coarse: building it is brute force)
_SHRINK = {1: 0.67, 2: 0.4}  # candidates of a child cell / its parent's, measured on meandering lines
_PAIRS = 1 << 15          # point-candidate pairs per numpy batch: the temporaries stay in the CPU cache
_CHUNK = 1 << 20          # points per query chunk (bounds the memory of a call)
_WORKERS = min(2, os.cpu_count() or 1)  # threads for large calls
_PARALLEL_MIN = 1 << 19   # points per thread worth a thread (under it, thread start-up and contention cost more)


def segment_dist2(px, py, x0, y0, dx, dy, inv_len2):
    """Squared distance from points to segments (arrays broadcast); the foot is clamped to the segment."""
    rx = px - x0
    ry = py - y0
    t = (rx * dx + ry * dy) * inv_len2
    np.clip(t, 0.0, 1.0, out=t)
    ex = rx - t * dx
    ey = ry - t * dy
    return ex * ex + ey * ey


class _Level:
    """Built cells of one level: per slot the cell's (ix, iy) and the slice of its candidate list."""

    def __init__(self, h: float, nx: int, ny: int, shift: int):
        self.h, self.nx, self.ny, self.shift = h, nx, ny, shift  # shift: 2**shift children per axis
        self.half_diag = h * np.sqrt(0.5)
        self.ix = np.zeros(0, np.int64)
        self.iy = np.zeros(0, np.int64)
        self.start = np.zeros(0, np.int64)
        self.count = np.zeros(0, np.int64)
        self.cand = np.zeros(0, np.int64)
        self.block = np.zeros(0, np.int64)  # per slot of the level above: first child slot here, or -1

    def append(self, ix, iy, counts, cand) -> None:
        starts = self.cand.size + np.cumsum(counts) - counts
        self.ix = np.concatenate((self.ix, ix))
        self.iy = np.concatenate((self.iy, iy))
        self.start = np.concatenate((self.start, starts))
        self.count = np.concatenate((self.count, counts))
        self.cand = np.concatenate((self.cand, cand.astype(np.int64)))


class SegmentIndex:
    """Nearest-segment index over segments ``(x0, y0) → (x0 + dx, y0 + dy)`` (local metres, lengths > 0)."""

    def __init__(self, x0, y0, dx, dy):
        self.x0 = np.ascontiguousarray(x0, dtype=float)
        self.y0 = np.ascontiguousarray(y0, dtype=float)
        self.dx = np.ascontiguousarray(dx, dtype=float)
        self.dy = np.ascontiguousarray(dy, dtype=float)
        self.inv_len2 = 1.0 / (self.dx * self.dx + self.dy * self.dy)
        self.nseg = self.x0.size
        xs = np.concatenate((self.x0, self.x0 + self.dx))
        ys = np.concatenate((self.y0, self.y0 + self.dy))
        seg_len = np.sqrt(1.0 / self.inv_len2)
        w, h = float(np.ptp(xs)), float(np.ptp(ys))
        extent = max(w, h, float(seg_len.max()))
        margin = max(1000.0, 0.25 * extent)
        self.gx0, self.gy0 = float(xs.min()) - margin, float(ys.min()) - margin
        W, H = w + 2 * margin, h + 2 * margin
        h_fine = max(float(np.median(seg_len)), 1e-5 * extent, 1e-6)
        # total refinement 2**total from level 0 to the finest level; 4 × 4 children per cell, but 2 × 2 at
        # the last step (fewer cells built around sparse points) and, for an odd total, at the first
        total = max(0, int(round(np.log2(np.sqrt(W * H / _LEVEL0_CELLS) / h_fine))))
        shifts = [] if total == 0 else ([1] * ((total - 1) % 2) + [2] * ((total - 1) // 2) + [1])
        h0 = h_fine * 2.0 ** total
        nx0, ny0 = int(np.ceil(W / h0)), int(np.ceil(H / h0))
        self.levels = [_Level(h0, nx0, ny0, 0)]
        for sh in shifts:
            up = self.levels[-1]
            self.levels.append(_Level(up.h / 2 ** sh, up.nx << sh, up.ny << sh, sh))
        # float slack of the candidate test: relative to the coordinate scale, far above rounding
        self._eps = 1e-9 * (extent + 2 * margin) + 1e-9
        self._tree = None
        self._lock = threading.Lock()
        self._build_level0()

    # --- construction ---------------------------------------------------------------------------------------

    @property
    def tree(self) -> shapely.STRtree:
        """A shapely STRtree over the segments (fallback for points far from the line)."""
        if self._tree is None:
            a = np.stack([self.x0, self.y0], -1)
            segs = shapely.linestrings(np.stack([a, a + np.stack([self.dx, self.dy], -1)], 1))
            self._tree = shapely.STRtree(segs)
        return self._tree

    def _build_level0(self) -> None:
        lev = self.levels[0]
        iy, ix = np.divmod(np.arange(lev.nx * lev.ny, dtype=np.int64), lev.nx)
        cx, cy = self._centres(lev, ix, iy)
        slack = 2 * lev.half_diag + self._eps
        if cx.size * self.nseg <= 50_000_000:  # brute force in numpy is faster than GEOS here
            counts = np.empty(cx.size, np.int64)
            parts = []
            step = max(1, _PAIRS // self.nseg)
            for a in range(0, cx.size, step):
                d2 = segment_dist2(cx[a:a + step, None], cy[a:a + step, None], self.x0, self.y0,
                                   self.dx, self.dy, self.inv_len2)
                keep = d2 <= (np.sqrt(d2.min(axis=1, keepdims=True)) + slack) ** 2
                counts[a:a + step] = keep.sum(axis=1)
                parts.append(np.nonzero(keep)[1])
            cand = np.concatenate(parts)
        else:
            pts = shapely.points(cx, cy)
            (inp, _), dist = self.tree.query_nearest(pts, all_matches=False, return_distance=True)
            dc = np.full(cx.size, np.inf)
            dc[inp] = dist
            inp, seg = self.tree.query(pts, predicate="dwithin", distance=dc + slack)
            order = np.lexsort((seg, inp))
            counts, cand = np.bincount(inp, minlength=cx.size), seg[order]
        lev.append(ix, iy, counts, cand)

    def _centres(self, lev, ix, iy):
        return self.gx0 + (ix + 0.5) * lev.h, self.gy0 + (iy + 0.5) * lev.h

    def _build_children(self, k: int, parents: np.ndarray) -> None:
        """Build the children at level ``k`` of each slot in ``parents`` (unique, level ``k - 1``).

        Parents are grouped by candidate count, so that the segments are gathered once per parent and the
        distances of all its children come from one dense (parents, children, candidates) computation.
        """
        lev, up = self.levels[k], self.levels[k - 1]
        sh = lev.shift
        nchild = 1 << (2 * sh)
        sub = np.arange(nchild)
        sub_x, sub_y = sub & ((1 << sh) - 1), sub >> sh
        off_x, off_y = (sub_x + 0.5) * lev.h, (sub_y + 0.5) * lev.h  # child centres from the parent corner
        pcount = up.count[parents]
        order = np.argsort(pcount, kind="stable")
        parents, pcount = parents[order], pcount[order]
        pstart = up.start[parents]
        corner_x = self.gx0 + up.ix[parents] * up.h
        corner_y = self.gy0 + up.iy[parents] * up.h
        slack = 2 * lev.half_diag + self._eps
        counts = np.empty((parents.size, nchild), np.int64)
        parts = []
        edges = np.flatnonzero(np.diff(pcount)) + 1
        for g0, g1 in zip(np.concatenate(([0], edges)), np.concatenate((edges, [pcount.size]))):
            K = int(pcount[g0])
            step = max(1, _PAIRS // (K * nchild))
            ar = np.arange(K)
            for a in range(g0, g1, step):
                b = min(a + step, g1)
                seg = up.cand[pstart[a:b, None] + ar]                                   # (n, K)
                d2 = self._dist2((corner_x[a:b, None] + off_x)[:, :, None],
                                 (corner_y[a:b, None] + off_y)[:, :, None], seg[:, None, :])  # (n, nchild, K)
                limit = np.sqrt(d2.min(axis=2)) + slack
                keep = d2 <= (limit * limit)[:, :, None]
                counts[a:b] = keep.sum(axis=2)
                parts.append(np.broadcast_to(seg[:, None, :], keep.shape)[keep])  # child-major, ascending
        ix = ((up.ix[parents] << sh)[:, None] + sub_x).ravel()
        iy = ((up.iy[parents] << sh)[:, None] + sub_y).ravel()
        first_slot = lev.count.size + nchild * np.arange(parents.size)
        lev.append(ix, iy, counts.ravel(), np.concatenate(parts))
        lev.block[parents] = first_slot

    # --- queries -------------------------------------------------------------------------------------------

    def _dist2(self, px, py, seg):
        """Squared distance from points to segments ``seg`` (int64 array); ``px``/``py`` broadcast against it.

        Same arithmetic as :func:`segment_dist2`, with the temporaries reused (this is the hot loop).
        """
        dx = np.take(self.dx, seg)
        dy = np.take(self.dy, seg)
        rx = np.subtract(px, np.take(self.x0, seg))
        ry = np.subtract(py, np.take(self.y0, seg))
        t = rx * dx
        t += ry * dy
        t *= np.take(self.inv_len2, seg)
        np.clip(t, 0.0, 1.0, out=t)
        dx = dx * t
        dy = dy * t
        rx -= dx
        ry -= dy
        rx *= rx
        ry *= ry
        rx += ry
        return rx

    def nearest(self, px: np.ndarray, py: np.ndarray, *, workers: int | None = None) -> np.ndarray:
        """Index of the nearest segment of each (finite) point; the lowest index on exact ties.

        Large inputs are cut into chunks shared among ``workers`` threads (default: up to 2, as many as
        there are CPUs): numpy releases the GIL for the arithmetic; building cells is serialised by a lock.
        """
        px = np.asarray(px, dtype=float).ravel()
        py = np.asarray(py, dtype=float).ravel()
        out = np.empty(px.size, np.int64)
        workers = max(1, _WORKERS if workers is None else int(workers))
        size = _CHUNK
        if workers > 1 and px.size >= 2 * _PARALLEL_MIN:
            size = min(_CHUNK, -(-px.size // workers))  # at least one chunk per thread
        starts = range(0, px.size, size)
        workers = min(workers, len(starts))
        # credit: the points still to come in this call reuse what a chunk builds
        jobs = [(a, px[a:a + size], py[a:a + size], (px.size - a) / min(size, px.size - a)) for a in starts]
        if workers <= 1:
            for a, qx, qy, credit in jobs:
                out[a:a + qx.size] = self._nearest_chunk(qx, qy, credit)
            return out
        with ThreadPoolExecutor(workers) as pool:
            futures = [(a, qx.size, pool.submit(self._nearest_chunk, qx, qy, credit)) for a, qx, qy, credit in jobs]
            for a, n, fut in futures:
                out[a:a + n] = fut.result()
        return out

    def _descend(self, fx: np.ndarray, fy: np.ndarray, credit: float = 1.0):
        """Per point (finest-level integer cell coordinates): the level it stops at and its slot there.

        A point descends while its child cells exist. Missing children are built when that is cheaper than
        testing the points concerned against their current, longer candidate lists (estimated cost of the
        build versus the candidate tests it saves, times ``credit`` = the chunks of the call still to come,
        which reuse the cells; a finer cell has about ``_SHRINK[shift]`` as many candidates).
        Points whose children are not worth building stop at the current level.
        """
        nlev = len(self.levels)
        below = [0] * nlev  # total shift from level k to the finest level
        for k in range(nlev - 2, -1, -1):
            below[k] = below[k + 1] + self.levels[k + 1].shift
        slot = (fy >> below[0]) * self.levels[0].nx + (fx >> below[0])
        level = np.zeros(fx.size, np.int8)
        active = None  # None: all points
        for k in range(1, nlev):
            lev, up = self.levels[k], self.levels[k - 1]
            if lev.block.size < up.count.size:
                lev.block = np.concatenate((lev.block, np.full(up.count.size - lev.block.size, -1, np.int64)))
            cur = slot if active is None else slot[active]
            first = lev.block[cur]
            missing = first < 0
            if missing.any():
                mark = np.zeros(up.count.size, bool)
                mark[cur[missing]] = True
                parents = np.flatnonzero(mark)  # unique, without sorting
                build = parents.size * (1 << (2 * lev.shift)) * up.count[parents].mean()
                saved = up.count[cur[missing]].sum() * (1.0 - _SHRINK[lev.shift])
                if build < credit * saved:
                    self._build_children(k, parents)
                    first = lev.block[cur]
                else:
                    keep = ~missing
                    active = np.flatnonzero(keep) if active is None else active[keep]
                    first, cur = first[keep], cur[keep]
                    if active.size == 0:
                        break
            mask = (1 << lev.shift) - 1
            fxa = fx if active is None else fx[active]
            fya = fy if active is None else fy[active]
            child = first + (((fya >> below[k]) & mask) << lev.shift) + ((fxa >> below[k]) & mask)
            if active is None:
                slot, level[:] = child, k
            else:
                slot[active], level[active] = child, k
        return level, slot

    def _nearest_chunk(self, px, py, credit: float = 1.0):
        fine = self.levels[-1]
        fx = np.floor((px - self.gx0) / fine.h)
        fy = np.floor((py - self.gy0) / fine.h)
        inside = (fx >= 0) & (fx < fine.nx) & (fy >= 0) & (fy < fine.ny)
        out = np.empty(px.size, np.int64)
        near = None
        if not inside.all():
            far = np.flatnonzero(~inside)
            with self._lock:
                out[far] = self._nearest_tree(px[far], py[far])
            near = np.flatnonzero(inside)
            px, py, fx, fy = px[near], py[near], fx[near], fy[near]
        with self._lock:  # building cells changes the levels; evaluating only reads their built part
            level, slot = self._descend(fx.astype(np.int64), fy.astype(np.int64), credit)
        levels = np.unique(level)
        if levels.size == 1:
            best = self._nearest_in_cells(self.levels[int(levels[0])], px, py, slot)
        else:
            best = np.empty(px.size, np.int64)
            for k in levels:
                sel = np.flatnonzero(level == k)
                best[sel] = self._nearest_in_cells(self.levels[int(k)], px[sel], py[sel], slot[sel])
        if near is None:
            return best
        out[near] = best
        return out

    def _nearest_in_cells(self, lev: _Level, px, py, slot):
        """Nearest among the candidates of each point's cell: dense (n, K) arithmetic per candidate count K."""
        count = lev.count[slot]
        order = np.argsort(count.astype(np.int16 if count.max(initial=0) < 32768 else np.int64), kind="stable")
        cs = count[order]
        st = lev.start[slot][order]
        qx, qy = px[order], py[order]
        best = np.empty(px.size, np.int64)
        edges = np.flatnonzero(np.diff(cs)) + 1
        for g0, g1 in zip(np.concatenate(([0], edges)), np.concatenate((edges, [cs.size]))):
            K = int(cs[g0])
            step = max(1, _PAIRS // K)
            ar = np.arange(K)
            for a in range(g0, g1, step):
                b = min(a + step, g1)
                seg = lev.cand[st[a:b, None] + ar]
                d2 = self._dist2(qx[a:b, None], qy[a:b, None], seg)
                best[a:b] = np.take_along_axis(seg, np.argmin(d2, axis=1)[:, None], axis=1)[:, 0]
        out = np.empty(px.size, np.int64)
        out[order] = best
        return out

    def _nearest_tree(self, px, py):
        """Nearest segment of points outside the grid: the STRtree's nearest distance, then every segment
        within it (+ rounding slack) measured with the same arithmetic as the grid (lowest index on ties)."""
        pts = shapely.points(px, py)
        (inp, _), dist = self.tree.query_nearest(pts, all_matches=False, return_distance=True)
        near = np.full(px.size, np.inf)
        near[inp] = dist
        inp, seg = self.tree.query(pts, predicate="dwithin", distance=near * (1 + 1e-9) + self._eps)
        d2 = self._dist2(px[inp], py[inp], seg)
        order = np.lexsort((seg, d2, inp))  # per point: smallest distance, then lowest index
        inp, seg = inp[order], seg[order]
        first = np.concatenate(([True], inp[1:] != inp[:-1]))
        best = np.empty(px.size, np.int64)
        best[inp[first]] = seg[first]
        return best

    def nearest_in_range(self, px, py, lo: int, hi: int) -> np.ndarray:
        """Nearest segment of each point among segments ``lo..hi`` (inclusive); lowest index on ties."""
        px = np.asarray(px, dtype=float)
        py = np.asarray(py, dtype=float)
        seg = np.arange(max(int(lo), 0), min(int(hi), self.nseg - 1) + 1)
        best = np.empty(px.size, np.int64)
        step = max(1, _PAIRS // max(seg.size, 1))
        for a in range(0, px.size, step):
            d2 = self._dist2(px[a:a + step, None], py[a:a + step, None], seg[None, :])
            best[a:a + step] = seg[np.argmin(d2, axis=1)]
        return best


def _batches(counts: np.ndarray, budget: int):
    """(start, stop) ranges over ``counts`` whose sums stay within ``budget`` (at least one item each)."""
    cum = np.cumsum(counts)
    a, n = 0, counts.size
    while a < n:
        base = cum[a - 1] if a else 0
        b = max(int(np.searchsorted(cum, base + budget, side="right")), a + 1)
        yield a, min(b, n)
        a = b
