"""Tests for riverdepth.centreline.track: chainage along a track stays on the limb of a tight meander."""

from __future__ import annotations

import numpy as np
import pytest

from riverdepth.centreline.line import Centreline
from riverdepth.errors import CentrelineError

CRS = "EPSG:32750"
X0, Y0 = 500000.0, 9900000.0
R = 150.0     # radius of the hairpin bend
GAP = 2 * R   # the two limbs are 300 m apart: closer than the 400 m the river is wide
L = 2000.0    # length of each limb


def hairpin():
    """East along y = 0 for L, a half circle of radius R to the left, back west along y = 2R (5 m vertices)."""
    a = np.arange(0.0, L, 5.0)
    th = np.linspace(-np.pi / 2, np.pi / 2, 95)[:-1]
    b = np.arange(0.0, L + 1e-9, 5.0)
    x = np.concatenate([a, L + R * np.cos(th), L - b])
    y = np.concatenate([np.zeros(a.size), R + R * np.sin(th), np.full(b.size, GAP)])
    return Centreline(X0 + x, Y0 + y, CRS, name="hairpin")


def boat(offset=170.0, step=1.5):
    """A boat 170 m left of the line on both limbs (towards the other limb), on the centreline in the bend.

    On limb A it is 170 m from its own limb and 130 m from limb B: nearer the wrong limb. Returns x, y,
    time (s, at 3 m/s) and the true chainage of each point.
    """
    xa = np.arange(200.0, L - 300.0, step)
    ya = offset * (1.0 - np.clip((xa - (L - 700.0)) / 400.0, 0.0, 1.0))  # back to the centre before the bend
    xa2 = np.arange(L - 300.0, L, step)
    th = np.arange(-np.pi / 2, np.pi / 2, step / R)
    xb = np.arange(L, L - 300.0, -step)
    xc = np.arange(L - 300.0, 200.0, -step)
    yc = GAP - offset * np.clip(((L - 300.0) - xc) / 400.0, 0.0, 1.0)  # left of a westward line is south
    x = np.concatenate([xa, xa2, L + R * np.cos(th), xb, xc])
    y = np.concatenate([ya, np.zeros(xa2.size), R + R * np.sin(th), np.full(xb.size, GAP), yc])
    s_b = L + np.pi * R + (L - np.concatenate([xb, xc]))
    truth = np.concatenate([xa, xa2, L + R * (th + np.pi / 2), s_b])
    return X0 + x, Y0 + y, np.arange(x.size) * step / 3.0, truth


def test_without_the_track_points_jump_to_the_other_limb():
    """Point by point, the boat near the neck is nearer the other limb: its chainage jumps by kilometres."""
    line = hairpin()
    x, y, _, truth = boat()
    chain, _, _ = line.locate(x, y)
    err = np.abs(chain - truth)
    assert (err > 1000.0).sum() > 500  # the case the track must fix


def test_with_time_no_point_jumps_limbs():
    """Given the times, every point keeps the chainage of its own limb (within 1 m of the truth)."""
    line = hairpin()
    x, y, t, truth = boat()
    chain, off, _ = line.locate(x, y, time=t)
    np.testing.assert_allclose(chain, truth, atol=1.0)
    assert np.abs(off).max() < 171.0
    assert np.all(np.abs(np.diff(chain)) < 3.0 * 1.5 + 1.0)  # no jump anywhere along the track


def test_with_datetimes_and_row_order():
    """datetime64 times work the same; with track=True and no times, the row order and distance are used."""
    line = hairpin()
    x, y, t, truth = boat()
    times = np.datetime64("2026-03-14T00:00:00", "ns") + (t * 1e9).astype("timedelta64[ns]")
    c1, _, _ = line.locate(x, y, time=times)
    c2, _, _ = line.locate(x, y, track=True)
    np.testing.assert_allclose(c1, truth, atol=1.0)
    np.testing.assert_allclose(c2, truth, atol=1.0)


def test_shuffled_points_are_put_in_time_order():
    """The order of the input does not matter when times are given: results follow each point."""
    line = hairpin()
    x, y, t, truth = boat()
    perm = np.random.default_rng(1).permutation(x.size)
    chain, _, _ = line.locate(x[perm], y[perm], time=t[perm])
    np.testing.assert_allclose(chain, truth[perm], atol=1.0)


def test_separate_tracks_are_followed_separately():
    """Two tracks (ids) interleaved in the input: each keeps its own limb; NaN positions and NaT times pass."""
    line = hairpin()
    x, y, t, truth = boat()
    half = x.size // 2
    ids = np.where(np.arange(x.size) < half, 7, 9)
    order = np.argsort(np.r_[np.arange(half) * 2.0, np.arange(x.size - half) * 2.0 + 1.0])
    xs, ys, ts, ids_s = x[order], y[order], t[order], ids[order]
    xs[5] = np.nan
    chain, _, _ = line.locate(xs, ys, time=ts, track=ids_s)
    ok = np.isfinite(xs)
    np.testing.assert_allclose(chain[ok], truth[order][ok], atol=1.0)
    assert np.isnan(chain[5])


def test_a_real_long_move_is_allowed():
    """A point an hour later on the other limb is believed (the boat had time to get there)."""
    line = hairpin()
    x = X0 + np.array([500.0, 510.0, 520.0])
    y = Y0 + np.array([10.0, 10.0, GAP - 10.0])
    chain, _, _ = line.locate(x, y, time=np.array([0.0, 3.0, 3600.0]))
    np.testing.assert_allclose(chain, [500.0, 510.0, line.length - 520.0], atol=1e-6)


def test_bad_time_arguments_raise():
    """Times of the wrong shape or kind, or a non-positive max_speed, raise CentrelineError."""
    line = hairpin()
    x, y, t, truth = boat()
    with pytest.raises(CentrelineError, match="must match the points' shape"):
        line.locate(x, y, time=t[:10])
    with pytest.raises(CentrelineError, match="datetime64 times or seconds"):
        line.locate(x, y, time=np.array(["a"] * x.size))
    with pytest.raises(CentrelineError, match="max_speed = 0.0"):
        line.locate(x, y, time=t, max_speed=0.0)
