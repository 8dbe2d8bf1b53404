"""RiverTide.level against the implementation it replaced (kept here as the reference, per gauge interval and
per source call), on small rivers with every kind of interval: tables with an asymmetric tide, a double low
water at one gauge only, a missing extreme, series/shape/secondary/constant sources, beyond hold/refuse, NaN
chainages and NaT times, sorted and shuffled queries."""

from __future__ import annotations

import warnings

import numpy as np
import pytest

from riverdepth.errors import RiverdepthWarning
from riverdepth.tide import ConstantSource, RiverTide, SecondarySource, SeriesSource, TableSource
from riverdepth.tide import river as river_module
from riverdepth.tide.river import TideFlag
from riverdepth.tide.sources import DEFAULT_SIGMA_M, interval_index
from riverdepth.utc import to_seconds
from tests.tide.test_halfwave_and_river import L, _m2m4, _m2m4_gauge, ns
from tests.tide.test_pairing import HALF, alternating, table


# ------------------------------------------------------------------ the present implementation (2026-12, 5b15351)

def ref_phase_sigma(src: TableSource, t):
    ev = src.events
    i, inside = interval_index(t, ev.t)
    with np.errstate(invalid="ignore", divide="ignore"):
        tau = np.clip((t - ev.t[i]) / (ev.t[i + 1] - ev.t[i]), 0.0, 1.0)
    sigma = np.hypot(src._peak_sigma()[i] * np.sin(np.pi * tau), DEFAULT_SIGMA_M["tables_extreme_m"])
    return np.where(inside & ~ev.gap[i], sigma, np.nan)


def ref_sigma(src, t):
    if isinstance(src, TableSource) and src._sigma_override is None and src.method == "tables":
        return ref_phase_sigma(src, t)
    return np.where(np.isfinite(src._level_s(t)), src.sigma_m, np.nan)


def ref_between(rt: RiverTide, k, t, w):
    sa, sb = rt.sources[k], rt.sources[k + 1]
    iv = rt._intervals[k]
    if iv["blend"]:
        return ((1.0 - w) * sa._level_s(t) + w * sb._level_s(t),
                (1.0 - w) * ref_sigma(sa, t) + w * ref_sigma(sb, t))
    n_ev = iv["ta"].size
    c_hi = np.searchsorted(iv["hi"], t, side="right")
    c_lo = np.searchsorted(iv["lo"], t, side="right")
    width = min(n_ev, int((c_lo - c_hi).max(initial=0)) + 2)
    start = np.clip(c_hi - 1, 0, n_ev - width)
    cols = start[:, None] + np.arange(width)
    tr = iv["ta"][cols] + w[:, None] * iv["dt"][cols]
    jl = np.clip((tr <= t[:, None]).sum(axis=1) - 1, 0, width - 2)
    j = start + jl
    t_lo = iv["ta"][j] + w * iv["dt"][j]
    t_hi = iv["ta"][j + 1] + w * iv["dt"][j + 1]
    inside = (t >= tr[:, 0]) & (t <= tr[:, -1])
    tau = (t - t_lo) / (t_hi - t_lo)
    t_a = iv["ta"][j] + tau * (iv["ta"][j + 1] - iv["ta"][j])
    t_b = iv["tb"][j] + tau * (iv["tb"][j + 1] - iv["tb"][j])
    level = (1.0 - w) * sa._level_s(t_a) + w * sb._level_s(t_b)
    sigma = (1.0 - w) * ref_sigma(sa, t_a) + w * ref_sigma(sb, t_b)
    ok = inside & iv["ok"][j]
    return np.where(ok, level, np.nan), np.where(ok, sigma, np.nan)


def ref_level(rt: RiverTide, s, t_ns):
    s = np.asarray(s, float)
    t = to_seconds(t_ns)
    n = s.size
    level = np.full(n, np.nan)
    flags = np.zeros(n, dtype=np.uint8)
    ga = np.full(n, -1, dtype=np.intp)
    gb = np.full(n, -1, dtype=np.intp)
    w = np.full(n, np.nan)
    sigma_method = np.full(n, np.nan)
    dist_km = np.full(n, np.nan)
    k_per_km = np.full(n, rt.sigma_per_km)
    ch = rt.chainages_m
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
        dist_km[idx] = np.abs(s[idx] - ch[gi]) / 1000.0
        k_per_km[idx] = rt.sigma_beyond_per_km
        if rt.beyond == "hold" and idx.size:
            level[idx] = rt.sources[gi]._level_s(t[idx])
            sigma_method[idx] = ref_sigma(rt.sources[gi], t[idx])
    if last == 0:
        ga[inner] = gb[inner] = 0
        w[inner] = 0.0
        dist_km[inner] = 0.0
        level[inner] = rt.sources[0]._level_s(t[inner])
        sigma_method[inner] = ref_sigma(rt.sources[0], t[inner])
    elif inner.size:
        k = np.clip(np.searchsorted(ch, s[inner], side="right") - 1, 0, last - 1)
        order = np.argsort(k, kind="stable")
        inner, k = inner[order], k[order]
        bounds = np.flatnonzero(np.diff(k)) + 1
        for idx, kk in zip(np.split(inner, bounds), k[np.r_[0, bounds]]):
            kk = int(kk)
            wi = (s[idx] - ch[kk]) / (ch[kk + 1] - ch[kk])
            ga[idx], gb[idx], w[idx] = kk, kk + 1, wi
            dist_km[idx] = np.minimum(s[idx] - ch[kk], ch[kk + 1] - s[idx]) / 1000.0
            at_a, at_b = wi == 0.0, wi == 1.0
            mid = ~(at_a | at_b)
            out, sig = np.full(idx.size, np.nan), np.full(idx.size, np.nan)
            if mid.any():
                out[mid], sig[mid] = ref_between(rt, kk, t[idx[mid]], wi[mid])
            for sel, g in ((at_a, kk), (at_b, kk + 1)):
                if sel.any():
                    out[sel] = rt.sources[g]._level_s(t[idx[sel]])
                    sig[sel] = ref_sigma(rt.sources[g], t[idx[sel]])
            level[idx], sigma_method[idx] = out, sig
    computed = finite & ~((below | above) & (rt.beyond == "refuse"))
    flags[computed & np.isnan(level)] |= np.uint8(TideFlag.OUTSIDE_TABLES)
    unc = np.hypot(sigma_method, k_per_km * dist_km)
    unc = np.where(np.isfinite(level), unc, np.nan)
    return level, flags, ga, gb, w, unc


# ------------------------------------------------------------------ rivers and queries

def _m2m4_river(**kw):
    """Four gauges of an asymmetric (M2 + M4) progressive tide, tables."""
    s = [0.0, 0.3 * L, 0.55 * L, L]
    return RiverTide([_m2m4_gauge(f"G{i}", c) for i, c in enumerate(s)], s, **kw)


def _double_lw_river():
    t_a, k_a = [], []
    for c in range(6):
        base = c * 2 * HALF
        t_a += [base, base + 0.7 * HALF, base + HALF, base + 1.3 * HALF]
        k_a += ["HW", "LW1", "AG", "LW2"]
    t_a.append(12 * HALF)
    k_a.append("HW")
    tb, kb = alternating(13, t0=3600.0)
    tc, kc = alternating(13, t0=5400.0)
    return RiverTide([table("A", t_a, k_a), table("B", tb, kb), table("C", tc, kc, sigma_m=0.07)],
                     [0.0, 12_000.0, 30_000.0])


def _gap_river():
    ta, ka = alternating(16)
    tb, kb = alternating(16, t0=3600.0)
    keep = np.r_[0:6, 7:16]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RiverdepthWarning)
        return RiverTide([table("A", ta, ka), table("B", tb[keep], kb[keep])], [0.0, L], beyond="refuse")


def _mixed_river():
    t_ext = np.arange(16) * HALF
    k = np.where(np.arange(16) % 2 == 0, "HW", "LW")
    h = np.where(k == "HW", 2.1, 0.4)
    a = TableSource("A", ns(t_ext), h, k)
    ts = np.arange(-3600.0, 16 * HALF + 3600.0, 600.0)
    series = SeriesSource("B", ns(ts), 1.25 + 0.85 * np.cos(np.pi * (ts - 2400.0) / HALF))
    sec = SecondarySource("C", a, hw_time_offset_min=95, lw_time_offset_min=130, hw_height_ratio=0.9,
                          lw_height_ratio=1.1)
    return RiverTide([a, series, sec, ConstantSource("Weir", 1.7)], [0.0, 9000.0, 21_000.0, 33_000.0])


def _queries(rt, n, rng, sort):
    """Random points (shuffled or time-sorted), or a boat's track up and down the river (time-sorted)."""
    lo, hi = rt.chainages_m[0], rt.chainages_m[-1]
    span = hi - lo
    a, b = to_seconds(rt.span[0]), to_seconds(rt.span[1])
    t = rng.uniform(a - 0.1 * (b - a), b + 0.1 * (b - a), n)
    if sort:
        t.sort()
    if sort == "track":  # blocks of pings inside one gauge interval and between two events
        s = lo + span * (0.5 - 0.6 * np.cos(2 * np.pi * np.linspace(0, 1.5, n)))
    else:
        s = rng.uniform(lo - 0.1 * span, hi + 0.1 * span, n)
    s[rng.integers(0, n, 20)] = rng.choice(rt.chainages_m, 20)  # exactly at gauges
    s[rng.integers(0, n, 5)] = np.nan
    t_ns = ns(t - to_seconds(ns(0.0)))
    t_ns[rng.integers(0, n, 5)] = np.datetime64("NaT")
    return s, t_ns


@pytest.mark.parametrize("river", [_m2m4_river, lambda: _m2m4_river(beyond="refuse"), _double_lw_river,
                                   _gap_river, _mixed_river], ids=["m2m4", "m2m4-refuse", "double-lw", "gap", "mixed"])
@pytest.mark.parametrize("sort", [True, False, "track"], ids=["sorted", "shuffled", "track"])
@pytest.mark.parametrize("block", [1 << 15, 3000], ids=["one-block", "blocks"])
def test_level_equals_the_previous_implementation(river, sort, block, monkeypatch):
    monkeypatch.setattr(river_module, "_BLOCK", block)
    rt = river()
    s, t = _queries(rt, 20_000, np.random.default_rng(13), sort)
    level, flags, ga, gb, w, unc = ref_level(rt, s, t)
    r = rt.level(s, t)
    assert np.isfinite(level).mean() > 0.5
    np.testing.assert_array_equal(r.flags, flags)
    np.testing.assert_array_equal(r.gauge_a, ga)
    np.testing.assert_array_equal(r.gauge_b, gb)
    np.testing.assert_array_equal(r.w, w)
    # between two sine tables the half-waves now take the phase τ directly instead of the time t_A at that
    # phase, and sin(πτ) comes from the level's sine: the same up to the round-off of float seconds since
    # 1970 (ulp 0.24 µs × a slope of 1.4e-4 m/s = 3.4e-11 m)
    np.testing.assert_allclose(r.level_m, level, rtol=0, atol=5e-11, equal_nan=True)
    np.testing.assert_allclose(r.uncertainty_m, unc, rtol=0, atol=1e-11, equal_nan=True)


def test_level_keeps_shapes_and_sigma_matches_phase_sigma():
    rt = _m2m4_river()
    s, t = _queries(rt, 600, np.random.default_rng(3), True)
    r = rt.level(s.reshape(20, 30), t.reshape(20, 30))
    assert r.level_m.shape == r.uncertainty_m.shape == (20, 30)
    ref = ref_level(rt, s, t)
    np.testing.assert_allclose(r.level_m.ravel(), ref[0], rtol=0, atol=5e-11, equal_nan=True)
    g = rt.sources[1]
    q = to_seconds(t)
    np.testing.assert_allclose(g.phase_sigma(q), ref_phase_sigma(g, q), rtol=0, atol=1e-11, equal_nan=True)
    assert np.isfinite(_m2m4(0.0, q[np.isfinite(q)])).all()


def test_track_blocks_take_the_one_interval_path(monkeypatch):
    """On a track most blocks lie inside one gauge interval and between two events: the shortcut is taken."""
    monkeypatch.setattr(river_module, "_BLOCK", 500)
    rt = _m2m4_river()
    s, t = _queries(rt, 20_000, np.random.default_rng(5), "track")
    s[:] = np.where(np.isnan(s), 0.5 * L, s)
    t[np.isnat(t)] = t[0]
    t = np.sort(t)
    calls = []
    between = rt._between
    monkeypatch.setattr(rt, "_between", lambda k, tt, ww: calls.append(tt.size) or between(k, tt, ww))
    r = rt.level(s, t)
    assert sum(c == 500 for c in calls) > 10
    np.testing.assert_allclose(r.level_m, ref_level(rt, s, t)[0], rtol=0, atol=5e-11, equal_nan=True)
