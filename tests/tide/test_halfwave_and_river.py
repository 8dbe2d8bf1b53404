"""Tests for riverdepth.tide: sine half-wave and along-river interpolation, against analytic tides."""

from __future__ import annotations

import csv
import datetime as dt

import numpy as np
import pytest

from riverdepth.errors import RiverdepthWarning, TideError
from riverdepth.io.tides import Gauge, parse_utc
from riverdepth.tide import RiverTide, TideFlag, halfwave_level, halfwave_level_rows
from tests.paths import SHARED_DATA

DATA = SHARED_DATA
T0 = np.datetime64("2024-03-01T00:00:00", "ns")
OMEGA = 2 * np.pi / (12.4206 * 3600.0)  # M2, rad/s


def ns(sec) -> np.ndarray:
    """Float seconds after T0 → datetime64[ns] (rounded to the ns)."""
    return T0 + np.round(np.asarray(sec, float) * 1e9).astype(np.int64).astype("timedelta64[ns]")


def sec(t) -> np.ndarray:
    """datetime64[ns] → float seconds after T0."""
    return (np.asarray(t, "datetime64[ns]") - T0).astype(np.int64) / 1e9


def make_gauge(name, t_sec, heights, kinds, source="") -> Gauge:
    return Gauge(name, 0.0, 0.0, "CD", ns(t_sec), np.asarray(heights, float), np.asarray(kinds), source=source)


# --- progressive single-constituent tide: h(s, t) = m(s) + A(s) cos(ω (t − τ(s))), all linear in s ---
L = 40_000.0  # m between the two gauges


def prog_params(s):
    s = np.asarray(s, float)
    return 1.2 + 0.3 * s / L, 1.0 - 0.35 * s / L, 2.5 * 3600.0 * s / L  # mean, amplitude, lag (s)


def prog_truth(s, t_sec):
    m, a, tau = prog_params(s)
    return m + a * np.cos(OMEGA * (t_sec - tau))


def prog_gauge(name, s, k0=0, k1=20) -> Gauge:
    """Extremes of the progressive tide at chainage s: HW at k even, LW at k odd."""
    m, a, tau = prog_params(s)
    k = np.arange(k0, k1)
    even = k % 2 == 0
    return make_gauge(name, tau + k * np.pi / OMEGA, m + np.where(even, a, -a), np.where(even, "HW", "LW"))


def two_gauge_river(**kw) -> RiverTide:
    return RiverTide([prog_gauge("A", 0.0), prog_gauge("B", L)], [0.0, L], **kw)


# ================================================================================ half-wave at one gauge

def test_halfwave_reproduces_extremes_and_midpoint():
    """At each extreme the level is the extreme's height; at the mid-time it is the mean m."""
    tx = np.array([0.0, 6.1, 12.5, 18.4]) * 3600
    hx = np.array([1.9, 0.4, 2.1, 0.2])
    np.testing.assert_allclose(halfwave_level(tx, tx, hx), hx, rtol=0, atol=1e-14)  # exact to rounding
    mid = 0.5 * (tx[:-1] + tx[1:])
    np.testing.assert_allclose(halfwave_level(mid, tx, hx), 0.5 * (hx[:-1] + hx[1:]), atol=1e-12)


def test_halfwave_monotonic_between_extremes():
    """Between a LW and the next HW the curve only rises, between a HW and the next LW it only falls."""
    tx = np.array([0.0, 5.2, 12.9, 18.0]) * 3600
    hx = np.array([2.0, 0.1, 1.7, 0.6])
    for i in range(3):
        t = np.linspace(tx[i], tx[i + 1], 2001)
        d = np.diff(halfwave_level(t, tx, hx))
        assert np.all(np.sign(hx[i + 1] - hx[i]) * d > 0)


def test_halfwave_is_exact_for_a_pure_sinusoid():
    """h = 1 + cos(ωt) with its exact extremes is reproduced to 1e-9 m everywhere (floats and datetime64)."""
    k = np.arange(0, 9)
    tx = k * np.pi / OMEGA
    hx = 1 + np.cos(OMEGA * tx)
    t = np.linspace(tx[0], tx[-1], 50_001)
    assert np.max(np.abs(halfwave_level(t, tx, hx) - (1 + np.cos(OMEGA * t)))) < 1e-9
    lev = halfwave_level(ns(t), ns(tx), hx)
    assert np.max(np.abs(lev - (1 + np.cos(OMEGA * sec(ns(t)))))) < 1e-9


def test_halfwave_outside_is_nan_and_shapes_follow_input():
    """Outside [first, last] extreme (and for NaT) the level is NaN; scalar in → 0-d out, 2-D kept."""
    tx, hx = ns([0.0, 21600.0]), [2.0, 0.0]
    out = halfwave_level(ns([-1.0, 0.0, 21600.0, 21601.0]), tx, hx)
    np.testing.assert_array_equal(np.isnan(out), [True, False, False, True])
    assert np.isnan(halfwave_level(np.datetime64("NaT", "ns"), tx, hx))
    assert halfwave_level("2024-03-01T03:00Z", tx, hx).shape == ()
    assert float(halfwave_level("2024-03-01T03:00Z", tx, hx)) == pytest.approx(1.0, abs=1e-12)
    assert halfwave_level(ns(np.full((3, 4), 100.0)), tx, hx).shape == (3, 4)


def test_halfwave_rejects_bad_extremes():
    """Unsorted extremes, mismatched lengths and float-vs-datetime mixes raise TideError."""
    with pytest.raises(TideError, match="strictly increasing"):
        halfwave_level(1.0, [0.0, 5.0, 5.0], [1, 0, 1])
    with pytest.raises(TideError, match="equal length"):
        halfwave_level(1.0, [0.0, 5.0], [1, 0, 1])
    with pytest.raises(TideError, match="numbers or both as datetime64"):
        halfwave_level(ns(1.0), [0.0, 5.0], [1, 0])


def test_halfwave_rows_matches_single_sequence():
    """Per-row sequences give the same level as the single-sequence search, NaN outside each row."""
    tx = np.array([0.0, 6.0, 12.5, 18.2, 24.9]) * 3600
    hx = np.array([2.0, 0.3, 1.8, 0.5, 2.1])
    rng = np.random.default_rng(1)
    shift = rng.uniform(0, 3600, 500)
    t = rng.uniform(-3600, 26 * 3600, 500)
    rows = halfwave_level_rows(t, tx[None, :] + shift[:, None], np.broadcast_to(hx, (500, 5)))
    single = np.array([halfwave_level(ti - si, tx, hx) for ti, si in zip(t, shift)])
    np.testing.assert_allclose(rows, single, atol=1e-12, equal_nan=True)
    assert np.isnan(rows).any() and not np.isnan(rows).all()
    with pytest.raises(TideError, match="row"):
        halfwave_level_rows([1.0], [[0.0, 0.0, 5.0]], [[1, 0, 1]])


# ================================================================================ between gauges

def test_progressive_sinusoid_is_exact_between_gauges():
    """Lag, amplitude and mean linear in chainage: interpolated level equals the analytic tide to 1e-9 m."""
    rt = two_gauge_river()
    rng = np.random.default_rng(2)
    n = 20_000
    s = rng.uniform(0, L, n)
    t = rng.uniform(3 * 3600, 4 * 86400, n)  # inside every chainage's paired span, crosses midnights
    tq = ns(t)
    r = rt.level(s, tq)
    err = r.level_m - prog_truth(s, sec(tq))
    assert np.all(r.flags == TideFlag.OK)
    assert np.max(np.abs(err)) < 1e-9
    np.testing.assert_allclose(r.w, s / L, rtol=0, atol=1e-15)
    assert np.all((r.gauge_a == 0) & (r.gauge_b == 1))


def test_at_gauges_level_equals_gauge_curve():
    """At the gauges' chainages the river level is the gauge's own half-wave curve (w = 0 and w = 1)."""
    rt = two_gauge_river()
    t = ns(np.linspace(3 * 3600, 86400 * 3, 777))
    np.testing.assert_allclose(rt.level(0.0, t).level_m, rt.at_gauge("A", t), atol=1e-12)
    np.testing.assert_allclose(rt.level(L, t).level_m, rt.at_gauge("B", t), atol=1e-12)


def _m2m4(s, t_sec):
    """M2 + M4 progressive tide, M4 with its own lag: asymmetric, so the sine half-wave is not exact."""
    a2, tau2 = 1.0 - 0.2 * s / L, 2.0 * 3600 * s / L
    a4, tau4 = 0.08 + 0.04 * s / L, 2.6 * 3600 * s / L
    return 1.5 + a2 * np.cos(OMEGA * (t_sec - tau2)) + a4 * np.cos(2 * OMEGA * (t_sec - tau4) - 0.7)


def _m2m4_gauge(name, s, days=3.0) -> Gauge:
    """Extremes of the M2+M4 tide found by bisection on the sign of dh/dt (to ~1e-9 s)."""
    def dh(t):
        return _m2m4(s, t + 0.5) - _m2m4(s, t - 0.5)

    g = np.arange(0.0, days * 86400, 60.0)
    d = dh(g)
    i = np.flatnonzero(np.sign(d[:-1]) != np.sign(d[1:]))
    lo, hi = g[i], g[i + 1]
    sign_lo = np.sign(dh(lo))
    for _ in range(40):
        mid = 0.5 * (lo + hi)
        left = np.sign(dh(mid)) == sign_lo
        lo, hi = np.where(left, mid, lo), np.where(left, hi, mid)
    te = 0.5 * (lo + hi)
    return make_gauge(name, te, _m2m4(s, te), np.where(sign_lo > 0, "HW", "LW"))


def test_m2m4_error_is_small_but_not_zero():
    """With M2+M4 the method is not exact: RMS error is of the order of the M4 amplitude at every chainage."""
    rt = RiverTide([_m2m4_gauge("A", 0.0), _m2m4_gauge("B", L)], [0.0, L])
    t = np.arange(0.5 * 86400, 2.5 * 86400, 120.0)
    rms = {}
    for s in (0.0, 0.25 * L, 0.5 * L, 0.75 * L, L):
        r = rt.level(np.full(t.size, s), ns(t))
        assert not np.isnan(r.level_m).any()
        rms[s] = float(np.sqrt(np.mean((r.level_m - _m2m4(s, sec(ns(t)))) ** 2)))
    print("M2+M4 RMS error (m) by chainage:", {f"{k / 1000:g} km": round(v, 4) for k, v in rms.items()})
    # the half-wave cannot carry the M4 shape: for M4 in phase with M2 the error is a4·(1 − cos 2x), RMS 1.22·a4
    a4 = {s: 0.08 + 0.04 * s / L for s in rms}
    assert all(0.25 * a4[s] < v < 1.25 * a4[s] for s, v in rms.items())
    # interpolating between gauges adds little to the half-wave's own shape error at the gauges
    assert rms[0.5 * L] < 1.2 * max(rms[0.0], rms[L])


# ================================================================================ pairing

def test_unpaired_first_downstream_event_is_dropped():
    """A's first two events precede B's table: they have no partner, are dropped, and nothing crashes."""
    rt = RiverTide([prog_gauge("A", 0.0, 0, 10), prog_gauge("B", L, 2, 10)], [0.0, L])
    p = rt.pairs[0]
    np.testing.assert_array_equal(p.index_a, np.arange(2, 10))
    np.testing.assert_array_equal(p.index_b, np.arange(0, 8))
    assert p.contiguous.all()
    t = np.linspace(sec(rt.span[0]), sec(rt.span[1]), 5000)
    r = rt.level(0.4 * L, ns(t))
    assert np.max(np.abs(r.level_m - prog_truth(0.4 * L, sec(ns(t))))) < 1e-9
    early = rt.level(0.4 * L, ns(3600.0))  # covered at A alone, not by any paired event
    assert np.isnan(early.level_m) and early.flags == TideFlag.OUTSIDE_TABLES


def test_pairing_across_midnight():
    """A HW at 23:10 at A pairs with B's HW at 01:10 the next day; levels around midnight are exact."""
    m, a = 1.0, 0.9

    def gauge(name, t_hw):  # HW, LW, HW, LW ... from t_hw (s after T0)
        k = np.arange(6)
        return make_gauge(name, t_hw + k * np.pi / OMEGA, m + a * np.where(k % 2 == 0, 1, -1),
                          np.where(k % 2 == 0, "HW", "LW"))

    t_a = 23 * 3600 + 600.0
    rt = RiverTide([gauge("A", t_a), gauge("B", t_a + 7200.0)], [0.0, L])
    np.testing.assert_array_equal(rt.pairs[0].index_a, np.arange(6))
    assert str(rt.gauges[1].times[0])[:10] == "2024-03-02"
    s = 0.25 * L  # interpolated HW at 23:40
    t = np.linspace(23.75 * 3600, 26.5 * 3600, 1001)  # 23:45 .. 02:30
    truth = m + a * np.cos(OMEGA * (sec(ns(t)) - t_a - 1800.0))
    r = rt.level(s, ns(t))
    assert np.all(r.flags == TideFlag.OK) and np.max(np.abs(r.level_m - truth)) < 1e-9


def test_different_numbers_of_extremes_and_negative_lag():
    """B has fewer extremes than A and peaks 30 min earlier (within max_lead_h): pairs match, exact inside."""
    k = np.arange(0, 12)
    even = k % 2 == 0
    ga = make_gauge("A", 3600.0 + k * np.pi / OMEGA, 1 + np.where(even, 1.0, -1.0), np.where(even, "HW", "LW"))
    kb = k[3:9]
    gb = make_gauge("B", 1800.0 + kb * np.pi / OMEGA, 1 + np.where(kb % 2 == 0, 0.8, -0.8),
                    np.where(kb % 2 == 0, "HW", "LW"))
    rt = RiverTide([gb, ga], [L, 0.0])  # given out of chainage order on purpose
    assert [g.name for g in rt.gauges] == ["A", "B"]
    np.testing.assert_array_equal(rt.pairs[0].index_a, np.arange(3, 9))
    np.testing.assert_array_equal(rt.pairs[0].index_b, np.arange(6))
    s = 0.25 * L
    t = np.linspace(sec(rt.span[0]), sec(rt.span[1]), 3001)
    amp, lag = 1.0 - 0.2 * 0.25, 3600.0 - 1800.0 * 0.25
    truth = 1 + amp * np.cos(OMEGA * (sec(ns(t)) - lag))
    assert np.max(np.abs(rt.level(s, ns(t)).level_m - truth)) < 1e-9


def test_middle_gap_warns_and_is_flagged():
    """An HW/LW missing mid-table at B: warning; levels across the gap NaN + OUTSIDE_TABLES, rest exact."""
    gb = prog_gauge("B", L, 0, 10)
    keep = np.r_[0:4, 6:10]
    gb = Gauge("B", 0, 0, "CD", gb.times[keep], gb.heights[keep], gb.kinds[keep])
    with pytest.warns(RiverdepthWarning, match="no partner"):
        rt = RiverTide([prog_gauge("A", 0.0), gb], [0.0, L])
    assert list(rt.pairs[0].contiguous) == [True, True, True, False, True, True, True]
    ta = sec(rt.gauges[0].times)
    t_gap, t_ok = 0.5 * (ta[4] + ta[5]), 0.5 * (ta[1] + ta[2])
    r = rt.level([0.5 * L, 0.5 * L], ns([t_gap, t_ok]))
    assert np.isnan(r.level_m[0]) and r.flags[0] == TideFlag.OUTSIDE_TABLES
    assert abs(r.level_m[1] - prog_truth(0.5 * L, sec(ns(t_ok)))) < 1e-9 and r.flags[1] == TideFlag.OK


def test_no_shared_events_raises():
    """Tables whose events lie further apart than max_lag_h cannot be paired: TideError names both gauges."""
    with pytest.raises(TideError, match="'A'.*'B'.*share 0 tidal event"):
        RiverTide([prog_gauge("A", 0.0), prog_gauge("B", L)], [0.0, L], max_lag_h=1.0)


# ================================================================================ validation

def test_two_high_waters_in_a_row_raise_naming_file_and_times():
    """Two HW in a row: TideError naming the gauge, its file and both times."""
    g = make_gauge("Bad", [0.0, 3 * 3600, 9 * 3600], [1.5, 1.6, 0.2], ["HW", "HW", "LW"], source="tides/Bad.csv")
    with pytest.raises(TideError, match=r"'Bad' \(tides/Bad\.csv\): two HW in a row at "
                                        r"2024-03-01T00:00:00.*Z and 2024-03-01T03:00:00.*Z"):
        RiverTide([g], [0.0])


def test_other_bad_tables_and_arguments_raise():
    """HW below LW, shared chainages, missing chainage, unknown beyond and number times raise TideError."""
    with pytest.raises(TideError, match="higher than"):
        RiverTide([make_gauge("X", [0.0, 6 * 3600], [0.5, 0.9], ["HW", "LW"])], [0.0])
    with pytest.raises(TideError, match="share chainage"):
        RiverTide([prog_gauge("A", 0.0), prog_gauge("B", L)], [5.0, 5.0])
    with pytest.raises(TideError, match="no chainage"):
        RiverTide([prog_gauge("A", 0.0), prog_gauge("B", L)])
    with pytest.raises(TideError, match="'hold' or 'refuse'"):
        two_gauge_river(beyond="extrapolate")
    with pytest.raises(TideError, match="numbers"):
        two_gauge_river().level(100.0, 1.7e9)
    with pytest.raises(TideError, match="no gauge 'C'"):
        two_gauge_river().at_gauge("C", T0)


# ================================================================================ beyond, outside, inputs

def test_beyond_hold_and_refuse():
    """Beyond the ends: hold gives the end gauge's curve, refuse NaN; both flag BEYOND_GAUGES only."""
    t = ns(np.linspace(4 * 3600, 86400, 50))
    hold = two_gauge_river(beyond="hold")
    up = hold.level(L + 5000.0, t)
    np.testing.assert_array_equal(up.level_m, hold.at_gauge("B", t))
    assert np.all(up.flags == TideFlag.BEYOND_GAUGES) and np.all(up.gauge_a == 1) and np.all(up.w == 0)
    down = hold.level(-10.0, t)
    np.testing.assert_array_equal(down.level_m, hold.at_gauge("A", t))
    assert np.all(down.gauge_b == 0)
    ref = two_gauge_river(beyond="refuse").level([-10.0, L + 1.0, 0.5 * L], t[:1])
    np.testing.assert_array_equal(np.isnan(ref.level_m), [True, True, False])
    np.testing.assert_array_equal(ref.flags, [TideFlag.BEYOND_GAUGES, TideFlag.BEYOND_GAUGES, TideFlag.OK])


def test_outside_tables_and_bad_points_are_flagged_not_dropped():
    """Times outside the tables, NaT and NaN chainage give NaN with the right flag; output length kept."""
    rt = two_gauge_river()
    s = [0.5 * L, 0.5 * L, 0.5 * L, np.nan, L + 1.0]
    t = np.array([ns(-3600.0), ns(30 * 86400.0), np.datetime64("NaT"), ns(36000.0), ns(-3600.0)],
                 dtype="datetime64[ns]")
    r = rt.level(s, t)
    assert r.level_m.shape == (5,) and np.isnan(r.level_m).all()
    out, beyond = TideFlag.OUTSIDE_TABLES, TideFlag.BEYOND_GAUGES
    np.testing.assert_array_equal(r.flags, [out, out, out, beyond, beyond | out])
    assert r.gauge_a[3] == -1 and np.isnan(r.w[3])


def test_input_kinds_lists_scalars_arrays():
    """Scalars give 0-d results; lists, strings, aware datetimes and arrays broadcast to the same values."""
    rt = two_gauge_river()
    t = ns(12 * 3600.0)
    ref = prog_truth(10_000.0, sec(t))
    r0 = rt.level(10_000.0, t)
    assert r0.level_m.shape == () and abs(float(r0.level_m) - ref) < 1e-9
    iso = "2024-03-01T12:00:00Z"
    aware = dt.datetime(2024, 3, 1, 20, 0, tzinfo=dt.timezone(dt.timedelta(hours=8)))  # 12:00 UTC
    for when in (iso, aware, [iso, iso], np.array([t, t]), "2024-03-01T14:00+02:00"):
        lev = rt.level(10_000, when).level_m
        np.testing.assert_allclose(lev, ref, atol=1e-9)
    grid = rt.level(np.array([[1e3], [2e3], [3e3]]), ns([4e4, 5e4, 6e4, 7e4]))
    assert grid.level_m.shape == grid.flags.shape == grid.w.shape == (3, 4)
    np.testing.assert_allclose(grid.level_m, prog_truth(np.array([[1e3], [2e3], [3e3]]),
                                                        sec(ns([4e4, 5e4, 6e4, 7e4]))), atol=1e-9)
    with pytest.raises(TideError, match="chainage_m"):
        rt.level(["upstream"], t)


def test_span_is_covered_everywhere():
    """span is where every chainage has a level: inside it nothing is NaN, just outside some point is."""
    rt = RiverTide([prog_gauge("A", 0.0, 0, 8), prog_gauge("B", L, 0, 7)], [0.0, L])
    assert rt.span == (rt.gauges[1].times[0], rt.gauges[0].times[6])  # B lags A; A's 8th event is unpaired
    s = np.linspace(0, L, 101)
    for edge in rt.span:
        assert not np.isnan(rt.level(s, edge).level_m).any()
    assert np.isnan(rt.level(s, rt.span[0] - np.timedelta64(1, "s")).level_m).any()
    # just after the span, points next to A (w > 0) have no paired event left; at A itself its own curve goes on
    after = rt.level([0.0, 1.0, 0.5 * L], rt.span[1] + np.timedelta64(1, "s")).level_m
    np.testing.assert_array_equal(np.isnan(after), [False, True, False])


def test_level_at_200k_points_equals_the_prediction():
    """200,000 points over a day with 4 gauges (a month of tables each): every level equals the analytic one."""
    gauges = [prog_gauge(f"G{i}", i * L / 3, -2, 60) for i in range(4)]
    rt = RiverTide(gauges, [i * L / 3 for i in range(4)])
    rng = np.random.default_rng(3)
    n = 200_000
    s = rng.uniform(-1000, L + 1000, n)
    t = ns(np.sort(rng.uniform(5 * 86400, 6 * 86400, n)))
    r = rt.level(s, t)
    inside = (s >= 0) & (s <= L)
    assert np.max(np.abs(r.level_m[inside] - prog_truth(s[inside], sec(t[inside])))) < 1e-9


# ================================================================================ Mahakam worked example

def _mahakam():
    ext = DATA / "mahakam" / "tide_extremes_2006-08-02.csv"
    cl = DATA / "mahakam" / "centreline_points.csv"
    if not (ext.exists() and cl.exists()):
        pytest.skip(f"Mahakam example data not found under {DATA / 'mahakam'}")
    from pyproj import Transformer

    with open(cl, newline="") as fh:
        rows = list(csv.DictReader(fh))
    x, y = Transformer.from_crs("EPSG:4326", "EPSG:32750", always_xy=True).transform(
        [float(r["longitude_deg"]) for r in rows], [float(r["latitude_deg"]) for r in rows])
    chain = dict(zip((r["name"] for r in rows), np.r_[0.0, np.cumsum(np.hypot(np.diff(x), np.diff(y)))]))
    with open(ext, newline="") as fh:
        ev = list(csv.DictReader(fh))
    gauges = []
    for name in dict.fromkeys(r["gauge"] for r in ev):
        mine = [r for r in ev if r["gauge"] == name]
        gauges.append(Gauge(name, 0.0, 0.0, "CD", np.array([parse_utc(r["time_utc"]) for r in mine]),
                            np.array([float(r["height_m"]) for r in mine]), np.array([r["kind"] for r in mine]),
                            source=str(ext)))
    return RiverTide(gauges, [chain[g.name] for g in gauges]), chain


def test_mahakam_level_at_41_543_km():
    """Mahakam 2006-08-02 03:28Z at 41.543 km: between MuaraPegah and TanjungDewa, next to TanjungDewa's curve."""
    rt, chain = _mahakam()
    when = "2006-08-02T03:28:00Z"
    r = rt.level(41_543.0, when)
    print(f"Mahakam chainages (m): { {g.name: round(float(c), 1) for g, c in zip(rt.gauges, rt.chainages_m)} }; "
          f"level at 41.543 km, {when}: {float(r.level_m):.4f} m, flags {int(r.flags)}, "
          f"gauges {int(r.gauge_a)}-{int(r.gauge_b)}, w {float(r.w):.6f}; span {rt.span}")
    assert [g.name for g in rt.gauges] == ["MuaraPegah", "TanjungDewa", "Samarinda"]
    assert 41_543.0 < chain["TanjungDewa"] and r.flags == TideFlag.OK
    assert (int(r.gauge_a), int(r.gauge_b)) == (0, 1) and float(r.w) == pytest.approx(41_543 / chain["TanjungDewa"])
    # w ≈ 0.9999: the level is within 1 mm of TanjungDewa's own curve (its HW 1.49 m was at 03:05:37Z)
    assert abs(float(r.level_m) - float(rt.at_gauge("TanjungDewa", when))) < 1e-3
    assert 1.44 < float(r.level_m) < 1.49
    # the tables' extremes are reproduced at the gauges' chainages
    for g, c in zip(rt.gauges, rt.chainages_m):
        np.testing.assert_allclose(rt.level(c, g.times).level_m, g.heights, atol=1e-12)
    past = rt.level(chain["Samarinda"] + 1000.0, "2006-08-02T12:00Z")
    assert past.flags == TideFlag.BEYOND_GAUGES
    assert float(past.level_m) == pytest.approx(float(rt.at_gauge("Samarinda", "2006-08-02T12:00Z")))
