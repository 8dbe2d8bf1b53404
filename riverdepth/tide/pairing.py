"""Pairing tidal events between two neighbouring gauges (the same high or low water at both).

The tide travels upstream, so an event at the upstream gauge B follows the same event at A by a lag that
is roughly constant from tide to tide. Pairing is robust to the awkward cases of real tables:

* **different numbers of extremes** and tables that start or end on different days: events without a
  partner at the ends are left out (the river's span shrinks to the shared events);
* **a missing extreme** (a table with two highs in a row, or a gap in a series): the events either side
  still pair, but the interval across the missing one is marked not contiguous, so no level is made up;
* **double low waters** (LW1, AG, LW2): only the *main* events — HW and LW or LW1 — are paired across
  gauges; an agger and second low water are paired too when both gauges have them between the same main
  events, and otherwise stay inside that gauge's own curve (the interval stays usable: each gauge's level
  is taken from its own curve at the matching phase, see :mod:`riverdepth.tide.river`);
* **events that cross midnight** or any date boundary: times are continuous seconds, never clock times.

Algorithm: (1) for each main event at A, the first event of the same class at B within
[t − max_lead, t + max_lag] gives a first guess of the lag, and the median per class (HW, LW) is the
typical lag; (2) each event at A is paired with the event of its class at B closest to t + typical lag,
within the window and within ``tolerance`` of the typical lag; (3) pairs must be one-to-one and in order —
of two claims on the same B event the closer to the typical lag wins.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .sources import Events

__all__ = ["EventPairs", "pair_events", "MAIN_KINDS"]

MAIN_KINDS = ("HW", "LW", "LW1")


@dataclass(frozen=True)
class EventPairs:
    """The tidal events shared by neighbouring gauges a (downstream) and b (upstream).

    ``index_a``/``index_b`` (K,) index each gauge's events; ``contiguous`` (K-1,) is False where an event
    between two pairs had no partner (or a gauge has a missing extreme there), so the interval between
    them cannot be interpolated.
    """

    a: int
    b: int
    index_a: np.ndarray
    index_b: np.ndarray
    contiguous: np.ndarray


def _cls(kinds: np.ndarray) -> np.ndarray:
    """'H' for HW, 'L' for LW/LW1, '' for the sub-events AG and LW2."""
    k = np.asarray(kinds)
    return np.where(k == "HW", "H", np.where(np.isin(k, ("LW", "LW1")), "L", ""))


def pair_events(a: Events, b: Events, *, max_lag_s: float, max_lead_s: float,
                tolerance_s: float = 3 * 3600.0) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Pair events of ``a`` with the same events of ``b``: ``(index_a, index_b, contiguous)`` (see module)."""
    ca, cb = _cls(a.kinds), _cls(b.kinds)
    main_a, main_b = np.flatnonzero(ca != ""), np.flatnonzero(cb != "")
    empty = (np.zeros(0, np.intp), np.zeros(0, np.intp), np.zeros(0, bool))
    if main_a.size == 0 or main_b.size == 0:
        return empty
    tb_by = {c: (main_b[cb[main_b] == c], b.t[main_b[cb[main_b] == c]]) for c in ("H", "L")}

    # (1) typical lag per class from the first candidate in the window
    lags: dict[str, list[float]] = {"H": [], "L": []}
    for i in main_a:
        idx, tt = tb_by[ca[i]]
        j = int(np.searchsorted(tt, a.t[i] - max_lead_s, side="left"))
        if j < tt.size and tt[j] <= a.t[i] + max_lag_s:
            lags[ca[i]].append(tt[j] - a.t[i])
    all_lags = lags["H"] + lags["L"]
    if not all_lags:
        return empty
    typical = {c: float(np.median(lags[c])) if lags[c] else float(np.median(all_lags)) for c in ("H", "L")}

    # (2) nearest to the typical lag, inside the window and the tolerance; (3) one-to-one, in order
    ia: list[int] = []
    ib: list[int] = []
    dev: list[float] = []
    for i in main_a:
        c = ca[i]
        idx, tt = tb_by[c]
        target = a.t[i] + typical[c]
        lo = int(np.searchsorted(tt, max(a.t[i] - max_lead_s, target - tolerance_s), side="left"))
        hi = int(np.searchsorted(tt, min(a.t[i] + max_lag_s, target + tolerance_s), side="right"))
        if hi <= lo:
            continue
        k = lo + int(np.argmin(np.abs(tt[lo:hi] - target)))
        j, d = int(idx[k]), abs(float(tt[k] - target))
        if ib and j <= ib[-1]:
            if d < dev[-1]:
                ia[-1], ib[-1], dev[-1] = int(i), j, d
            continue
        ia.append(int(i))
        ib.append(j)
        dev.append(d)
    if not ia:
        return empty

    # sub-events (agger, second low water) present at both gauges between the same main pairs
    pa, pb = [ia[0]], [ib[0]]
    for p in range(1, len(ia)):
        sa = np.arange(ia[p - 1] + 1, ia[p])
        sb = np.arange(ib[p - 1] + 1, ib[p])
        if sa.size and sa.size == sb.size and (ca[sa] == "").all() and (cb[sb] == "").all() \
                and (a.kinds[sa] == b.kinds[sb]).all():
            pa.extend(sa.tolist())
            pb.extend(sb.tolist())
        pa.append(ia[p])
        pb.append(ib[p])
    index_a, index_b = np.asarray(pa, np.intp), np.asarray(pb, np.intp)

    # contiguity: no main event left out and no missing extreme between consecutive pairs, at either gauge
    def clean(cls_, gap, i0, i1):
        between = np.arange(i0 + 1, i1)
        return not (cls_[between] != "").any() and not gap[i0:i1].any()

    contiguous = np.array([clean(ca, a.gap, index_a[p], index_a[p + 1]) and clean(cb, b.gap, index_b[p], index_b[p + 1])
                           for p in range(index_a.size - 1)], dtype=bool)
    return index_a, index_b, contiguous
