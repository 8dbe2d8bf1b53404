"""Tests of riverdepth.products.approach: closest point of approach along a track, landmarks file."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from riverdepth.products.approach import APPROACH_COLUMNS, nearest_approach, pass_times, read_landmarks
from riverdepth.errors import InputFileError, InputFormatError

T0 = np.datetime64("2026-03-14T00:00:00", "ns")


def track(x, y, p=1, t0=T0, speed=None, heading=None):
    n = len(x)
    t = t0 + (np.arange(n) * 1e9).astype("timedelta64[ns]")
    return pd.DataFrame({"time": t, "x": np.asarray(x, float), "y": np.asarray(y, float), "pass": p,
                         "speed_ms": 1.0 if speed is None else speed, "heading_deg": 90.0 if heading is None else heading,
                         "chainage_m": np.asarray(x, float)})


def targets(*rows):
    return pd.DataFrame([{"name": n, "kind": k, "x": x, "y": y} for n, k, x, y in rows])


def test_cpa_on_a_straight_run():
    """East at 1 m/s along y = 0: a target at (500.5, 100) is passed 100 m off to port at t0 + 500.5 s."""
    e = track(np.arange(0, 1001.0), np.zeros(1001))
    a = nearest_approach(targets(("pier", "landmark", 500.5, 100.0)), e)
    r = a.iloc[0]
    assert list(a.columns) == APPROACH_COLUMNS
    assert r.distance_m == pytest.approx(100.0)
    assert r.time_utc == T0 + np.timedelta64(500500, "ms")
    assert r.side == "port" and r.relative_bearing_deg == pytest.approx(270.0)
    assert r.boat_chainage_m == pytest.approx(500.5) and not r.at_pass_end


def test_target_beyond_the_end_of_the_pass():
    """A target ahead of where the pass ends is closest at the last epoch, marked at_pass_end."""
    e = track(np.arange(0, 101.0), np.zeros(101))
    r = nearest_approach(targets(("jetty", "landmark", 400.0, 0.0)), e).iloc[0]
    assert r.at_pass_end and r.distance_m == pytest.approx(300.0)
    assert pass_times(nearest_approach(targets(("jetty", "landmark", 400.0, 0.0)), e), "jetty") == {}


def test_track_is_not_bridged_across_a_gnss_gap():
    """With epochs missing from x = 400 to 600 the track has no segment across the gap: the CPA to a target
    at (500, 10) is the gap's edge, 100.5 m away, not 10 m."""
    x = np.r_[np.arange(0, 401.0), np.arange(600, 1001.0)]
    e = track(x, np.zeros(x.size))
    e.loc[401:, "time"] += np.timedelta64(199, "s")  # the outage: time runs on, no epochs
    r = nearest_approach(targets(("g", "tide gauge", 500.0, 10.0)), e, max_gap_s=3).iloc[0]
    assert r.distance_m == pytest.approx(np.hypot(100.0, 10.0), abs=0.01)  # table rounds to cm


def test_one_row_per_target_and_pass_with_names():
    """Two passes (there and back) → two rows per target; pass_times keys are the pass names."""
    e = pd.concat([track(np.arange(0, 1001.0), np.zeros(1001), p=1),
                   track(np.arange(1000, -1.0, -1), np.full(1001, 50.0), p=2, t0=T0 + np.timedelta64(2000, "s"),
                         heading=270.0)], ignore_index=True)
    a = nearest_approach(targets(("g", "tide gauge", 250.0, 25.0)), e, pass_names={1: "1 downstream", 2: "2 upstream"})
    assert a.pass_name.tolist() == ["1 downstream", "2 upstream"]
    assert a.distance_m.tolist() == pytest.approx([25.0, 25.0])
    assert a.side.tolist() == ["port", "port"]
    times = pass_times(a, "g")
    assert times["2 upstream"] == T0 + np.timedelta64(2750, "s")


def test_read_landmarks(tmp_path):
    """name,latitude_deg,longitude_deg[,kind] with comments; errors name the file and the line."""
    f = tmp_path / "marks.csv"
    f.write_text("# piers\nname,latitude_deg,longitude_deg,kind\nBridge P3,-0.90,117.40,bridge pier\nJetty,-0.91,117.41,\n")
    m = read_landmarks(f)
    assert m.name.tolist() == ["Bridge P3", "Jetty"] and m.kind.tolist() == ["bridge pier", "landmark"]
    f.write_text("name,lat,lon\nA,1,2\n")
    with pytest.raises(InputFormatError, match=r"marks.csv: line 1: .*lacks latitude_deg, longitude_deg"):
        read_landmarks(f)
    f.write_text("name,latitude_deg,longitude_deg\nA,north,117\n")
    with pytest.raises(InputFormatError, match=r"line 2: latitude_deg='north'"):
        read_landmarks(f)
    with pytest.raises(InputFileError, match="nope.csv"):
        read_landmarks(tmp_path / "nope.csv")
