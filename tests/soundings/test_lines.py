"""Survey lines from the track (riverdepth.soundings.lines) on synthetic tracks with known lines."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
import shapely
import geopandas as gpd

from riverdepth.centreline.line import Centreline
from riverdepth.errors import InputFormatError
from riverdepth.geodesy import Projector
from riverdepth.sim.dredge import _Pen
from riverdepth.soundings.lines import assign_lines, read_plan, split_lines

CRS = "EPSG:32750"
T0 = np.datetime64("2026-03-14T00:00:00", "ns")


def _epochs(x, y, speed):
    """1 Hz epochs along a path of vertices x, y travelled at vertex speeds ``speed`` (m/s)."""
    d = np.r_[0.0, np.cumsum(np.hypot(np.diff(x), np.diff(y)))]
    t = np.r_[0.0, np.cumsum(np.diff(d) / (0.5 * (speed[1:] + speed[:-1])))]
    ts = np.arange(0.0, t[-1], 1.0)
    xs, ys = np.interp(ts, t, x), np.interp(ts, t, y)
    return pd.DataFrame({"time": T0 + (ts * 1e9).astype("timedelta64[ns]"), "x": xs, "y": ys,
                         "speed_ms": np.interp(ts, t, speed)})


def _straight_river():
    """A straight centreline running north from (500000, 9900000): chainage = y − 9900000, offset = 500000 − x."""
    return Centreline([500000.0, 500000.0], [9900000.0, 9906000.0], CRS)


def _zigzag(n_lines=6, s0=1000.0, spacing=50.0, left=60.0, right=-140.0):
    """(s, n) path: in along the river, then n_lines cross lines joined by U-turns of radius spacing/2."""
    pen = _Pen(s0 - 400.0, left + 100.0, 0.0)
    pen.line_to(s0 - 30.0, left + 100.0)
    pen.arc(30.0, -np.pi / 2)
    for i in range(n_lines):
        s = s0 + i * spacing
        a, b = (left, right) if i % 2 == 0 else (right, left)
        if i:
            pen.arc(spacing / 2, np.pi if pen.h < 0 else -np.pi, heading=-np.pi / 2 if pen.h < 0 else np.pi / 2)
        else:
            pen.line_to(s, a)
        pen.line_to(s, b, i)
    pen.arc(spacing / 2, np.pi if pen.h < 0 else -np.pi, heading=-np.pi / 2 if pen.h < 0 else np.pi / 2)
    s, n, tag = np.array(pen.s), np.array(pen.n), np.array(pen.tag)
    speed = np.where(tag >= 0, 2.2, 1.6)
    return s, n, speed


def test_zigzag_gives_exactly_the_cross_lines():
    river = _straight_river()
    s, n, speed = _zigzag()
    ep = _epochs(500000.0 - n, 9900000.0 + s, speed)
    lines = split_lines(ep, river)
    tab = lines.table
    cross = tab[tab.line_kind == "cross"]
    assert len(cross) == 6
    assert np.allclose(cross.chainage_start_m, 1000.0 + 50.0 * np.arange(6), atol=0.5)
    assert np.allclose(cross.chainage_end_m, cross.chainage_start_m, atol=0.5)
    # the first line starts where the boat turned onto it, 70 m before the planned start (a straight run-in)
    assert 240 < cross.length_m.iloc[0] <= 270.5
    assert (cross.length_m.iloc[1:] > 150).all() and (cross.length_m <= 200.5).iloc[1:].all()
    assert list(cross.direction) == ["to right bank", "to left bank"] * 3
    assert (tab.line_kind == "long").sum() == 1            # the run-in along the river before the first turn
    assert set(lines.epoch_kind) == {"", "cross", "long"}
    assert (lines.epoch_line[lines.epoch_kind == ""] == 0).all()
    assert list(tab.survey_line) == list(range(1, len(tab) + 1))
    assert all(isinstance(g, shapely.LineString) for g in tab.geometry)


def _meander(length=12000.0):
    s = np.arange(0.0, length + 1.0, 10.0)
    az = np.deg2rad(300.0) + 0.6 * np.sin(2 * np.pi * s / 4000.0)
    x = 500000.0 + np.r_[0.0, np.cumsum(10.0 * np.sin(0.5 * (az[1:] + az[:-1])))]
    y = 9900000.0 + np.r_[0.0, np.cumsum(10.0 * np.cos(0.5 * (az[1:] + az[:-1])))]
    return s, az, x, y


def test_long_pass_along_a_meander_is_one_long_line():
    s_c, az, xc, yc = _meander()
    river = Centreline(xc, yc, CRS)
    s = np.arange(500.0, 11500.0, 2.0)
    a = np.interp(s, s_c, az)
    n = 60.0 + 1.5 * np.sin(s / 150.0) + 0.8 * np.sin(s / 60.0)      # steering wobble
    x = np.interp(s, s_c, xc) - n * np.cos(a)
    y = np.interp(s, s_c, yc) + n * np.sin(a)
    ep = _epochs(x, y, np.full(s.size, 3.6))
    tab = split_lines(ep, river).table
    assert len(tab) == 1
    row = tab.iloc[0]
    assert row.line_kind == "long" and row.direction == "upstream"
    assert row.chainage_start_m < 520.0 and row.chainage_end_m > 11480.0
    # downstream the same way, and a wide U-turn between the two passes is no line
    back = _epochs(x[::-1], y[::-1], np.full(s.size, 3.6))
    assert list(split_lines(back, river).table.direction) == ["downstream"]


def test_wide_u_turn_splits_a_pass_and_is_not_a_line():
    river = _straight_river()
    pen = _Pen(200.0, -120.0, 0.0)
    pen.line_to(3000.0, -120.0)
    pen.arc(120.0, np.pi)                       # across the river at the pass speed: ~1.7 deg/s
    pen.line_to(200.0, 120.0)
    s, n = np.array(pen.s), np.array(pen.n)
    ep = _epochs(500000.0 - n, 9900000.0 + s, np.full(s.size, 3.6))
    tab = split_lines(ep, river).table
    assert list(tab.line_kind) == ["long", "long"]
    assert list(tab.direction) == ["upstream", "downstream"]


def _plan_for(s_lines, left, right, proj):
    x0 = 500000.0
    geoms = [shapely.LineString([(x0 - left, 9900000.0 + s), (x0 - right, 9900000.0 + s)]) for s in s_lines]
    names = [f"XS {s:.0f}" for s in s_lines]
    plan = gpd.GeoDataFrame({"name": names, "kind": "cross"}, geometry=geoms, crs=CRS)
    return plan


def test_plan_each_line_gets_its_planned_name(tmp_path):
    river = _straight_river()
    s, n, speed = _zigzag()
    ep = _epochs(500000.0 - n, 9900000.0 + s, speed)
    s_lines = 1000.0 + 50.0 * np.arange(6)
    plan = _plan_for(s_lines, 60.0, -140.0, None)
    # a planned long line on the channel axis the boat never followed, and one cross line never run
    plan = pd.concat([plan, gpd.GeoDataFrame({"name": ["L axis", "XS 1400"], "kind": ["long", "cross"]},
                      geometry=[shapely.LineString([(500040.0, 9900900.0), (500040.0, 9901500.0)]),
                                shapely.LineString([(499940.0, 9901400.0), (500140.0, 9901400.0)])], crs=CRS)],
                     ignore_index=True)
    # through a GeoJSON file in WGS 84, as a plan comes
    path = tmp_path / "lines.geojson"
    plan.to_crs(4326).to_file(path, driver="GeoJSON")
    got = read_plan(path)
    assert list(got.name) == list(plan.name) and got.crs.to_epsg() == 4326
    tab = split_lines(ep, river, plan=got).table
    cross = tab[tab.line_kind == "cross"]
    assert list(cross.planned_line) == [f"XS {v:.0f}" for v in s_lines]
    assert (cross.plan_distance_m < 0.5).all()
    assert (tab[tab.line_kind != "cross"].planned_line == "").all()


def test_read_plan_csv_forms(tmp_path):
    proj = Projector("EPSG:32750")
    lon, lat = proj.inverse(np.array([500000.0, 500200.0, 500000.0, 500010.0, 500020.0]),
                            np.array([9900000.0, 9900000.0, 9900100.0, 9900600.0, 9901100.0]))
    two = tmp_path / "two.csv"
    two.write_text("name,kind,lat1,lon1,lat2,lon2\n"
                   f"XS 0,cross,{lat[0]:.8f},{lon[0]:.8f},{lat[1]:.8f},{lon[1]:.8f}\n")
    plan = read_plan(two)
    assert list(plan.name) == ["XS 0"] and list(plan.kind) == ["cross"]
    assert len(plan.geometry.iloc[0].coords) == 2
    verts = tmp_path / "verts.csv"
    rows = [f"L axis,long,{i},{lat[k]:.8f},{lon[k]:.8f}" for i, k in enumerate((2, 3, 4))]
    rows.insert(1, f"XS 0,cross,0,{lat[0]:.8f},{lon[0]:.8f}")
    rows.append(f"XS 0,cross,1,{lat[1]:.8f},{lon[1]:.8f}")
    verts.write_text("name,kind,vertex,latitude_deg,longitude_deg\n" + "\n".join(rows) + "\n")
    plan = read_plan(verts)
    assert list(plan.name) == ["L axis", "XS 0"] and list(plan.kind) == ["long", "cross"]
    assert [len(g.coords) for g in plan.geometry] == [3, 2]
    bad = tmp_path / "bad.csv"
    bad.write_text("name,kind,x,y\nA,cross,1,2\n")
    with pytest.raises(InputFormatError, match="lat1,lon1,lat2,lon2"):
        read_plan(bad)


def test_pings_take_the_line_of_the_epoch_before():
    river = _straight_river()
    s, n, speed = _zigzag(n_lines=2)
    ep = _epochs(500000.0 - n, 9900000.0 + s, speed)
    lines = split_lines(ep, river)
    t = ep.time.to_numpy()
    sound = pd.DataFrame({"time": np.r_[t[:-1] + np.timedelta64(500, "ms"), t[-1]],
                          "positioned": np.r_[np.ones(len(t) - 1, bool), False]})
    line, kind = assign_lines(ep, lines, sound)
    assert (line[:-1] == lines.epoch_line[:-1]).all() and (kind[:-1] == lines.epoch_kind[:-1]).all()
    assert line[-1] == 0 and kind[-1] == ""
