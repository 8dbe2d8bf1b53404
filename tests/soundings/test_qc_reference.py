"""The QC filters' later iterations (recomputed only near what the previous one found) and the passes' names
against the implementations they replaced, kept here as the reference."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from riverdepth.soundings import qc
from riverdepth.soundings.passes import assign_passes


def ref_multiple_echoes(time, depth, usable, *, draft=0.0, window_s=20.0, tolerance=0.15, iterations=3):
    time = np.asarray(time, "datetime64[ns]")
    timed = np.flatnonzero(~np.isnat(time))
    order = timed[np.argsort(time[timed], kind="stable")]
    d = np.asarray(depth, float)[order]
    use = np.asarray(usable, bool)[order]
    found = np.zeros(d.shape, bool)
    index = pd.DatetimeIndex(time[order])
    for _ in range(iterations):
        series = pd.Series(np.where(use & ~found, d, np.nan), index=index)
        local = series.rolling(f"{window_s}s", center=True, min_periods=3).quantile(0.25).to_numpy()
        with np.errstate(divide="ignore", invalid="ignore"):
            ratio = (d + draft) / (local + draft)
        new = use & ~found & ((np.abs(ratio - 2) < 2 * tolerance) | (np.abs(ratio - 3) < 3 * tolerance))
        if not new.any():
            break
        found |= new
    out = np.zeros(time.shape, bool)
    out[order] = found
    return out


def ref_spikes(time, depth, usable, *, window_s=10.0, n_mad=5.0, min_abs_m=0.3, min_rel=0.1, min_periods=5,
               iterations=2):
    order, index = qc._time_order(time)
    d = np.asarray(depth, float)[order]
    use = np.asarray(usable, bool)[order] & np.isfinite(d)
    found = np.zeros(d.shape, bool)
    window = f"{int(round(window_s * 1e9))}ns"
    for _ in range(max(1, iterations)):
        series = pd.Series(np.where(use & ~found, d, np.nan), index=index)
        med = series.rolling(window, center=True, min_periods=min_periods).median().to_numpy()
        dev = pd.Series(np.abs(series.to_numpy() - med), index=index)
        mad = dev.rolling(window, center=True, min_periods=min_periods).median().to_numpy()
        with np.errstate(invalid="ignore"):
            limit = np.fmax(np.fmax(n_mad * 1.4826 * mad, min_rel * np.abs(med)), min_abs_m)
            new = use & ~found & np.isfinite(med) & (np.abs(d - med) > limit)
        if not new.any():
            break
        found |= new
    out = np.zeros(np.shape(depth), bool)
    out[order] = found
    return out


def _day(seed, n=30_000, hz=10.0):
    """A bed with slopes and noise, bursts of 2nd/3rd echoes and spikes (clusters, so later iterations find more),
    a gap, some untimed and unusable pings, shuffled."""
    rng = np.random.default_rng(seed)
    t = np.datetime64("2026-03-13T22:00", "ns") + np.round(np.arange(n) / hz * 1e9).astype("timedelta64[ns]")
    t[n // 2:] += np.timedelta64(90, "s")  # a gap
    bed = 6 + 2 * np.sin(np.arange(n) / 900) + rng.normal(0, 0.05, n)
    d = bed.copy()
    for c in rng.integers(0, n - 200, 40):  # echo bursts, denser in the middle
        k = rng.integers(20, 160)
        d[c:c + k] = np.where(rng.random(k) < 0.7, (rng.choice([2, 3], k)) * (bed[c:c + k] + 0.6) - 0.6, d[c:c + k])
    for c in rng.integers(0, n - 900, 4):  # long bursts of mostly echoes: found from their edges inwards
        d[c:c + 800] = np.where(rng.random(800) < 0.9, 2 * (bed[c:c + 800] + 0.6) - 0.6, d[c:c + 800])
    for c in rng.integers(0, n - 30, 120):  # spikes, some in clusters
        k = rng.integers(1, 25)
        d[c:c + k] *= rng.choice([0.4, 0.6, 1.5], k)
    usable = rng.random(n) > 0.02
    t[rng.integers(0, n, 10)] = np.datetime64("NaT")
    perm = rng.permutation(n)
    return t[perm], d[perm], usable[perm]


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_multiple_echoes_equal_the_previous_implementation(seed):
    t, d, usable = _day(seed)
    for kw in ({"draft": 0.6}, {"draft": 0.6, "window_s": 5.0, "iterations": 5}, {"iterations": 1}):
        ref = ref_multiple_echoes(t, d, usable, **kw)
        assert ref.sum() > 100
        np.testing.assert_array_equal(qc.multiple_echoes(t, d, usable, **kw), ref)


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_spikes_equal_the_previous_implementation(seed):
    t, d, usable = _day(seed)
    for kw in ({}, {"iterations": 4, "window_s": 4.0}, {"iterations": 1}, {"n_mad": 3.0, "min_abs_m": 0.1}):
        ref = ref_spikes(t, d, usable, **kw)
        assert ref.sum() > 50
        np.testing.assert_array_equal(qc.spikes(t, d, usable, **kw), ref)


def test_later_iterations_find_more():
    """The reference cases do exercise the recomputation near what an iteration found."""
    t, d, usable = _day(1)
    assert ref_spikes(t, d, usable, iterations=1).sum() < ref_spikes(t, d, usable, iterations=4).sum()
    assert (ref_multiple_echoes(t, d, usable, draft=0.6, iterations=1).sum()
            < ref_multiple_echoes(t, d, usable, draft=0.6, iterations=3).sum())


def test_pass_names_equal_the_per_ping_loop():
    n_ep = 4000
    t = np.datetime64("2026-03-13T22:00", "ns") + np.arange(n_ep) * np.timedelta64(1, "s")
    ch = np.r_[np.linspace(0, 8000, 1500), np.linspace(8000, 100, 1500), np.linspace(100, 6000, 1000)]
    epochs = pd.DataFrame({"time": t, "chainage_m": ch, "speed_ms": np.full(n_ep, 3.0)})
    rng = np.random.default_rng(0)
    pt = np.sort(t[0] + (rng.uniform(-5, n_ep + 5, 20_000) * 1e9).astype("timedelta64[ns]"))
    sound = pd.DataFrame({"time": pt, "positioned": rng.random(pt.size) > 0.05})
    epoch_pass, ping_pass, names, directions = assign_passes(epochs, sound, 0.5)
    assert len(set(ping_pass.tolist())) == 4 and set(directions.values()) == {"upstream", "downstream"}
    assert names.tolist() == [f"{p} {directions.get(p, '')}".strip() if p else "" for p in ping_pass]
