"""Tests for riverdepth.soundings.reduce and riverdepth.soundings.qc: reduction identities, flags, echoes, passes."""

import numpy as np
import pytest

from riverdepth.soundings import qc
from riverdepth.position.motion import transducer_draft
from riverdepth.soundings.reduce import reduce_soundings
from riverdepth.flags import Flag, flag_names
from riverdepth.soundings.passes import split_passes


def test_reduction_identities():
    """bed = transducer − depth; depth_cd = depth_surface − tide; CD height = surface − tide."""
    r = reduce_soundings(np.array([10.0]), np.array([47.4]), np.array([0.6]), np.array([1.5]))
    assert r["bed_elevation_m"][0] == pytest.approx(37.4)
    assert r["depth_surface_m"][0] == pytest.approx(10.6)
    assert r["water_surface_m"][0] == pytest.approx(48.0)
    assert r["depth_cd_m"][0] == pytest.approx(9.1)
    assert r["cd_height_m"][0] == pytest.approx(46.5)


def test_depth_below_cd_needs_no_height():
    """Without a GNSS height, depth below CD still follows from the draft; bed elevation is NaN."""
    r = reduce_soundings(np.array([10.0]), np.array([np.nan]), np.array([0.6]), np.array([1.5]))
    assert r["depth_cd_m"][0] == pytest.approx(9.1) and np.isnan(r["bed_elevation_m"][0])


def test_draft_includes_squat_and_removes_heave():
    """Transducer 0.6 m below the RP at the waterline, sunk 5 cm by squat, lifted 0.1 m by a wave."""
    assert transducer_draft(-0.6, 0.1, 0.05, 0.0) == pytest.approx(0.6 + 0.05 - 0.1)


def test_depth_gate_flags():
    """Empty and zero depths are NO_DEPTH, out-of-gate depths DEPTH_GATE, others clean."""
    f = qc.depth_gate([np.nan, 0.0, 0.2, 5.0, 150.0], 0.3, 100.0)
    assert f.tolist() == [Flag.NO_DEPTH, Flag.NO_DEPTH, Flag.DEPTH_GATE, 0, Flag.DEPTH_GATE]


def test_multiple_echoes_found_in_bursts():
    """Bursts of double-depth pings on a sloping bed are found; the true pings are not flagged."""
    rng = np.random.default_rng(1)
    n = 5000
    t = np.datetime64("2026-03-14T00:00", "ns") + (np.arange(n) * 2e8).astype("timedelta64[ns]")
    true = 6 + 2 * np.sin(np.arange(n) / 800) + rng.normal(0, 0.03, n)
    d = true.copy()
    bad = np.zeros(n, bool)
    for start in rng.choice(n - 40, 25, replace=False):
        bad[start:start + rng.integers(5, 40)] = True
    d[bad] = 2 * (true[bad] + 0.6) - 0.6
    found = qc.multiple_echoes(t, d, np.ones(n, bool), draft=0.6)
    assert (found & bad).sum() >= 0.98 * bad.sum()
    assert (found & ~bad).sum() <= 0.005 * (~bad).sum()


def test_split_passes_down_stop_turn_up():
    """Down 10 km with a stop, a turn, up again: two passes, stop inside the first."""
    down = np.linspace(20000, 10000, 3000)
    stop = np.full(600, 10000.0)
    downtwo = np.linspace(10000, 5000, 1500)
    turn = 5000 + 20 * np.sin(np.linspace(0, np.pi, 60))
    up = np.linspace(5000, 20000, 4500)
    s = np.r_[down, stop, downtwo, turn, up]
    t = np.arange(s.size, dtype=float)
    moving = np.r_[np.ones(3000), np.zeros(600), np.ones(1500), np.ones(60), np.ones(4500)].astype(bool)
    passes, directions = split_passes(t, s, moving)
    assert directions == {1: "downstream", 2: "upstream"}
    assert set(passes[:5100]) == {1} and set(passes[-4000:]) == {2}


def test_flag_names_are_readable():
    """Combined flags read as NAME|NAME."""
    names = flag_names([0, Flag.NO_DEPTH | Flag.STOPPED])
    assert names.tolist() == ["", "NO_DEPTH|STOPPED"]
