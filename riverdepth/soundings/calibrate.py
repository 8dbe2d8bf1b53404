"""Calibration of a survey day: sound speed, bar check, sounder latency from the data.

- :func:`sound_speed` — speed of sound in water from temperature, salinity and depth by a published
  equation: Coppens (1981, valid 0–35 °C, 0–45 ppt, 0–4000 m: fresh, brackish and sea water, the default
  for rivers) or Mackenzie (1981, 2–30 °C, 25–40 ppt, 0–8000 m: sea water).
- :func:`correct_sound_speed` — a depth measured with the sounder's nominal sound speed, rescaled to the
  actual one; :func:`bar_check` — the scale and index offset fitted from a bar (or plate) lowered to known depths.
- :func:`corrected_depth` — the sounder's depth with the configured sound speed and the beam tilt corrected.
- :func:`estimate_latency` — the sounder time offset that best reconciles the data: the heave in the
  depth series against the GNSS height series (``"heave"``), or passes over the same ground in opposite
  directions on a sloping bed (``"passes"``); with a bootstrap over blocks for its uncertainty.
  :func:`latency_check` reports it for a survey day.
"""

from __future__ import annotations

import copy
import logging
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field

import numpy as np

from ..config import QcSettings, SounderSettings
from ..errors import ConfigError, RiverdepthError
from ..flags import HEIGHT_REJECTING, Flag
from ..position import motion, timebase
from ..utc import seconds_since
from .qc import tilt

log = logging.getLogger(__name__)

__all__ = [
    "corrected_depth", "latency_check", "sound_speed", "correct_sound_speed", "bar_check", "BarCheck",
    "estimate_latency", "LatencyEstimate", "SOUND_SPEED_VALIDITY",
]

#: Validity ranges (temperature °C, salinity ppt, depth m) of the sound-speed equations, as published.
SOUND_SPEED_VALIDITY = {
    "coppens": {"temperature_c": (0.0, 35.0), "salinity_psu": (0.0, 45.0), "depth_m": (0.0, 4000.0)},
    "mackenzie": {"temperature_c": (2.0, 30.0), "salinity_psu": (25.0, 40.0), "depth_m": (0.0, 8000.0)},
}


def sound_speed(temperature_c, salinity_psu, depth_m=0.0, *, equation: str = "coppens") -> np.ndarray:
    """Speed of sound in water (m/s); arrays broadcast.

    ``"coppens"``: A. B. Coppens (1981), J. Acoust. Soc. Am. 69(3) 862–863, with t = T/10 and D in km::

        c(0,S,t) = 1449.05 + 45.7t − 5.21t² + 0.23t³ + (1.333 − 0.126t + 0.009t²)(S − 35)
        c(D,S,t) = c(0,S,t) + (16.23 + 0.253t)D + (0.213 − 0.1t)D² + [0.016 + 0.0002(S − 35)](S − 35)tD

    ``"mackenzie"``: K. V. Mackenzie (1981), J. Acoust. Soc. Am. 70(3) 807–812 (check value 1550.744 m/s
    at 25 °C, 35 ppt, 1000 m)::

        c = 1448.96 + 4.591T − 5.304e-2 T² + 2.374e-4 T³ + 1.340(S − 35) + 1.630e-2 D + 1.675e-7 D²
            − 1.025e-2 T(S − 35) − 7.139e-13 T D³

    Values outside the equation's validity (:data:`SOUND_SPEED_VALIDITY`) raise :class:`ConfigError`
    naming the value and the range (fresh water with Mackenzie: use Coppens). NaN passes through.
    """
    if equation not in SOUND_SPEED_VALIDITY:
        raise ConfigError(f"sound speed equation {equation!r}: expected one of {', '.join(SOUND_SPEED_VALIDITY)}")
    T, S, D = np.broadcast_arrays(*(np.asarray(a, float) for a in (temperature_c, salinity_psu, depth_m)))
    for name, value in (("temperature_c", T), ("salinity_psu", S), ("depth_m", D)):
        lo, hi = SOUND_SPEED_VALIDITY[equation][name]
        bad = np.isfinite(value) & ((value < lo) | (value > hi))
        if bad.any():
            raise ConfigError(f"sound_speed: {name} = {value[bad].flat[0]:g} is outside the {equation} equation's "
                              f"range {lo:g}..{hi:g}" + ("; for fresh or brackish water use equation='coppens'"
                                                         if equation == "mackenzie" and name == "salinity_psu" else ""))
    if equation == "coppens":
        t, d, s = T / 10.0, D / 1000.0, S - 35.0
        c0 = 1449.05 + 45.7 * t - 5.21 * t**2 + 0.23 * t**3 + (1.333 - 0.126 * t + 0.009 * t**2) * s
        return c0 + (16.23 + 0.253 * t) * d + (0.213 - 0.1 * t) * d**2 + (0.016 + 0.0002 * s) * s * t * d
    s = S - 35.0
    return (1448.96 + 4.591 * T - 5.304e-2 * T**2 + 2.374e-4 * T**3 + 1.340 * s + 1.630e-2 * D + 1.675e-7 * D**2
            - 1.025e-2 * T * s - 7.139e-13 * T * D**3)


def correct_sound_speed(depth_m, nominal_c, actual_c) -> np.ndarray:
    """Depth rescaled from the sounder's nominal sound speed to the actual (harmonic-mean) one.

    The sounder turns a two-way travel time τ into depth = nominal_c·τ/2; the true depth is actual_c·τ/2,
    so ``depth × actual_c / nominal_c``. Applies to the range below the transducer.
    """
    nominal_c, actual_c = np.asarray(nominal_c, float), np.asarray(actual_c, float)
    if np.any(nominal_c <= 0) or np.any(actual_c <= 0):
        raise ConfigError(f"correct_sound_speed: sound speeds must be > 0 m/s (got nominal {nominal_c}, actual {actual_c})")
    return np.asarray(depth_m, float) * actual_c / nominal_c


@dataclass(frozen=True)
class BarCheck:
    """Fit of ``true depth = scale × reading + index_m`` from a bar check (1σ from the residuals)."""

    scale: float
    index_m: float
    scale_sd: float
    index_sd: float
    rms_m: float
    residuals_m: np.ndarray
    sound_speed_ms: float | None = None  # nominal × scale, when the nominal sound speed was given

    def correct(self, reading_m):
        """Apply the fit to sounder readings (m)."""
        return self.scale * np.asarray(reading_m, float) + self.index_m


def bar_check(bar_depths_m, readings_m, *, nominal_c: float | None = None) -> BarCheck:
    """Sound-speed scale and index offset from readings of a bar lowered to known depths below the transducer.

    Least squares of ``bar = scale × reading + index`` (scale = actual / nominal sound speed, index = a
    constant offset: draft or index error). Needs at least 2 distinct bar depths; the standard deviations
    need 3 or more (NaN otherwise). With ``nominal_c`` the actual sound speed ``scale × nominal_c`` is given.
    """
    bar, rd = np.asarray(bar_depths_m, float).ravel(), np.asarray(readings_m, float).ravel()
    if bar.shape != rd.shape:
        raise ConfigError(f"bar_check: {bar.size} bar depths but {rd.size} readings; give one reading per bar depth")
    ok = np.isfinite(bar) & np.isfinite(rd)
    bar, rd = bar[ok], rd[ok]
    if np.unique(rd).size < 2:
        raise ConfigError(f"bar_check: need readings at 2 or more different bar depths, got {np.unique(rd).size}")
    a = np.column_stack([rd, np.ones_like(rd)])
    (scale, index), *_ = np.linalg.lstsq(a, bar, rcond=None)
    res = bar - (scale * rd + index)
    dof = rd.size - 2
    if dof > 0:
        cov = np.linalg.inv(a.T @ a) * float(res @ res) / dof
        ssd, isd = float(np.sqrt(cov[0, 0])), float(np.sqrt(cov[1, 1]))
    else:
        ssd = isd = float("nan")
    return BarCheck(float(scale), float(index), ssd, isd, float(np.sqrt(np.mean(res**2))), res,
                    None if nominal_c is None else float(scale * nominal_c))


# --------------------------------------------------------------------------- latency


@dataclass
class LatencyEstimate:
    """Result of :func:`estimate_latency`.

    ``offset_s`` is the time the depths must be moved back against the positions: the true sounder latency
    is the configured ``sounder.latency_s`` + ``offset_s``. ``uncertainty_s`` is the 1σ spread of the
    estimate over a bootstrap of blocks (``n_blocks`` blocks); ``misfit`` is the criterion on the ``scan``
    grid (each block's mean square relative to its median over the scan, averaged with the blocks'
    sounding counts as weights: 1 = no better than a typical offset). ``at_edge`` warns that the minimum
    lies on the scan's edge.
    """

    offset_s: float
    uncertainty_s: float
    method: str
    n: int
    n_blocks: int
    scan_s: np.ndarray = field(repr=False)
    misfit: np.ndarray = field(repr=False)
    at_edge: bool = False

    def as_dict(self) -> dict:
        """JSON-friendly summary (for summary.json)."""
        return {"offset_s": round(self.offset_s, 4), "uncertainty_s": round(self.uncertainty_s, 4),
                "method": self.method, "n": self.n, "blocks": self.n_blocks, "at_edge": self.at_edge}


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
    """Sounder time offset that minimises the disagreement in the data; see :class:`LatencyEstimate`.

    Inputs are per ping: ``time`` (as processed, i.e. with the configured latency applied), ``depth``
    below the transducer, ``height`` the transducer's ellipsoidal height from GNSS at that time (so
    ``height − depth`` is the tide-free bed elevation) and ``usable`` (default: finite depths). For each
    trial offset δ on ``scan_s`` (default −1.0 … +1.0 s by 0.02) the GNSS-derived series are read at
    ``t − δ`` (interpolated along the ping series, never across a gap of more than 1 s) against the
    unmoved depths:

    - ``"heave"`` (depth series against the GNSS height series): waves move the transducer up and down
      by centimetres to decimetres within seconds; the sounder sees the same motion in its depths. Only
      at the right offset does the bed ``height(t − δ) − depth(t)`` lose it: the criterion is the mean
      square of the bed minus its running mean over ``window_s``. Needs some heave (a few cm); blocks of
      ``block_s`` seconds.
    - ``"passes"`` (passes over sloping bed): with ``chainage``, ``offset`` and ``passes`` per ping, the
      bed of each pass is compared with every other pass's bed at the same chainage where their tracks
      are within ``max_pair_offset_m`` of each other; a latency error moves opposite-direction passes in
      opposite directions along a slope. Blocks of ``block_m`` of chainage. Passes on separate lines never
      meet: use ``"heave"``.
    - ``"auto"``: ``"passes"`` when at least ``min_pairs`` soundings pair up, else ``"heave"``.

    Both series are first smoothed by the same running mean over ``smooth_s`` (linear interpolation of
    white noise is quieter at half-sample shifts than at whole ones, which would ripple the scan). The
    minimum of the scan is refined by a parabola through its neighbours; its uncertainty is the standard
    deviation of the refined minimum over ``n_boot`` resamplings of the blocks with replacement. Exclude
    spikes, echoes and soundings on doubtful GNSS heights (:data:`riverdepth.flags.HEIGHT_REJECTING`) with
    ``usable``, and estimate each stretch between logger clock jumps on its own. Waves make the heave
    criterion periodic in the offset: keep the scan within ± half the wave period of the answer.
    """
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
    shifts = _Shifts(t, window_s)
    if have_passes and method in ("auto", "passes"):
        s, n, p = (np.asarray(a)[order] for a in (chainage, offset, passes))
        pairs, paired = _pass_pairs(shifts, d, h, s.astype(float), n.astype(float), p, scan, max_pair_offset_m)
        if paired >= min_pairs:  # decided before the scan: the pairs are chosen at the offset nearest zero
            sums, counts, blocks = _pass_misfits(shifts, d, h, s.astype(float), pairs, scan, block_m)
            return _finish(scan, sums, counts, blocks, "passes", n_boot, seed)
        if method == "passes":
            raise ConfigError(f"estimate_latency: only {paired} soundings have another pass within {max_pair_offset_m} m "
                              f"at the same chainage (need min_pairs = {min_pairs}); passes on separate lines: "
                              "use method='heave'")
    sums, counts, blocks = _heave_misfits(shifts, d, h, scan, block_s)
    return _finish(scan, sums, counts, blocks, "heave", n_boot, seed)


class _Shifts:
    """Series sampled at the sorted unique ping times ``t`` read at ``t − δ`` for one trial offset after another.

    What does not depend on δ is done once: the seconds, the gaps, the bounds of each ping's running-mean
    window. :meth:`read` is linear interpolation that never bridges a gap of more than 1 s
    (:func:`timebase.interp_at`); :meth:`highpass` is :func:`motion.heave_from_height` over ``window_s``
    (the same sums: the window's finite samples are counted by cumulative sums over all pings, zeros in
    place of the others, which leaves every partial sum unchanged).
    """

    def __init__(self, t, window_s: float):
        self.ns = (t - t[0]).astype(np.int64)
        self.ts = seconds_since(t, t[0])
        dt = np.diff(self.ts)
        self.step = np.r_[1.0, dt]                    # ts[j] − ts[j−1], the interpolation's denominator at j
        self.bridged = np.r_[False, dt <= 1.0]        # no gap between ping j−1 and ping j
        self.lo = np.searchsorted(self.ts, self.ts - window_s / 2, "left")
        self.hi = np.searchsorted(self.ts, self.ts + window_s / 2, "right")
        self._padded = np.r_[-np.inf, self.ts, np.inf]
        self._walk_s = 2.0 * float(np.median(dt)) if dt.size else 0.0
        self._last: tuple[float, np.ndarray] | None = None

    def _after(self, tq, delta_s: float) -> np.ndarray:
        """Index of the first ping after each query time (``searchsorted(ts, tq, "right")``).

        Walked from the previous offset's answer when the offsets are close: the scan's next offset moves each
        answer by a ping or two, and a walk of a few vectorised steps is ~10× faster than a binary search per
        ping. The walk goes one way: ``tq`` moves the same way for every ping.
        """
        if self._last is None or abs(delta_s - self._last[0]) > self._walk_s:
            j = np.searchsorted(self.ts, tq, side="right")
        else:
            j, pad = self._last[1].copy(), self._padded           # pad[j] = ts[j − 1], pad[j + 1] = ts[j]
            if delta_s > self._last[0]:                           # earlier query times: step back
                while (m := pad[j] > tq).any():
                    j -= m
            else:
                while (m := pad[j + 1] <= tq).any():
                    j += m
        self._last = (delta_s, j)
        return j

    def read(self, values, delta_s: float) -> np.ndarray:
        """``values`` (N,) or (N, k) at ``t − delta_s``; NaN outside the pings' span and across gaps > 1 s."""
        ts = self.ts
        tq = (self.ns - int(round(delta_s * 1e9))) / 1e9
        j = np.clip(self._after(tq, delta_s), 1, ts.size - 1)
        t0 = ts[j - 1]
        inside = (tq >= ts[0]) & (tq <= ts[-1]) & self.bridged[j]
        f = np.where(inside, (tq - t0) / self.step[j], 0.0)
        if values.ndim == 1:
            out = values[j - 1] * (1 - f) + values[j] * f
            out[~(inside & np.isfinite(out))] = np.nan
        else:
            out = values[j - 1] * (1 - f[:, None]) + values[j] * f[:, None]
            out[~(inside & np.isfinite(out).all(axis=1))] = np.nan
        return out

    def highpass(self, x) -> np.ndarray:
        """``x`` minus its running mean over the finite samples within ± window/2 (NaN where ``x`` is)."""
        good = np.isfinite(x)
        c = np.zeros(x.size + 1)
        np.cumsum(np.where(good, x, 0.0), out=c[1:])
        m = np.zeros(x.size + 1, np.int64)
        np.cumsum(good, out=m[1:])
        lo, hi = self.lo, self.hi
        with np.errstate(invalid="ignore", divide="ignore"):
            return np.where(good, x - (c[hi] - c[lo]) / (m[hi] - m[lo]), np.nan)


def _block_sums(values, block, n_blocks):
    """Sums and counts of the finite ``values`` per block."""
    ok = np.isfinite(values)
    return (np.bincount(block, np.where(ok, values, 0.0), minlength=n_blocks),
            np.bincount(block, ok, minlength=n_blocks))


def _scan(misfit, shifts: _Shifts, k0: int, n: int) -> None:
    """``misfit(reader, k)`` at every offset of the scan but ``k0`` (read last): those below walked downwards and
    those above upwards from it, on two threads (numpy lets go of the GIL in its array loops), each half with its
    own copy of the reader's walking state."""
    def run(ks):
        reader = copy.copy(shifts)
        for k in ks:
            misfit(reader, k)

    with ThreadPoolExecutor(max_workers=2) as pool:
        for done in [pool.submit(run, ks) for ks in (range(k0 - 1, -1, -1), range(k0 + 1, n))]:
            done.result()


def _heave_misfits(shifts: _Shifts, d, h, scan, block_s):
    block = np.floor(shifts.ts / block_s).astype(np.int64)   # sorted: each block is one run of pings
    nb = int(block.max()) + 1
    starts = np.flatnonzero(np.r_[True, block[1:] != block[:-1]])
    sums, counts = np.zeros((nb, scan.size)), np.zeros((nb, scan.size))
    k0 = int(np.argmin(np.abs(scan)))
    hp0 = shifts.highpass(shifts.read(h, scan[k0]) - d)
    # squares clipped at 5 robust σ (at the offset nearest 0): a missed spike or a height jump cannot dominate
    ref = hp0[np.isfinite(hp0)]
    clip2 = (5.0 * 1.4826 * float(np.median(np.abs(ref - np.median(ref)))) + 1e-4 if ref.size else np.inf) ** 2

    def misfit(reader, k, hp=None):
        sq = np.minimum((reader.highpass(reader.read(h, scan[k]) - d) if hp is None else hp) ** 2, clip2)
        ok = np.isfinite(sq)
        sums[block[starts], k] = np.add.reduceat(np.where(ok, sq, 0.0), starts)
        counts[block[starts], k] = np.add.reduceat(ok.astype(float), starts)

    misfit(shifts, k0, hp0)
    _scan(misfit, shifts, k0, scan.size)
    return sums, counts, nb


def _bed_diff(sh, d, sel, ib):
    """Bed of pings ``sel`` minus the other pass's (pings ``ib``) bed at their chainage, from shifted series ``sh``
    (chainage first, transducer height last)."""
    ok_b = ib[np.isfinite(sh[ib, 0]) & np.isfinite(sh[ib, -1])]
    if ok_b.size < 2:
        return np.full(sel.size, np.nan)
    o = np.argsort(sh[ok_b, 0], kind="stable")
    zb = sh[ok_b, -1][o] - d[ok_b][o]
    return sh[sel, -1] - d[sel] - np.interp(sh[sel, 0], sh[ok_b, 0][o], zb)


def _pass_pairs(shifts: _Shifts, d, h, s, n, p, scan, max_pair_offset_m):
    """Pings of pass a where pass b ran within ``max_pair_offset_m``, chosen at the offset nearest zero: a list of
    (pings of a, pings of b, median and clip of their bed differences), and how many soundings pair up."""
    names = [q for q in np.unique(p) if q not in (0, "", None)]
    fin = np.isfinite(s) & np.isfinite(n)
    sh0 = shifts.read(np.column_stack([s, n, h]), scan[int(np.argmin(np.abs(scan)))])
    pairs, paired = [], 0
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
            ref = _bed_diff(sh0, d, sel, ib)
            ref = ref[np.isfinite(ref)]
            if ref.size < 10:
                continue
            med = float(np.median(ref))
            clip = 5.0 * 1.4826 * float(np.median(np.abs(ref - med))) + 1e-3
            pairs.append((sel, ib, med, clip))
            paired += ref.size
    return pairs, paired


def _pass_misfits(shifts: _Shifts, d, h, s, pairs, scan, block_m):
    """Per-block sums of squared bed differences between the paired passes at each trial offset."""
    block = np.floor(np.where(np.isfinite(s), s, 0.0) / block_m).astype(np.int64)
    block -= block.min()
    nb = int(block.max()) + 1
    sums, counts = np.zeros((nb, scan.size)), np.zeros((nb, scan.size))
    series = np.column_stack([s, h])

    def misfit(reader, k):
        sh = reader.read(series, scan[k])
        for sel, ib, med, clip in pairs:
            sq = np.minimum((_bed_diff(sh, d, sel, ib) - med) ** 2, clip**2)
            ss, cc = _block_sums(sq, block[sel], nb)
            sums[:, k] += ss
            counts[:, k] += cc

    k0 = int(np.argmin(np.abs(scan)))
    misfit(shifts, k0)
    _scan(misfit, shifts, k0, scan.size)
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


# --------------------------------------------------------------------------- dead reckoning


def corrected_depth(snd: SounderSettings, q: QcSettings, pitch_deg: float, sound) -> tuple[np.ndarray, np.ndarray]:
    """Depth below the transducer corrected for sound speed and beam tilt, and the tilt flags."""
    depth = sound.depth_raw_m.to_numpy()
    if snd.nominal_sound_speed_ms is not None:
        actual = snd.sound_speed_ms
        if actual is None and snd.water_temperature_c is not None:
            actual = float(sound_speed(snd.water_temperature_c, snd.salinity_psu or 0.0))
        if actual is not None:
            depth = correct_sound_speed(depth, snd.nominal_sound_speed_ms, actual)
    factor, tilt_flags = tilt(sound.roll_deg.to_numpy(), pitch_deg, snd.beam_half_angle_deg, q.max_tilt_deg)
    return depth * factor, tilt_flags


def latency_check(configured_s: float, sound, flags, rejecting: int) -> dict:
    """Sounder latency as the data see it (heave in depths vs GNSS heights, or passes over slopes).

    Reported, not applied: the configured ``sounder.latency_s`` stays in force; a clear disagreement is
    logged as a warning with the value to configure.
    """
    usable = (flags & (rejecting | HEIGHT_REJECTING | Flag.TIME_SUSPECT | Flag.STOPPED)) == 0
    if usable.sum() < 1000:
        return {"estimated": False, "reason": f"only {int(usable.sum())} usable soundings with good heights"}
    try:
        est = estimate_latency(sound.time.to_numpy(), sound.depth_m.to_numpy(), sound.transducer_height_m.to_numpy(),
                               usable=usable, chainage=sound.chainage_m.to_numpy(), offset=sound.offset_m.to_numpy(),
                               passes=sound["pass"].to_numpy())
    except RiverdepthError as exc:
        return {"estimated": False, "reason": str(exc)}
    out = {"estimated": True, "configured_s": configured_s, "estimated_s": round(configured_s + est.offset_s, 4),
           **est.as_dict()}
    if abs(est.offset_s) > max(3 * est.uncertainty_s, 0.05) and not est.at_edge:
        log.warning("the data suggest a sounder latency of %.3f ± %.3f s (configured %.3f s): check sounder.latency_s",
                    configured_s + est.offset_s, est.uncertainty_s, configured_s)
    return out
