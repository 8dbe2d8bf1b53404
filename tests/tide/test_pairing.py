"""Tests for riverdepth.tide.pairing: the same tidal event at neighbouring gauges, in every awkward case."""

from __future__ import annotations

import numpy as np
import pytest

from riverdepth.errors import RiverdepthWarning
from riverdepth.tide import RiverTide, TableSource, TideFlag, pair_events
from riverdepth.tide.sources import Events
from riverdepth.utc import to_seconds
from tests.paths import TIDE_TABLES

T0 = np.datetime64("2024-03-01T00:00:00", "ns")
OMEGA = 2 * np.pi / (12.4206 * 3600.0)
HALF = np.pi / OMEGA  # 6.21 h between a HW and the next LW
L = 30_000.0


def ns(sec) -> np.ndarray:
    return T0 + np.round(np.asarray(sec, float) * 1e9).astype(np.int64).astype("timedelta64[ns]")


def events(t_sec, kinds, h=None) -> Events:
    t = np.asarray(t_sec, float)
    kinds = np.asarray(kinds, "<U3")
    if h is None:
        h = np.where(np.isin(kinds, ("HW", "AG")), 1.0, -1.0)
    return Events(t, np.asarray(h, float), kinds, np.zeros(max(t.size - 1, 0), bool))


def alternating(n, t0=0.0, first="HW"):
    k = np.arange(n)
    hw = (k % 2 == 0) if first == "HW" else (k % 2 == 1)
    return t0 + k * HALF, np.where(hw, "HW", "LW")


def table(name, t_sec, kinds, heights=None, **kw) -> TableSource:
    kinds = np.asarray(kinds)
    if heights is None:
        heights = np.where(kinds == "HW", 2.0, np.where(kinds == "AG", 0.9, 0.5))
    return TableSource(name, ns(t_sec), heights, kinds, **kw)


def test_different_numbers_of_extremes():
    """B starts 3 events later and ends 2 earlier: only the shared events pair, one-to-one and in order."""
    ta, ka = alternating(14)
    tb, kb = alternating(9, t0=3 * HALF + 1800.0, first="LW")
    ia, ib, ok = pair_events(events(ta, ka), events(tb, kb), max_lag_s=8 * 3600, max_lead_s=3600)
    np.testing.assert_array_equal(ia, np.arange(3, 12))
    np.testing.assert_array_equal(ib, np.arange(9))
    assert ok.all()


def test_missing_extreme_keeps_pairs_either_side_but_breaks_the_interval():
    """B lacks one LW (two HW in a row): HW pairs on both sides, the interval across is not contiguous."""
    ta, ka = alternating(10)
    tb, kb = alternating(10, t0=2400.0)
    keep = np.r_[0:5, 6:10]
    eb = events(tb[keep], kb[keep])
    eb = Events(eb.t, eb.h, eb.kinds, np.r_[False, False, False, False, True, False, False, False])
    ia, ib, ok = pair_events(events(ta, ka), eb, max_lag_s=8 * 3600, max_lead_s=3600)
    np.testing.assert_array_equal(ia, [0, 1, 2, 3, 4, 6, 7, 8, 9])
    np.testing.assert_array_equal(ib, np.arange(9))
    assert ok.tolist() == [True, True, True, True, False, True, True, True]


def test_missing_extreme_along_the_river():
    """A table missing one LW: warned once, NaN + OUTSIDE_TABLES across the gap, the sine elsewhere."""
    ta, ka = alternating(12)
    tb, kb = alternating(12, t0=3600.0)
    keep = np.r_[0:6, 7:12]
    with pytest.warns(RiverdepthWarning) as rec:
        rt = RiverTide([table("A", ta, ka), table("B", tb[keep], kb[keep])], [0.0, L])
    assert any("missing from the table" in str(w.message) for w in rec)
    t_gap = 0.5 * (ta[6] + ta[7]) + 1800.0
    t_ok = 0.5 * (ta[2] + ta[3]) + 1800.0
    r = rt.level([0.5 * L, 0.5 * L], ns([t_gap, t_ok]))
    assert np.isnan(r.level_m[0]) and r.flags[0] == TideFlag.OUTSIDE_TABLES
    assert r.level_m[1] == pytest.approx(1.25, abs=1e-9) and r.flags[1] == TideFlag.OK  # mid-time → mean level


def test_double_low_water_at_one_gauge_only():
    """LW1, AG, LW2 at A where B has one LW: LW1 pairs with LW, the agger stays in A's curve, no NaN between."""
    # A: HW, LW1, AG, LW2, HW, LW1, AG, LW2, HW ...; B: HW, LW, HW, LW, HW (lag 1 h)
    t_a, k_a = [], []
    for c in range(4):
        base = c * 2 * HALF
        t_a += [base, base + 0.7 * HALF, base + HALF, base + 1.3 * HALF]
        k_a += ["HW", "LW1", "AG", "LW2"]
    t_a.append(8 * HALF)
    k_a.append("HW")
    tb, kb = alternating(9, t0=3600.0)
    ia, ib, ok = pair_events(events(t_a, k_a), events(tb, kb), max_lag_s=8 * 3600, max_lead_s=3600)
    np.testing.assert_array_equal(np.asarray(k_a)[ia], ["HW", "LW1"] * 4 + ["HW"])
    np.testing.assert_array_equal(ib, np.arange(9))
    assert ok.all()
    a, b = table("A", t_a, k_a), table("B", tb, kb)
    rt = RiverTide([a, b], [0.0, L])
    q = np.linspace(tb[0] + 60, t_a[-1] - 60, 3000)
    lev = rt.level(0.5 * L, ns(q)).level_m
    assert not np.isnan(lev).any()
    # continuity: close to A the level tends to A's own curve (agger included)
    near = rt.level(1e-3, ns(q)).level_m
    assert np.max(np.abs(near - a.level(ns(q)))) < 1e-3
    # the definition: (1 − w)·A(t_A) + w·B(t_B) at the same phase τ of the paired interval LW1↔LW .. HW↔HW
    t_lo, t_hi = 0.5 * (t_a[1] + tb[1]), 0.5 * (t_a[4] + tb[2])
    for tau in (0.1, 0.5, 0.9):
        t = t_lo + tau * (t_hi - t_lo)
        t_ga, t_gb = t_a[1] + tau * (t_a[4] - t_a[1]), tb[1] + tau * (tb[2] - tb[1])
        expect = 0.5 * float(a.level(ns(t_ga))) + 0.5 * float(b.level(ns(t_gb)))
        assert float(rt.level(0.5 * L, ns(t)).level_m) == pytest.approx(expect, abs=1e-6)


def test_double_low_water_at_both_gauges_pairs_the_agger_too():
    """Both gauges have LW1, AG, LW2: the agger and second low water are paired as well."""
    t_a, k_a = [], []
    for c in range(3):
        base = c * 2 * HALF
        t_a += [base, base + 0.7 * HALF, base + HALF, base + 1.3 * HALF]
        k_a += ["HW", "LW1", "AG", "LW2"]
    t_a.append(6 * HALF)
    k_a.append("HW")
    ea = events(t_a, k_a)
    eb = events(np.asarray(t_a) + 2700.0, k_a)
    ia, ib, ok = pair_events(ea, eb, max_lag_s=8 * 3600, max_lead_s=3600)
    np.testing.assert_array_equal(ia, np.arange(13))
    np.testing.assert_array_equal(ib, np.arange(13))
    assert ok.all()


def test_events_crossing_midnight_and_month_end():
    """HW at 23:40 on Feb 29 pairs with B's HW at 01:10 on Mar 1; times are continuous, not clock times."""
    t_leap = (np.datetime64("2024-02-29T23:40", "ns") - T0) / np.timedelta64(1, "s")
    ta, ka = alternating(6, t0=t_leap)
    tb, kb = alternating(6, t0=t_leap + 5400.0)
    ia, ib, ok = pair_events(events(ta, ka), events(tb, kb), max_lag_s=8 * 3600, max_lead_s=3600)
    np.testing.assert_array_equal(ia, np.arange(6))
    np.testing.assert_array_equal(ib, np.arange(6))
    rt = RiverTide([table("A", ta, ka), table("B", tb, kb)], [0.0, L])
    assert str(rt.gauges[0].times[0])[:10] == "2024-02-29" and str(rt.gauges[1].times[0])[:10] == "2024-03-01"
    # interpolated HW at w = 1/3 is at 00:10 on Mar 1 with the HW height
    t_hw = t_leap + 1800.0
    assert float(rt.level(L / 3, ns(t_hw)).level_m) == pytest.approx(2.0, abs=1e-9)


def test_typical_lag_per_class_beats_first_come_pairing():
    """HW lag 1 h, LW lag 4 h, and an early spurious B event: each event pairs with its own, not the nearest."""
    ta, ka = alternating(10)
    tb = ta + np.where(ka == "HW", 3600.0, 4 * 3600.0)
    ia, ib, ok = pair_events(events(ta, ka), events(tb, ka), max_lag_s=8 * 3600, max_lead_s=3600)
    np.testing.assert_array_equal(ia, np.arange(10))
    np.testing.assert_array_equal(ib, np.arange(10))
    # B also lists an extra LW 30 min after A's LW (a data error): the LW 4 h later is the real partner
    extra = ta[1] + 1800.0
    tb2 = np.sort(np.r_[tb, extra])
    kb2 = np.r_[ka[:1], ["LW"], ka[1:]]  # the extra LW sits between B's first HW and its real LW
    eb = events(tb2, kb2)
    ia, ib, ok = pair_events(events(ta, ka), eb, max_lag_s=8 * 3600, max_lead_s=3600)
    assert tb2[ib[1]] == pytest.approx(tb[1])


def test_no_main_events_or_no_overlap_gives_no_pairs():
    """No events at all, or all further apart than the window: nothing pairs (RiverTide then raises)."""
    ta, ka = alternating(6)
    empty = events([], [])
    assert pair_events(events(ta, ka), empty, max_lag_s=8 * 3600, max_lead_s=3600)[0].size == 0
    far = events(ta + 10 * 86400, ka)
    assert pair_events(events(ta, ka), far, max_lag_s=8 * 3600, max_lead_s=3600)[0].size == 0


def test_pairing_of_real_mahakam_tables():
    """Mahakam 2006-08-02 (shipped example): every HW and LW pairs between neighbours, contiguous."""
    from riverdepth.tide import load_tide_source

    rt = load_tide_source(TIDE_TABLES / "mahakam_2006-08-02")
    for p in rt.pairs:
        np.testing.assert_array_equal(p.index_a, [0, 1, 2])
        np.testing.assert_array_equal(p.index_b, [0, 1, 2])
        assert p.contiguous.all()
    lag = to_seconds(rt.gauges[1].times) - to_seconds(rt.gauges[0].times)
    assert np.all((lag > 1.4 * 3600) & (lag < 2.2 * 3600))
