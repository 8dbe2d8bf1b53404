"""Water level at one gauge, from whatever the user has: one interface, several kinds of source.

Every source is a :class:`GaugeSource`: ``level(time)`` (m above the gauge's datum, NaN where it has
nothing), ``uncertainty(time)`` (1 σ, m: the method's known error at the gauge), ``extremes()`` (the high
and low waters it implies: the tables themselves, or found in a series/prediction) and ``span``. The
kinds live in their own modules:

====================  ============================================  ===========================================
``method``            class                                         level between the extremes
====================  ============================================  ===========================================
``tables``            :class:`TableSource` (here)                   sine half-wave
``shape``             :class:`riverdepth.tide.shape.ShapeSource`    rise/fall shapes learned from a series
``series``            :class:`riverdepth.tide.series.SeriesSource`  the series, interpolated, gaps limited
``harmonic``          :class:`riverdepth.tide.harmonic.HarmonicSource`  UTide prediction
``secondary``         :class:`riverdepth.tide.secondary.SecondarySource`  reference gauge, offsets applied
``constant``          :class:`ConstantSource` (here)                one level at all times (lakes, weirs)
====================  ============================================  ===========================================

Extremes have a kind: ``HW``, ``LW``, or a double low water ``LW1``, ``AG`` (the agger: the small high
between the two), ``LW2``. ``HW`` and ``AG`` are highs, the others lows; highs and lows alternate. Two
highs (or lows) in a row more than 1.5 median spacings apart mean an extreme is missing from the table:
that interval has no level (NaN) and is reported; closer together they are an error.

Internally times are float seconds since 1970-01-01 UTC (0.2 µs resolution in this century).
"""

from __future__ import annotations

import json
import math
import warnings
from pathlib import Path
from typing import NamedTuple

import numpy as np

from ..errors import InputFileError, InputFormatError, RiverdepthWarning, TideError
from ..io.tides import Gauge
from ..utc import to_ns, to_seconds
from .halfwave import as_utc_ns, sine_halfwave

__all__ = ["GaugeSource", "TableSource", "ConstantSource", "Events", "find_extremes",
           "HIGH_KINDS", "LOW_KINDS", "DEFAULT_SIGMA_M"]

HIGH_KINDS = ("HW", "AG")
LOW_KINDS = ("LW", "LW1", "LW2")

#: Default method errors at a gauge (1 σ, m) where nothing better is known; see each class for the rule.
#: tables: the sine half-wave's error peaks mid-way between the extremes at a fraction of the half-cycle's
#: range: at least ``tables_peak_fraction``, more on the longer half-cycle of an asymmetric tide
#: (``tables_asymmetry_factor`` × its duration asymmetry; :meth:`TableSource.phase_sigma`), with the
#: tabulated extremes' own error (``tables_extreme_m``: heights to the cm); series: a good
#: tide gauge, secondary: added (in quadrature) to the reference's, constant: a regulated level.
DEFAULT_SIGMA_M = {"tables_peak_fraction": 0.021, "tables_asymmetry_factor": 0.67, "tables_extreme_m": 0.005,
                   "series": 0.02, "secondary_extra": 0.10, "constant": 0.05}



def read_json_document(path, fmt: str, what: str, writer: str, *, expected: str | None = None) -> dict:
    """A JSON file written by riverdepth whose ``format`` field is ``fmt``; clear errors otherwise."""
    path = Path(path)
    try:
        d = json.loads(path.read_text(encoding="utf-8"))
    except OSError as exc:
        raise InputFileError(f"{path}: cannot open {what} ({exc.strerror})") from None
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise InputFormatError(f"{path}: not JSON ({exc})") from None
    if not isinstance(d, dict) or d.get("format") != fmt:
        raise InputFormatError(f"{path}: not {expected or fmt} (written by {writer})")
    return d


class Events(NamedTuple):
    """A gauge's extremes: times ``t`` (float s), heights ``h`` (m), ``kinds``, ``gap`` (len−1: interval unusable)."""

    t: np.ndarray
    h: np.ndarray
    kinds: np.ndarray
    gap: np.ndarray

    @classmethod
    def empty(cls) -> "Events":
        return cls(np.zeros(0), np.zeros(0), np.zeros(0, "<U3"), np.zeros(0, bool))

    def window(self, t0: float, t1: float) -> "Events":
        """The events from the last one at or before ``t0`` to the first one at or after ``t1``."""
        if self.t.size == 0:
            return self
        a = max(int(np.searchsorted(self.t, t0, side="right")) - 1, 0)
        b = min(int(np.searchsorted(self.t, t1, side="left")) + 1, self.t.size)
        return Events(self.t[a:b], self.h[a:b], self.kinds[a:b], self.gap[a:max(b - 1, a)])


def is_high(kinds) -> np.ndarray:
    return np.isin(np.asarray(kinds), HIGH_KINDS)


class GaugeSource:
    """Water level at one gauge. Subclasses implement ``_level_s`` and ``_events_s`` (float seconds).

    Attributes kept for the pipeline and products: ``name``, ``latitude_deg``, ``longitude_deg``,
    ``datum``, ``chainage_m`` (NaN until placed), ``source`` (where it came from), ``extra`` (a dict),
    ``sigma_m`` (the method's error at the gauge, 1 σ, m) and ``method``.
    """

    method = ""

    def __init__(self, name: str, *, latitude_deg: float = math.nan, longitude_deg: float = math.nan,
                 datum: str = "", chainage_m: float = math.nan, source: str = "", sigma_m: float | None = None,
                 extra: dict | None = None):
        self.name = str(name)
        self.latitude_deg = float(latitude_deg)
        self.longitude_deg = float(longitude_deg)
        self.datum = str(datum)
        self.chainage_m = float(chainage_m)
        self.source = str(source)
        self.extra = dict(extra or {})
        if sigma_m is not None and not (math.isfinite(sigma_m) and sigma_m >= 0):
            raise TideError(f"gauge {self.name!r}: sigma_m = {sigma_m!r}; expected a finite number >= 0 (m)")
        self._sigma_override = None if sigma_m is None else float(sigma_m)

    # -- to implement -----------------------------------------------------------------------------
    def _level_s(self, t: np.ndarray) -> np.ndarray:  # pragma: no cover - abstract
        raise NotImplementedError

    def _events_s(self, t0: float, t1: float) -> Events:  # pragma: no cover - abstract
        """Extremes covering [t0, t1] as far as the source reaches (t0/t1 may be ±inf for bounded sources)."""
        raise NotImplementedError

    def _span_s(self) -> tuple[float, float]:
        """First and last time with a level (float s); ±inf when unbounded."""
        return -math.inf, math.inf

    def _natural_span_s(self) -> tuple[float, float]:
        """A finite window for :attr:`times` etc. (the span, or the data a model was built from)."""
        return self._span_s()

    def _default_sigma(self) -> float:
        return 0.0

    # -- public -----------------------------------------------------------------------------------
    @property
    def sigma_m(self) -> float:
        """The method's error at the gauge (1 σ, m): the ``sigma_m`` given, else the method's own estimate."""
        return self._sigma_override if self._sigma_override is not None else float(self._default_sigma())

    @property
    def bounded(self) -> bool:
        """True if the source covers a finite span (tables, series); False for predictions and constants."""
        a, b = self._span_s()
        return math.isfinite(a) and math.isfinite(b)

    @property
    def span(self) -> tuple[np.datetime64, np.datetime64]:
        """First and last time with a level (UTC); NaT for an unbounded end."""
        a, b = self._span_s()
        return tuple(to_ns(x)[()] if math.isfinite(x) else np.datetime64("NaT", "ns") for x in (a, b))

    def level(self, time) -> np.ndarray:
        """Level (m above the datum) at UTC ``time`` (datetime64, ISO strings, datetimes); shaped like it."""
        t_ns = as_utc_ns(time, what=f"gauge {self.name!r} time")
        t = to_seconds(t_ns)
        return self._level_s(t.ravel()).reshape(t.shape)

    def uncertainty(self, time) -> np.ndarray:
        """The method's error (1 σ, m) at UTC ``time`` where there is a level, else NaN: :attr:`sigma_m`,
        or a method's own error at that time (tide tables: :meth:`TableSource.phase_sigma`)."""
        t = to_seconds(as_utc_ns(time, what=f"gauge {self.name!r} time"))
        return self._sigma_s(t.ravel()).reshape(t.shape)

    def _sigma_s(self, t: np.ndarray) -> np.ndarray:
        """The method's error (1 σ, m) at float times ``t``; NaN where there is no level."""
        return self._level_sigma_s(t)[1]

    def _level_sigma_s(self, t: np.ndarray, near: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
        """Level and method error at float times ``t`` in one pass (the error needs the level's NaNs).

        ``near``: for tables, an index of :meth:`_events_s` at or before each t (a hint, see interval_index).
        """
        level = self._level_s(t)
        return level, np.where(np.isfinite(level), self.sigma_m, np.nan)

    def extremes(self, start=None, end=None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """High and low waters ``(times datetime64[ns], heights m, kinds)`` between ``start`` and ``end``.

        Without them: over the source's span (for a prediction: the period its model was built from).
        """
        a, b = self._natural_span_s()
        t0 = a if start is None else float(to_seconds(as_utc_ns(start, what="start")))
        t1 = b if end is None else float(to_seconds(as_utc_ns(end, what="end")))
        if not (math.isfinite(t0) and math.isfinite(t1)):
            raise TideError(f"gauge {self.name!r} ({self.method}) is unbounded in time; give start and end")
        ev = self._events_s(t0, t1)
        sel = (ev.t >= t0) & (ev.t <= t1)
        return to_ns(ev.t[sel]), ev.h[sel], ev.kinds[sel]

    # the pipeline reads a gauge's extremes as .times/.heights/.kinds (like io.tides.Gauge)
    @property
    def times(self) -> np.ndarray:
        return self.extremes()[0]

    @property
    def heights(self) -> np.ndarray:
        return self.extremes()[1]

    @property
    def kinds(self) -> np.ndarray:
        return self.extremes()[2]

    def describe(self) -> str:
        """One line: name, method, span, error."""
        a, b = self.span
        span = "unbounded" if np.isnat(a) else f"{np.datetime_as_string(a, unit='m')}Z..{np.datetime_as_string(b, unit='m')}Z"
        return f"{self.name} ({self.method}, {span}, ±{self.sigma_m:.2f} m)"

    def __repr__(self) -> str:
        return f"{type(self).__name__}({self.describe()})"


# ================================================================================================ tables

def _where(name: str, source: str) -> str:
    return f"gauge {name!r}" + (f" ({source})" if source else "")


def validate_extremes(name: str, source: str, t_ns, h, kinds, *, warn: bool = True) -> Events:
    """Check a table of extremes and return it as :class:`Events` (with missing-extreme gaps marked).

    Raises TideError for unsorted or non-finite entries, unknown kinds, two highs/lows in a row closer than
    1.5 median spacings, a broken double low water (LW1, AG, LW2 must follow each other), or a high not
    above its neighbouring lows.
    """
    where = _where(name, source)
    t_ns = np.asarray(t_ns, dtype="datetime64[ns]")
    h = np.asarray(h, dtype=float)
    k = np.char.upper(np.asarray(kinds, dtype=str))
    if not (t_ns.ndim == 1 and t_ns.shape == h.shape == k.shape):
        raise TideError(f"{where}: times, heights and kinds must be 1-D of equal length; "
                        f"got {t_ns.shape}, {h.shape}, {k.shape}")
    if t_ns.size < 2:
        raise TideError(f"{where}: {t_ns.size} high/low waters; need at least 2")
    if np.isnat(t_ns).any() or not np.isfinite(h).all():
        i = int(np.flatnonzero(np.isnat(t_ns) | ~np.isfinite(h))[0])
        raise TideError(f"{where}: extreme {i} has time {t_ns[i]} and height {h[i]}; both must be given")
    bad_kind = ~np.isin(k, HIGH_KINDS + LOW_KINDS)
    if bad_kind.any():
        i = int(np.flatnonzero(bad_kind)[0])
        raise TideError(f"{where}: extreme {i} at {t_ns[i]}Z has kind {str(k[i])!r}; expected HW or LW "
                        "(or LW1, AG, LW2 for a double low water)")
    d = np.flatnonzero(~(np.diff(t_ns) > np.timedelta64(0, "ns")))
    if d.size:
        i = int(d[0])
        raise TideError(f"{where}: extremes not in strictly increasing time: {t_ns[i]}Z is followed by {t_ns[i + 1]}Z")
    t = to_seconds(t_ns)
    high = is_high(k)
    dt = np.diff(t)
    same = np.flatnonzero(high[1:] == high[:-1])
    gap = np.zeros(t.size - 1, bool)
    if same.size:
        alternating = np.setdiff1d(np.arange(dt.size), same)
        typical = float(np.median(dt[alternating])) if alternating.size else float(np.median(dt))
        for i in same:
            if dt[i] > 1.5 * typical:
                gap[i] = True
            else:
                raise TideError(f"{where}: two {k[i]} in a row at {t_ns[i]}Z and {t_ns[i + 1]}Z "
                                f"({dt[i] / 3600:.1f} h apart); high and low waters must alternate "
                                "(a double low water is LW1, AG, LW2)")
    for i in range(k.size):
        prev_k = k[i - 1] if i > 0 and not gap[i - 1] else None
        next_k = k[i + 1] if i + 1 < k.size and not gap[i] else None
        ok = True
        if k[i] == "AG":
            ok = prev_k in (None, "LW1") and next_k in (None, "LW2")
        elif k[i] == "LW1":
            ok = next_k in (None, "AG")
        elif k[i] == "LW2":
            ok = prev_k in (None, "AG")
        if not ok:
            raise TideError(f"{where}: {k[i]} at {t_ns[i]}Z is between {prev_k} and {next_k}; a double low water "
                            "is written LW1, AG, LW2 in that order")
    valid = np.flatnonzero(~gap)
    hw_minus_lw = np.where(high[:-1], h[:-1] - h[1:], h[1:] - h[:-1])[valid]
    inv = valid[~(hw_minus_lw > 0)]
    if inv.size:
        i = int(inv[0])
        raise TideError(f"{where}: {k[i]} {h[i]:.3f} m at {t_ns[i]}Z then {k[i + 1]} {h[i + 1]:.3f} m at "
                        f"{t_ns[i + 1]}Z; every HW must be higher than its neighbouring LW")
    if warn and gap.any():
        text = ", ".join(f"{k[i]} {t_ns[i]}Z and {k[i + 1]} {t_ns[i + 1]}Z" for i in np.flatnonzero(gap)[:5])
        warnings.warn(f"{where}: {int(gap.sum())} extreme(s) missing from the table ({text}); "
                      "the level between them is NaN (flagged OUTSIDE_TABLES)", RiverdepthWarning, stacklevel=4)
    return Events(t, h, k.astype("<U3"), gap)


def at_finite_times(t, level_of) -> np.ndarray:
    """``level_of(times)`` at the finite float-second times of ``t``, NaN at the others (a NaT query)."""
    t = np.asarray(t, float)
    out = np.full(t.shape, np.nan)
    ok = np.isfinite(t)
    if ok.any():
        out[ok] = level_of(t[ok])
    return out


def interval_index(t: np.ndarray, tx: np.ndarray, near: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Index i of the interval [tx[i], tx[i+1]] holding each t (clipped) and whether t is inside [tx0, txN].

    ``near``: a known index at or before each t's interval (tx[near] <= t), e.g. the event that starts a
    paired interval; i is then found by stepping forward (0 or 1 step, a few at a double low water)
    instead of searching the whole table.
    """
    n = tx.size - 2
    if near is None:
        i = np.clip(np.searchsorted(tx, t, side="right") - 1, 0, n)
    else:
        i = np.minimum(near, n)
        rows = np.flatnonzero((i < n) & (tx[i + 1] <= t))
        while rows.size:
            i[rows] += 1
            rows = rows[i[rows] < n]
            rows = rows[tx[i[rows] + 1] <= t[rows]]
    inside = (t >= tx[0]) & (t <= tx[-1])
    return i, inside


def phase_sigma_of(peak, sin2_pi_tau):
    """The tables' error: peak × sin(π·τ) ⊕ the extremes' own error (see :meth:`TableSource.phase_sigma`)."""
    return np.sqrt(peak * peak * sin2_pi_tau + DEFAULT_SIGMA_M["tables_extreme_m"] ** 2)  # hypot, cheaper


class TableSource(GaugeSource):
    """High/low-water tables with the sine half-wave between successive extremes (:mod:`riverdepth.tide.halfwave`).

    Build from a :class:`riverdepth.io.tides.Gauge` with :meth:`from_gauge`. Without ``sigma_m`` the error
    depends on the time (:meth:`phase_sigma`): 0 at the extremes, largest mid-way, larger on the long
    half-cycle of an asymmetric tide; ``sigma_m`` is then its RMS over the table.
    """

    method = "tables"

    def __init__(self, name: str, times, heights, kinds, **kw):
        super().__init__(name, **kw)
        self.events = validate_extremes(self.name, self.source, times, heights, kinds)
        self._peak: np.ndarray | None = None

    @classmethod
    def from_gauge(cls, g: Gauge, *, sigma_m: float | None = None) -> "TableSource":
        sigma = sigma_m if sigma_m is not None else g.extra.get("sigma_m")
        sigma = None if sigma is None or not math.isfinite(sigma) else float(sigma)
        return cls(g.name, g.times, g.heights, g.kinds, latitude_deg=g.latitude_deg, longitude_deg=g.longitude_deg,
                   datum=g.datum, chainage_m=g.chainage_m, source=g.source, sigma_m=sigma, extra=g.extra)

    def _span_s(self):
        return float(self.events.t[0]), float(self.events.t[-1])

    def _events_s(self, t0, t1):
        return self.events

    def median_range_m(self) -> float:
        ev = self.events
        return float(np.median(np.abs(np.diff(ev.h))[~ev.gap])) if (~ev.gap).any() else 0.0

    def _peak_sigma(self) -> np.ndarray:
        """Per interval of the table: the sine's error mid-way between its extremes (1 σ, m).

        On the simulated river (M2 … MS4, overtides growing upstream) the sine's error against the true
        curve is small on the short half-cycle (the rise: 0.02 × its range mid-way) and large on the long
        one (the fall: 0.03–0.12 × range at its four gauges, about 0.5 × the duration asymmetry
        A = (T − T') / (T + T') of its duration T against the neighbouring half-cycles' T'), and varies
        about twofold from one half-cycle to the next. Peak = range × max(0.021, 0.67·A): the fall's factor
        some 30 % above its mean, set so that the tide at the boat — with the interpolation along the river, whose
        per-km term underestimates it there — is calibrated on the simulated survey days (95–97 % of the
        soundings within their 95 % TVU; docs/architecture.md §4.6).
        """
        if self._peak is not None:
            return self._peak
        ev = self.events
        dt = np.diff(ev.t)
        ok = ~ev.gap
        near = np.where(ok, dt, np.nan)
        nb = np.nanmean(np.vstack([np.r_[np.nan, near[:-1]], np.r_[near[1:], np.nan]]), axis=0) \
            if dt.size > 1 else np.full(dt.size, np.nan)
        asym = np.where(np.isfinite(nb), (dt - nb) / (dt + nb), 0.0)
        frac = np.maximum(DEFAULT_SIGMA_M["tables_peak_fraction"], DEFAULT_SIGMA_M["tables_asymmetry_factor"] * asym)
        self._peak = np.abs(np.diff(ev.h)) * frac
        return self._peak

    def phase_sigma(self, t: np.ndarray) -> np.ndarray:
        """The sine half-wave's error (1 σ, m) at float times ``t``: peak × sin(π·τ), τ the phase between
        the extremes around t (:meth:`_peak_sigma`), ⊕ the extremes' own error; NaN where there is no level."""
        ev = self.events
        i, inside = interval_index(t, ev.t)
        sigma = self._phase_sigma_at(i, sine_halfwave(t, ev.t[i], ev.h[i], ev.t[i + 1], ev.h[i + 1], phase=True)[1])
        return np.where(inside & ~ev.gap[i], sigma, np.nan)

    def _phase_sigma_at(self, i, sin2_pi_tau):
        return phase_sigma_of(self._peak_sigma()[i], sin2_pi_tau)

    def _default_sigma(self):
        """RMS over the table of :meth:`phase_sigma` (mean of sin² over a half-cycle is ½, time-weighted)."""
        ev = self.events
        dt = np.where(ev.gap, 0.0, np.diff(ev.t))
        if ev.t.size < 2 or dt.sum() <= 0:
            return 0.0
        mean_sq = np.sum(dt * self._peak_sigma() ** 2 / 2.0) / dt.sum()
        return float(np.sqrt(mean_sq + DEFAULT_SIGMA_M["tables_extreme_m"] ** 2))

    def _curve(self, t: np.ndarray, i: np.ndarray) -> np.ndarray:
        """Level at t inside interval i of the table (the sine half-wave; subclasses change the shape)."""
        ev = self.events
        return sine_halfwave(t, ev.t[i], ev.h[i], ev.t[i + 1], ev.h[i + 1])

    def _level_s(self, t):
        ev = self.events
        i, inside = interval_index(t, ev.t)
        out = self._curve(t, i)
        return np.where(inside & ~ev.gap[i], out, np.nan)

    def _level_sigma_s(self, t, near=None):
        # one interval search for both, and for the tables' phase error one sine (sin(πτ) from the level's)
        ev = self.events
        i, inside = interval_index(t, ev.t, near)
        if self._sigma_override is None and self.method == "tables":
            level, sin2 = sine_halfwave(t, ev.t[i], ev.h[i], ev.t[i + 1], ev.h[i + 1], phase=True)
            sigma = self._phase_sigma_at(i, sin2)
        else:
            level, sigma = self._curve(t, i), np.full(t.shape, self.sigma_m)
        np.copyto(level, np.nan, where=~(inside & ~ev.gap[i]))
        np.copyto(sigma, np.nan, where=np.isnan(level))
        return level, sigma


class ConstantSource(GaugeSource):
    """One level at all times: a lake, an impounded reach above a weir. Default error 0.05 m."""

    method = "constant"

    def __init__(self, name: str, level_m: float, **kw):
        super().__init__(name, **kw)
        if not math.isfinite(level_m):
            raise TideError(f"gauge {self.name!r}: constant level {level_m!r} is not a finite number (m)")
        self.level_m = float(level_m)

    def _level_s(self, t):
        return np.where(np.isfinite(t), self.level_m, np.nan)

    def _events_s(self, t0, t1):
        return Events.empty()

    def _natural_span_s(self):
        return 0.0, 0.0

    def _default_sigma(self):
        return DEFAULT_SIGMA_M["constant"]

    def describe(self) -> str:
        return f"{self.name} (constant {self.level_m:.3f} m, ±{self.sigma_m:.2f} m)"


# ================================================================================================ extremes in a curve

def _parabola_vertex(t0, h0, t1, h1, t2, h2):
    """Vertex (t, h) of the parabola through three points (vectorised); falls back to the middle point."""
    d0, d2 = t0 - t1, t2 - t1
    a_num = (h0 - h1) * d2 - (h2 - h1) * d0
    denom = d0 * d2 * (d0 - d2)
    with np.errstate(divide="ignore", invalid="ignore"):
        a = a_num / denom
        b = ((h0 - h1) * d2 * d2 - (h2 - h1) * d0 * d0) / (d0 * d2 * (d2 - d0))
        x = -b / (2 * a)
    ok = np.isfinite(x) & (a != 0) & (x >= d0) & (x <= d2)
    x = np.where(ok, x, 0.0)
    return t1 + x, np.where(ok, h1 + b * x + a * x * x, h1)


def _zigzag(h: np.ndarray, threshold: float) -> tuple[list[int], list[bool]]:
    """Indices of alternating maxima/minima that stand out by more than ``threshold`` (one pass, O(n))."""
    idx: list[int] = []
    hi: list[bool] = []
    i_max = i_min = 0
    direction = 0  # +1 looking for a max, -1 for a min, 0 not yet known
    for i in range(1, h.size):
        v = h[i]
        if direction >= 0 and v > h[i_max]:
            i_max = i
        if direction <= 0 and v < h[i_min]:
            i_min = i
        if direction >= 0 and v < h[i_max] - threshold:
            if direction == 1 or i_max > i_min:
                idx.append(i_max)
                hi.append(True)
            direction, i_min = -1, i
        elif direction <= 0 and v > h[i_min] + threshold:
            if direction == -1 or i_min > i_max:
                idx.append(i_min)
                hi.append(False)
            direction, i_max = 1, i
    return idx, hi


def find_extremes(t: np.ndarray, h: np.ndarray, *, max_gap_s: float, min_range_m: float = 0.05,
                  double_low_water: bool = False, agger_fraction: float = 0.2) -> Events:
    """High and low waters of a sampled curve (float seconds, metres; NaN = missing).

    Each run of finite samples without a gap longer than ``max_gap_s`` is followed in one pass: a maximum
    (minimum) counts once the curve has fallen (risen) more than ``min_range_m`` from it, so wiggles and
    noise smaller than that are ignored and highs and lows alternate. A flat top of rounded data counts at
    its middle; the time and height are refined by the parabola through it and its neighbours. Extremes
    at the very ends of a run (no neighbour) are not used. With ``double_low_water``, a high rising less
    than ``agger_fraction`` × the large ranges (90th percentile) above either neighbouring low becomes an agger
    (``LW1, AG, LW2``). Extremes of different runs are separated by a gap.
    """
    t = np.asarray(t, float)
    h = np.asarray(h, float)
    ok = np.isfinite(t) & np.isfinite(h)
    t, h = t[ok], h[ok]
    if t.size < 3:
        return Events.empty()
    breaks = np.flatnonzero(np.diff(t) > max_gap_s) + 1
    out_t, out_h, out_hi, out_run = [], [], [], []
    for r, (a, b) in enumerate(zip(np.r_[0, breaks], np.r_[breaks, t.size])):
        if b - a < 3:
            continue
        tt, hh = t[a:b], h[a:b]
        idx, hi = _zigzag(hh, float(min_range_m))
        if not idx:
            continue
        idx = np.asarray(idx)
        hi = np.asarray(hi)
        # the flat top around each extreme: equal values either side
        lo_i, up_i = idx.copy(), idx.copy()
        for j in range(idx.size):
            while lo_i[j] > 0 and hh[lo_i[j] - 1] == hh[idx[j]]:
                lo_i[j] -= 1
            while up_i[j] < hh.size - 1 and hh[up_i[j] + 1] == hh[idx[j]]:
                up_i[j] += 1
        inner = (lo_i > 0) & (up_i < hh.size - 1)
        idx, hi, lo_i, up_i = idx[inner], hi[inner], lo_i[inner], up_i[inner]
        if idx.size == 0:
            continue
        mid_t = 0.5 * (tt[lo_i] + tt[up_i])
        ft, fh = _parabola_vertex(tt[lo_i - 1], hh[lo_i - 1], mid_t, hh[idx], tt[up_i + 1], hh[up_i + 1])
        out_t.append(ft)
        out_h.append(fh)
        out_hi.append(hi)
        out_run.append(np.full(idx.size, r))
    if not out_t:
        return Events.empty()
    ct, ch, chi, crun = (np.concatenate(x) for x in (out_t, out_h, out_hi, out_run))
    kinds = np.where(chi, "HW", "LW").astype("<U3")
    gap = np.diff(crun) != 0
    if double_low_water and ct.size >= 3:
        rng = np.abs(np.diff(ch))[~gap]
        big = float(np.percentile(rng, 90)) if rng.size else 0.0
        for i in range(1, ct.size - 1):
            if kinds[i] == "HW" and not gap[i - 1] and not gap[i]:
                prom = min(ch[i] - ch[i - 1], ch[i] - ch[i + 1])
                if prom < agger_fraction * big and kinds[i - 1] == "LW" and kinds[i + 1] == "LW":
                    kinds[i - 1], kinds[i], kinds[i + 1] = "LW1", "AG", "LW2"
    return Events(ct, ch, kinds, gap)
