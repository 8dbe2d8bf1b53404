"""Tide along the river: gauges' tidal events paired and interpolated by chainage (docs/architecture.md,
"Tide between gauges"), for gauges of any source kind (:mod:`riverdepth.tide.sources`).

For a point at chainage s between gauges A and B (s_A < s_B), w = (s − s_A)/(s_B − s_A). Each tidal event
at A is paired with the same event at B (:mod:`.pairing`); the paired events' times are interpolated
linearly in w, T_k(w) = (1 − w)·T_k^A + w·T_k^B. A query time t between interpolated events k and k+1 has
phase τ = (t − T_k(w)) / (T_k+1(w) − T_k(w)); the same phase at each gauge is the time
t_A = T_k^A + τ·(T_k+1^A − T_k^A) (likewise t_B), and the level is

    H(s, t) = (1 − w)·H_A(t_A) + w·H_B(t_B)

with H_A, H_B each gauge's own curve. For two tide-table gauges (sine half-waves) this is exactly the
sine half-wave method — the sine half-wave applied between the extremes whose times *and* heights are
interpolated linearly in w — and it carries any other source's shape (series, shape-aware, harmonic,
secondary, a double low water at one gauge only) along the river the same way. Next to a gauge without
tidal events (a constant level: a lake, a weir), the levels are interpolated at the same time t.

At a gauge's own chainage the level is that gauge's curve. Beyond the end gauges nothing is interpolated:
``beyond="hold"`` uses the nearest end gauge's curve, ``"refuse"`` gives NaN; both set
:attr:`TideFlag.BEYOND_GAUGES`. Times a place's gauges do not cover give NaN and
:attr:`TideFlag.OUTSIDE_TABLES`. No point is ever dropped.

**Uncertainty** (1 σ, m) per point::

    σ = sqrt( σ_method² + (k · d)² ),   σ_method = (1 − w)·σ_A + w·σ_B

σ_A, σ_B are the gauges' method errors at the same phase (``sigma_m`` given or learned from a series, else
the method's default; for tide tables the sine's error at that time, :meth:`TableSource.phase_sigma`),
d is the distance to the nearest gauge in km, and k is
``sigma_per_km`` (default 0.005 m/km) between gauges, ``sigma_beyond_per_km`` (default 0.02 m/km) past
the end gauges where the tide is held. On the simulated river, interpolating between gauges with exact
curves (series) misses the truth by 0.0045 m RMS within 2 km of a gauge and 0.017 m at 8–9 km, i.e.
0.002–0.005 m per km: the default k is the upper end. σ is NaN where the level is.
"""

from __future__ import annotations

import enum
import logging
import math
import warnings
from dataclasses import dataclass

import numpy as np

from ..errors import RiverdepthWarning, TideError
from ..io.tides import Gauge
from ..utc import to_ns, to_seconds
from .halfwave import as_utc_ns, halfwave_heights, halfwave_sine, sin2_pi_tau
from .pairing import EventPairs, pair_events
from .sources import GaugeSource, TableSource, phase_sigma_of

__all__ = ["RiverTide", "TideResult", "TideFlag", "EventPairs", "as_source"]

logger = logging.getLogger(__name__)
_DAY = 86400.0
_BLOCK = 1 << 15  # points per block in RiverTide.level (256 kB per float array)


class TideFlag(enum.IntFlag):
    """Why a tide level is held or missing (bit flags, stored as uint8)."""

    OK = 0
    BEYOND_GAUGES = 1  # chainage outside [first gauge, last gauge] or not finite: held or refused
    OUTSIDE_TABLES = 2  # the gauges do not cover this time at this place: level is NaN


@dataclass(frozen=True)
class TideResult:
    """Tide at N points: level (m above CD, NaN where unknown), flags, the gauges used, the weight and the
    uncertainty (1 σ, m; NaN where the level is).

    ``gauge_a``/``gauge_b`` index :attr:`RiverTide.gauges` (sorted by chainage); beyond the ends both are
    the nearest end gauge and ``w`` is 0; for a non-finite chainage they are -1 and ``w`` is NaN.
    """

    level_m: np.ndarray
    flags: np.ndarray
    gauge_a: np.ndarray
    gauge_b: np.ndarray
    w: np.ndarray
    uncertainty_m: np.ndarray


def as_source(g) -> GaugeSource:
    """A :class:`GaugeSource` for ``g``: sources pass through, a tide-table :class:`Gauge` becomes a TableSource."""
    if isinstance(g, GaugeSource):
        return g
    if isinstance(g, Gauge):
        return TableSource.from_gauge(g)
    raise TideError(f"RiverTide: a gauge must be a riverdepth Gauge or GaugeSource, got {type(g).__name__}")


class RiverTide:
    """Tide level anywhere along the river at any time the gauges cover.

    Parameters
    ----------
    gauges : list of :class:`riverdepth.io.tides.Gauge` (tide tables) or :class:`GaugeSource` (any kind).
    chainages_m : the gauges' chainages (m, same order as ``gauges``); ``None`` uses each ``chainage_m``.
    beyond : ``"hold"`` (nearest end gauge's curve) or ``"refuse"`` (NaN) outside the gauges' chainages.
    max_lag_h : latest an upstream event may follow the downstream one (hours).
    max_lead_h : earliest it may precede it (hours), for upstream gauges that peak marginally earlier.
    sigma_per_km, sigma_beyond_per_km : growth of the uncertainty with the distance to the nearest gauge
        (m per km) between gauges and beyond the end gauges.
    window : ``(start, end)`` UTC for sources without a fixed span (harmonic predictions); by default the
        span of the bounded sources, extended automatically to the times asked for.
    """

    def __init__(self, gauges, chainages_m=None, *, beyond: str = "hold", max_lag_h: float = 8.0,
                 max_lead_h: float = 1.0, sigma_per_km: float = 0.005, sigma_beyond_per_km: float = 0.02,
                 window=None):
        sources = [as_source(g) for g in gauges]
        if not sources:
            raise TideError("RiverTide: no gauges given; need at least one tide gauge")
        if beyond not in ("hold", "refuse"):
            raise TideError(f"RiverTide: beyond={beyond!r}; expected 'hold' or 'refuse'")
        if not (np.isfinite(max_lag_h) and max_lag_h > 0 and np.isfinite(max_lead_h) and max_lead_h >= 0):
            raise TideError(f"RiverTide: max_lag_h={max_lag_h!r}, max_lead_h={max_lead_h!r}; "
                            "expected max_lag_h > 0 and max_lead_h >= 0 (hours)")
        if not (np.isfinite(sigma_per_km) and sigma_per_km >= 0 and np.isfinite(sigma_beyond_per_km)
                and sigma_beyond_per_km >= 0):
            raise TideError(f"RiverTide: sigma_per_km={sigma_per_km!r}, sigma_beyond_per_km={sigma_beyond_per_km!r}; "
                            "expected numbers >= 0 (m per km)")
        if chainages_m is None:
            ch = np.array([s.chainage_m for s in sources], dtype=float)
        else:
            try:
                ch = np.asarray(chainages_m, dtype=float).reshape(-1)
            except (TypeError, ValueError):
                raise TideError(f"RiverTide: chainages_m {chainages_m!r:.80} are not numbers (m)") from None
            if ch.size != len(sources):
                raise TideError(f"RiverTide: {len(sources)} gauges but {ch.size} chainages")
        names = [s.name for s in sources]
        if not np.isfinite(ch).all():
            if len(sources) == 1:
                ch = np.zeros(1)  # a single gauge needs no chainage: every place is "at" or "beyond" it
            else:
                bad = [n for n, c in zip(names, ch) if not np.isfinite(c)]
                raise TideError(f"RiverTide: gauge(s) {', '.join(bad)} have no chainage; give chainages_m "
                                "or a chainage_m column in gauges.csv (or a centreline.csv to place them on)")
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

        self.sources: list[GaugeSource] = [sources[i] for i in order]
        self.gauges = self.sources  # name kept from the tables-only engine
        self.chainages_m: np.ndarray = ch
        self.beyond = beyond
        self.max_lag_h = float(max_lag_h)
        self.max_lead_h = float(max_lead_h)
        self.sigma_per_km = float(sigma_per_km)
        self.sigma_beyond_per_km = float(sigma_beyond_per_km)
        self._index = {s.name: i for i, s in enumerate(self.sources)}
        self.centreline = None  # set by load_tide_source when the directory has one
        self.origin = ""
        tidal = [s.method != "constant" for s in self.sources]
        self._paired = [tidal[i] and tidal[i + 1] for i in range(len(self.sources) - 1)]
        self._needs_window = any(p and not (self.sources[i].bounded and self.sources[i + 1].bounded)
                                 for i, p in enumerate(self._paired))
        self.pairs: list[EventPairs | None] = []
        self._intervals: list[dict] = []
        self._window: tuple[float, float] | None = None
        self.span: tuple[np.datetime64, np.datetime64] = (np.datetime64("NaT", "ns"),) * 2
        if window is not None:
            w0, w1 = (float(to_seconds(as_utc_ns(x, what="RiverTide window"))) for x in window)
            if not (np.isfinite(w0) and np.isfinite(w1) and w1 > w0):
                raise TideError(f"RiverTide: window {window!r} must be (start, end) UTC times with end > start")
            self._prepare(w0, w1)
        else:
            spans = [s._span_s() for s in self.sources if s.bounded]
            if spans:
                self._prepare(min(a for a, _ in spans), max(b for _, b in spans))
            elif not self._needs_window:
                self._prepare(0.0, 0.0)

    # ---------------------------------------------------------------------------------------------
    def _prepare(self, t0: float, t1: float) -> None:
        """Pair the events of neighbouring tidal gauges over [t0, t1] (float s)."""
        self._window = (t0, t1)
        self._events = [None] * len(self.sources)
        for i, s in enumerate(self.sources):
            if (i > 0 and self._paired[i - 1]) or (i < len(self._paired) and self._paired[i]):
                self._events[i] = s._events_s(t0, t1)
        self.pairs, self._intervals = [], []
        for a in range(len(self.sources) - 1):
            p = self._build_pairs(a)
            self.pairs.append(p)
            self._intervals.append(self._interval_arrays(a, p))
        self.span = self._span()

    def _ensure_window(self, t: np.ndarray) -> None:
        """Extend the paired window of unbounded sources (predictions) to the query times."""
        if not self._needs_window:
            return
        fin = t[np.isfinite(t)]
        if fin.size == 0:
            return
        lo, hi = float(fin.min()), float(fin.max())
        if self._window is not None and self._window[0] <= lo and hi <= self._window[1]:
            return
        if self._window is None:
            self._prepare(lo - _DAY, hi + _DAY)
        else:
            self._prepare(min(self._window[0], lo - _DAY), max(self._window[1], hi + _DAY))

    def _build_pairs(self, a: int) -> EventPairs | None:
        b = a + 1
        ga, gb = self.sources[a], self.sources[b]
        if not self._paired[a]:
            return None  # a constant level on one side: levels are blended at the same time
        ea, eb = self._events[a], self._events[b]
        ia, ib, contiguous = pair_events(ea, eb, max_lag_s=self.max_lag_h * 3600.0, max_lead_s=self.max_lead_h * 3600.0)
        if ia.size < 2:
            def span(e):
                return (f"{np.datetime_as_string(to_ns(e.t[0]), unit='m')}Z.."
                        f"{np.datetime_as_string(to_ns(e.t[-1]), unit='m')}Z") if e.t.size else "no events"
            raise TideError(
                f"gauges {ga.name!r} ({span(ea)}) and {gb.name!r} ({span(eb)}) share {ia.size} tidal event(s) within "
                f"-{self.max_lead_h:g} h..+{self.max_lag_h:g} h; need at least 2 (tables for the same days? "
                "max_lag_h large enough?)")
        for g, e, idx in ((ga, ea, ia), (gb, eb, ib)):
            unpaired = np.setdiff1d(np.arange(e.t.size), idx)
            ends = unpaired[(unpaired < idx[0]) | (unpaired > idx[-1])]
            if ends.size:
                logger.debug("gauge %s: %d event(s) at the ends of its table have no partner between %s and %s "
                             "and are not used there", g.name, ends.size, ga.name, gb.name)
        if not contiguous.all():
            gaps = np.flatnonzero(~contiguous)
            text = ", ".join(f"{np.datetime_as_string(to_ns(ea.t[ia[i]]), unit='m')}Z.."
                             f"{np.datetime_as_string(to_ns(ea.t[ia[i + 1]]), unit='m')}Z" for i in gaps[:6])
            warnings.warn(f"gauges {ga.name!r}/{gb.name!r}: some events between {text} (times at "
                          f"{ga.name!r}) have no partner within -{self.max_lead_h:g} h..+{self.max_lag_h:g} h "
                          "or an extreme is missing; levels between them are NaN and flagged OUTSIDE_TABLES",
                          RiverdepthWarning, stacklevel=4)
        return EventPairs(a, b, ia, ib, contiguous)

    def _interval_arrays(self, a: int, p: EventPairs | None) -> dict:
        if p is None:
            return {"blend": True}
        ea, eb = self._events[a], self._events[a + 1]
        ta, tb = ea.t[p.index_a], eb.t[p.index_b]
        dt = tb - ta
        iv = {"blend": False, "ta": ta, "dt": dt, "tb": tb, "lo": np.minimum(ta, tb), "hi": np.maximum(ta, tb),
              "ok": p.contiguous, "ia": p.index_a, "ib": p.index_b, "dta": np.diff(ta), "dtb": np.diff(tb),
              "ta1": ta[1:], "dt1": dt[1:],  # the interval's right-hand event
              "lo_next": np.r_[np.minimum(ta, tb), np.inf], "ok_by_count": np.r_[False, p.contiguous, False],
              "sine": None}
        sa, sb = self.sources[a], self.sources[a + 1]
        if all(isinstance(g, TableSource) and g.method == "tables" for g in (sa, sb)):
            # two sine tables: between paired events that follow each other at both gauges, the phase τ
            # *is* each gauge's phase in its own interval, so both half-waves share one sine of τ
            sn = {"next": (np.diff(p.index_a) == 1) & (np.diff(p.index_b) == 1)}
            for key, g, e, idx in (("a", sa, ea, p.index_a), ("b", sb, eb, p.index_b)):
                sn["m" + key], sn["amp" + key] = halfwave_heights(e.h[idx[:-1]], e.h[idx[1:]])
                sn["peak" + key] = g._peak_sigma()[idx[:-1]] if g._sigma_override is None else None
                sn["sigma" + key] = g._sigma_override
            iv["sine"] = sn
        return iv

    def _span(self) -> tuple[np.datetime64, np.datetime64]:
        nat = np.datetime64("NaT", "ns")
        firsts, lasts = [], []
        if len(self.sources) == 1:
            a, b = self.sources[0]._span_s()
            firsts.append(a)
            lasts.append(b)
        for k, iv in enumerate(self._intervals):
            if iv["blend"]:
                for s in (self.sources[k], self.sources[k + 1]):
                    a, b = s._span_s()
                    firsts.append(a)
                    lasts.append(b)
            else:
                firsts.append(max(iv["ta"][0], iv["tb"][0]))
                lasts.append(min(iv["ta"][-1], iv["tb"][-1]))
        f, l_ = max(firsts, default=-math.inf), min(lasts, default=math.inf)
        return (to_ns(f)[()] if math.isfinite(f) else nat, to_ns(l_)[()] if math.isfinite(l_) else nat)

    # ---------------------------------------------------------------------------------------------
    def _between(self, k: int, t: np.ndarray, w: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Level and method error (1σ) at float times t (n,) and weights w (n,) in (0, 1) inside gauge
        interval k: each gauge's at the same phase, weighted like the levels."""
        sa, sb = self.sources[k], self.sources[k + 1]
        iv = self._intervals[k]
        if iv["blend"]:
            (la, ea), (lb, eb) = sa._level_sigma_s(t), sb._level_sigma_s(t)
            return (1.0 - w) * la + w * lb, (1.0 - w) * ea + w * eb
        ta, dt = iv["ta"], iv["dt"]
        n_ev = ta.size
        # j + 1 = how many interpolated events T_c(w) = ta_c + w·dt_c are <= t. T_c lies in [lo_c, hi_c] for
        # every w, and lo, hi increase: the events with hi_c <= t surely are; the next ones are tested one
        # column at a time, only on the rows where lo_c <= t (few: t within the lag of an event).
        t_first, t_last = t.min(), t.max()
        c = np.searchsorted(iv["hi"], (t_first, t_last), side="right")
        if c[0] == c[1] < n_ev and iv["lo_next"][c[0]] > t_last:
            count = c[:1]  # no event between the first and last time (NaN fails): one count, broadcast
        else:
            count = np.searchsorted(iv["hi"], t, side="right")
            rows = np.flatnonzero(iv["lo_next"][count] <= t)  # lo_next[n_ev] = inf: no column left
            while rows.size:
                c = count[rows]
                rows = rows[ta[c] + w[rows] * dt[c] <= t[rows]]
                count[rows] += 1
                rows = rows[iv["lo_next"][count[rows]] <= t[rows]]
        j = count - 1
        np.clip(j, 0, n_ev - 2, out=j)
        t_lo = ta.take(j) + w * dt.take(j)
        t_hi = iv["ta1"].take(j) + w * iv["dt1"].take(j)
        tau = (t - t_lo) / (t_hi - t_lo)
        # inside [T_0, T_last] and the interval usable: count in 1 .. n_ev - 1, or t exactly at T_last
        good = iv["ok_by_count"].take(count)
        end = np.flatnonzero(count == n_ev)  # also NaN times
        if end.size:
            good[end] = iv["ok"][-1] & (t[end] == ta[-1] + w[end] * dt[-1])
        sn = iv["sine"]
        if sn is None:
            other = np.arange(t.size)
            level, sigma = np.empty(t.size), np.empty(t.size)
        else:  # (1 − w)·(m_A + a_A·sine) + w·(m_B + a_B·sine), errors alike; in place, the same arithmetic
            sine = halfwave_sine(tau, 0.0, 1.0)
            wa = 1.0 - w
            level, lb = sn["ampa"].take(j) * sine, sn["ampb"].take(j) * sine
            level += sn["ma"].take(j)
            lb += sn["mb"].take(j)
            level *= wa
            lb *= w
            level += lb
            phase = sin2_pi_tau(sine) if sn["peaka"] is not None or sn["peakb"] is not None else None
            sigma = sn["sigmaa"] if sn["peaka"] is None else phase_sigma_of(sn["peaka"].take(j), phase)
            sigma = sigma * wa  # sigma_m given: a scalar
            sigma += w * (sn["sigmab"] if sn["peakb"] is None else phase_sigma_of(sn["peakb"].take(j), phase))
            nxt = sn["next"].take(j)  # False: a sub-event (agger) at one gauge between the pairs
            other = np.flatnonzero(~np.broadcast_to(nxt, t.shape)) if not nxt.all() else j[:0]
        if other.size:
            jo, tau_o = np.broadcast_to(j, t.shape)[other], tau[other]
            t_a = ta[jo] + tau_o * iv["dta"][jo]
            t_b = iv["tb"][jo] + tau_o * iv["dtb"][jo]
            level[other], sigma[other] = self._at_phase(sa, sb, w[other], t_a, t_b, iv["ia"][jo], iv["ib"][jo])
        if not good.all():
            np.copyto(level, np.nan, where=~good)
            np.copyto(sigma, np.nan, where=~good)
        return level, sigma

    @staticmethod
    def _at_phase(sa, sb, w, t_a, t_b, near_a, near_b):
        """(1 − w)·H_A(t_A) + w·H_B(t_B) and the errors alike; the paired events at or before t_A, t_B
        (near_a, near_b) start each gauge's interval search."""
        (la, ea), (lb, eb) = sa._level_sigma_s(t_a, near_a), sb._level_sigma_s(t_b, near_b)
        return (1.0 - w) * la + w * lb, (1.0 - w) * ea + w * eb

    def level(self, chainage_m, time) -> TideResult:
        """Tide level (m above CD) at chainages (m) and UTC times; both broadcast, arrays keep the shape.

        ``time``: datetime64, ISO 8601 strings or datetimes. NaN chainage → NaN + BEYOND_GAUGES;
        NaT → NaN + OUTSIDE_TABLES. ``uncertainty_m`` follows the model in the module docstring.
        """
        try:
            s = np.asarray(chainage_m, dtype=float)
        except (TypeError, ValueError):
            raise TideError(f"RiverTide.level: chainage_m {chainage_m!r:.80} is not numbers; expected "
                            "chainages in metres (scalar, list or array)") from None
        t_ns = as_utc_ns(time, what="RiverTide.level time")
        shape = np.broadcast_shapes(s.shape, t_ns.shape)
        s = np.broadcast_to(s, shape).ravel()
        t_ns = np.broadcast_to(t_ns, shape).ravel()
        if self._needs_window:
            known = t_ns[~np.isnat(t_ns)]
            if known.size:
                self._ensure_window(to_seconds(np.array([known.min(), known.max()])))
        n = s.size
        out = (np.empty(n), np.empty(n, np.uint8), np.empty(n, np.intp), np.empty(n, np.intp), np.empty(n),
               np.empty(n))
        # in blocks: the temporaries stay in the cache and are reused, not page-faulted in afresh
        for a in range(0, n, _BLOCK):
            sl = slice(a, a + _BLOCK)
            self._level_block(s[sl], to_seconds(t_ns[sl]), [o[sl] for o in out])
        return TideResult(*(o.reshape(shape) for o in out))

    def _level_block(self, s: np.ndarray, t: np.ndarray, out: list[np.ndarray]) -> None:
        """level() on flat chainages and float-second times, into ``out`` (level, flags, gauge_a, gauge_b,
        w, uncertainty)."""
        level, flags, ga, gb, w, unc = out
        # every point's gauge interval k, weight w and distance to the nearest gauge at once, as if between
        # gauges; then the few points beyond the end gauges (or NaN) are set apart
        ch = self.chainages_m
        last = ch.size - 1
        n = s.size
        s_min, s_max = s.min(), s.max()
        k = int(np.searchsorted(ch, s_min, side="right")) - 1
        one = 0 <= k < last and ch[k] < s_min and s_max < ch[k + 1]  # all strictly inside interval k (NaN fails)
        if last == 0:  # a single gauge: "inside" means exactly at it
            k = np.zeros(n, np.intp)
            w[:] = 0.0
            dist_km = np.zeros(n)
        else:
            if not one:
                k = np.searchsorted(ch, s, side="right") - 1
                np.clip(k, 0, last - 1, out=k)
            c0, c1 = ch[k], ch[k + 1]
            d0 = s - c0
            np.divide(d0, c1 - c0, out=w)
            dist_km = np.minimum(d0, c1 - s, out=d0)
            dist_km /= 1000.0
        ga[:] = k
        gb[:] = k + 1 if last else k
        flags[:] = 0
        if one:
            level[:], sigma_method = self._between(k, t, w)
            dist_km *= self.sigma_per_km
            self._finish_block(s, level, flags, sigma_method, dist_km, unc, off=np.zeros(0, np.intp))
            return
        k_per_km = np.full(n, self.sigma_per_km)
        off = np.flatnonzero(~((s >= ch[0]) & (s <= ch[-1])))  # beyond the ends, or NaN
        off_fin = off[:0]
        if off.size:
            so = s[off]
            fin = np.isfinite(so)
            end = np.where(so < ch[0], 0, last)
            ga[off] = gb[off] = np.where(fin, end, -1)
            w[off] = np.where(fin, 0.0, np.nan)
            dist_km[off] = np.abs(so - ch[end]) / 1000.0  # NaN for a NaN chainage
            k_per_km[off] = self.sigma_beyond_per_km
            flags[off] = np.uint8(TideFlag.BEYOND_GAUGES)
            off_fin = off[fin]

        sigma_method = None
        # a gauge's own curve at it (w = 0 or 1) and held beyond the ends
        own = (w == 0.0) | (w == 1.0)
        if self.beyond == "refuse":
            own[off_fin] = False
        own = np.flatnonzero(own)
        g_own = np.where(w[own] == 0.0, ga[own], gb[own])
        level[:] = np.nan
        sigma_method = np.full(n, np.nan)
        for g in np.unique(g_own):
            idx = own[g_own == g]
            level[idx], sigma_method[idx] = self.sources[g]._level_sigma_s(t[idx])
        if last:  # between gauges: one pass per gauge interval
            k_mid = np.where((w > 0.0) & (w < 1.0), k, last)  # last: not between
            for kk in np.flatnonzero(np.bincount(k_mid, minlength=last + 1)[:last]):
                idx = np.flatnonzero(k_mid == kk)
                level[idx], sigma_method[idx] = self._between(int(kk), t[idx], w[idx])
        self._finish_block(s, level, flags, sigma_method, k_per_km * dist_km, unc, off=off)

    def _finish_block(self, s, level, flags, sigma_method, x, unc, *, off):
        """OUTSIDE_TABLES where a level was computed but is NaN; σ = hypot(σ_method, k·d), NaN with the level."""
        missing = np.isnan(level)
        not_computed = off[~np.isfinite(s[off])] if self.beyond == "hold" else off
        missing[not_computed] = False
        flags |= missing.view(np.uint8) * np.uint8(TideFlag.OUTSIDE_TABLES)
        np.sqrt(sigma_method * sigma_method + x * x, out=unc)  # hypot, without np.hypot's cost

    def at_gauge(self, name: str, time) -> np.ndarray:
        """One gauge's own curve (m) at UTC times; NaN outside its coverage. Shaped like ``time``."""
        if name not in self._index:
            raise TideError(f"RiverTide.at_gauge: no gauge {name!r}; gauges are {', '.join(self._index)}")
        return self.sources[self._index[name]].level(time)

    def source(self, name: str) -> GaugeSource:
        """The gauge source called ``name``."""
        if name not in self._index:
            raise TideError(f"RiverTide: no gauge {name!r}; gauges are {', '.join(self._index)}")
        return self.sources[self._index[name]]

    def describe(self) -> list[str]:
        """One line per gauge: chainage, method, span and error."""
        return [f"{c / 1000:9.3f} km  {s.describe()}" for s, c in zip(self.sources, self.chainages_m)]

    def __repr__(self) -> str:
        gs = ", ".join(f"{g.name}@{c / 1000:.3f}km" for g, c in zip(self.sources, self.chainages_m))
        a, b = self.span if self._window is not None else (np.datetime64("NaT"),) * 2
        sa = "unbounded" if np.isnat(a) else np.datetime_as_string(a, unit="s") + "Z"
        sb = "unbounded" if np.isnat(b) else np.datetime_as_string(b, unit="s") + "Z"
        return f"RiverTide([{gs}], beyond={self.beyond!r}, span={sa}..{sb})"
