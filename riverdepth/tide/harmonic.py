"""Harmonic constants: UTide analysis of a gauge series, and prediction from the constants.

:meth:`HarmonicSource.from_series` runs ``utide.solve`` (ordinary least squares, nodal corrections,
no trend, constituents chosen by UTide's Rayleigh criterion for the record length) on a series; the
level at any time is ``utide.reconstruct`` — evaluated once on a 10-minute grid per day (cached) and
interpolated with 4-point Lagrange cubics, which stays within 0.1 mm of the direct sum (3e-5 m for
Vlissingen's 29 constituents, overtides up to M8) and keeps ``level()`` fast. With ``infer=True``, constituents a short record cannot
separate from a larger neighbour (K2 from S2, P1 from K1, ν2 from N2, L2 from M2) are inferred with
their equilibrium amplitude ratios and zero phase offset, as UTide's ``infer`` option allows.

Constants are saved to and read from JSON (:meth:`save`, :meth:`load`): the UTide solution itself.

Default error (``sigma_m``): the RMS residual of the fit on its own series; for a record shorter than a
year, at least 0.2 × the standard deviation of the series — a one-month analysis of Vlissingen 2019
misses the rest of the year by 0.25 m RMS, 0.21 × its standard deviation.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np

from ..errors import TideError
from ..io.atomic import atomic_write_text
from ..utc import to_ns, to_seconds
from .sources import Events, GaugeSource, at_finite_times, find_extremes, read_json_document

__all__ = ["HarmonicSource", "EQUILIBRIUM_INFERENCE"]

_DAY = 86400.0
_STEP = 600.0
_PER_DAY = int(_DAY / _STEP)
_PAD = 2

#: inferred constituent → (reference, equilibrium amplitude ratio)
EQUILIBRIUM_INFERENCE = {"K2": ("S2", 0.2717), "P1": ("K1", 0.3309), "NU2": ("N2", 0.1942), "L2": ("M2", 0.0283)}


def _utide():
    try:
        import utide  # heavy (slow to import): loaded only when a harmonic gauge is analysed or predicted
    except ImportError:  # pragma: no cover - utide is a dependency
        raise TideError("harmonic analysis needs the 'utide' package (pip install utide)") from None
    return utide


def _solve(t_ns, h, lat, constit, infer):
    utide = _utide()
    from utide.utilities import Bunch  # utide: heavy, imported on use (see _utide)

    kw = dict(lat=lat, method="ols", conf_int="linear", trend=False, nodal=True, verbose=False)
    coef = utide.solve(t_ns, h, constit=constit, **kw)
    if infer:
        names = set(str(n) for n in coef["name"])
        todo = [(k, r, a) for k, (r, a) in EQUILIBRIUM_INFERENCE.items() if k not in names and r in names]
        if todo:
            inf = Bunch(inferred_names=[k for k, _, _ in todo], reference_names=[r for _, r, _ in todo],
                        amp_ratios=[a for _, _, a in todo], phase_offsets=[0.0] * len(todo))
            coef = utide.solve(t_ns, h, constit=constit, infer=inf, **kw)
    return coef


def _to_jsonable(x):
    if isinstance(x, dict):
        return {str(k): _to_jsonable(v) for k, v in x.items()}
    if isinstance(x, np.ndarray):
        return {"__ndarray__": x.tolist(), "dtype": str(x.dtype)}
    if isinstance(x, (np.floating, np.integer, np.bool_)):
        return x.item()
    if isinstance(x, (list, tuple)):
        return [_to_jsonable(v) for v in x]
    if isinstance(x, float) and not math.isfinite(x):
        return {"__float__": str(x)}
    return x


def _from_jsonable(x):
    from utide.utilities import Bunch  # utide: heavy, imported on use (see _utide)

    if isinstance(x, dict):
        if "__ndarray__" in x:
            return np.array(x["__ndarray__"], dtype=x["dtype"])
        if "__float__" in x:
            return float(x["__float__"])
        return Bunch({k: _from_jsonable(v) for k, v in x.items()})
    if isinstance(x, list):
        return [_from_jsonable(v) for v in x]
    return x


class HarmonicSource(GaugeSource):
    """Water level predicted from harmonic constants (a UTide ``coef``)."""

    method = "harmonic"

    def __init__(self, name: str, coef, *, analysed: tuple | None = None, fit_rms_m: float = math.nan,
                 series_std_m: float = math.nan, **kw):
        super().__init__(name, **kw)
        self.coef = coef
        self.analysed = analysed  # (start, end) datetime64[ns] of the analysed series
        self.fit_rms_m = float(fit_rms_m)
        self.series_std_m = float(series_std_m)
        self._days: dict[int, np.ndarray] = {}
        self._events: Events | None = None
        self._events_window = (math.inf, -math.inf)

    @classmethod
    def from_series(cls, name: str, times, levels_m, *, latitude_deg: float, constit="auto", infer: bool = False,
                    **kw) -> "HarmonicSource":
        """Analyse a series (UTC ``datetime64``, m; NaN samples ignored) at a gauge at ``latitude_deg``."""
        t = np.asarray(times, "datetime64[ns]")
        h = np.asarray(levels_m, float)
        ok = ~np.isnat(t) & np.isfinite(h)
        where = f"gauge {name!r}" + (f" ({kw['source']})" if kw.get("source") else "")
        if not (latitude_deg is not None and math.isfinite(latitude_deg) and -90 <= latitude_deg <= 90):
            raise TideError(f"{where}: harmonic analysis needs the gauge's latitude (for the nodal corrections); "
                            f"got {latitude_deg!r} — give latitude_deg in gauges.csv")
        if ok.sum() < 48:
            raise TideError(f"{where}: {int(ok.sum())} valid samples; harmonic analysis needs at least a day of data")
        t, h = t[ok], h[ok]
        span_days = float((t[-1] - t[0]) / np.timedelta64(1, "D"))
        if span_days < 1.0:
            raise TideError(f"{where}: the series spans {span_days * 24:.1f} h; harmonic analysis needs at least a day "
                            "(a month or more for a useful prediction)")
        coef = _solve(t, h, float(latitude_deg), constit, infer)
        fit = _utide().reconstruct(t, coef, verbose=False, min_SNR=0)
        rms = float(np.sqrt(np.mean((np.asarray(fit["h"]) - h) ** 2)))
        src = cls(name, coef, analysed=(t[0], t[-1]), fit_rms_m=rms, series_std_m=float(np.std(h)),
                  latitude_deg=latitude_deg, **kw)
        src.extra.setdefault("analysed_days", round(span_days, 2))
        src.extra.setdefault("constituents", [str(c) for c in coef["name"]])
        return src

    # ------------------------------------------------------------------ persistence
    def save(self, path) -> None:
        """Write the constants (the UTide solution) and their provenance as JSON."""
        d = {"format": "riverdepth harmonic constants", "version": 1, "name": self.name,
             "latitude_deg": self.latitude_deg, "datum": self.datum, "fit_rms_m": self.fit_rms_m,
             "series_std_m": self.series_std_m,
             "analysed": None if self.analysed is None else [str(x) for x in self.analysed],
             "coef": _to_jsonable(dict(self.coef))}
        atomic_write_text(path, json.dumps(d) + "\n")

    @classmethod
    def load(cls, path, **kw) -> "HarmonicSource":
        path = Path(path)
        d = read_json_document(path, "riverdepth harmonic constants", "harmonic constants", "HarmonicSource.save")
        _utide()
        analysed = None if d.get("analysed") is None else tuple(np.datetime64(x, "ns") for x in d["analysed"])
        kw.setdefault("latitude_deg", d.get("latitude_deg", math.nan))
        kw.setdefault("datum", d.get("datum", ""))
        kw.setdefault("source", str(path))
        return cls(kw.pop("name", d.get("name", path.stem)), _from_jsonable(d["coef"]), analysed=analysed,
                   fit_rms_m=d.get("fit_rms_m", math.nan), series_std_m=d.get("series_std_m", math.nan), **kw)

    # ------------------------------------------------------------------ prediction
    def _default_sigma(self):
        s = self.fit_rms_m if math.isfinite(self.fit_rms_m) else 0.0
        if self.analysed is not None and math.isfinite(self.series_std_m):
            days = float((self.analysed[1] - self.analysed[0]) / np.timedelta64(1, "D"))
            if days < 365.0:
                s = max(s, 0.2 * self.series_std_m)
        return s

    def _natural_span_s(self):
        if self.analysed is None:
            return -math.inf, math.inf
        return float(to_seconds(self.analysed[0])), float(to_seconds(self.analysed[1]))

    def _grid_days(self, days: np.ndarray) -> None:
        """Predict the missing days on the 10-min grid (with _PAD points either side) in one UTide call."""
        missing = [int(d) for d in days if int(d) not in self._days]
        if not missing:
            return
        off = np.arange(-_PAD, _PER_DAY + _PAD) * _STEP
        t = (np.asarray(missing, float)[:, None] * _DAY + off[None, :]).ravel()
        h = np.asarray(_utide().reconstruct(to_ns(t), self.coef, verbose=False, min_SNR=0)["h"], float)
        for k, d in enumerate(missing):
            self._days[d] = h[k * off.size:(k + 1) * off.size]

    def _level_s(self, t):
        return at_finite_times(t, self._level_finite)

    def _level_finite(self, tt):
        """Level at finite times: cubic (4-point Lagrange) interpolation of the day grids."""
        day = np.floor(tt / _DAY).astype(np.int64)
        uniq, inv = np.unique(day, return_inverse=True)
        self._grid_days(uniq)
        grid = np.stack([self._days[int(d)] for d in uniq])
        u = (tt - day * _DAY) / _STEP
        i0 = np.minimum(np.floor(u).astype(np.int64), _PER_DAY - 1)
        f = u - i0
        c = i0 + _PAD  # column of grid point i0
        w = (-f * (f - 1) * (f - 2) / 6, (f + 1) * (f - 1) * (f - 2) / 2, -(f + 1) * f * (f - 2) / 2,
             (f + 1) * f * (f - 1) / 6)
        return sum(wk * grid[inv, c + k - 1] for k, wk in enumerate(w))

    def _events_s(self, t0, t1):
        a, b = self._events_window
        if not (a <= t0 and t1 <= b):
            lo = math.floor(t0 / _DAY) - 1
            hi = math.floor(t1 / _DAY) + 1
            if hi - lo > 3 * 366:
                raise TideError(f"gauge {self.name!r} (harmonic): extremes asked for {hi - lo} days; at most 3 years "
                                "at a time")
            tg = np.arange(lo * _DAY, (hi + 1) * _DAY, _STEP)
            self._events = find_extremes(tg, self._level_s(tg), max_gap_s=2 * _STEP)
            self._events_window = (lo * _DAY + _DAY / 2, hi * _DAY + _DAY / 2)
        return self._events

    def describe(self) -> str:
        n = len(self.coef["name"]) if "name" in self.coef else 0
        an = "" if self.analysed is None else (f", analysed {np.datetime_as_string(self.analysed[0], unit='D')}.."
                                               f"{np.datetime_as_string(self.analysed[1], unit='D')}")
        return f"{self.name} (harmonic, {n} constituents{an}, ±{self.sigma_m:.2f} m)"
