"""Tests for riverdepth.pipeline.load_centreline: orientation (mouth, reverse, tide check) and distance kind."""

from __future__ import annotations

import logging

import numpy as np
import pandas as pd
import pytest

import dataclasses

from riverdepth.centreline.survey import survey_centreline
from riverdepth.config import CentrelineSettings
from riverdepth.geodesy import Projector
from riverdepth.io.tides import Gauge

CRS = "EPSG:32750"
PROJ = Projector(CRS)
LON = np.linspace(117.30, 117.40, 21)
LAT = np.linspace(-0.95, -0.85, 21)


def config(tmp_path, reverse_file=False, **centreline):
    path = tmp_path / "cl.csv"
    lon, lat = (LON[::-1], LAT[::-1]) if reverse_file else (LON, LAT)
    path.write_text("lat,lon\n" + "".join(f"{b},{a}\n" for a, b in zip(lon, lat)))
    return CentrelineSettings(file=path, **centreline)


def load_centreline(settings, crs, epochs, gauges, projector):
    return survey_centreline(settings, crs, epochs, gauges, projector, config_path="survey.toml")


def epochs_along():
    """A round trip along the river line at ±40 m (1 Hz positions), starting at the head end."""
    from riverdepth.centreline.line import Centreline

    line = Centreline.from_lonlat(LON, LAT, CRS)
    c = np.arange(line.length - 50.0, 50.0, -4.0)
    down = line.point_at(c, -40.0)
    up = line.point_at(c[::-1], 40.0)
    x, y = np.concatenate([down[0], up[0]]), np.concatenate([down[1], up[1]])
    return pd.DataFrame({"x": x, "y": y, "height": np.full(x.size, 52.0)})


def gauges(lag_h=1.0):
    """Two gauges, at the mouth end and the head end; high water reaches the head ``lag_h`` hours later."""
    t0 = np.datetime64("2026-03-14T00:00", "ns")
    hw = t0 + np.array([0, 745, 1490], "timedelta64[m]").astype("timedelta64[ns]")
    lag = np.timedelta64(int(lag_h * 60), "m")
    mk = lambda name, k, shift: Gauge(name, float(LAT[k]), float(LON[k]), "CD", hw + shift, np.ones(3), np.array(["HW"] * 3))
    return [mk("Mouth", 0, np.timedelta64(0, "m")), mk("Head", -1, lag)]


def test_file_kept_and_orientation_checked_by_tide(tmp_path, caplog):
    """A file drawn head first is kept as drawn but warned about when the tide reaches its far end first."""
    line, source = load_centreline(config(tmp_path), CRS, epochs_along(), gauges(), PROJ)
    assert "warning" not in source and "grid metres of EPSG:32750" in source
    with caplog.at_level(logging.WARNING):
        line, source = load_centreline(config(tmp_path, reverse_file=True), CRS, epochs_along(), gauges(), PROJ)
    assert "tide lag suggests the far end is the mouth" in source
    assert any("tide reaches the far end" in r.message for r in caplog.records)
    ex, ey = PROJ.forward(LON[-1], LAT[-1])
    assert line.x[0] == pytest.approx(ex, abs=1e-6)  # not turned round silently


def test_mouth_orients_file_and_fitted_line(tmp_path):
    """centreline.mouth puts chainage 0 at the nearer end, for a file drawn head first and for a fitted line."""
    mouth = f"{LAT[0]},{LON[0]}"
    mx, my = PROJ.forward(LON[0], LAT[0])
    for file in (True, False):
        cfg = config(tmp_path, reverse_file=True, mouth=mouth)
        if not file:
            cfg = dataclasses.replace(cfg, file=None)
        line, source = load_centreline(cfg, CRS, epochs_along(), [], PROJ)
        assert "chainage 0 at centreline.mouth" in source
        assert np.hypot(line.x[0] - mx, line.y[0] - my) < 200.0  # a fit ends short of the U-turn


def test_fitted_line_turned_by_tide_and_ground_distance(tmp_path):
    """A line fitted to a day that starts at the head is turned mouth-first by the tide; ground distance is
    stated and longer than grid by 1/(k · R/(R+h)) (h = the epochs' median height)."""
    cfg = config(tmp_path, distance="ground")
    cfg = dataclasses.replace(cfg, file=None)
    line, source = load_centreline(cfg, CRS, epochs_along(), gauges(), PROJ)
    mx, my = PROJ.forward(LON[0], LAT[0])
    assert np.hypot(line.x[0] - mx, line.y[0] - my) < 200.0  # a fit ends short of the U-turn
    assert "turned mouth-first by the tide lag" in source and "ground metres at ellipsoidal height 52.0 m" in source
    info = line.describe()
    assert info["distance"] == "ground" and info["height_m"] == 52.0
    assert 1.0 < line.length / line.grid_length < 1.0 + 1e-3
    assert line.fit_report["passes"][0]["direction"] == "downstream"  # the day started at the head
