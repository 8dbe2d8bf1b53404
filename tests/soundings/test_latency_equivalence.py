"""The sounder-latency estimate, made linear in the pings for issue 13, gives what the implementation before it gave
(kept in tests/soundings/latency_reference.py) on heave and passes data with gaps, spikes, duplicated times,
unusable soundings and NaN heights: the misfit curve to 1e-12 relative, the offset, its bootstrap spread and the
counts the same."""

from __future__ import annotations

import numpy as np
import pytest

from riverdepth.soundings import calibrate
from tests.soundings import latency_reference as reference

T0 = np.datetime64("2026-03-02T01:00:00", "ns")


def _times(seconds):
    return T0 + np.round(np.asarray(seconds) * 1e9).astype("timedelta64[ns]")


def _messy(n, rng, rate_hz):
    """Ping times at ``rate_hz`` with jitter, two gaps (0.8 s: bridged; 40 s: not), a duplicate and a NaT."""
    t = np.arange(n) / rate_hz + rng.uniform(0, 0.3 / rate_hz, n)
    t[n // 3:] += 0.8
    t[2 * n // 3:] += 40.0
    time = _times(t)
    time[n // 2] = time[n // 2 - 1]
    time[n // 4] = np.datetime64("NaT")
    return t, time


def _heave_inputs(n=6000, offset=0.23, seed=1, rate_hz=5.0):
    rng = np.random.default_rng(seed)
    t, time = _messy(n, rng, rate_hz)
    heave = lambda x: 0.08 * np.sin(2 * np.pi * x / 3.7) + 0.04 * np.sin(2 * np.pi * x / 5.3 + 1.0)  # noqa: E731
    bed = 40.0 - 0.3 * np.sin(2 * np.pi * t / 60.0)
    height = 50.0 + heave(t) + rng.normal(0, 0.01, n)
    depth = 50.0 + heave(t - offset) - bed + rng.normal(0, 0.02, n)
    depth[rng.choice(n, 30, replace=False)] += 3.0          # spikes the clip must hold
    height[rng.choice(n, 20, replace=False)] = np.nan
    usable = rng.random(n) > 0.05
    return time, depth, height, usable


def _passes_inputs(offset=0.22, seed=3, n_passes=3):
    rng = np.random.default_rng(seed)
    t = np.arange(0, 400, 0.2)
    bed = lambda s: -6.0 + 0.5 * np.sin(2 * np.pi * s / 75.0) + 0.2 * np.sin(2 * np.pi * s / 31.0)  # noqa: E731
    times, chain, true_s, names = [], [], [], []
    for k in range(n_passes):
        sign, speed = (1, 3.0 + 0.2 * k) if k % 2 == 0 else (-1, 3.3)
        start = 1000.0 if sign > 0 else 2250.0
        times.append(t + 600.0 * k)
        chain.append(start + sign * speed * t)
        true_s.append(start + sign * speed * (t - offset))
        names.append(np.full(t.size, k + 1))
    time, chain, true_s, names = (np.concatenate(x) for x in (times, chain, true_s, names))
    depth = -bed(true_s) + rng.normal(0, 0.03, chain.size)
    off = rng.normal(0, 0.8, chain.size)
    chain[rng.choice(chain.size, 15, replace=False)] = np.nan
    return _times(time), depth, np.zeros(chain.size) + rng.normal(0, 0.005, chain.size), chain, off, names


def _same(new, old):
    assert (new.method, new.n, new.n_blocks, new.at_edge) == (old.method, old.n, old.n_blocks, old.at_edge)
    np.testing.assert_array_equal(new.scan_s, old.scan_s)
    np.testing.assert_allclose(new.misfit, old.misfit, rtol=1e-12, atol=0)
    assert new.offset_s == pytest.approx(old.offset_s, rel=1e-9, abs=1e-12)
    assert new.uncertainty_s == pytest.approx(old.uncertainty_s, rel=1e-9, abs=1e-12)


@pytest.mark.parametrize("seed, rate_hz, window_s", [(1, 5.0, 8.0), (2, 10.0, 4.0), (3, 2.0, 8.0)])
def test_heave_estimate_unchanged(seed, rate_hz, window_s):
    time, depth, height, usable = _heave_inputs(seed=seed, rate_hz=rate_hz)
    kw = dict(usable=usable, method="heave", window_s=window_s, block_s=90.0, n_boot=50)
    _same(calibrate.estimate_latency(time, depth, height, **kw), reference.estimate_latency(time, depth, height, **kw))


@pytest.mark.parametrize("n_passes", [2, 3])
def test_passes_estimate_unchanged(n_passes):
    time, depth, height, chain, off, names = _passes_inputs(n_passes=n_passes)
    kw = dict(chainage=chain, offset=off, passes=names, n_boot=50)
    new, old = (f(time, depth, height, **kw) for f in (calibrate.estimate_latency, reference.estimate_latency))
    assert new.method == "passes"
    _same(new, old)


def test_auto_falls_back_to_heave_as_before():
    """Passes that never meet (one 50 m off the other): both implementations fall back to the heave estimate."""
    time, depth, height, usable = _heave_inputs(n=4000, seed=4)
    half = np.arange(depth.size) < depth.size // 2
    chain = np.where(half, 1000.0 + np.arange(depth.size), 5000.0 - np.arange(depth.size))
    kw = dict(usable=usable, chainage=chain, offset=np.where(half, 0.0, 50.0), passes=np.where(half, 1, 2), n_boot=30)
    new, old = (f(time, depth, height, **kw) for f in (calibrate.estimate_latency, reference.estimate_latency))
    assert new.method == "heave"
    _same(new, old)
