"""Tests for the track, point-table and centreline-writing parts of riverdepth.io.vectors."""

from __future__ import annotations

import numpy as np
import pytest

from riverdepth.centreline.line import Centreline
from riverdepth.errors import InputFileError, InputFormatError
from riverdepth.geodesy import Projector
from riverdepth.centreline.points import locate_points
from riverdepth.io.vectors import read_points, read_track, write_centreline
from tests.lines import line_of_heading

CRS = "EPSG:32750"
T0 = np.datetime64("2026-03-14T00:00:00", "ns")


def truth_line():
    return line_of_heading(lambda s: 300 + 30 * np.sin(2 * np.pi * s / 5000), 7990.0, 10.0, 510000.0, 9910000.0)


def lonlat(line, chain, off):
    return Projector(CRS).inverse(*line.point_at(chain, off))


def test_read_track_pos_and_nmea(tmp_path):
    """A track written as RTKLIB .pos (GPS time) and as NMEA GGA reads back to the same lon/lat and UTC times."""
    from riverdepth.io.ppk import write_pos
    from riverdepth.sim.formats import nav_lines, write_lines

    line = truth_line()
    c = np.arange(100.0, 7900.0, 3.0)
    lon, lat = lonlat(line, c, -50.0)
    t = T0 + (np.arange(c.size) * 1e9).astype("timedelta64[ns]")
    n = c.size
    write_pos(tmp_path / "a.pos", t + np.timedelta64(18, "s"), lat, lon, np.full(n, 50.0), np.ones(n, int),
              np.full(n, 12), *(np.full(n, 0.01),) * 3)
    write_lines(tmp_path / "a.nmea", nav_lines(t, lat, lon, np.zeros(n), 50.0, np.full(n, 12), np.ones(n),
                                               np.ones(n), np.full(n, 3.0), np.zeros(n)), eol="\r\n")
    for name, kind in (("a.pos", "RTKLIB .pos"), ("a.nmea", "NMEA")):
        tr = read_track(tmp_path / name)
        assert tr.kind == kind and len(tr) == n
        np.testing.assert_allclose(tr.lat, lat, atol=1e-7)
        np.testing.assert_allclose(tr.lon, lon, atol=1e-7)
        assert (tr.time == t).all()


def test_read_track_csv_and_geojson(tmp_path):
    """A CSV of lat/lon/time and a GeoJSON of points (in UTM) read back in file order."""
    gpd = pytest.importorskip("geopandas")
    line = truth_line()
    c = np.arange(100.0, 7900.0, 50.0)
    lon, lat = lonlat(line, c, 20.0)
    rows = "".join(f"{a:.9f},{b:.9f},2026-03-14T00:{k // 60:02d}:{k % 60:02d}Z\n" for k, (a, b) in enumerate(zip(lat, lon)))
    (tmp_path / "t.csv").write_text("# boat\nLatitude,Longitude,time_utc\n" + rows)
    tr = read_track(tmp_path / "t.csv")
    np.testing.assert_allclose(tr.lon, lon, atol=1e-9)
    assert tr.time[61] == np.datetime64("2026-03-14T00:01:01", "ns")
    x, y = line.point_at(c, 20.0)
    gpd.GeoDataFrame(geometry=gpd.points_from_xy(x, y), crs=CRS).to_file(tmp_path / "t.geojson")
    tr = read_track(tmp_path / "t.geojson")
    np.testing.assert_allclose(tr.lat, lat, atol=1e-8)
    assert np.isnat(tr.time).all()


def test_read_track_errors(tmp_path):
    """A missing file, and a CSV without lat/lon, name the file and what is accepted."""
    with pytest.raises(InputFileError, match="no such track file"):
        read_track(tmp_path / "none.pos")
    (tmp_path / "xy.csv").write_text("x,y\n1,2\n")
    with pytest.raises(InputFormatError, match="xy.csv: a track CSV needs latitude/longitude"):
        read_track(tmp_path / "xy.csv")


def test_read_points_latlon_xy_and_errors(tmp_path):
    """Point tables: lat/lon or x/y columns (any case) are found; a bad value names its row."""
    (tmp_path / "a.csv").write_text("id,LAT,Lon\n1,-0.9,117.3\n2,-0.8,117.4\n")
    t = read_points(tmp_path / "a.csv")
    assert t.kind == "latlon" and t.columns == ("Lon", "LAT") and t.x.tolist() == [117.3, 117.4]
    (tmp_path / "b.csv").write_text("Easting,Northing\n510000,9910000\n")
    assert read_points(tmp_path / "b.csv").kind == "xy"
    (tmp_path / "c.csv").write_text("lat,lon\n-0.9,117.3\n95,117.3\n")
    with pytest.raises(InputFormatError, match=r"row 2 of the data: lat = '95.0' is not a number in \[-90, 90\]"):
        read_points(tmp_path / "c.csv")
    (tmp_path / "d.csv").write_text("a,b\n1,2\n")
    with pytest.raises(InputFormatError, match="accepted pairs"):
        read_points(tmp_path / "d.csv")


def test_locate_points_adds_columns(tmp_path):
    """locate_points keeps the table's columns and adds chainage, offset (mm) and beyond."""
    line = truth_line()
    lon, lat = lonlat(line, np.array([505.0, 4005.0]), np.array([30.0, -12.0]))  # not at vertices
    path = tmp_path / "p.csv"
    path.write_text("name,lat,lon\n" + "".join(f"p{k},{b:.10f},{a:.10f}\n" for k, (a, b) in enumerate(zip(lon, lat))))
    out = locate_points(line, read_points(path), max_offset=20.0)
    assert list(out.columns) == ["name", "lat", "lon", "chainage_m", "offset_m", "beyond"]
    np.testing.assert_allclose(out.chainage_m, [505.0, 4005.0], atol=2e-3)
    np.testing.assert_allclose(out.offset_m, [30.0, -12.0], atol=2e-3)
    assert out.beyond.tolist() == [True, False]


@pytest.mark.parametrize("suffix", [".gpkg", ".geojson", ".csv"])
def test_write_centreline_round_trip(tmp_path, suffix):
    """A written centreline reads back with the same vertices (< 1 mm) and length; the GeoPackage has km posts."""
    line = truth_line()
    path = write_centreline(tmp_path / f"cl{suffix}", line, stations=1000.0)
    back = Centreline.read(path, CRS)
    assert np.max(np.hypot(back.x - line.x, back.y - line.y)) < 1e-3
    assert back.length == pytest.approx(line.length, abs=1e-3)
    if suffix == ".gpkg":
        import pyogrio

        assert [n for n, _ in pyogrio.list_layers(path)] == ["centreline", "stations"]
        st = pyogrio.read_dataframe(path, layer="stations")
        assert st.label.tolist()[:3] == ["km 0", "km 1", "km 2"]
        cl = pyogrio.read_dataframe(path, layer="centreline")
        assert cl["distance"][0] == "grid" and "grid metres of EPSG:32750" in cl["chainage"][0]
    with pytest.raises(InputFormatError, match="use .gpkg, .geojson or .csv"):
        write_centreline(tmp_path / "cl.kml", line)
