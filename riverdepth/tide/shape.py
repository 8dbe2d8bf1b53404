"""Shape-aware interpolation between high and low waters, learned from any full series at the gauge.

The sine half-wave assumes every rise and fall has the same shape. Many tides do not: at Vlissingen the
water stands low for hours and then rises late and fast. Given a series (even a month) and the extremes
that bound it, each rise and each fall is normalised to

    τ = (t − t_i) / (t_i+1 − t_i)  ∈ [0, 1],      η = (h − h_i) / (h_i+1 − h_i)  ∈ [0, 1]

and its departure from the sine half-wave (:func:`riverdepth.tide.halfwave.sine_halfwave`, which in these
units is (1 − cos πτ)/2), δ(τ) = η − (1 − cos πτ)/2, is modelled as a sum of half-period sines (which
vanish at both extremes, so the curve still passes through every table value)::

    δ(τ) = Σ_k=1..K  c_k · sin(kπτ),    c_k = Σ_p β_kp · x_p

with predictors x of the half-wave: 1, its range r and duration d (each as a ratio to its phase's mean in
the training data, minus 1), the change of mean level across it (a diurnal or river-flow slope: the
next half-wave's mean level minus the previous one's, over twice the mean range), and how the range and
duration of the half-waves before and after it differ from its own (diurnal inequality). So the
shape changes with the range (spring to neap), the duration and the diurnal inequality. Rise, fall and
— for a double low water — the agger's rise (LW1→AG) and fall (AG→LW2) are separate phases.

β is fitted by least squares weighted by the range (errors in metres). The number of sines K, the
predictors used and a ridge penalty (shrinking towards the sine) are chosen by 5-fold cross-validation
over whole half-waves; each predictor beyond the constant needs 10 half-waves of its phase in training
(a few days of series give the mean shape only; a month, the dependence on range and duration). That
cross-validated RMS (m) is the method's error (``sigma_m``, at least 0.01 m). At prediction the
predictors and the resulting coefficients c_k are clipped to the ranges seen in training, so an unusual
half-wave never gets a shape unlike any learnt. A phase with fewer than 2 half-waves in training
keeps the sine.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..errors import InputFormatError, TideError
from ..io.atomic import atomic_write_text
from ..utc import to_seconds
from .halfwave import sine_halfwave
from .sources import Events, TableSource, find_extremes, interval_index, is_high, read_json_document

__all__ = ["ShapeModel", "ShapeSource", "learn_shape", "table_events_over", "PHASES"]

PHASES = ("rise", "fall", "agger_rise", "agger_fall")
PREDICTORS = ("const", "range", "duration", "level_slope", "range_change_before", "range_change_after",
              "duration_change_before", "duration_change_after")
_P_SETS = (1, 2, 3, 4, 6, 8)  # nested predictor sets tried
_K_SETS = (2, 4, 6, 8, 12)  # nested numbers of sines tried
_K_MAX = max(_K_SETS)
SIGMA_FLOOR_M = 0.01
_RIDGE = (1e-6, 1e-3, 1e-2, 0.1, 1.0)  # ridge penalties tried, relative to each column's weight
_HALFWAVES_PER_PREDICTOR = 10  # a predictor beyond the constant needs 10 half-waves of the phase in training
_P_MAX = len(PREDICTORS)


def interval_phase(kinds: np.ndarray) -> np.ndarray:
    """Phase index (into PHASES) of each interval between successive extremes."""
    k0, k1 = np.asarray(kinds[:-1]), np.asarray(kinds[1:])
    ph = np.where(is_high(k1), 0, 1)
    ph = np.where((k0 == "LW1") & (k1 == "AG"), 2, ph)
    ph = np.where((k0 == "AG") & (k1 == "LW2"), 3, ph)
    return ph


def _raw_features(ev: Events) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Range (m), duration (s) and phase of each interval."""
    return np.abs(np.diff(ev.h)), np.diff(ev.t), interval_phase(ev.kinds)


def _features(ev: Events, mean_r: np.ndarray, mean_d: np.ndarray) -> np.ndarray:
    """Predictor matrix (n_intervals, len(PREDICTORS)), see PREDICTORS (ratios to the phase means − 1)."""
    rng, dur, ph = _raw_features(ev)
    with np.errstate(divide="ignore", invalid="ignore"):
        r = rng / mean_r[ph] - 1.0
        d = dur / mean_d[ph] - 1.0
        scale = np.nanmean(mean_r[:2]) if np.isfinite(mean_r[:2]).any() else 1.0
    r = np.nan_to_num(r)
    d = np.nan_to_num(d)
    n = r.size
    usable_before = np.r_[False, ~ev.gap[:-1]] if n else np.zeros(0, bool)
    usable_after = np.r_[~ev.gap[1:], False] if n else np.zeros(0, bool)

    def before(v):
        return np.where(usable_before, np.r_[v[:1], v[:-1]], v)

    def after(v):
        return np.where(usable_after, np.r_[v[1:], v[-1:]], v)

    mid = 0.5 * (ev.h[:-1] + ev.h[1:])  # mean level of each half-wave
    slope = (after(mid) - before(mid)) / (2.0 * scale)  # a slow (diurnal, river) change of level across it
    cols = {"const": np.ones(n), "range": r, "duration": d, "level_slope": slope,
            "range_change_before": before(r) - r, "range_change_after": after(r) - r,
            "duration_change_before": before(d) - d, "duration_change_after": after(d) - d}
    return np.column_stack([cols[k] for k in PREDICTORS])


def _unit_sine(tau: np.ndarray) -> np.ndarray:
    """The sine half-wave η(τ) = (1 − cos πτ)/2 from (0, 0) to (1, 1), in normalised time and height.

    Normalised first (τ from the interval's start), so that the time of day in float seconds does not
    round the phase.
    """
    return sine_halfwave(tau, 0.0, 0.0, 1.0, 1.0)


def _basis(tau: np.ndarray, k: int = _K_MAX) -> np.ndarray:
    return np.sin(np.pi * np.arange(1, k + 1)[None, :] * tau[:, None])


@dataclass
class PhaseFit:
    """The fitted shape of one phase: ``beta`` (K, P) over ``PREDICTORS[:P]``."""

    beta: np.ndarray
    n_halfwaves: int
    cv_rms_m: float
    rms_m: float
    c_lo: np.ndarray | None = None  # range of the coefficients c_k over the training half-waves (K,)
    c_hi: np.ndarray | None = None

    @property
    def k(self) -> int:
        return self.beta.shape[0]

    @property
    def p(self) -> int:
        return self.beta.shape[1]


@dataclass
class ShapeModel:
    """Learned rise/fall shapes (see the module docstring). ``phases`` maps a phase name to its fit or None."""

    phases: dict
    mean_range_m: np.ndarray  # per phase (len 4; NaN where unseen)
    mean_duration_s: np.ndarray
    x_lo: np.ndarray  # predictor clip range (len(PREDICTORS),)
    x_hi: np.ndarray
    cv_rms_m: float
    rms_m: float
    trained_on: str = ""
    info: dict = field(default_factory=dict)

    # ------------------------------------------------------------------ learning
    @classmethod
    def learn(cls, t_s: np.ndarray, h: np.ndarray, events: Events, *, trained_on: str = "",
              folds: int = 5) -> "ShapeModel":
        """Learn from series samples (float s, m) lying between the ``events`` that bound them."""
        t_s = np.asarray(t_s, float)
        h = np.asarray(h, float)
        ok = np.isfinite(t_s) & np.isfinite(h)
        t_s, h = t_s[ok], h[ok]
        if events.t.size < 2:
            raise TideError(f"shape learning ({trained_on or 'series'}): fewer than 2 extremes; the series must "
                            "span at least one rise or fall")
        rng, dur, ph = _raw_features(events)
        usable = ~events.gap
        # an interval is learnt only if the series covers it densely (no gap longer than 1/6 of it)
        i, inside = interval_index(t_s, events.t)
        inside &= usable[i] & (t_s > events.t[i]) & (t_s < events.t[i + 1])
        counts = np.bincount(i[inside], minlength=rng.size)
        step = np.median(np.diff(t_s)) if t_s.size > 1 else np.inf
        covered = usable & (counts >= np.maximum(3, 0.8 * dur / step))
        mean_r = np.full(len(PHASES), np.nan)
        mean_d = np.full(len(PHASES), np.nan)
        for p in range(len(PHASES)):
            sel = covered & (ph == p)
            if sel.any():
                mean_r[p], mean_d[p] = rng[sel].mean(), dur[sel].mean()
        x = _features(events, np.nan_to_num(mean_r, nan=1.0), np.nan_to_num(mean_d, nan=1.0))
        use = inside & covered[i]
        ii = i[use]
        tau = (t_s[use] - events.t[ii]) / dur[ii]
        eta = (h[use] - events.h[ii]) / (events.h[ii + 1] - events.h[ii])
        delta = eta - _unit_sine(tau)
        signed_range = events.h[ii + 1] - events.h[ii]
        x_cov = x[covered]
        x_lo = x_cov.min(axis=0) if x_cov.size else np.zeros(_P_MAX)
        x_hi = x_cov.max(axis=0) if x_cov.size else np.zeros(_P_MAX)
        phases, sse_cv, sse_in, n_all = {}, 0.0, 0.0, 0
        for p, name in enumerate(PHASES):
            m = ph[ii] == p
            n_hw = int((covered & (ph == p)).sum())
            if n_hw < 2:
                phases[name] = None
                continue
            fit, cv_sse, in_sse = _fit_phase(tau[m], delta[m], x[ii[m]], signed_range[m], ii[m], n_hw, folds)
            c_train = x[covered & (ph == p), :fit.p] @ fit.beta.T
            fit.c_lo, fit.c_hi = c_train.min(axis=0), c_train.max(axis=0)
            phases[name] = fit
            sse_cv += cv_sse
            sse_in += in_sse
            n_all += int(m.sum())
        if n_all == 0:
            raise TideError(f"shape learning ({trained_on or 'series'}): the series covers no complete rise or "
                            "fall between the extremes (does it overlap the tables? is it dense enough?)")
        info = {"halfwaves": {k: (v.n_halfwaves if v else 0) for k, v in phases.items()},
                "samples": n_all, "config": {k: ([v.k, v.p] if v else None) for k, v in phases.items()}}
        return cls(phases, mean_r, mean_d, x_lo, x_hi, math.sqrt(sse_cv / n_all), math.sqrt(sse_in / n_all),
                   trained_on, info)

    # ------------------------------------------------------------------ applying
    def coefficients(self, events: Events) -> np.ndarray:
        """Shape coefficients c_k (n_intervals, K_max) for the intervals of a table."""
        n = max(events.t.size - 1, 0)
        c = np.zeros((n, _K_MAX))
        if n == 0:
            return c
        x = _features(events, np.nan_to_num(self.mean_range_m, nan=1.0), np.nan_to_num(self.mean_duration_s, nan=1.0))
        x = np.clip(x, self.x_lo, self.x_hi)
        ph = interval_phase(events.kinds)
        for p, name in enumerate(PHASES):
            fit = self.phases.get(name)
            sel = ph == p
            if fit is None or not sel.any():
                continue
            ck = x[sel, :fit.p] @ fit.beta.T
            if fit.c_lo is not None:  # never a shape outside those seen in training
                ck = np.clip(ck, fit.c_lo, fit.c_hi)
            c[sel, :fit.k] = ck
        return c

    @staticmethod
    def curve(t: np.ndarray, t_i, h_i, t_j, h_j, coef: np.ndarray) -> np.ndarray:
        """Level at t between (t_i, h_i) and (t_j, h_j) with shape coefficients ``coef`` (n, K).

        The sine half-wave plus the learned departure δ(τ), in units of the range.
        """
        tau = (t - t_i) / (t_j - t_i)
        eta = _unit_sine(tau) + np.einsum("nk,nk->n", _basis(tau, coef.shape[1]), coef)
        return h_i + eta * (h_j - h_i)

    # ------------------------------------------------------------------ saving
    def to_dict(self) -> dict:
        return {"format": "riverdepth shape model", "version": 1, "trained_on": self.trained_on,
                "cv_rms_m": self.cv_rms_m, "rms_m": self.rms_m,
                "mean_range_m": _nan_list(self.mean_range_m), "mean_duration_s": _nan_list(self.mean_duration_s),
                "x_lo": self.x_lo.tolist(), "x_hi": self.x_hi.tolist(), "predictors": list(PREDICTORS),
                "phases": {k: (None if v is None else {"beta": v.beta.tolist(), "n_halfwaves": v.n_halfwaves,
                                                        "cv_rms_m": v.cv_rms_m, "rms_m": v.rms_m,
                                                        "c_lo": v.c_lo.tolist(), "c_hi": v.c_hi.tolist()})
                           for k, v in self.phases.items()},
                "info": self.info}

    def save(self, path) -> None:
        """Write the model as JSON (atomically)."""
        atomic_write_text(path, json.dumps(self.to_dict(), indent=1) + "\n")

    @classmethod
    def load(cls, path) -> "ShapeModel":
        path = Path(path)
        d = read_json_document(path, "riverdepth shape model", "shape model", "ShapeModel.save",
                               expected="a riverdepth shape model")
        try:
            phases = {k: (None if v is None else PhaseFit(np.asarray(v["beta"], float), int(v["n_halfwaves"]),
                                                         float(v["cv_rms_m"]), float(v["rms_m"]),
                                                         np.asarray(v["c_lo"], float), np.asarray(v["c_hi"], float)))
                      for k, v in d["phases"].items()}
            return cls(phases, _arr(d["mean_range_m"]), _arr(d["mean_duration_s"]), _arr(d["x_lo"]),
                       _arr(d["x_hi"]), float(d["cv_rms_m"]), float(d["rms_m"]), d.get("trained_on", ""),
                       d.get("info", {}))
        except (KeyError, TypeError, ValueError) as exc:
            raise InputFormatError(f"{path}: shape model is incomplete ({exc!r})") from None

    def describe(self) -> str:
        cfg = ", ".join(f"{k} K={v.k} P={v.p} ({v.n_halfwaves})" for k, v in self.phases.items() if v)
        return f"shape learned from {self.trained_on or 'a series'}: {cfg}; cross-validated RMS {self.cv_rms_m:.3f} m"


def _nan_list(a):
    return [None if not np.isfinite(v) else float(v) for v in a]


def _arr(v):
    return np.array([np.nan if x is None else x for x in v], float)


def _fit_phase(tau, delta, x, signed_range, interval, n_hw, folds):
    """Choose (K, P) by cross-validation over half-waves and fit β; returns (PhaseFit, cv SSE, in-sample SSE)."""
    b = _basis(tau)  # (n, K_max)
    a = (b[:, :, None] * x[:, None, :]).reshape(tau.size, -1) * signed_range[:, None]  # rows in metres
    y = delta * signed_range
    labels = np.unique(interval, return_inverse=True)[1]
    nf = int(min(folds, n_hw))
    fold = labels % nf if nf >= 2 else np.zeros(labels.size, int)
    ncol = a.shape[1]
    g_f = np.zeros((max(nf, 1), ncol, ncol))
    r_f = np.zeros((max(nf, 1), ncol))
    yy_f = np.zeros(max(nf, 1))
    for f in range(max(nf, 1)):
        m = fold == f
        g_f[f] = a[m].T @ a[m]
        r_f[f] = a[m].T @ y[m]
        yy_f[f] = y[m] @ y[m]
    g, r, yy = g_f.sum(0), r_f.sum(0), yy_f.sum()
    kk = np.repeat(np.arange(1, _K_MAX + 1), _P_MAX)
    pp = np.tile(np.arange(1, _P_MAX + 1), _K_MAX)

    def solve(gm, rv, cols, lam):
        sub = gm[np.ix_(cols, cols)]
        d = np.diag(sub)
        return np.linalg.solve(sub + np.diag(lam * d + 1e-12 * max(float(d.max()), 1e-30)), rv[cols])

    def sse(beta, cols, gm, rv, yv):
        return float(yv - 2 * beta @ rv[cols] + beta @ gm[np.ix_(cols, cols)] @ beta)

    best = None
    p_allowed = 1 + n_hw // _HALFWAVES_PER_PREDICTOR
    if nf >= 3:
        for k in _K_SETS:
            for p in _P_SETS:
                if p > p_allowed:
                    continue
                cols = np.flatnonzero((kk <= k) & (pp <= p))
                if cols.size * 3 > tau.size:
                    continue
                for lam in _RIDGE:
                    total = 0.0
                    try:
                        for f in range(nf):
                            beta = solve(g - g_f[f], r - r_f[f], cols, lam)
                            total += max(sse(beta, cols, g_f[f], r_f[f], yy_f[f]), 0.0)
                    except np.linalg.LinAlgError:
                        continue
                    if best is None or total < best[0] * (1 - 1e-9):
                        best = (total, k, p, lam)
    if best is None:  # too few half-waves to cross-validate: the mean shape with 4 sines, error doubled
        k, p, lam = min(4, _K_MAX), 1, _RIDGE[-1]
    else:
        k, p, lam = best[1], best[2], best[3]
    cols = np.flatnonzero((kk <= k) & (pp <= p))
    beta = solve(g, r, cols, lam)
    in_sse = max(sse(beta, cols, g, r, yy), 0.0)
    cv_sse = best[0] if best is not None else 4.0 * in_sse
    n = tau.size
    fit = PhaseFit(beta.reshape(k, p), n_hw, math.sqrt(cv_sse / n), math.sqrt(in_sse / n))
    return fit, cv_sse, in_sse


def learn_shape(times, levels_m, events: Events | None = None, *, max_gap_s: float | None = None,
                trained_on: str = "") -> ShapeModel:
    """Learn a :class:`ShapeModel` from a series (UTC ``datetime64``, m).

    ``events``: the extremes bounding the series (e.g. the published tables for the same days); default:
    the series' own high and low waters (:func:`riverdepth.tide.sources.find_extremes`).
    """
    t = to_seconds(np.asarray(times, "datetime64[ns]"))
    h = np.asarray(levels_m, float)
    if events is None:
        step = float(np.median(np.diff(t))) if t.size > 1 else 600.0
        events = find_extremes(t, h, max_gap_s=max_gap_s if max_gap_s is not None else 3 * step)
    return ShapeModel.learn(t, h, events, trained_on=trained_on)


class ShapeSource(TableSource):
    """High/low-water tables with the learned shape (:class:`ShapeModel`) between the extremes.

    Default error (``sigma_m``): the model's cross-validated RMS, at least 0.01 m (the rounding of
    published tables: heights to the cm, times to the minute).
    """

    method = "shape"

    def __init__(self, name: str, times, heights, kinds, model: ShapeModel, **kw):
        super().__init__(name, times, heights, kinds, **kw)
        self.model = model
        self._coef = model.coefficients(self.events)

    @classmethod
    def from_gauge(cls, g, model: ShapeModel | None = None, *, sigma_m: float | None = None) -> "ShapeSource":
        if model is None:
            raise TideError(f"gauge {g.name!r}: a shape source needs a ShapeModel (learn_shape)")
        sigma = sigma_m if sigma_m is not None else g.extra.get("sigma_m")
        sigma = None if sigma is None or not math.isfinite(sigma) else float(sigma)
        return cls(g.name, g.times, g.heights, g.kinds, model, latitude_deg=g.latitude_deg,
                   longitude_deg=g.longitude_deg, datum=g.datum, chainage_m=g.chainage_m, source=g.source,
                   sigma_m=sigma, extra=g.extra)

    def _default_sigma(self):
        return max(self.model.cv_rms_m, SIGMA_FLOOR_M)

    def _curve(self, t, i):
        ev = self.events
        return ShapeModel.curve(t, ev.t[i], ev.h[i], ev.t[i + 1], ev.h[i + 1], self._coef[i])

    def describe(self) -> str:
        return super().describe() + f"; {self.model.describe()}"


def table_events_over(table: TableSource, t0_ns, t1_ns) -> Events:
    """The table's events restricted to [t0, t1] (for learning from a series that overlaps the tables)."""
    return table.events.window(float(to_seconds(t0_ns)), float(to_seconds(t1_ns)))

