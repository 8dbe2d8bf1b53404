"""Tests for riverdepth.centreline.index: the grid-pyramid nearest segment equals brute force, ties included."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import example, given, settings, strategies as st

import riverdepth.centreline.index as ci
from riverdepth.centreline.index import SegmentIndex, segment_dist2


def meander(n=3000, ds=10.0, a1=60.0, a2=25.0):
    """Vertices of a meandering line (heading a sum of two sinusoids of arc length), local metres."""
    s = np.arange(n) * ds
    head = np.radians(30 + a1 * np.sin(2 * np.pi * s / 4000) + a2 * np.sin(2 * np.pi * s / 1700 + 1.0))
    return (np.concatenate(([0.0], np.cumsum(np.sin(head[:-1]) * ds))),
            np.concatenate(([0.0], np.cumsum(np.cos(head[:-1]) * ds))))


def index_of(x, y):
    return SegmentIndex(x[:-1], y[:-1], np.diff(x), np.diff(y))


def brute(idx, px, py):
    """Nearest segment by testing every segment (argmin keeps the first, i.e. lowest, index)."""
    out = np.empty(px.size, np.int64)
    for a in range(0, px.size, 500):
        d2 = segment_dist2(px[a:a + 500, None], py[a:a + 500, None], idx.x0, idx.y0, idx.dx, idx.dy, idx.inv_len2)
        out[a:a + 500] = np.argmin(d2, axis=1)
    return out


def points_around(x, y, rng, n, spread):
    k = rng.integers(0, x.size, n)
    return x[k] + rng.uniform(-spread, spread, n), y[k] + rng.uniform(-spread, spread, n)


def test_equals_brute_force_near_and_far():
    """20 000 points near a 3000-vertex meander, and far outside the grid: the same segment as brute force."""
    x, y = meander()
    idx = index_of(x, y)
    rng = np.random.default_rng(1)
    px, py = points_around(x, y, rng, 20000, 400.0)
    far_x = np.concatenate([px, [x.min() - 50000.0, x.max() + 1e5]])
    far_y = np.concatenate([py, [y.min(), y.max() + 3e4]])
    np.testing.assert_array_equal(idx.nearest(far_x, far_y), brute(idx, far_x, far_y))


def test_ties_take_the_lowest_index():
    """Points at vertices and on the bisector inside a right-angle bend take the lower of the tied segments."""
    x = np.array([0.0, 1.0, 1.0, 2.0, 2.0])
    y = np.array([0.0, 0.0, 1.0, 1.0, 2.0])
    idx = index_of(x, y)
    px = np.array([1.0, 1.0, 0.5, 2.0, 1.5])
    py = np.array([0.0, 1.0, 0.5, 1.0, 0.5])
    got = idx.nearest(px, py)
    np.testing.assert_array_equal(got, brute(idx, px, py))
    np.testing.assert_array_equal(got, [0, 1, 0, 2, 1])


def test_cache_is_consistent_across_calls_and_chunks(monkeypatch):
    """Small chunks (cells built lazily over many calls) give the same answer as one call on a fresh index."""
    x, y = meander(2000)
    rng = np.random.default_rng(2)
    px, py = points_around(x[:300], y[:300], rng, 30000, 60.0)  # dense: worth building the finest cells
    expected = index_of(x, y).nearest(px, py)
    monkeypatch.setattr(ci, "_CHUNK", 1000)
    idx = index_of(x, y)
    np.testing.assert_array_equal(idx.nearest(px, py), expected)  # 30 chunks: worth building the finest cells
    again = np.concatenate([idx.nearest(px[a:a + 7000], py[a:a + 7000]) for a in range(0, px.size, 7000)])
    np.testing.assert_array_equal(again, expected)
    np.testing.assert_array_equal(again[:3000], brute(idx, px[:3000], py[:3000]))
    assert len(idx.levels) > 3 and idx.levels[-1].count.size > 0  # the finest cells were built


@settings(max_examples=25, deadline=None)
@given(st.integers(2, 400), st.floats(1.0, 5000.0), st.floats(0.0, 80.0), st.integers(0, 2**31))
@example(5, 777.0, 2.0, 0)  # far points (outside the grid) tied at a vertex to the last bit
def test_random_lines_equal_brute_force(nvert, ds, amp, seed):
    """Random lines from 1 to 399 segments, 1 m to 5 km long, straight to meandering: equal to brute force,
    also for points far outside the grid (the STRtree fallback)."""
    x, y = meander(nvert, ds, amp, amp / 3)
    idx = index_of(x, y)
    rng = np.random.default_rng(seed)
    px, py = points_around(x, y, rng, 2000, 3 * ds + 10.0)
    np.testing.assert_array_equal(idx.nearest(px, py), brute(idx, px, py))


def test_nearest_in_range():
    """nearest_in_range looks only at segments lo..hi, lowest index on ties, indices clipped to the line."""
    x, y = meander(500)
    idx = index_of(x, y)
    rng = np.random.default_rng(4)
    px, py = points_around(x, y, rng, 3000, 200.0)
    got = idx.nearest_in_range(px, py, 100, 200)
    d2 = segment_dist2(px[:, None], py[:, None], idx.x0[100:201], idx.y0[100:201], idx.dx[100:201],
                       idx.dy[100:201], idx.inv_len2[100:201])
    np.testing.assert_array_equal(got, 100 + np.argmin(d2, axis=1))
    assert idx.nearest_in_range(px[:5], py[:5], -10, 10**6).max() <= idx.nseg - 1


@pytest.mark.parametrize("n", [0, 1])
def test_empty_and_single_point(n):
    """Zero points give an empty result; one point works."""
    x, y = meander(50)
    idx = index_of(x, y)
    assert idx.nearest(x[:n] + 1.0, y[:n]).shape == (n,)
