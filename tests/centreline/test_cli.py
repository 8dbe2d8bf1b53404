"""Tests for the `riverdepth centreline fit` and `riverdepth chainage` commands."""

from __future__ import annotations


import numpy as np
import pandas as pd
import pytest

from riverdepth.centreline.line import Centreline
from riverdepth.cli import main
from riverdepth.geodesy import Projector
from tests.lines import line_of_heading
from tests.paths import SHARED_DATA

CRS = "EPSG:32750"
MAHAKAM = SHARED_DATA / "mahakam" / "centreline_points.csv"


def truth_line():
    return line_of_heading(lambda s: 300 + 35 * np.sin(2 * np.pi * s / 6000), 8990.0, 10.0, 510000.0, 9910000.0)


def write_track_csv(path, line, chain, off):
    lon, lat = Projector(CRS).inverse(*line.point_at(chain, off))
    path.write_text("lat,lon\n" + "".join(f"{b:.9f},{a:.9f}\n" for a, b in zip(lon, lat)))


def test_centreline_fit_two_tracks(tmp_path, capsys):
    """Two track files (up at −60 m, down at +60 m) → a GeoPackage line within 1 m of the truth, passes reported."""
    line = truth_line()
    c = np.arange(50.0, 8950.0, 2.0)
    write_track_csv(tmp_path / "up.csv", line, c, -60.0)
    write_track_csv(tmp_path / "down.csv", line, c[::-1], 60.0)
    mouth = Projector(CRS).inverse(line.x[0], line.y[0])
    out = tmp_path / "cl.gpkg"
    rc = main(["centreline", "fit", str(tmp_path / "up.csv"), str(tmp_path / "down.csv"), "-o", str(out),
               f"--mouth={mouth[1]:.7f},{mouth[0]:.7f}", "--smooth", "500"])
    assert rc == 0
    text = capsys.readouterr().out
    assert "2 track(s)" in text and "pass 1 (track 1, upstream" in text and "pass 2 (track 2, downstream" in text
    assert "median -60.0 m" in text and "median +60.0 m" in text
    fit = Centreline.read(out, CRS)
    _, n, _ = line.locate(fit.x, fit.y)
    assert np.abs(n).max() < 1.0
    c_fit, _, _ = line.locate(fit.x[[0, -1]], fit.y[[0, -1]])
    assert c_fit[0] < 100.0 and c_fit[1] > 8900.0  # chainage 0 at --mouth
    assert main(["centreline", "fit", str(tmp_path / "up.csv"), "-o", str(out)]) == 2  # exists, no --overwrite
    assert "--overwrite" in capsys.readouterr().err


def test_chainage_command_to_stdout_and_file(tmp_path, capsys):
    """`riverdepth chainage` adds chainage_m, offset_m, beyond to lat/lon rows; -o writes the file."""
    line = truth_line()
    cl = tmp_path / "cl.csv"
    lon, lat = Projector(CRS).inverse(line.x, line.y)
    cl.write_text("latitude_deg,longitude_deg\n" + "".join(f"{b:.10f},{a:.10f}\n" for a, b in zip(lon, lat)))
    pts = tmp_path / "pts.csv"
    plon, plat = Projector(CRS).inverse(*line.point_at(np.array([1205.0, 7005.0]), np.array([40.0, -25.0]), extend=True))
    plon2, plat2 = Projector(CRS).inverse(*line.point_at(np.array([-100.0]), np.array([0.0]), extend=True))
    pts.write_text("id,lat,lon\n" + "".join(f"{k},{b:.10f},{a:.10f}\n" for k, (a, b) in
                                            enumerate(zip(np.r_[plon, plon2], np.r_[plat, plat2]))))
    assert main(["chainage", str(cl), "--points", str(pts), "--crs", CRS]) == 0
    captured = capsys.readouterr()
    rows = [r.split(",") for r in captured.out.strip().splitlines()]
    assert rows[0] == ["id", "lat", "lon", "chainage_m", "offset_m", "beyond"]
    np.testing.assert_allclose([float(r[3]) for r in rows[1:]], [1205.0, 7005.0, 0.0], atol=0.01)
    np.testing.assert_allclose([float(r[4]) for r in rows[1:3]], [40.0, -25.0], atol=0.01)
    assert [r[5] for r in rows[1:]] == ["False", "False", "True"]
    assert "3 points, 1 beyond" in captured.err and "grid metres of EPSG:32750" in captured.err
    out = tmp_path / "out.csv"
    assert main(["chainage", str(cl), "--points", str(pts), "-o", str(out), "-q", "--distance", "ground"]) == 0
    table = pd.read_csv(out)
    assert table.chainage_m[0] == pytest.approx(1205.0 / 0.99960, rel=1e-4)  # ground distance near the CM


def test_chainage_errors_are_one_line(tmp_path, capsys):
    """A points file without coordinate columns exits 2 with one line naming the file and the accepted columns."""
    line = truth_line()
    cl = tmp_path / "cl.csv"
    lon, lat = Projector(CRS).inverse(line.x, line.y)
    cl.write_text("lat,lon\n" + "".join(f"{b},{a}\n" for a, b in zip(lon, lat)))
    (tmp_path / "p.csv").write_text("a,b\n1,2\n")
    assert main(["chainage", str(cl), "--points", str(tmp_path / "p.csv")]) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "p.csv: no coordinate columns" in err and "latitude_deg/longitude_deg" in err


def test_chainage_of_the_mahakam_gauges(tmp_path, capsys):
    """The Mahakam polyline: the three gauges (on vertices) get their vertex chainage; TanjungDewa ≈ 41.5 km."""
    if not MAHAKAM.exists():
        pytest.skip(f"{MAHAKAM} not present")
    rows = [r.split(",") for r in MAHAKAM.read_text().splitlines()[1:] if r.strip()]
    gauges = tmp_path / "gauges.csv"
    gauges.write_text("gauge,latitude_deg,longitude_deg\n" + "".join(
        f"{r[0]},{r[1]},{r[2]}\n" for r in rows if r[0] in ("MuaraPegah", "TanjungDewa", "Samarinda")))
    assert main(["chainage", str(MAHAKAM), "--points", str(gauges), "--crs", CRS, "-o", str(tmp_path / "g.csv")]) == 0
    table = pd.read_csv(tmp_path / "g.csv").set_index("gauge")
    line = Centreline.read(MAHAKAM, CRS)
    names = [r[0] for r in rows]
    for name in table.index:
        assert table.chainage_m[name] == pytest.approx(line.vertex_chainage[names.index(name)], abs=1e-3)
        assert abs(table.offset_m[name]) < 1e-3
    assert table.chainage_m["MuaraPegah"] == 0.0
    assert table.chainage_m["TanjungDewa"] == pytest.approx(41547.5, abs=1.0)
