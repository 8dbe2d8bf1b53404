"""Tests of riverdepth.products.plots: every figure is drawn from small synthetic inputs; map helpers and the
velocity/acceleration vectors are checked against analytic answers."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pandas as pd
import pytest

from riverdepth.products import plots
from riverdepth.centreline.line import Centreline

T0 = np.datetime64("2026-03-14T00:00:00", "ns")
PNG = b"\x89PNG\r\n\x1a\n"


def is_png(path) -> bool:
    return path.exists() and path.read_bytes()[:8] == PNG and path.stat().st_size > 5000


@pytest.fixture(scope="module")
def day():
    """A boat going east 2 km, stopping 5 min, coming back 60 m further north; a straight centreline."""
    x = np.r_[np.arange(0, 2000, 2.0), np.full(300, 2000.0), np.arange(2000, 0, -2.0)]
    y = np.r_[np.zeros(1000), np.zeros(300), np.full(1000, 60.0)]
    n = x.size
    t = T0 + (np.arange(n) * 1e9).astype("timedelta64[ns]")
    speed = np.r_[np.full(1000, 2.0), np.zeros(300), np.full(1000, 2.0)]
    heading = np.r_[np.full(1000, 90.0), np.full(300, 90.0), np.full(1000, 270.0)]
    passes = np.r_[np.ones(1300, int), np.full(1000, 2)]
    epochs = pd.DataFrame({"time": t, "x": x + 500000, "y": y + 9900000, "speed_ms": speed, "heading_deg": heading,
                           "pass": passes, "chainage_m": x})
    cl = Centreline([499900, 502100], [9900030, 9900030], "EPSG:32750")
    return epochs, cl


def test_velocity_vectors_straight_and_circle():
    """Constant velocity (2, −1) m/s → exactly that, acceleration 0; a 100 m circle at 2 m/s → centripetal
    acceleration v²/r = 0.04 m/s² pointing at the centre (within 2 %)."""
    t = T0 + (np.arange(200) * 1e9).astype("timedelta64[ns]")
    ve, vn, ae, an = plots.velocity_vectors(t, 2.0 * np.arange(200), -1.0 * np.arange(200))
    assert np.allclose(ve[20:-20], 2.0) and np.allclose(vn[20:-20], -1.0)
    assert np.allclose(ae[20:-20], 0.0, atol=1e-12)
    w = 2.0 / 100.0
    ang = w * np.arange(600)
    x, y = 100 * np.cos(ang), 100 * np.sin(ang)
    t = T0 + (np.arange(600) * 1e9).astype("timedelta64[ns]")
    ve, vn, ae, an = plots.velocity_vectors(t, x, y, window_s=2.0, accel_window_s=2.0)
    k = slice(50, -50)
    assert np.hypot(ve, vn)[k] == pytest.approx(2.0, rel=0.01)
    assert np.hypot(ae, an)[k] == pytest.approx(0.04, rel=0.02)
    assert np.allclose((ae * x + an * y)[k] / (np.hypot(ae, an) * 100)[k], -1.0, atol=1e-3)  # towards the centre


def test_map_helpers():
    """Round scale-bar lengths; limits widened to the axes' shape so that the map is at true scale;
    lines broken at gaps."""
    assert plots._nice_length(5234.0) == 1000.0 and plots._nice_length(47000.0) == 10000.0
    assert plots._nice_length(900.0) == 200.0
    plt = plots._pyplot()
    fig, ax = plt.subplots(figsize=(10, 4))
    plots._pad_limits(ax, [0, 1000], [0, 100])
    (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
    w, h = fig.get_size_inches() * np.array(ax.get_position().size)
    assert (y1 - y0) / (x1 - x0) == pytest.approx(h / w)
    plt.close(fig)
    x, y = plots._break_gaps([0, 1, 2, 5, 6], [1, 1, 1, 1, 1], step=1.0)
    assert np.isnan(x[3]) and x.size == 6 and np.isnan(y[3])


def test_track_speed_and_velocity_figures(day, tmp_path):
    """Track chart, speed/heading and velocity-vector figures are written as PNG."""
    epochs, cl = day
    gauges = pd.DataFrame({"name": ["G1"], "x": [501000.0], "y": [9900100.0]})
    st = pd.DataFrame({"x": [500000.0, 501000.0], "y": [9900030.0, 9900030.0], "chainage_m": [0.0, 5000.0]})
    plots.plot_track_chart(epochs, tmp_path / "t.png", centreline=cl, stations=st, gauges=gauges,
                           convergence_deg=0.01, crs_name="UTM zone 50S")
    plots.plot_speed_heading(epochs, tmp_path / "s.png")
    plots.plot_velocity_vectors(epochs, tmp_path / "v.png", centreline=cl, gauges=gauges)
    assert all(is_png(tmp_path / f) for f in ("t.png", "s.png", "v.png"))


def test_along_river_and_tide_figures(day, tmp_path):
    """Profile, CD height, water level and gauge tide figures are written as PNG."""
    epochs, _ = day
    km = np.arange(50.0, 2000.0, 100.0)
    prof = pd.concat([pd.DataFrame({"group": g, "chainage_m": km, "depth_cd_m_median": 5 + km / 1000,
                                    "depth_cd_m_min": 4.8 + km / 1000, "depth_cd_m_max": 5.2 + km / 1000, "n": 10})
                      for g in ("1 downstream", "2 upstream")])
    cdp = pd.concat([pd.DataFrame({"group": g, "chainage_m": km, "cd_height_m_median": 48 + d + km / 1e4,
                                   "cd_height_m_min": 47.9 + km / 1e4, "cd_height_m_max": 48.1 + km / 1e4, "n": 10})
                     for g, d in (("1 downstream", 0.0), ("2 upstream", 0.03))])
    gauge = SimpleNamespace(name="G1", chainage_m=1000.0, datum="CD",
                            times=np.array(["2026-03-13T22:00", "2026-03-14T04:10", "2026-03-14T10:20"], "datetime64[ns]"),
                            heights=np.array([2.8, 1.2, 2.9]), kinds=np.array(["HW", "LW", "HW"]))
    tide = SimpleNamespace(at_gauge=lambda name, t: 2.0 + 0.8 * np.cos(
        2 * np.pi * ((np.asarray(t, "datetime64[ns]") - gauge.times[0]) / np.timedelta64(1, "h")) / 12.4))
    snd = epochs.assign(water_surface_m=50.0 + 0.01 * np.arange(len(epochs)) / 100, tide_m=2.0,
                        tide_uncertainty_m=0.05)
    approach = pd.DataFrame({"target": ["G1", "G1"], "pass": [1, 2], "time_utc": [T0 + np.timedelta64(500, "s"),
                             T0 + np.timedelta64(1800, "s")], "distance_m": [70.0, 30.0], "at_pass_end": [False, False]})
    plots.plot_profile(prof, [gauge], tmp_path / "p.png", cd_profile=cdp)
    plots.plot_cd_height(cdp, tmp_path / "c.png", gauges=[gauge])
    plots.plot_water_level(snd, tmp_path / "w.png", cd_profile=cdp)
    plots.plot_gauge_tides(tide, [gauge], tmp_path / "g.png", start=T0, end=T0 + np.timedelta64(3, "h"),
                           approach=approach)
    assert all(is_png(tmp_path / f) for f in ("p.png", "c.png", "w.png", "g.png"))


def test_bed_figures(tmp_path):
    """Bed map, bed strip and cross-section figures from a gridded synthetic two-line survey."""
    from riverdepth.products.grid import cross_section_lines, grid_soundings

    theta = np.linspace(0.0, 1.0, 200)
    cl = Centreline(500000 + 3000 * np.sin(theta), 9900000 + 3000 * (1 - np.cos(theta)), "EPSG:32750")
    frames = []
    for p, n0 in ((1, -50.0), (2, 50.0)):
        s = np.arange(50.0, cl.length - 50, 2.0)
        x, y = cl.point_at(s, np.full(s.size, n0))
        frames.append(pd.DataFrame({"x": x, "y": y, "depth_cd_m": 6 + 0.01 * n0 + s / 2000, "bed_elevation_m": 40.0,
                                    "pass": p, "qc_flags": 0, "chainage_m": s, "offset_m": n0}))
    snd = pd.concat(frames, ignore_index=True)
    g = grid_soundings(snd, cl, "EPSG:32750")
    sec, prof = cross_section_lines(g, cl, [1000.0, 2000.0])
    plots.plot_bed_map(g, tmp_path / "m.png", soundings=snd, sections=sec, centreline=cl)
    plots.plot_bed_strip(g, tmp_path / "b.png")
    near = snd[np.abs(snd.chainage_m - 1000) < 5].assign(section_m=1000.0)
    plots.plot_cross_sections(prof, tmp_path / "x.png", soundings=near)
    assert all(is_png(tmp_path / f) for f in ("m.png", "b.png", "x.png"))
