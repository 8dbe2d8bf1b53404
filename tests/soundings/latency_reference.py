"""The sounder-latency estimate as it was before issue 13 made it linear in the pings (commit 5b15351), kept
as the reference the fast implementation is compared with (tests/soundings/test_latency_equivalence.py)."""

import numpy as np

from riverdepth.errors import ConfigError
from riverdepth.position import motion, timebase
from riverdepth.soundings.calibrate import LatencyEstimate
from riverdepth.utc import seconds_since


def _vertex(x, y, i):
    """Sub-grid minimum: the vertex of the parabola through the three points around index i."""
    i = int(np.clip(i, 1, x.size - 2))
    y0, y1, y2 = y[i - 1], y[i], y[i + 1]
    den = y0 - 2 * y1 + y2
    if not np.isfinite(den) or den <= 0:
        return float(x[i])
    h = x[i + 1] - x[i]
    return float(x[i] + 0.5 * h * (y0 - y2) / den)


def _argmin_refined(scan, curve):
    finite = np.isfinite(curve)
    if not finite.any():
        return float("nan"), True
    i = int(np.nanargmin(curve))
    return _vertex(scan, curve, i), i in (0, scan.size - 1)


def estimate_latency(time, depth, height, *, usable=None, chainage=None, offset=None, passes=None,
                     method: str = "auto", scan_s=None, window_s: float = 8.0, smooth_s: float = 1.0,
                     block_s: float = 120.0,
                     block_m: float = 250.0, max_pair_offset_m: float = 3.0, min_pairs: int = 500,
                     n_boot: int = 200, seed: int = 0) -> LatencyEstimate:
    """The present ``calibrate.estimate_latency`` before issue 13 (its docstring there)."""
    t = np.asarray(time, "datetime64[ns]")
    d = np.asarray(depth, float)
    h = np.asarray(height, float)
    use = np.isfinite(d) & np.isfinite(h) & ~np.isnat(t)
    if usable is not None:
        use &= np.asarray(usable, bool)
    if method not in ("auto", "heave", "passes"):
        raise ConfigError(f"estimate_latency: method {method!r}: expected auto, heave or passes")
    scan = np.round(np.arange(-1.0, 1.0 + 1e-9, 0.02), 6) if scan_s is None else np.asarray(scan_s, float)
    if scan.size < 3:
        raise ConfigError(f"estimate_latency: scan_s needs at least 3 offsets, got {scan.size}")
    order, _ = timebase.sort_unique(t)
    order = order[use[order]]
    if order.size < 50:
        raise ConfigError(f"estimate_latency: {order.size} usable soundings with time, depth and height; need 50 or more")
    t, d, h = t[order], d[order], h[order]
    if smooth_s > 0:  # the same running mean on both series: white noise would make the scan ripple
        ts = seconds_since(t, t[0])   # between whole-ping and half-ping shifts
        d = d - motion.heave_from_height(ts, d, window_s=smooth_s)
        h = h - motion.heave_from_height(ts, h, window_s=smooth_s)
    have_passes = chainage is not None and offset is not None and passes is not None
    if method == "passes" and not have_passes:
        raise ConfigError("estimate_latency: method 'passes' needs chainage, offset and passes per sounding")
    if have_passes and method in ("auto", "passes"):
        s, n, p = (np.asarray(a)[order] for a in (chainage, offset, passes))
        sums, counts, blocks = _pass_misfits(t, d, h, s.astype(float), n.astype(float), p, scan, max_pair_offset_m, block_m)
        paired = int(counts[:, int(np.argmin(np.abs(scan)))].sum())
        if paired >= min_pairs:
            return _finish(scan, sums, counts, blocks, "passes", n_boot, seed)
        if method == "passes":
            raise ConfigError(f"estimate_latency: only {paired} soundings have another pass within {max_pair_offset_m} m "
                              f"at the same chainage (need min_pairs = {min_pairs}); passes on separate lines: "
                              "use method='heave'")
    sums, counts, blocks = _heave_misfits(t, d, h, scan, window_s, block_s)
    return _finish(scan, sums, counts, blocks, "heave", n_boot, seed)


def _shifted(t, values, delta_s):
    """``values`` (sampled at sorted unique ``t``) read at ``t − delta_s``; NaN across gaps > 1 s."""
    shift = np.timedelta64(int(round(delta_s * 1e9)), "ns")
    out, ok = timebase.interp_at(t, values, t - shift, max_gap_s=1.0)
    out[~ok] = np.nan
    return out


def _block_sums(values, block, n_blocks):
    ok = np.isfinite(values)
    return (np.bincount(block[ok], values[ok], minlength=n_blocks),
            np.bincount(block[ok], minlength=n_blocks).astype(float))


def _heave_misfits(t, d, h, scan, window_s, block_s):
    ts = seconds_since(t, t[0])
    block = np.floor(ts / block_s).astype(np.int64)
    nb = int(block.max()) + 1
    sums, counts = np.zeros((nb, scan.size)), np.zeros((nb, scan.size))
    clip = None
    for k in np.r_[int(np.argmin(np.abs(scan))), np.arange(scan.size)]:  # the offset nearest 0 first: sets the clip
        bed = _shifted(t, h, scan[k]) - d
        hp = motion.heave_from_height(ts, bed, window_s=window_s)
        if clip is None:  # squares clipped at 5 robust σ: a missed spike or a height jump cannot dominate
            ref = hp[np.isfinite(hp)]
            clip = 5.0 * 1.4826 * float(np.median(np.abs(ref - np.median(ref)))) + 1e-4 if ref.size else np.inf
        sums[:, k], counts[:, k] = _block_sums(np.minimum(hp**2, clip**2), block, nb)
    return sums, counts, nb


def _pass_misfits(t, d, h, s, n, p, scan, max_pair_offset_m, block_m):
    """Per-block sums of squared bed differences between passes (at the same chainage, tracks close)."""
    names = [q for q in np.unique(p) if q not in (0, "", None)]
    fin = np.isfinite(s) & np.isfinite(n)
    block = np.floor(np.where(np.isfinite(s), s, 0.0) / block_m).astype(np.int64)
    block -= block.min()
    nb = int(block.max()) + 1
    sums, counts = np.zeros((nb, scan.size)), np.zeros((nb, scan.size))
    k0 = int(np.argmin(np.abs(scan)))
    series = np.column_stack([s, n, h])

    def bed_diff(sh, sel, ib):  # bed of pings `sel` minus the other pass's bed at their (shifted) chainage
        ok_b = ib[np.isfinite(sh[ib, 0]) & np.isfinite(sh[ib, 2])]
        if ok_b.size < 2:
            return np.full(sel.size, np.nan)
        o = np.argsort(sh[ok_b, 0], kind="stable")
        zb = sh[ok_b, 2][o] - d[ok_b][o]
        return sh[sel, 2] - d[sel] - np.interp(sh[sel, 0], sh[ok_b, 0][o], zb)

    # pairs chosen once, at the offset nearest zero: pings of pass a where pass b ran within max_pair_offset_m
    sh0 = _shifted(t, series, scan[k0])
    pairs = []
    for a in names:
        for b in names:
            ia, ib = np.flatnonzero((p == a) & fin), np.flatnonzero((p == b) & fin)
            if a == b or ia.size < 10 or ib.size < 10:
                continue
            ob = ib[np.argsort(s[ib], kind="stable")]
            sa = sh0[ia, 0]
            inside = np.isfinite(sa) & (sa >= s[ob[0]]) & (sa <= s[ob[-1]])
            close = inside & (np.abs(sh0[ia, 1] - np.interp(sa, s[ob], n[ob])) <= max_pair_offset_m)
            sel = ia[close]
            ref = bed_diff(sh0, sel, ib)
            ref = ref[np.isfinite(ref)]
            if ref.size < 10:
                continue
            med = float(np.median(ref))
            clip = 5.0 * 1.4826 * float(np.median(np.abs(ref - med))) + 1e-3
            pairs.append((sel, ib, med, clip))
    if not pairs:
        return sums, counts, nb
    for k, delta in enumerate(scan):
        sh = sh0 if k == k0 else _shifted(t, series, delta)
        for sel, ib, med, clip in pairs:
            sq = np.minimum((bed_diff(sh, sel, ib) - med) ** 2, clip**2)
            ss, cc = _block_sums(sq, block[sel], nb)
            sums[:, k] += ss
            counts[:, k] += cc
    return sums, counts, nb


def _finish(scan, sums, counts, n_blocks, method, n_boot, seed) -> LatencyEstimate:
    # each block's mean-square curve relative to its own median level, weighted by its soundings: a block
    # of noise (single-point heights, weed) adds a flat curve instead of swamping the informative ones
    with np.errstate(invalid="ignore", divide="ignore"):
        per_block = sums / counts
    level = np.full(per_block.shape[0], np.nan)
    full = counts.min(axis=1) > 0
    if full.any():
        level[full] = np.median(per_block[full], axis=1)
    used = full & np.isfinite(level) & (level > 0)
    weight = counts[used].mean(axis=1)
    sums, counts = per_block[used] / level[used, None] * weight[:, None], np.repeat(weight[:, None], scan.size, 1)
    with np.errstate(invalid="ignore", divide="ignore"):
        curve = sums.sum(0) / counts.sum(0)
    best, edge = _argmin_refined(scan, curve)
    nb = int(used.sum())
    if nb >= 2 and np.isfinite(best):
        rng = np.random.default_rng(seed)
        picks = rng.integers(0, nb, (n_boot, nb))
        w = np.stack([np.bincount(row, minlength=nb) for row in picks]).astype(float)
        with np.errstate(invalid="ignore", divide="ignore"):
            curves = (w @ sums) / (w @ counts)
        boot = np.array([_argmin_refined(scan, c)[0] for c in curves])
        sd = float(np.nanstd(boot, ddof=1))
    else:
        sd = float("nan")
    n = int(counts[:, int(np.argmin(np.abs(scan)))].sum()) if counts.size else 0
    return LatencyEstimate(float(best), sd, method, n, nb, scan, curve, bool(edge))
