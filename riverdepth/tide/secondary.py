"""Secondary ports: a gauge defined from a reference gauge (the standard port) by published corrections.

As tide tables publish them: the time of each high water at the secondary port is the reference's plus
``hw_time_offset_min``, each low water's plus ``lw_time_offset_min``; each height is
``ratio × reference height + offset``, with separate ratio and offset for high and low water (a range
ratio about the mean level r is ratio r for both and offset (1 − r) × mean level). The lows of a double
low water and its agger take the low-water corrections.

Between the corrected extremes the secondary port keeps the reference's own curve shape: a time t between
corrected extremes i and i+1, at fraction τ of that interval, is mapped to the same fraction τ of the
reference's interval, the reference's level there is normalised between its two extremes
(η = (h_ref − h_i)/(h_i+1 − h_i)) and carried to the corrected heights. A sine-half-wave reference so
gives a sine half-wave between the corrected extremes; a series or shape-aware reference lends its shape.

Default error (``sigma_m``): the reference's error and 0.10 m (the corrections' own error), in quadrature.
"""

from __future__ import annotations

import math

import numpy as np

from ..errors import TideError
from .sources import DEFAULT_SIGMA_M, Events, GaugeSource, at_finite_times, interval_index, is_high

__all__ = ["SecondarySource"]

_DAY = 86400.0


class SecondarySource(GaugeSource):
    """A secondary port from ``reference`` (any :class:`GaugeSource` with tidal extremes) and corrections."""

    method = "secondary"

    def __init__(self, name: str, reference: GaugeSource, *, hw_time_offset_min: float = 0.0,
                 lw_time_offset_min: float = 0.0, hw_height_offset_m: float = 0.0, lw_height_offset_m: float = 0.0,
                 hw_height_ratio: float = 1.0, lw_height_ratio: float = 1.0, **kw):
        super().__init__(name, **kw)
        vals = dict(hw_time_offset_min=hw_time_offset_min, lw_time_offset_min=lw_time_offset_min,
                    hw_height_offset_m=hw_height_offset_m, lw_height_offset_m=lw_height_offset_m,
                    hw_height_ratio=hw_height_ratio, lw_height_ratio=lw_height_ratio)
        bad = {k: v for k, v in vals.items() if not (isinstance(v, (int, float)) and math.isfinite(v))}
        if bad:
            raise TideError(f"secondary port {self.name!r}: corrections {bad} must be finite numbers")
        if not (hw_height_ratio > 0 and lw_height_ratio > 0):
            raise TideError(f"secondary port {self.name!r}: height ratios {hw_height_ratio}, {lw_height_ratio} "
                            "must be > 0")
        if not isinstance(reference, GaugeSource):
            raise TideError(f"secondary port {self.name!r}: reference must be a GaugeSource, got {type(reference).__name__}")
        if reference.method == "constant":
            raise TideError(f"secondary port {self.name!r}: reference {reference.name!r} is a constant level; "
                            "a secondary port needs a tidal reference")
        self.reference = reference
        self.corrections = vals
        self._dt_hw = 60.0 * hw_time_offset_min
        self._dt_lw = 60.0 * lw_time_offset_min

    def _shift(self, ev: Events) -> Events:
        high = is_high(ev.kinds) & (ev.kinds == "HW")
        c = self.corrections
        t = ev.t + np.where(high, self._dt_hw, self._dt_lw)
        h = np.where(high, c["hw_height_ratio"] * ev.h + c["hw_height_offset_m"],
                     c["lw_height_ratio"] * ev.h + c["lw_height_offset_m"])
        bad = np.flatnonzero(~(np.diff(t) > 0))
        if bad.size:
            i = int(bad[0])
            raise TideError(f"secondary port {self.name!r}: the time corrections (HW {c['hw_time_offset_min']:+g} min, "
                            f"LW {c['lw_time_offset_min']:+g} min) put reference events {i} and {i + 1} of "
                            f"{self.reference.name!r} out of order; they must keep high and low waters in sequence")
        hi = is_high(ev.kinds)
        wrong = np.flatnonzero(~np.where(hi[:-1], h[:-1] > h[1:], h[1:] > h[:-1]) & ~ev.gap)
        if wrong.size:
            i = int(wrong[0])
            raise TideError(f"secondary port {self.name!r}: the height corrections make {ev.kinds[i]} {h[i]:.2f} m and "
                            f"{ev.kinds[i + 1]} {h[i + 1]:.2f} m; a high water must stay above its low waters")
        return Events(t, h, ev.kinds, ev.gap)

    def _pair_windows(self, t0: float, t1: float) -> tuple[Events, Events]:
        pad = _DAY + abs(self._dt_hw) + abs(self._dt_lw)
        ref = self.reference._events_s(t0 - pad, t1 + pad)
        return ref, self._shift(ref)

    def _span_s(self):
        a, b = self.reference._span_s()
        if not (math.isfinite(a) and math.isfinite(b)):
            return -math.inf, math.inf
        ev = self._shift(self.reference._events_s(a, b))
        return (float(ev.t[0]), float(ev.t[-1])) if ev.t.size >= 2 else (math.nan, math.nan)

    def _natural_span_s(self):
        a, b = self.reference._natural_span_s()
        return a + min(self._dt_hw, self._dt_lw), b + max(self._dt_hw, self._dt_lw)

    def _events_s(self, t0, t1):
        return self._pair_windows(t0, t1)[1]

    def _default_sigma(self):
        return math.hypot(self.reference.sigma_m, DEFAULT_SIGMA_M["secondary_extra"])

    def _level_s(self, t):
        return at_finite_times(t, self._level_finite)

    def _level_finite(self, tt):
        """Level at finite times: the reference's curve, mapped between the shifted extremes."""
        ref, sec = self._pair_windows(float(tt.min()), float(tt.max()))
        if sec.t.size < 2:
            return np.full(tt.shape, np.nan)
        i, inside = interval_index(tt, sec.t)
        tau = (tt - sec.t[i]) / (sec.t[i + 1] - sec.t[i])
        t_ref = ref.t[i] + tau * (ref.t[i + 1] - ref.t[i])
        h_ref = self.reference._level_s(t_ref)
        eta = (h_ref - ref.h[i]) / (ref.h[i + 1] - ref.h[i])
        val = sec.h[i] + eta * (sec.h[i + 1] - sec.h[i])
        return np.where(inside & ~sec.gap[i], val, np.nan)

    def describe(self) -> str:
        c = self.corrections
        return (f"{self.name} (secondary of {self.reference.name}: HW {c['hw_time_offset_min']:+g} min "
                f"×{c['hw_height_ratio']:g} {c['hw_height_offset_m']:+.2f} m, LW {c['lw_time_offset_min']:+g} min "
                f"×{c['lw_height_ratio']:g} {c['lw_height_offset_m']:+.2f} m, ±{self.sigma_m:.2f} m)")
