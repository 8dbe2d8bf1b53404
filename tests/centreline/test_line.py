"""Tests for riverdepth.centreline.line and riverdepth.io.vectors, against analytic answers."""

from __future__ import annotations

import pickle

import numpy as np
import pytest
import shapely
from hypothesis import given, settings, strategies as st
from pyproj import Geod

from riverdepth.centreline.line import Centreline
from riverdepth.errors import CentrelineError, InputFileError, InputFormatError
from riverdepth.geodesy import Projector
from tests.lines import meander
from tests.paths import SHARED_DATA

CRS = "EPSG:32750"
DATA = SHARED_DATA
MAHAKAM = DATA / "mahakam" / "centreline_points.csv"


def straight(length=1000.0, nvert=5):
    """A line along +x from (0, 0), with ``nvert`` vertices."""
    x = np.linspace(0.0, length, nvert)
    return Centreline(x, np.zeros_like(x), CRS)


# --- locate / point_at ---------------------------------------------------------------------------------

def test_straight_line_chainage_is_x_offset_is_y():
    """Along +x: chainage = x, offset = +y (left of +x), beyond flags on both ends with clamped chainage."""
    line = straight()
    x = np.array([-50.0, 0.0, 123.4, 250.0, 999.0, 1000.0, 1070.0])
    y = np.array([3.0, -2.0, 7.5, -40.0, 0.0, 1.0, -6.0])
    chain, off, beyond = line.locate(x, y)
    np.testing.assert_allclose(chain, np.clip(x, 0, 1000), atol=1e-9)
    np.testing.assert_allclose(off, y, atol=1e-9)
    assert beyond.tolist() == [True, False, False, False, False, False, True]


def test_point_at_inverts_locate_on_straight_line():
    """point_at(locate(p)) == p to < 1e-9 m for points within the line's span."""
    line = straight()
    rng = np.random.default_rng(1)
    x, y = rng.uniform(0, 1000, 500), rng.uniform(-200, 200, 500)
    bx, by = line.point_at(*line.locate(x, y)[:2])
    assert np.max(np.hypot(bx - x, by - y)) < 1e-9


def test_extend_measures_beyond_the_ends():
    """With extend=True a point past an end gets chainage < 0 or > length, and point_at inverts it."""
    line = straight()
    chain, off, beyond = line.locate([-50.0, 1070.0], [3.0, -6.0], extend=True)
    np.testing.assert_allclose(chain, [-50.0, 1070.0], atol=1e-9)
    np.testing.assert_allclose(off, [3.0, -6.0], atol=1e-9)
    assert beyond.all()
    bx, by = line.point_at(chain, off, extend=True)
    np.testing.assert_allclose(bx, [-50.0, 1070.0], atol=1e-9)
    np.testing.assert_allclose(by, [3.0, -6.0], atol=1e-9)


def test_point_at_outside_the_line_is_nan():
    """Chainage outside [0, length] or NaN gives NaN without extend; the ends themselves are valid."""
    x, y = straight().point_at([-1.0, 0.0, 1000.0, 1000.5, np.nan], 2.0)
    assert np.isnan(x[[0, 3, 4]]).all() and np.isnan(y[[0, 3, 4]]).all()
    np.testing.assert_allclose(x[1:3], [0.0, 1000.0])
    np.testing.assert_allclose(y[1:3], [2.0, 2.0])


def test_line_going_north_west_is_positive():
    """Facing north (upstream), a point to the west is on the left: positive offset."""
    line = Centreline([500000.0, 500000.0], [9000000.0, 9001000.0], CRS)
    _, off, _ = line.locate([499990.0, 500010.0], [9000500.0, 9000500.0])
    np.testing.assert_allclose(off, [10.0, -10.0], atol=1e-9)
    x, _ = line.point_at(500.0, 10.0)
    assert x == pytest.approx(499990.0, abs=1e-9)


def test_circle_arc_chainage_is_r_times_angle():
    """500 vertices on R = 2 km anticlockwise: chainage = R·angle, offset = R − r, within the chord tolerance."""
    R, nv = 2000.0, 500
    th = np.linspace(0.0, np.pi, nv)
    line = Centreline(300000 + R * np.cos(th), 9500000 + R * np.sin(th), CRS)
    rng = np.random.default_rng(2)
    ang = rng.uniform(0.01, np.pi - 0.01, 400)
    r = R + np.where(rng.random(400) < 0.5, -100.0, 100.0)
    chain, off, beyond = line.locate(300000 + r * np.cos(ang), 9500000 + r * np.sin(ang))
    half = np.pi / (nv - 1) / 2  # half the angle of one chord
    # along a chord the foot moves r·sin(α) for R·α of arc: error ≤ |r − R|·half + O(R·half³)
    assert np.max(np.abs(chain - R * ang)) < 100.0 * half + 0.01
    # inside the arc (r < R) is the left bank of a counter-clockwise line: positive; sagitta ~1 cm
    np.testing.assert_allclose(off, R - r, atol=0.05)
    assert not beyond.any()


def test_tie_at_a_vertex_takes_the_lowest_segment():
    """A point on the bisector inside a bend is equidistant from both segments: the first one wins, always."""
    line = Centreline([0.0, 1.0, 1.0], [0.0, 0.0, 1.0], CRS)
    chain, off, _ = line.locate(0.5, 0.5)
    assert (float(chain), float(off)) == (0.5, 0.5)
    rng = np.random.default_rng(3)
    px = np.concatenate((rng.uniform(-1, 2, 999), [0.5]))
    py = np.concatenate((rng.uniform(-1, 2, 999), [0.5]))
    for order in (np.arange(1000), np.arange(1000)[::-1]):
        c, o, _ = line.locate(px[order], py[order])
        k = int(np.flatnonzero(order == 999)[0])
        assert (c[k], o[k]) == (0.5, 0.5)


def test_outer_wedge_offset_is_distance_to_vertex():
    """Outside a left bend, past the vertex, the offset is minus the distance to the vertex."""
    line = Centreline([0.0, 1.0, 1.0], [0.0, 0.0, 1.0], CRS)
    chain, off, beyond = line.locate([2.0, 3.0], [-1.0, 0.0])
    np.testing.assert_allclose(chain, [1.0, 1.0])
    np.testing.assert_allclose(off, [-np.sqrt(2.0), -2.0])
    assert not beyond.any()


def test_nan_in_nan_out_and_shapes_kept():
    """NaN coordinates give NaN chainage/offset with beyond False; a 2-D input keeps its shape."""
    line = straight()
    x = np.array([[10.0, np.nan], [20.0, 30.0]])
    y = np.array([[1.0, 1.0], [np.nan, 2.0]])
    chain, off, beyond = line.locate(x, y)
    assert chain.shape == off.shape == beyond.shape == (2, 2)
    assert np.isnan(chain[0, 1]) and np.isnan(off[1, 0]) and not beyond[0, 1] and not beyond[1, 0]
    np.testing.assert_allclose(chain[[0, 1], [0, 1]], [10.0, 30.0])


def test_max_offset_flags_far_points():
    """|offset| > max_offset is flagged beyond; chainage and offset are still given."""
    chain, off, beyond = straight().locate([100.0, 100.0, 100.0], [49.0, -51.0, np.nan], max_offset=50.0)
    assert beyond.tolist() == [False, True, False]
    np.testing.assert_allclose(off[:2], [49.0, -51.0])


@st.composite
def smooth_lines(draw):
    """A random smooth line (heading a sum of two sinusoids) and points near it.

    Curvature stays below 1/225 m, so points within ~100 m (3σ of 30 m) lie inside the line's tubular
    neighbourhood, where (L, n) is unique and the round trip must hold.
    """
    a1 = draw(st.floats(0.0, 0.35))
    a2 = draw(st.floats(0.0, 0.35))
    w1 = draw(st.floats(1000.0, 4000.0))
    w2 = draw(st.floats(1000.0, 2000.0))
    base = draw(st.floats(0.0, 2 * np.pi))
    nv = draw(st.integers(25, 150))
    s = np.linspace(0.0, 5000.0, nv)
    head = base + a1 * np.sin(2 * np.pi * s / w1) + a2 * np.sin(2 * np.pi * s / w2 + 1.0)
    ds = np.diff(s)
    x = 400000 + np.concatenate(([0.0], np.cumsum(np.sin(head[:-1]) * ds)))
    y = 9600000 + np.concatenate(([0.0], np.cumsum(np.cos(head[:-1]) * ds)))
    seed = draw(st.integers(0, 2**31))
    return x, y, seed


@settings(max_examples=40, deadline=None)
@given(smooth_lines())
def test_locate_point_at_locate_is_stable(case):
    """Near a random smooth line, locate → point_at → locate gives the same (L, n), and L is in [0, length]."""
    x, y, seed = case
    line = Centreline(x, y, CRS)
    rng = np.random.default_rng(seed)
    k = rng.integers(0, x.size, 300)
    px, py = x[k] + rng.normal(0, 30, 300), y[k] + rng.normal(0, 30, 300)
    chain, off, _ = line.locate(px, py)
    assert np.all((chain >= 0) & (chain <= line.length))
    bx, by = line.point_at(chain, off)
    chain2, off2, _ = line.locate(bx, by)
    np.testing.assert_allclose(chain2, chain, atol=1e-6)
    np.testing.assert_allclose(off2, off, atol=1e-6)


# --- other methods -----------------------------------------------------------------------------------------

def test_reversed_swaps_chainage_and_offset_sign():
    """On the reversed line chainage = length − L and offset = −n."""
    line = meander(3000.0, 25.0)
    rev = line.reversed()
    rng = np.random.default_rng(4)
    px, py = line.point_at(rng.uniform(100, 2900, 200), rng.uniform(-30, 30, 200))
    chain, off, _ = line.locate(px, py)
    chain_r, off_r, _ = rev.locate(px, py)
    np.testing.assert_allclose(chain_r, line.length - chain, atol=1e-6)
    np.testing.assert_allclose(off_r, -off, atol=1e-6)
    assert rev.length == pytest.approx(line.length)


def test_direction_at_is_grid_azimuth():
    """A line east then north has azimuth 90° then 0°; NaN outside the line."""
    line = Centreline([0.0, 100.0, 100.0], [0.0, 0.0, 100.0], CRS)
    np.testing.assert_allclose(line.direction_at([0.0, 50.0, 150.0, 200.0]), [90.0, 90.0, 0.0, 0.0])
    assert np.isnan(line.direction_at(250.0))
    np.testing.assert_allclose(line.reversed().direction_at([10.0, 150.0]), [180.0, 270.0])


def test_stations_every_km():
    """Posts at 0, 1, 2 km on a 2.5 km line along x, labelled 'km N'; a post at an exact end is kept."""
    st_ = straight(2500.0).stations(1000.0)
    np.testing.assert_allclose(st_["chainage_m"], [0.0, 1000.0, 2000.0])
    np.testing.assert_allclose(st_["x"], [0.0, 1000.0, 2000.0])
    np.testing.assert_allclose(st_["y"], 0.0)
    assert st_["label"].tolist() == ["km 0", "km 1", "km 2"]
    assert straight(3000.0).stations(500.0)["label"].tolist()[-2:] == ["km 2.5", "km 3"]
    with pytest.raises(CentrelineError, match="interval"):
        straight().stations(0.0)


def test_attributes_and_shapely():
    """vertex_chainage starts at 0 and ends at length; to_shapely has the same vertices and length."""
    line = meander(2000.0, 20.0)
    assert line.vertex_chainage[0] == 0.0
    assert line.vertex_chainage[-1] == pytest.approx(line.length)
    geom = line.to_shapely()
    assert geom.length == pytest.approx(line.length, rel=1e-12)
    np.testing.assert_array_equal(shapely.get_coordinates(geom), np.c_[line.x, line.y])
    again = pickle.loads(pickle.dumps(line))
    np.testing.assert_array_equal(again.locate(line.x[3] + 1, line.y[3])[0], line.locate(line.x[3] + 1, line.y[3])[0])


# --- orientation, distance kinds ----------------------------------------------------------------------------

def test_oriented_puts_chainage_zero_at_the_nearer_end():
    """oriented(p) keeps the line if p is nearer its start and reverses it if nearer its end."""
    line = straight()
    assert line.oriented(-5.0, 3.0) is line
    rev = line.oriented(1100.0, 0.0)
    np.testing.assert_allclose(rev.x, line.x[::-1])
    with pytest.raises(CentrelineError, match="not a finite point"):
        line.oriented(np.nan, 0.0)


def test_read_with_mouth_orients_the_line(tmp_path):
    """read(mouth='lat,lon') gives chainage 0 at the end nearer the mouth, whatever the file's order."""
    path = tmp_path / "line.csv"
    path.write_text("lat,lon\n" + "".join(f"{la},{lo}\n" for lo, la in zip(LON[::-1], LAT[::-1])))
    line = Centreline.read(path, CRS, mouth=f"{LAT[0]},{LON[0]}")
    ex, ey = expected_xy()
    np.testing.assert_allclose(line.x, ex, atol=1e-6)
    with pytest.raises(CentrelineError, match="expected 'lat,lon'"):
        Centreline.read(path, CRS, mouth="north")


def test_ground_distance_matches_the_geodesic():
    """Ground length at h = 0 of a 20 km line off the central meridian = ellipsoidal (geodesic) length, < 2 mm."""
    geod = Geod(ellps="WGS84")
    lon = np.linspace(118.2, 118.35, 41)  # ~135 km east of the 117°E central meridian: k ≈ 0.99982
    lat = np.linspace(-0.9, -0.8, 41)
    grid = Centreline.from_lonlat(lon, lat, CRS)
    ground = grid.with_distance("ground", 0.0)
    length = geod.line_length(lon, lat)
    assert ground.length == pytest.approx(length, abs=2e-3)
    assert abs(grid.length - length) > 3.0  # the grid length differs by the scale factor (here ~3.7 m)
    assert ground.describe()["distance"] == "ground" and grid.describe()["distance"] == "grid"


def test_ground_distance_height_factor_and_inverse():
    """At height h chainage grows by (R + h) / R; locate and point_at stay inverse; offsets scale the same."""
    lon = np.array([117.0, 117.0])
    lat = np.array([-1.0, -0.9])  # on the central meridian: k = 0.9996 exactly
    g0 = Centreline.from_lonlat(lon, lat, CRS, distance="ground", height_m=0.0)
    g1 = g0.with_distance("ground", 1000.0)
    radius = 6.371e6
    assert g1.length / g0.length == pytest.approx((radius + 1000.0) / radius, rel=2e-6)
    grid = g0.with_distance("grid")
    assert g0.length / grid.length == pytest.approx(1 / 0.9996, rel=1e-7)
    px, py = g1.point_at([1000.0, 5000.0], [30.0, -40.0])
    c, n, _ = g1.locate(px, py)
    np.testing.assert_allclose(c, [1000.0, 5000.0], atol=1e-6)
    np.testing.assert_allclose(n, [30.0, -40.0], atol=1e-6)
    _, ngrid, _ = grid.locate(px, py)
    np.testing.assert_allclose(n / ngrid, g1.length / grid.length, rtol=1e-9)
    with pytest.raises(CentrelineError, match="distance = 'sky'"):
        Centreline([0, 1], [0, 0], CRS, distance="sky")


# --- stations and sections -------------------------------------------------------------------------------------

def test_stations_at_given_chainages():
    """stations(at=…) puts posts where asked; a chainage off the line names it and the line's range."""
    st_ = straight(2500.0).stations(at=[0.0, 1234.5, 2500.0])
    np.testing.assert_allclose(st_["x"], [0.0, 1234.5, 2500.0])
    assert st_["label"].tolist() == ["km 0", "km 1.2345", "km 2.5"]
    with pytest.raises(CentrelineError, match="chainage 3000.0 m; the line runs from 0 to 2500.0"):
        straight(2500.0).stations(at=[3000.0])


def test_sections_perpendicular_with_width():
    """On a line along +x, a 200 m section at L runs from (L, −100) (right bank) to (L, +100) (left bank)."""
    sec = straight(1000.0).sections(250.0, width=200.0)
    np.testing.assert_allclose(sec["chainage_m"], [0.0, 250.0, 500.0, 750.0, 1000.0])
    xy = np.array([shapely.get_coordinates(g) for g in sec["geometry"]])
    np.testing.assert_allclose(xy[:, 0, 0], sec["chainage_m"], atol=1e-9)
    np.testing.assert_allclose(xy[:, :, 1], [[-100.0, 100.0]] * 5, atol=1e-9)
    np.testing.assert_allclose(sec["left_m"], 100.0)
    with pytest.raises(CentrelineError, match="width"):
        straight().sections(100.0)


def test_section_at_a_vertex_is_on_the_bisector():
    """At the vertex of a right-angle bend the section is perpendicular to the bisector (45°)."""
    line = Centreline([0.0, 100.0, 100.0], [0.0, 0.0, 100.0], CRS)
    sec = line.sections(at=[100.0], width=20.0)
    (a, b) = shapely.get_coordinates(sec["geometry"][0])
    d = (b - a) / np.hypot(*(b - a))
    np.testing.assert_allclose(d, [-np.sqrt(0.5), np.sqrt(0.5)], atol=1e-12)


def test_sections_clipped_to_a_polygon():
    """Clipped to a river polygon 60 m left / 40 m right of the line, with an island cut out of the middle."""
    river = shapely.Polygon([(-10, -40), (1010, -40), (1010, 60), (-10, 60)])
    sec = straight(1000.0).sections(at=[100.0, 500.0], polygon=river)
    np.testing.assert_allclose(sec["left_m"], 60.0)
    np.testing.assert_allclose(sec["right_m"], 40.0)
    island = river.difference(shapely.box(480, 10, 520, 30))
    sec = straight(1000.0).sections(at=[500.0], polygon=island, width=1000.0)
    assert sec["left_m"][0] == pytest.approx(10.0)  # only the piece through the centreline point
    outside = straight(1000.0).sections(at=[500.0], polygon=shapely.box(0, 100, 10, 110))
    assert np.isnan(outside["left_m"][0]) and outside["geometry"][0].is_empty


# --- construction errors -----------------------------------------------------------------------------------

def test_duplicate_vertices_dropped():
    """Consecutive duplicate vertices are dropped; the geometry is unchanged."""
    line = Centreline([0.0, 0.0, 10.0, 10.0, 20.0], [0.0, 0.0, 0.0, 0.0, 5.0], CRS)
    assert line.x.tolist() == [0.0, 10.0, 20.0]
    assert line.length == pytest.approx(10.0 + np.hypot(10.0, 5.0))


@pytest.mark.parametrize("x, y, match", [
    ([0.0, 0.0], [1.0, 1.0], "1 distinct vertex"),
    ([0.0], [0.0], "1 distinct vertex"),
    ([0.0, np.nan, 2.0], [0.0, 1.0, 2.0], "vertex 1 is not finite"),
    ([0.0, 10.0, 10.0, 5.0, 5.0], [0.0, 0.0, 10.0, 10.0, -5.0], "intersects itself"),
    ([0.0, 10.0, 10.0, 0.0], [0.0, 0.0, 10.0, 0.0], "closed"),
])
def test_bad_lines_raise(x, y, match):
    """Too few vertices, NaN, a self-crossing or a closed line raise CentrelineError naming the problem."""
    with pytest.raises(CentrelineError, match=match):
        Centreline(x, y, CRS)


def test_self_crossing_message_names_segments():
    """The message of a self-crossing line names the two segments and where they cross."""
    with pytest.raises(CentrelineError, match=r"segments 0 and 3 cross near x=5.0, y=0.0"):
        Centreline([0.0, 10.0, 10.0, 5.0, 5.0], [0.0, 0.0, 10.0, 10.0, -5.0], CRS)


# --- reading files -------------------------------------------------------------------------------------------

LON = np.array([117.30, 117.31, 117.33, 117.32])
LAT = np.array([-0.90, -0.88, -0.86, -0.84])


def expected_xy():
    return Projector(CRS).forward(LON, LAT)


def test_from_lonlat_projects():
    """from_lonlat gives the Projector's coordinates; 'auto' picks UTM 50S here."""
    ex, ey = expected_xy()
    line = Centreline.from_lonlat(LON, LAT, CRS)
    np.testing.assert_allclose(line.x, ex, atol=1e-6)
    np.testing.assert_allclose(line.y, ey, atol=1e-6)
    assert Centreline.from_lonlat(LON, LAT, "auto").crs.to_epsg() == 32750


@pytest.mark.parametrize("header", ["latitude_deg,longitude_deg", "Lat,Lon", "LATITUDE,LONGITUDE"])
def test_read_csv(tmp_path, header):
    """A CSV with any accepted column pair (any case) gives the projected vertices in file order."""
    lat_name, lon_name = header.split(",")
    text = f"# a comment\nname,{lon_name},{lat_name}\n" + "".join(
        f"v{k},{lo},{la}\n" for k, (lo, la) in enumerate(zip(LON, LAT)))
    path = tmp_path / "line.csv"
    path.write_text(text)
    line = Centreline.read(path, CRS)
    ex, ey = expected_xy()
    np.testing.assert_allclose(line.x, ex, atol=1e-6)
    np.testing.assert_allclose(line.y, ey, atol=1e-6)
    rev = Centreline.read(path, CRS, reverse=True)
    np.testing.assert_allclose(rev.x, ex[::-1], atol=1e-6)


def test_read_csv_wrong_columns(tmp_path):
    """A CSV without lat/lon columns names the columns that would be accepted."""
    path = tmp_path / "bad.csv"
    path.write_text("name,x,y\na,1,2\nb,3,4\n")
    with pytest.raises(InputFormatError, match="latitude_deg/longitude_deg, lat/lon, latitude/longitude") as e:
        Centreline.read(path, CRS)
    assert "bad.csv" in str(e.value)


def test_read_csv_bad_value_names_line(tmp_path):
    """A non-numeric latitude names the file, the line number and the value."""
    path = tmp_path / "bad.csv"
    path.write_text("lat,lon\n-0.9,117.3\nabc,117.31\n")
    with pytest.raises(InputFormatError, match=r"bad.csv:3: lat = 'abc'"):
        Centreline.read(path, CRS)


def test_read_missing_file(tmp_path):
    """A missing file raises InputFileError naming it."""
    with pytest.raises(InputFileError, match="nope.gpkg"):
        Centreline.read(tmp_path / "nope.gpkg", CRS)


@pytest.mark.parametrize("suffix", [".geojson", ".gpkg"])
def test_read_vector_file_in_wgs84(tmp_path, suffix):
    """GeoJSON and GeoPackage written by geopandas in EPSG:4326 give the same vertices (< 1 mm)."""
    gpd = pytest.importorskip("geopandas")
    path = tmp_path / f"line{suffix}"
    gpd.GeoDataFrame({"name": ["river"]}, geometry=[shapely.LineString(np.c_[LON, LAT])],
                     crs="EPSG:4326").to_file(path)
    line = Centreline.read(path, CRS)
    ex, ey = expected_xy()
    assert np.max(np.hypot(line.x - ex, line.y - ey)) < 1e-3


def test_read_reprojects_from_another_projected_crs(tmp_path):
    """A GeoPackage in UTM 50N-extended (EPSG:32650) is reprojected to UTM 50S to < 1 mm."""
    gpd = pytest.importorskip("geopandas")
    path = tmp_path / "line.gpkg"
    gdf = gpd.GeoDataFrame(geometry=[shapely.LineString(np.c_[LON, LAT])], crs="EPSG:4326").to_crs("EPSG:32650")
    gdf.to_file(path)
    line = Centreline.read(path, CRS)
    ex, ey = expected_xy()
    assert np.max(np.hypot(line.x - ex, line.y - ey)) < 1e-3


def test_read_picks_the_line_layer(tmp_path):
    """In a GeoPackage with a point layer first, the line layer is used; layer= selects explicitly."""
    gpd = pytest.importorskip("geopandas")
    path = tmp_path / "two.gpkg"
    gpd.GeoDataFrame(geometry=shapely.points(np.c_[LON, LAT]), crs="EPSG:4326").to_file(path, layer="gauges")
    gpd.GeoDataFrame(geometry=[shapely.LineString(np.c_[LON, LAT])], crs="EPSG:4326").to_file(path, layer="river")
    line = Centreline.read(path, CRS)
    assert line.name == "river" and line.x.size == 4
    with pytest.raises(CentrelineError, match="no LineString"):
        Centreline.read(path, CRS, layer="gauges")
    with pytest.raises(CentrelineError, match=r"no layer 'x'; layers: \['gauges', 'river'\]"):
        Centreline.read(path, CRS, layer="x")


def test_read_file_without_line(tmp_path):
    """A GeoJSON of points only raises CentrelineError naming the file."""
    gpd = pytest.importorskip("geopandas")
    path = tmp_path / "points.geojson"
    gpd.GeoDataFrame(geometry=shapely.points(np.c_[LON, LAT]), crs="EPSG:4326").to_file(path)
    with pytest.raises(CentrelineError, match="points.geojson: no LineString"):
        Centreline.read(path, CRS)


def test_read_multilinestring_parts_joined(tmp_path):
    """MultiLineString parts that join end to end (one drawn backwards, out of order) are merged in order."""
    gpd = pytest.importorskip("geopandas")
    xy = np.c_[LON, LAT]
    multi = shapely.MultiLineString([xy[0:2], xy[3:1:-1], xy[1:3]])  # 0-1, 3-2 (backwards), 1-2
    path = tmp_path / "multi.gpkg"
    gpd.GeoDataFrame(geometry=[multi], crs="EPSG:4326").to_file(path)
    line = Centreline.read(path, CRS)
    ex, ey = expected_xy()
    assert line.x.size == 4
    assert np.max(np.hypot(line.x - ex, line.y - ey)) < 1e-3


def test_read_multilinestring_gap_raises(tmp_path):
    """MultiLineString parts with a gap raise CentrelineError naming the file and the gap."""
    gpd = pytest.importorskip("geopandas")
    xy = np.c_[LON, LAT]
    multi = shapely.MultiLineString([xy[0:2], xy[2:4]])
    path = tmp_path / "gap.gpkg"
    gpd.GeoDataFrame(geometry=[multi], crs="EPSG:4326").to_file(path)
    with pytest.raises(CentrelineError, match=r"gap.gpkg:gap: 2 line parts do not join end to end"):
        Centreline.read(path, CRS)


def test_read_garbage_file(tmp_path):
    """A file GDAL cannot read raises InputFormatError listing accepted formats."""
    path = tmp_path / "line.gpkg"
    path.write_bytes(b"not a geopackage at all")
    with pytest.raises(InputFormatError, match="GeoPackage, GeoJSON, Shapefile"):
        Centreline.read(path, CRS)


# --- the Mahakam polyline --------------------------------------------------------------------------------

def test_mahakam_centreline():
    """Mahakam line in UTM 50S: length = geodesic length × UTM scale (~0.9996); the gauges sit on vertices."""
    if not MAHAKAM.exists():
        pytest.skip(f"{MAHAKAM} not present")
    line = Centreline.read(MAHAKAM, CRS)
    rows = [ln.split(",") for ln in MAHAKAM.read_text().splitlines()[1:] if ln.strip()]
    names = [r[0] for r in rows]
    lat = np.array([float(r[1]) for r in rows])
    lon = np.array([float(r[2]) for r in rows])
    assert line.x.size == 37 and names[0] == "MuaraPegah"
    geod_len = Geod(ellps="WGS84").line_length(lon, lat)
    # 0.2° from the central meridian 117°E the UTM scale is 0.9996·(1 + ~1e-5)
    assert line.length / geod_len == pytest.approx(0.99961, abs=5e-5)
    assert 65000 < line.length < 67000
    gx, gy = Projector(CRS).forward(lon, lat)
    chain, off, beyond = line.locate(gx, gy)
    for name in ("MuaraPegah", "TanjungDewa", "Samarinda"):
        k = names.index(name)
        assert chain[k] == pytest.approx(line.vertex_chainage[k], abs=1e-6)
        assert abs(off[k]) < 1e-6 and not beyond[k]
    assert line.vertex_chainage[names.index("TanjungDewa")] == pytest.approx(41547.5, abs=1.0)
