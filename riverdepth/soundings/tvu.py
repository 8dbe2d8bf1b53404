"""Vertical uncertainty of soundings and the IHO S-44 order they meet.

IHO S-44 (6th edition, 2020) allows a total vertical uncertainty at the **95 % confidence level** of
``TVU = sqrt(a² + (b·d)²)`` for a depth ``d`` (IHO S-44 6th ed., table 1):

============  ======  =======
order         a (m)   b
============  ======  =======
Exclusive     0.15    0.0075
Special       0.25    0.0075
1a / 1b       0.50    0.013
2             1.00    0.023
============  ======  =======

A sounding's *estimated* TVU combines independent 1-σ components in quadrature and scales the result to
95 % with k = 1.96 (one-dimensional normal):

- the echo sounder: ``sqrt(a_s² + (b_s·d)²)`` with a_s = 0.03 m, b_s = 0.1 % of depth by default;
- the GNSS height (``sdu`` of the RTKLIB solution): it enters the depth below chart datum through the heave
  taken from the GNSS height, and the bed elevation directly;
- the tide (``tide_uncertainty_m`` per sounding when the tide stage provides it; otherwise the value implied
  by the pass-to-pass disagreement of the chart-datum height, see :func:`tide_sigma_from_pass_agreement`).

Functions take scalars or arrays and return arrays (NaN in → NaN out).
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..config import VesselSettings
from ..flags import Flag
from ..labels import labels
from .qc import _time_order

__all__ = ["IHO_ORDERS", "ORDER_NAMES", "K95", "allowed_tvu", "sounder_sigma", "estimate_tvu", "best_order",
           "order_shares", "tide_sigma_from_pass_agreement",
           "sounding_tvu", "tvu_components", "gnss_vertical_sigma", "unmeasured_heave_sigma",
           "FIX_VERTICAL_SIGMA_M"]

#: (a m, b) of each IHO S-44 (6th ed.) order, strictest first; 1b has the TVU of 1a.
IHO_ORDERS: dict[str, tuple[float, float]] = {
    "exclusive": (0.15, 0.0075),
    "special": (0.25, 0.0075),
    "1a": (0.50, 0.013),
    "2": (1.00, 0.023),
}
#: order names strictest first (as used in ``best_order`` and ``order_shares``)
ORDER_NAMES: tuple[str, ...] = tuple(IHO_ORDERS)
#: coverage factor from a 1-σ uncertainty to the 95 % level of S-44 (one-dimensional normal)
K95 = 1.96


def allowed_tvu(depth_m, order: str) -> np.ndarray:
    """Maximum allowed TVU (m, 95 %) of ``order`` at depth ``depth_m`` (m).

    >>> float(allowed_tvu(10.0, "special"))  # sqrt(0.25² + (0.0075·10)²)
    0.261...
    """
    try:
        a, b = IHO_ORDERS[order]
    except KeyError:
        raise ValueError(f"IHO order {order!r} unknown; expected one of {', '.join(ORDER_NAMES)}") from None
    d = np.abs(np.asarray(depth_m, float))
    return np.sqrt(a * a + (b * d) ** 2)


def sounder_sigma(depth_m, a: float = 0.03, b: float = 0.001) -> np.ndarray:
    """1-σ uncertainty (m) of an echo sounder of accuracy ``a`` (m) and ``b`` (fraction of depth)."""
    d = np.abs(np.asarray(depth_m, float))
    return np.sqrt(a * a + (b * d) ** 2)


def estimate_tvu(depth_m, *, gnss_sigma_m=None, tide_sigma_m=None, other_sigma_m=(), sounder_a: float = 0.03,
                 sounder_b: float = 0.001, k: float = K95) -> np.ndarray:
    """Estimated TVU (m, at the 95 % level by default) of soundings at depth ``depth_m``.

    Components are 1-σ, independent, combined in quadrature and multiplied by ``k``; ``other_sigma_m`` adds
    more (roll, heave, …). ``None`` leaves a component out; NaN in a given component makes that sounding's
    TVU NaN (unknown, not zero).
    """
    d = np.asarray(depth_m, float)
    var = sounder_sigma(d, sounder_a, sounder_b) ** 2
    for comp in (gnss_sigma_m, tide_sigma_m, *other_sigma_m):
        if comp is not None:
            var = var + np.asarray(comp, float) ** 2
    return k * np.sqrt(var)


def best_order(tvu_m, depth_m) -> np.ndarray:
    """The strictest IHO order each sounding meets: ``"exclusive"``, ``"special"``, ``"1a"``, ``"2"``, or
    ``"none"`` (TVU above order 2, or the TVU or the depth below CD unknown: no order can be claimed)."""
    tvu = np.asarray(tvu_m, float)
    d = np.asarray(depth_m, float)
    tvu, d = np.broadcast_arrays(tvu, d)
    code = np.full(tvu.shape, len(ORDER_NAMES))             # "none"
    for k in range(len(ORDER_NAMES) - 1, -1, -1):           # the strictest order met last
        code[tvu <= allowed_tvu(d, ORDER_NAMES[k])] = k
    code[~(np.isfinite(tvu) & np.isfinite(d))] = len(ORDER_NAMES)
    return labels(code, [*ORDER_NAMES, "none"])


def order_shares(tvu_m, depth_m) -> dict:
    """Share (0–1) of the soundings with a known TVU that meet each order (cumulative: meeting Special
    counts for 1a and 2 as well), and how many had a known TVU.

    Returns ``{"n": …, "exclusive": …, "special": …, "1a": …, "2": …}``; shares are None when n is 0.
    """
    tvu = np.asarray(tvu_m, float).ravel()
    d = np.asarray(depth_m, float).ravel()
    known = np.isfinite(tvu) & np.isfinite(d)
    n = int(known.sum())
    out: dict = {"n": n}
    for name in ORDER_NAMES:
        out[name] = round(float(np.mean(tvu[known] <= allowed_tvu(d[known], name))), 4) if n else None
    return out


def tide_sigma_from_pass_agreement(per_reach) -> float | None:
    """1-σ tide uncertainty implied by the chart-datum height disagreement of two passes.

    ``per_reach``: rows with ``mean_m`` and ``std_m`` of pass a − pass b per reach (``summary.json``'s
    ``cd_height_pass_agreement.per_5km``). Both passes' CD heights carry their own tide error; if those are
    independent with σ each, the difference has an RMS of √2·σ, so σ = RMS / √2. None without rows.
    """
    rows = [r for r in (per_reach or []) if r.get("mean_m") is not None]
    if not rows:
        return None
    ms = np.array([float(r["mean_m"]) ** 2 + float(r.get("std_m") or 0.0) ** 2 for r in rows])
    return float(np.sqrt(ms.mean()) / np.sqrt(2.0))


#: 1σ vertical error (m) of a GNSS solution by its class where it reports none (NMEA GGA/GLL): RTK fixed,
#: float, DGPS/SBAS, single point (typical figures; a reported ``sdu`` wins).
FIX_VERTICAL_SIGMA_M = {"fixed": 0.03, "GNSS_FLOAT": 0.30, "GNSS_DGPS": 1.0, "GNSS_SINGLE": 3.0}


def gnss_vertical_sigma(sdu_m, gnss_flags) -> np.ndarray:
    """1σ of each sounding's GNSS height: the solution's ``sdu`` where known, else the typical figure of its
    fix class (:data:`FIX_VERTICAL_SIGMA_M`, the weakest class flagged)."""
    sdu = np.asarray(sdu_m, float)
    f = np.asarray(gnss_flags, np.int64)
    nominal = np.full(sdu.shape, FIX_VERTICAL_SIGMA_M["fixed"])
    for name in ("GNSS_FLOAT", "GNSS_DGPS", "GNSS_SINGLE"):
        nominal = np.where((f & Flag[name]) != 0, FIX_VERTICAL_SIGMA_M[name], nominal)
    return np.where(np.isfinite(sdu), sdu, nominal)


def unmeasured_heave_sigma(time, depth_m, usable, *, sounder_sigma_m, window_s: float = 30.0) -> np.ndarray:
    """1σ (m) of the wave motion left in depths whose heave was not measured (no good GNSS heights).

    The usable depths' RMS departure from their centred rolling mean over ``window_s`` (the bed changes little
    in that time, waves of a few seconds average out; a median would not: a wave's values are densest at its
    crests, so their median wobbles), over the same window, less the sounder's own noise in quadrature. NaN
    where fewer than 5 usable depths are in the window.
    """
    order, index = _time_order(time)
    d = np.where(np.asarray(usable, bool), np.asarray(depth_m, float), np.nan)[order]
    window = f"{int(round(window_s * 1e9))}ns"
    med = pd.Series(d, index=index).rolling(window, center=True, min_periods=5).mean().to_numpy()
    ms = pd.Series((d - med) ** 2, index=index).rolling(window, center=True, min_periods=5).mean().to_numpy()
    sig = np.sqrt(np.maximum(ms - np.asarray(sounder_sigma_m, float)[order] ** 2, 0.0))
    out = np.full(np.shape(depth_m), np.nan)
    out[order] = sig
    return out


def sounding_tvu(v: VesselSettings, depth_cd_m, gnss_sdu_m, tide_sigma_m, *, two_antennas: bool, gnss_flags=None,
                 heave_m=None, unmeasured_heave_m=None, heights_reduce: bool = False) -> np.ndarray:
    """Estimated TVU (m, 95 %) of each sounding of a survey day from its parts (1σ each, in quadrature).

    Sounder 0.03 m ⊕ 0.1 % of depth; the tide's own uncertainty; the GNSS height where it enters the depth
    below CD directly (``heights_reduce``: GNSS tide mode, the surface is measured; ``sdu``, or the fix
    class's typical figure, :func:`gnss_vertical_sigma`); heave: ``vessel.heave_sigma_m`` left after the GNSS
    high-pass where heave was measured (``heave_m`` finite: good heights — the high-pass is also all of the
    GNSS height that reaches the depth in tables or constant mode), else the wave motion left in the depths
    (``unmeasured_heave_m``, at least ``vessel.heave_sigma_m``); and roll: with two antennas the roll error
    σφ ≈ √2·sdu / baseline moves a transducer ``y`` off the centre line by y·σφ.
    """
    sdu = np.asarray(gnss_sdu_m, float)
    flags = np.zeros(sdu.shape, np.int64) if gnss_flags is None else np.asarray(gnss_flags, np.int64)
    sigma_h = gnss_vertical_sigma(sdu, flags)
    gnss = sigma_h if heights_reduce else np.zeros(sdu.shape)
    roll = np.zeros(sdu.shape)
    if two_antennas:
        base = float(np.linalg.norm(np.subtract(v.starboard_antenna, v.port_antenna)))
        lever_y = abs(v.transducer[1] - 0.5 * (v.starboard_antenna[1] + v.port_antenna[1]))
        roll = lever_y * np.sqrt(2.0) * np.where(np.isfinite(sdu), sdu, 0.0) / base
    heave = np.full(sdu.shape, v.heave_sigma_m)
    if heave_m is not None:
        left = np.asarray(unmeasured_heave_m, float) if unmeasured_heave_m is not None else np.zeros(sdu.shape)
        heave = np.where(np.isfinite(np.asarray(heave_m, float)), heave, np.fmax(left, v.heave_sigma_m))
    return estimate_tvu(depth_cd_m, gnss_sigma_m=gnss, tide_sigma_m=np.asarray(tide_sigma_m, float),
                        other_sigma_m=(roll, heave))


def tvu_components(v: VesselSettings, median_sdu_m, median_tide_sigma_m, *, heights_reduce: bool = False,
                   unmeasured_heave_share=None) -> dict:
    """What :func:`sounding_tvu` combined, for summary.json and the report."""
    gnss = (f"GNSS height (GNSS tide mode): sdu, or the fix class's typical 1σ without one, median {median_sdu_m} m"
            if heights_reduce else "GNSS height: enters the depth below CD only through the heave (its high-pass)")
    heave = f"vessel.heave_sigma_m = {v.heave_sigma_m} m (1σ) where heave was measured"
    if unmeasured_heave_share:
        heave += (f"; elsewhere ({unmeasured_heave_share:.1%} of the accepted soundings: no good GNSS heights) "
                  "the wave motion left in the depths")
    return {
        "source": "riverdepth.soundings.tvu.sounding_tvu (95 %: 1.96 × the 1σ parts in quadrature)",
        "sounder": "0.03 m ⊕ 0.1 % of depth (1σ)",
        "gnss": gnss,
        "tide": f"tide uncertainty of the tide stage, median {median_tide_sigma_m} m (1σ)",
        "roll": "transducer athwartship lever arm × √2·sdu / antenna baseline (1σ)",
        "heave": heave, "k": K95}
