"""Fitting a centreline to survey tracks (one or many passes, round trips, stops, turns, short detours).

Algorithm of :func:`fit_tracks` (``spacing`` = bin size, ``smooth_m`` = smoothing window, ``h`` = pass
hysteresis ``max(smooth_m, 4·spacing)``):

1. **First guess, no assumption on the river's shape.** The positions are binned in square cells of
   ``2·spacing``; occupied cells are nodes of a graph whose edges join neighbouring cells (8-connected) and
   the cells of successive positions of a track (so a GNSS gap does not cut the graph). The longest
   shortest path through the graph (two Dijkstra sweeps) runs from one end of the surveyed reach to the
   other; stops collapse into one cell, round trips share cells, short detours are side branches it does
   not take. Its cell centroids less ``h/2`` at each end (where it may hook into a U-turn), smoothed, give a
   first chainage; as the path may hop between the lanes of different passes, the first line is the
   longest pass alone: its positions averaged per chainage bin (less ``h/2`` where it turns into another
   pass), smoothed.
2. **Orientation.** The line runs the way the boat travelled on the first long pass (the first whose
   chainage extent is at least half the largest): a day that starts going upstream gives a mouth-first line.
3. **Centring, iterated.** All positions are located on the current line (extended straight past its ends,
   so the line can grow); the tracks are split into passes where the chainage turns back by more than ``h``
   (the cut at the apex). Points in a U-turn (within half the distance between the two passes of the apex)
   are left out: a turn crosses the river and centres nothing. Per pass and chainage bin of ``spacing`` the
   offset is averaged, each point weighted by the chainage it advances (a stop or a sideways detour
   advances none and weighs nothing; a pass counts once per bin however long it stayed). Each pass is
   interpolated across its own gaps, the passes present in a bin are averaged — the line lands midway
   between passes — and the means are mapped back to x/y, resampled every ``vertex_spacing`` m and smoothed
   (Savitzky–Golay, cubic, window ``smooth_m`` of arc length: removes the boat's weaving, keeps bends).
   Repeated until the line moves less than ``tolerance``, or no longer by less than 0.7 × as much as the
   time before (it then jitters at the noise level of the positions), at most 8 times.
4. **Simplify.** Vertices the line does not need within ``tolerance`` are dropped (Douglas–Peucker).

Where only one pass covers a stretch, the line follows that pass. The line ends at the first and last
chainage surveyed (about a turning radius short of a U-turn's apex). :func:`fit_tracks` attaches
``fit_report`` to the line: per pass, how far its points are from the fitted line.
"""

from __future__ import annotations

import logging

import numpy as np
import shapely
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components, dijkstra

from ..config import CentrelineSettings as _FIT  # the fit's defaults are those of [centreline]
from ..errors import CentrelineError

__all__ = ["fit_tracks", "split_passes", "smooth_resample", "longest_path", "reverse_report", "track_scaled_settings",
           "MIN_FIT_EXTENT_M"]

log = logging.getLogger(__name__)

_MAX_ITER = 8
#: a track whose extent is below this is no river reach to fit a line to
MIN_FIT_EXTENT_M = 20.0
#: the default spacing fits tracks at least this many bins long; shorter tracks get a finer spacing
_BINS_PER_TRACK = 20


def track_scaled_settings(x, y, spacing: float, smooth_m: float) -> tuple[float, float, float]:
    """``(spacing, smooth_m, extent)`` for a track: both scaled down by the same factor on a track whose extent
    (diagonal of its bounding box, m) is shorter than ``20 × spacing``, so that it still spans 20 bins and the
    smoothing window keeps its ratio to the bin; unchanged on longer tracks."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    ok = np.isfinite(x) & np.isfinite(y)
    extent = float(np.hypot(np.ptp(x[ok]), np.ptp(y[ok]))) if ok.any() else 0.0
    scale = min(1.0, extent / (_BINS_PER_TRACK * spacing)) if spacing > 0 else 1.0
    return spacing * scale, smooth_m * scale, extent


def smooth_resample(px: np.ndarray, py: np.ndarray, step: float, smooth_m: float):
    """Resample an ordered point sequence every ``step`` m of arc length and smooth it (Savitzky–Golay)."""
    keep = np.concatenate(([True], np.hypot(np.diff(px), np.diff(py)) > 0))
    px, py = px[keep], py[keep]
    s = np.concatenate(([0.0], np.cumsum(np.hypot(np.diff(px), np.diff(py)))))
    if s[-1] <= 0:
        return px, py
    n = max(int(np.ceil(s[-1] / step)) + 1, 2)
    si = np.linspace(0.0, s[-1], n)
    xi, yi = np.interp(si, s, px), np.interp(si, s, py)
    window = int(round(smooth_m / (s[-1] / (n - 1))))
    window += 1 - window % 2  # odd
    window = min(window, n - (1 - n % 2))
    if window >= 5:
        from scipy.signal import savgol_filter  # here: scipy.signal takes ~1.5 s to import, only a fit needs it

        xi = savgol_filter(xi, window, 3, mode="interp")
        yi = savgol_filter(yi, window, 3, mode="interp")
    return xi, yi


def split_passes(s: np.ndarray, hysteresis: float) -> np.ndarray:
    """Pass number of each sample of an along-river coordinate ``s`` (no NaN), split at reversals.

    A reversal is confirmed once ``s`` has moved back ``hysteresis`` from its running extreme; the pass
    boundary is placed at that extreme. The loop runs over the samples where ``s`` enters a new step of
    hysteresis/8, not over every record.
    """
    q = np.floor(s / (hysteresis / 8.0)).astype(np.int64)
    change = np.flatnonzero(np.concatenate(([True], q[1:] != q[:-1])))
    qs = q[change].tolist()
    cuts = []
    direction, hi, lo, ext = 0, 0, 0, 0
    for k in range(1, len(qs)):  # per step of the quantised position
        if direction == 0:  # not yet moved a full hysteresis: track both extremes
            hi = k if qs[k] > qs[hi] else hi
            lo = k if qs[k] < qs[lo] else lo
            if qs[hi] - qs[lo] >= 8:
                direction = 1 if hi > lo else -1
                ext = max(hi, lo)
        elif direction * (qs[k] - qs[ext]) > 0:
            ext = k
        elif direction * (qs[ext] - qs[k]) >= 8:
            cuts.append((ext, direction))
            direction, ext = -direction, k
    bounds = np.append(change, s.size)
    cut_idx = []
    for e, d in cuts:  # place each cut at the extreme sample inside the extreme step
        a, b = bounds[e], bounds[e + 1]
        cut_idx.append(a + int(np.argmax(d * s[a:b])))
    return np.searchsorted(np.asarray(cut_idx, dtype=np.int64), np.arange(s.size), side="right")


def _passes(chain: np.ndarray, code: np.ndarray, hyst: float) -> np.ndarray:
    """Pass ids over all tracks: reversals of chainage within a track, and a new pass at each new track."""
    pid = np.zeros(chain.size, np.int64)
    starts = np.flatnonzero(np.concatenate(([True], code[1:] != code[:-1])))
    ends = np.append(starts[1:], chain.size)
    base = 0
    for a, b in zip(starts, ends):  # per track
        p = split_passes(chain[a:b], hyst)
        pid[a:b] = base + p
        base += int(p[-1]) + 1
    return pid


def _turn_points(chain, off, pass_id, code, spacing: float, hyst: float) -> np.ndarray:
    """Mask of the points in the turns between passes (they cross the river and centre nothing).

    At a turn between passes a and b, at apex chainage L0, the points of a and b within r of L0 are turn
    points, with r = 1.5 × half the distance between the two passes' median offsets between 2h and h/2
    before the apex (1.5 × the radius of a U-turn from one side to the other), at least ``spacing`` and at
    most ``h`` = ``hyst``. Where a new track (``code``) starts there is no turn.
    """
    turn = np.zeros(chain.size, bool)
    for c in np.flatnonzero(np.diff(pass_id)) + 1:  # per turn
        a, b = pass_id[c - 1], pass_id[c]
        if code[c] != code[c - 1]:  # a new track, not a turn
            continue
        in_a, in_b = pass_id == a, pass_id == b
        side = 1.0 if chain[c] > np.median(chain[in_a]) else -1.0  # apex is a maximum or a minimum
        back = side * (chain[c] - chain)  # distance before the apex
        near = (back > 0.5 * hyst) & (back < 2.0 * hyst)
        na, nb = near & in_a, near & in_b
        if na.any() and nb.any():
            r = 0.75 * abs(np.median(off[na]) - np.median(off[nb]))
        else:
            r = 0.75 * abs(np.median(off[in_a]) - np.median(off[in_b]))
        r = np.clip(r, spacing, hyst)
        turn |= (in_a | in_b) & (back < r)
    return turn


def longest_path(graph, weights, nodes=None) -> tuple[np.ndarray, float]:
    """Nodes of the longest shortest path through the largest component of ``graph``, and its length.

    ``graph``: a symmetric sparse matrix of edge lengths. The largest component is the one with the largest
    sum of ``weights`` (one per node, or one per entry of ``nodes``, the node each belongs to). Two Dijkstra
    sweeps: from the component's first node to the node farthest from it (one end), then from there to the
    node farthest from that (the other end); the path between them, from the first end to the second.
    """
    _, comp = connected_components(graph, directed=False)
    owner = comp if nodes is None else comp[nodes]
    big = np.argmax(np.bincount(owner, weights=weights, minlength=comp.max() + 1))
    start = int(np.flatnonzero(comp == big)[0])
    d = dijkstra(graph, indices=start)
    end_a = int(np.argmax(np.where(np.isfinite(d), d, -1)))
    d, pred = dijkstra(graph, indices=end_a, return_predecessors=True)
    end_b = int(np.argmax(np.where(np.isfinite(d), d, -1)))
    path = [end_b]
    while path[-1] != end_a:  # per node of the path: a few thousand
        path.append(int(pred[path[-1]]))
    return np.asarray(path[::-1]), float(d[end_b])


def _occupancy_path(px, py, code, cell: float):
    """Centroids of the occupied cells along the longest shortest path of the track occupancy graph."""
    ix = np.floor((px - px.min()) / cell).astype(np.int64)
    iy = np.floor((py - py.min()) / cell).astype(np.int64)
    width = int(ix.max()) + 3
    key = (iy + 1) * width + (ix + 1)
    ukey, inv = np.unique(key, return_inverse=True)
    inv = inv.ravel()
    cnt = np.bincount(inv)
    nx, ny = np.bincount(inv, px) / cnt, np.bincount(inv, py) / cnt
    ea, eb = [], []
    for ddx, ddy in ((1, 0), (0, 1), (1, 1), (-1, 1)):  # 8-connected neighbours, each pair once
        nk = ukey + ddy * width + ddx
        pos = np.minimum(np.searchsorted(ukey, nk), ukey.size - 1)
        hit = ukey[pos] == nk
        ea.append(np.flatnonzero(hit))
        eb.append(pos[hit])
    step = (inv[1:] != inv[:-1]) & (code[1:] == code[:-1])  # successive positions of a track
    ea.append(inv[:-1][step])
    eb.append(inv[1:][step])
    a, b = np.concatenate(ea), np.concatenate(eb)
    w = np.hypot(nx[a] - nx[b], ny[a] - ny[b]) + 1e-6 * cell
    g = coo_matrix((np.concatenate((w, w)), (np.concatenate((a, b)), np.concatenate((b, a)))),
                   shape=(ukey.size, ukey.size)).tocsr()
    path, length = longest_path(g, cnt)
    return nx[path], ny[path], length


def _group_mean(keys: np.ndarray, weights: np.ndarray, *values: np.ndarray):
    """Unique ``keys`` and the weighted mean of each of ``values`` per key."""
    uniq, inv = np.unique(keys, return_inverse=True)
    wsum = np.bincount(inv, weights=weights)
    return (uniq, *(np.bincount(inv, weights=weights * v) / wsum for v in values))


def _provisional(cls, lx, ly, crs, name) -> object:
    try:
        return cls(lx, ly, crs, name=name)
    except CentrelineError as exc:
        raise CentrelineError(f"fit: the fitted line is not usable ({exc}); try a larger smooth_m or "
                              "fit each pass separately") from None


def fit_tracks(cls, x, y, crs, *, spacing: float = _FIT.fit_spacing_m, smooth_m: float = _FIT.fit_smooth_m,
               tolerance: float = 0.05, track=None, vertex_spacing: float = 5.0, name: str = "centreline", **kwargs):
    """Fit a centreline to tracks (see the module docstring); returns a ``cls`` with ``fit_report``."""
    if not (spacing > 0 and smooth_m >= 0 and tolerance > 0 and vertex_spacing > 0):
        raise CentrelineError(f"fit: spacing = {spacing!r} m, smooth_m = {smooth_m!r} m, tolerance = "
                              f"{tolerance!r} m, vertex_spacing = {vertex_spacing!r} m; use spacing > 0, "
                              "smooth_m >= 0, tolerance > 0 and vertex_spacing > 0")
    x = np.asarray(x, dtype=float).ravel()
    y = np.asarray(y, dtype=float).ravel()
    if x.shape != y.shape:
        raise CentrelineError(f"fit: x and y have {x.size} and {y.size} values; they must match")
    if track is None:
        code = np.zeros(x.size, np.int64)
    else:
        track = np.asarray(track).ravel()
        if track.size != x.size:
            raise CentrelineError(f"fit: track has {track.size} values for {x.size} positions; they must match")
        code = np.concatenate(([0], np.cumsum(track[1:] != track[:-1])))  # consecutive runs = tracks
    ok = np.isfinite(x) & np.isfinite(y)
    px, py, code = x[ok], y[ok], code[ok]
    if px.size < 3:
        raise CentrelineError(f"fit: {px.size} finite positions of {x.size}; need a track of at least 3")
    hyst = max(smooth_m, 4.0 * spacing)
    step = min(vertex_spacing, spacing)

    line = _first_line(cls, px, py, code, crs, name, spacing=spacing, smooth_m=smooth_m, step=step, hyst=hyst)

    shift, before, iterations, stop = np.inf, np.inf, 0, "iterations"
    for iterations in range(1, _MAX_ITER + 1):
        new = _centre_once(cls, line, px, py, code, crs, name, spacing=spacing, smooth_m=smooth_m, step=step,
                           hyst=hyst)
        _, moved, _ = line.locate(new.x, new.y, extend=True)
        before, shift = shift, float(np.max(np.abs(moved)))
        line = new
        log.debug("fit: iteration %d, line moved up to %.3f m", iterations, shift)
        if iterations >= 2 and shift < tolerance:
            stop = "tolerance"
            break
        if iterations >= 3 and shift > 0.7 * before:
            stop = "noise"  # the bins re-sample noisy positions: the line jitters at the noise level
            break
    simple = shapely.simplify(line.to_shapely(), tolerance, preserve_topology=True)
    xy = shapely.get_coordinates(simple)
    final = cls(xy[:, 0], xy[:, 1], crs, name=name, **kwargs)
    final.fit_report = _report(final, px, py, code, hyst, spacing, smooth_m, tolerance, iterations, shift,
                               line.x.size, stop)
    return final


def _first_line(cls, px, py, code, crs, name, *, spacing, smooth_m, step, hyst):
    """The first line (module docstring, steps 1 and 2): the longest pass, oriented like the first long pass."""
    gx, gy, span = _occupancy_path(px, py, code, 2.0 * spacing)
    if span < 2 * spacing:
        raise CentrelineError(f"fit: the track spans only {span:.1f} m; need at least 2·spacing = {2 * spacing:g} m")
    # leave out the ends, where the path may hook into a U-turn (the centring below grows the line back)
    along = np.concatenate(([0.0], np.cumsum(np.hypot(np.diff(gx), np.diff(gy)))))
    trim = min(hyst / 2.0, along[-1] / 4.0)
    mid = (along >= trim) & (along <= along[-1] - trim)
    if mid.sum() < 3:  # a short track: a path of a few cells
        mid[:] = True
    line = _provisional(cls, *smooth_resample(gx[mid], gy[mid], step, smooth_m), crs, name)

    # the path may hop between the lanes of different passes: restart from the longest pass alone, its
    # positions averaged per chainage bin on the path (less h/2 at an end where it turns into another pass)
    chain, _, _ = line.locate(px, py, extend=True)
    pid = _passes(chain, code, hyst)
    npass = int(pid[-1]) + 1
    extent = np.array([np.ptp(chain[pid == p]) for p in range(npass)])
    best = int(np.argmax(extent))
    sel = np.flatnonzero(pid == best)
    cb = chain[sel]
    trim = min(hyst / 2.0, extent[best] / 4.0)
    keep = np.ones(sel.size, bool)
    if best > 0 and code[sel[0]] == code[sel[0] - 1]:
        keep &= np.abs(cb - cb[0]) > trim
    if best < npass - 1 and code[sel[-1]] == code[sel[-1] + 1]:
        keep &= np.abs(cb - cb[-1]) > trim
    if keep.sum() >= 3:
        sel, cb = sel[keep], cb[keep]
    _, bx, by = _group_mean(np.floor(cb / spacing), np.ones(sel.size), px[sel], py[sel])
    if bx.size < 2:
        raise CentrelineError("fit: the longest pass covers fewer than 2 chainage bins; use a smaller spacing")
    line = _provisional(cls, *smooth_resample(bx, by, step, smooth_m), crs, name)

    # orientation: the way the boat went on the first long pass
    chain, _, _ = line.locate(px, py, extend=True)
    pid = _passes(chain, code, hyst)
    extent = np.array([np.ptp(chain[pid == p]) for p in range(int(pid[-1]) + 1)])
    lead = int(np.flatnonzero(extent >= 0.5 * extent.max())[0])
    lead_chain = chain[pid == lead]
    if lead_chain[-1] < lead_chain[0]:
        line = line.reversed()
    return line


def _centre_once(cls, line, px, py, code, crs, name, *, spacing, smooth_m, step, hyst):
    """One centring step (module docstring, step 3): the new line."""
    chain, off, _ = line.locate(px, py, extend=True)
    full_chain = chain
    pass_id = _passes(chain, code, hyst)
    # weight = chainage advanced since the previous position of the same track (stops, detours: ~0)
    # and only when moving more along the river than across it (turns, crossings, detours sideways: ~0)
    adv = np.abs(np.diff(chain, prepend=chain[0]))
    across = np.abs(np.diff(off, prepend=off[0]))
    first = np.flatnonzero(np.concatenate(([True], code[1:] != code[:-1])))
    nxt = np.minimum(first + 1, chain.size - 1)
    adv[first], across[first] = adv[nxt], across[nxt]  # a track's first point moves like its second
    adv[across > adv] = 0.0
    weight = np.minimum(adv, spacing) + 1e-9 * spacing
    use = ~_turn_points(chain, off, pass_id, code, spacing, hyst)
    if use.sum() < 3:
        use[:] = True
    moving = use & (adv > 0)
    if moving.sum() < 3:
        moving = use
    chain, off, pid, weight = chain[use], off[use], pass_id[use], weight[use]
    bins = np.floor(chain / spacing + 1e-9).astype(np.int64)  # a point at a bin edge, rounded, stays in
    b0 = int(bins.min())
    span = int(bins.max()) - b0 + 1
    uniq, inv = np.unique(pid * span + (bins - b0), return_inverse=True)
    wsum = np.bincount(inv, weights=weight)
    mc = np.bincount(inv, weights=weight * chain) / wsum
    mo = np.bincount(inv, weights=weight * off) / wsum
    # a pass covers a bin only where it travelled along the river there (not where it only stopped)
    travelled = wsum >= 0.25 * spacing
    if travelled.sum() >= 2:
        uniq, mc, mo = uniq[travelled], mc[travelled], mo[travelled]
    upass, ubin = uniq // span, uniq % span
    # each pass is filled in across its own gaps (NaN gaps, a bin skipped at speed), so a bin inside the
    # range of two passes always sees both and the line does not jump to one of them. In a gap the pass's
    # offset is the other passes' mean there plus its own difference from them, interpolated from where
    # both were seen: the filled value then moves with the others and the iteration converges at once
    pc, po, pn = np.zeros(span), np.zeros(span), np.zeros(span)  # passes present
    np.add.at(pc, ubin, mc)
    np.add.at(po, ubin, mo)
    np.add.at(pn, ubin, 1)
    sum_c, sum_o, cnt = pc.copy(), po.copy(), pn.copy()
    for k in np.unique(upass):  # per pass
        m = upass == k
        b, c_k, o_k = ubin[m], mc[m], mo[m]
        gap = np.setdiff1d(np.arange(b[0], b[-1] + 1), b)
        if gap.size == 0:
            continue
        fill = np.interp(gap, b, o_k)
        shared = pn[b] >= 2
        others = pn[gap] >= 1
        if shared.any() and others.any():
            diff = o_k[shared] - (po[b[shared]] - o_k[shared]) / (pn[b[shared]] - 1)
            fill[others] = po[gap[others]] / pn[gap[others]] + np.interp(gap[others], b[shared], diff)
        sum_c[gap] += np.interp(gap, b, c_k)
        sum_o[gap] += fill
        cnt[gap] += 1
    used = cnt > 0
    # short tails covered by fewer passes than the reach next to them would pull the line's end sideways
    tail = max(int(hyst / spacing), 1)
    idx = np.flatnonzero(used)
    for ends in (idx, idx[::-1]):
        ref = cnt[ends[tail:3 * tail]].max() if ends.size > 3 * tail else 0
        short = np.flatnonzero(cnt[ends[:tail]] >= ref)
        if ref and short.size:
            used[ends[:short[0]]] = False
    bc, bo = sum_c[used] / cnt[used], sum_o[used] / cnt[used]
    if bc.size < 2:
        raise CentrelineError("fit: the track collapses to fewer than 2 chainage bins; use a smaller spacing")
    # reach the first and last bins' extreme points moving along the river, not the bin means
    lo_c, hi_c = (b0 + np.flatnonzero(used)[[0, -1]] + np.array([-1e-6, 1 + 1e-6])) * spacing
    mv = full_chain[moving]
    bc[0] = min(bc[0], mv[mv >= lo_c].min(initial=bc[0]))
    bc[-1] = max(bc[-1], mv[mv < hi_c].max(initial=bc[-1]))
    nx, ny = line.point_at(bc, bo, extend=True)
    return _provisional(cls, *smooth_resample(nx, ny, step, smooth_m), crs, name)


def _report(line, px, py, code, hyst, spacing, smooth_m, tolerance, iterations, shift, nvert_smooth, stop) -> dict:
    """How far the fitted line is from each pass (offsets of the pass's points from the line).

    A pass's ``direction`` is relative to the line: ``upstream`` = towards increasing chainage.
    """
    chain, off, beyond = line.locate(px, py, extend=True)
    pid = _passes(chain, code, hyst)
    passes = []
    for p in range(int(pid[-1]) + 1):  # per pass
        m = pid == p
        if not m.any():
            continue
        c, o = chain[m], off[m]
        passes.append({
            "pass": p + 1, "track": int(code[m][0]) + 1, "points": int(m.sum()),
            "direction": "upstream" if c[-1] >= c[0] else "downstream",
            "chainage_m": [round(float(c.min()), 1), round(float(c.max()), 1)],
            "median_offset_m": round(float(np.median(o)), 2),
            "rms_offset_m": round(float(np.sqrt(np.mean(o * o))), 2),
            "max_abs_offset_m": round(float(np.abs(o).max()), 2),
        })
    a = np.abs(off)
    return {
        "method": "tracks", "points": int(px.size), "tracks": int(code.max()) + 1, "passes": passes,
        "offset_of_points_m": {"median_abs": round(float(np.median(a)), 2), "p95_abs": round(float(np.percentile(a, 95)), 2),
                               "max_abs": round(float(a.max()), 2)},
        "points_beyond_ends": int(beyond.sum()),
        "iterations": iterations, "last_shift_m": round(shift, 4), "converged": bool(shift < tolerance),
        "stopped_by": {"tolerance": "the line moved less than the tolerance",
                       "noise": "the line no longer moved less each time (the noise level of the positions)",
                       "iterations": f"the limit of {_MAX_ITER} iterations"}[stop],
        "spacing_m": spacing, "smooth_m": smooth_m, "tolerance_m": tolerance,
        "vertices": int(line.x.size), "vertices_before_simplify": int(nvert_smooth),
    }


def reverse_report(report: dict, length: float) -> dict:
    """The fit report of the same line run the other way (chainage from the other end, offsets negated)."""
    flip = {"upstream": "downstream", "downstream": "upstream"}
    passes = [{**p, "direction": flip.get(p["direction"], p["direction"]),
               "chainage_m": [round(length - p["chainage_m"][1], 1), round(length - p["chainage_m"][0], 1)],
               "median_offset_m": -p["median_offset_m"]} for p in report.get("passes", [])]
    return {**report, "passes": passes}
