"""Tide along the river: gauges' high/low waters paired event by event and interpolated by chainage
(DESIGN.md, "Tide between gauges").

For a point at chainage s between gauges A and B (s_A < s_B), w = (s − s_A)/(s_B − s_A). Each extreme at
A is paired with the same tidal event at B (the first extreme of the same kind at B within
[−max_lead_h, +max_lag_h] of it: the tide travels upstream, but an upstream gauge may peak marginally
earlier). The paired extremes' times and heights are interpolated linearly in w and the sine half-wave
(:mod:`.halfwave`) is applied between the interpolated extremes at the query time.

Beyond the end gauges nothing is interpolated: ``beyond="hold"`` uses the nearest end gauge's own curve,
``"refuse"`` gives NaN; both set :attr:`TideFlag.BEYOND_GAUGES`. Times a place's tables do not cover give
NaN and :attr:`TideFlag.OUTSIDE_TABLES`. No point is ever dropped.
"""

from __future__ import annotations

import enum
import logging
import warnings
from dataclasses import dataclass

import numpy as np

from ..errors import RiverdepthWarning, TideError
from ..io.tides import Gauge
from .halfwave import _level_rows, _level_seq, as_utc_ns, seconds_since

__all__ = ["RiverTide", "TideResult", "TideFlag", "EventPairs"]

logger = logging.getLogger(__name__)


class TideFlag(enum.IntFlag):
    """Why a tide level is held or missing (bit flags, stored as uint8)."""

    OK = 0
    BEYOND_GAUGES = 1  # chainage outside [first gauge, last gauge] or not finite: held or refused
    OUTSIDE_TABLES = 2  # the tables do not cover this time at this place: level is NaN


@dataclass(frozen=True)
class TideResult:
    """Tide at N points: level (m above CD, NaN where unknown), flags, the gauges used and the weight.

    ``gauge_a``/``gauge_b`` index :attr:`RiverTide.gauges` (sorted by chainage); beyond the ends both are
    the nearest end gauge and ``w`` is 0; for a non-finite chainage they are -1 and ``w`` is NaN.
    """

    level_m: np.ndarray
    flags: np.ndarray
    gauge_a: np.ndarray
    gauge_b: np.ndarray
    w: np.ndarray


@dataclass(frozen=True)
class EventPairs:
    """The tidal events shared by neighbouring gauges a (downstream) and b (upstream).

    ``index_a``/``index_b`` (K,) index each gauge's tables; ``contiguous`` (K-1,) is False where an event
    between two pairs had no partner, so the interval between them cannot be interpolated.
    """

    a: int
    b: int
    index_a: np.ndarray
    index_b: np.ndarray
    contiguous: np.ndarray


def _validate_gauge(g: Gauge) -> None:
    """Raise TideError unless the gauge's table is sorted, finite and alternates HW/LW sensibly."""
    where = f"gauge {g.name!r}" + (f" ({g.source})" if g.source else "")
    t = np.asarray(g.times, dtype="datetime64[ns]")
    h = np.asarray(g.heights, dtype=float)
    k = np.char.upper(np.asarray(g.kinds, dtype=str))
    if not (t.ndim == 1 and t.shape == h.shape == k.shape):
        raise TideError(f"{where}: times, heights and kinds must be 1-D of equal length; "
                        f"got {t.shape}, {h.shape}, {k.shape}")
    if t.size < 2:
        raise TideError(f"{where}: {t.size} high/low waters; need at least 2")
    if np.isnat(t).any() or not np.isfinite(h).all():
        i = int(np.flatnonzero(np.isnat(t) | ~np.isfinite(h))[0])
        raise TideError(f"{where}: extreme {i} has time {t[i]} and height {h[i]}; both must be given")
    bad_kind = ~np.isin(k, ("HW", "LW"))
    if bad_kind.any():
        i = int(np.flatnonzero(bad_kind)[0])
        raise TideError(f"{where}: extreme {i} at {t[i]}Z has kind {k[i]!r}; expected HW or LW")
    d = np.flatnonzero(~(np.diff(t) > np.timedelta64(0, "ns")))
    if d.size:
        i = int(d[0])
        raise TideError(f"{where}: extremes not in strictly increasing time: {t[i]}Z is followed by {t[i + 1]}Z")
    same = np.flatnonzero(k[1:] == k[:-1])
    if same.size:
        i = int(same[0])
        raise TideError(f"{where}: two {k[i]} in a row at {t[i]}Z and {t[i + 1]}Z; high and low waters must "
                        "alternate (double high/low waters are not handled yet)")
    # A high water must stand above both neighbouring low waters, or the half-wave runs the wrong way.
    hw_minus_lw = np.where(k[:-1] == "HW", h[:-1] - h[1:], h[1:] - h[:-1])
    inv = np.flatnonzero(~(hw_minus_lw > 0))
    if inv.size:
        i = int(inv[0])
        raise TideError(f"{where}: {k[i]} {h[i]:.3f} m at {t[i]}Z then {k[i + 1]} {h[i + 1]:.3f} m at "
                        f"{t[i + 1]}Z; every HW must be higher than its neighbouring LW")


def _pair_events(ta, ka, tb, kb, max_lag_s: float, max_lead_s: float) -> tuple[np.ndarray, np.ndarray]:
    """Pair events of A with the same event at B, in order, each used once (loop over events, not points)."""
    ia, ib = [], []
    j0 = 0
    nb = tb.size
    for i in range(ta.size):
        j = j0 + int(np.searchsorted(tb[j0:], ta[i] - max_lead_s, side="left"))
        if j < nb and kb[j] != ka[i]:
            j += 1  # kinds alternate at B: the next one is of the right kind
        if j < nb and tb[j] <= ta[i] + max_lag_s:
            ia.append(i)
            ib.append(j)
            j0 = j + 1
    return np.asarray(ia, dtype=np.intp), np.asarray(ib, dtype=np.intp)


class RiverTide:
    """Tide level anywhere along the river at any time the gauges' tables cover.

    Parameters
    ----------
    gauges : list of :class:`riverdepth.io.tides.Gauge`, each with alternating HW/LW extremes.
    chainages_m : the gauges' chainages (m, same order as ``gauges``); ``None`` uses ``Gauge.chainage_m``.
    beyond : ``"hold"`` (nearest end gauge's curve) or ``"refuse"`` (NaN) outside the gauges' chainages.
    max_lag_h : latest an upstream event may follow the downstream one (hours).
    max_lead_h : earliest it may precede it (hours), for upstream gauges that peak marginally earlier.
    """

    def __init__(self, gauges: list[Gauge], chainages_m=None, *, beyond: str = "hold",
                 max_lag_h: float = 8.0, max_lead_h: float = 1.0):
        gauges = list(gauges)
        if not gauges:
            raise TideError("RiverTide: no gauges given; need at least one tide gauge")
        if beyond not in ("hold", "refuse"):
            raise TideError(f"RiverTide: beyond={beyond!r}; expected 'hold' or 'refuse'")
        if not (np.isfinite(max_lag_h) and max_lag_h > 0 and np.isfinite(max_lead_h) and max_lead_h >= 0):
            raise TideError(f"RiverTide: max_lag_h={max_lag_h!r}, max_lead_h={max_lead_h!r}; "
                            "expected max_lag_h > 0 and max_lead_h >= 0 (hours)")
        if chainages_m is None:
            chainages_m = [g.chainage_m for g in gauges]
        ch = np.asarray(chainages_m, dtype=float).ravel()
        if ch.size != len(gauges):
            raise TideError(f"RiverTide: {ch.size} chainages for {len(gauges)} gauges; give one per gauge")
        names = [g.name for g in gauges]
        if not np.isfinite(ch).all():
            bad = [n for n, c in zip(names, ch) if not np.isfinite(c)]
            raise TideError(f"RiverTide: gauge(s) {', '.join(bad)} have no chainage; give chainages_m "
                            "or a chainage_m column in gauges.csv")
        dup = sorted({n for n in names if names.count(n) > 1})
        if dup:
            raise TideError(f"RiverTide: gauge name(s) {', '.join(dup)} given more than once")
        order = np.argsort(ch, kind="stable")
        ch = ch[order]
        same = np.flatnonzero(np.diff(ch) <= 0)
        if same.size:
            a, b = names[order[same[0]]], names[order[same[0] + 1]]
            raise TideError(f"RiverTide: gauges {a!r} and {b!r} share chainage {ch[same[0]]:.1f} m; "
                            "each gauge needs its own chainage")
        for g in gauges:
            _validate_gauge(g)

        self.gauges: list[Gauge] = [gauges[i] for i in order]
        self.chainages_m: np.ndarray = ch
        self.beyond = beyond
        self.max_lag_h = float(max_lag_h)
        self.max_lead_h = float(max_lead_h)
        self._index = {g.name: i for i, g in enumerate(self.gauges)}
        self._epoch = min(np.datetime64(g.times[0], "ns") for g in self.gauges)
        self._t = [seconds_since(g.times, self._epoch) for g in self.gauges]
        self._h = [np.asarray(g.heights, dtype=float) for g in self.gauges]
        self._k = [np.char.upper(np.asarray(g.kinds, dtype=str)) for g in self.gauges]
        self.pairs: list[EventPairs] = [self._build_pairs(i) for i in range(len(self.gauges) - 1)]
        self._intervals = [self._interval_arrays(p) for p in self.pairs]
        self.span: tuple[np.datetime64, np.datetime64] = self._span()

    # ---------------------------------------------------------------------------------------------
    def _build_pairs(self, a: int) -> EventPairs:
        b = a + 1
        ga, gb = self.gauges[a], self.gauges[b]
        ia, ib = _pair_events(self._t[a], self._k[a], self._t[b], self._k[b],
                              self.max_lag_h * 3600.0, self.max_lead_h * 3600.0)
        if ia.size < 2:
            raise TideError(
                f"gauges {ga.name!r} ({ga.times[0]}Z..{ga.times[-1]}Z) and {gb.name!r} "
                f"({gb.times[0]}Z..{gb.times[-1]}Z) share {ia.size} tidal event(s) within "
                f"-{self.max_lead_h:g} h..+{self.max_lag_h:g} h; need at least 2 (tables for the same days? "
                "max_lag_h large enough?)")
        contiguous = (np.diff(ia) == 1) & (np.diff(ib) == 1)
        for g, idx, n in ((ga, ia, len(self._t[a])), (gb, ib, len(self._t[b]))):
            unpaired = np.setdiff1d(np.arange(n), idx)
            ends = unpaired[(unpaired < idx[0]) | (unpaired > idx[-1])]
            if ends.size:
                logger.debug("gauge %s: %d event(s) at the ends of its table have no partner between %s and %s "
                             "and are not used there: %s", g.name, ends.size, ga.name, gb.name,
                             ", ".join(f"{g.times[i]}Z" for i in ends))
        if not contiguous.all():
            gaps = np.flatnonzero(~contiguous)
            text = ", ".join(f"{ga.times[ia[i]]}Z..{ga.times[ia[i + 1]]}Z" for i in gaps)
            warnings.warn(f"gauges {ga.name!r}/{gb.name!r}: some events between {text} (times at "
                          f"{ga.name!r}) have no partner within -{self.max_lead_h:g} h..+{self.max_lag_h:g} h; "
                          "levels between them are NaN and flagged OUTSIDE_TABLES", RiverdepthWarning,
                          stacklevel=3)
        return EventPairs(a, b, ia, ib, contiguous)

    def _interval_arrays(self, p: EventPairs) -> dict:
        ta, tb = self._t[p.a][p.index_a], self._t[p.b][p.index_b]
        return {"ta": ta, "dt": tb - ta, "ha": self._h[p.a][p.index_a],
                "dh": self._h[p.b][p.index_b] - self._h[p.a][p.index_a],
                "lo": np.minimum(ta, tb), "hi": np.maximum(ta, tb), "ok": p.contiguous}

    def _span(self) -> tuple[np.datetime64, np.datetime64]:
        if not self.pairs:
            g = self.gauges[0]
            return np.datetime64(g.times[0], "ns"), np.datetime64(g.times[-1], "ns")
        first, last = [], []
        for p in self.pairs:
            ta, tb = self.gauges[p.a].times, self.gauges[p.b].times
            first.append(max(ta[p.index_a[0]], tb[p.index_b[0]]))
            last.append(min(ta[p.index_a[-1]], tb[p.index_b[-1]]))
        return np.datetime64(max(first), "ns"), np.datetime64(min(last), "ns")

    # ---------------------------------------------------------------------------------------------
    def _between(self, k: int, t: np.ndarray, w: np.ndarray) -> np.ndarray:
        """Level at float times t (n,) and weights w (n,) inside gauge interval k."""
        iv = self._intervals[k]
        n_ev = iv["ta"].size
        # Event k's interpolated time lies in [lo_k, hi_k] for every w, and lo, hi are increasing: columns
        # below c_hi are surely <= t, columns from c_lo on surely > t. Only the few columns between
        # (plus one each side) need the per-row comparison count, so memory stays (n, few) for long tables.
        c_hi = np.searchsorted(iv["hi"], t, side="right")
        c_lo = np.searchsorted(iv["lo"], t, side="right")
        width = min(n_ev, int((c_lo - c_hi).max(initial=0)) + 2)
        start = np.clip(c_hi - 1, 0, n_ev - width)
        cols = start[:, None] + np.arange(width)
        wc = w[:, None]
        tr = iv["ta"][cols] + wc * iv["dt"][cols]
        hr = iv["ha"][cols] + wc * iv["dh"][cols]
        level, j = _level_rows(t, tr, hr)
        return np.where(iv["ok"][start + j], level, np.nan)

    def level(self, chainage_m, time) -> TideResult:
        """Tide level (m above CD) at chainages (m) and UTC times; both broadcast, arrays keep the shape.

        ``time``: datetime64, ISO 8601 strings or datetimes. NaN chainage → NaN + BEYOND_GAUGES;
        NaT → NaN + OUTSIDE_TABLES.
        """
        try:
            s = np.asarray(chainage_m, dtype=float)
        except (TypeError, ValueError):
            raise TideError(f"RiverTide.level: chainage_m {chainage_m!r:.80} is not numbers; expected "
                            "chainages in metres (scalar, list or array)") from None
        t_ns = as_utc_ns(time, what="RiverTide.level time")
        shape = np.broadcast_shapes(s.shape, t_ns.shape)
        s = np.broadcast_to(s, shape).ravel()
        t = seconds_since(np.broadcast_to(t_ns, shape).ravel(), self._epoch)

        n = s.size
        level = np.full(n, np.nan)
        flags = np.zeros(n, dtype=np.uint8)
        ga = np.full(n, -1, dtype=np.intp)
        gb = np.full(n, -1, dtype=np.intp)
        w = np.full(n, np.nan)
        ch = self.chainages_m
        last = ch.size - 1

        finite = np.isfinite(s)
        below = finite & (s < ch[0])
        above = finite & (s > ch[-1])
        inner = np.flatnonzero(finite & ~below & ~above)
        flags[~finite | below | above] |= np.uint8(TideFlag.BEYOND_GAUGES)

        for mask, gi in ((below, 0), (above, last)):
            idx = np.flatnonzero(mask)
            ga[idx] = gb[idx] = gi
            w[idx] = 0.0
            if self.beyond == "hold" and idx.size:
                level[idx] = _level_seq(t[idx], self._t[gi], self._h[gi])

        if last == 0:  # a single gauge: "inside" means exactly at it
            ga[inner] = gb[inner] = 0
            w[inner] = 0.0
            level[inner] = _level_seq(t[inner], self._t[0], self._h[0])
        elif inner.size:
            k = np.clip(np.searchsorted(ch, s[inner], side="right") - 1, 0, last - 1)
            order = np.argsort(k, kind="stable")
            inner, k = inner[order], k[order]
            bounds = np.flatnonzero(np.diff(k)) + 1
            for idx, kk in zip(np.split(inner, bounds), k[np.r_[0, bounds]]):  # loop over gauge intervals
                wi = (s[idx] - ch[kk]) / (ch[kk + 1] - ch[kk])
                ga[idx], gb[idx], w[idx] = kk, kk + 1, wi
                level[idx] = self._between(int(kk), t[idx], wi)

        computed = finite & ~((below | above) & (self.beyond == "refuse"))
        flags[computed & np.isnan(level)] |= np.uint8(TideFlag.OUTSIDE_TABLES)
        return TideResult(level.reshape(shape), flags.reshape(shape), ga.reshape(shape), gb.reshape(shape),
                          w.reshape(shape))

    def at_gauge(self, name: str, time) -> np.ndarray:
        """One gauge's own half-wave curve (m) at UTC times; NaN outside its table. Shaped like ``time``."""
        if name not in self._index:
            raise TideError(f"RiverTide.at_gauge: no gauge {name!r}; gauges are {', '.join(self._index)}")
        i = self._index[name]
        t_ns = as_utc_ns(time, what="RiverTide.at_gauge time")
        t = seconds_since(t_ns.ravel(), self._epoch)
        return _level_seq(t, self._t[i], self._h[i]).reshape(t_ns.shape)

    def __repr__(self) -> str:
        gs = ", ".join(f"{g.name}@{c / 1000:.3f}km" for g, c in zip(self.gauges, self.chainages_m))
        a, b = (np.datetime_as_string(x, unit="s") for x in self.span)
        return f"RiverTide([{gs}], beyond={self.beyond!r}, span={a}Z..{b}Z)"
