"""Tests for riverdepth.tide.loader and the extended gauges.csv of riverdepth.io.tides."""

from __future__ import annotations

import warnings

import numpy as np
import pytest

from riverdepth.errors import InputFormatError, RiverdepthWarning, TideError
from riverdepth.io.tides import read_gauge_index, read_series_file, read_tide_tables, write_series_csv
from riverdepth.tide import (ConstantSource, HarmonicSource, RiverTide, SecondarySource, SeriesSource, ShapeSource,
    TableSource, find_extremes, load_tide_source, read_gauge_sources)
from riverdepth.utc import to_ns, to_seconds
from tests.paths import REPO, SHARED_DATA

ROOT = REPO
T0 = np.datetime64("2024-03-01T00:00:00", "ns")
T0S = float(to_seconds(T0))
OMEGA = 2 * np.pi / (12.4206 * 3600.0)
DAY = 86400.0


def level(s, t_s):
    """A progressive M2 + M4 tide (s in m, t in s since T0)."""
    lag = 2.0 * 3600 * s / 50_000.0
    return 1.5 + (1.0 - 0.004 * s / 1000) * np.cos(OMEGA * (t_s - lag)) + 0.08 * np.cos(2 * OMEGA * (t_s - lag) - 1.0)


def write_extremes(path, s, t0, t1):
    tg = np.arange(t0, t1, 60.0)
    ev = find_extremes(tg, level(s, tg), max_gap_s=120.0)
    rows = [f"{np.datetime_as_string(to_ns(T0S + t), unit='m')}Z,{k},{h:.3f}" for t, k, h in zip(ev.t, ev.kinds, ev.h)]
    path.write_text("time_utc,kind,height_m\n" + "\n".join(rows) + "\n")


def write_series(path, s, t0, t1, step=600.0):
    ts = np.arange(t0, t1, step)
    write_series_csv(path, to_ns(T0S + ts), level(s, ts))


INDEX = """name,latitude_deg,longitude_deg,datum,file,chainage_m,method,series,reference,hw_time_offset_min,lw_time_offset_min,hw_height_ratio,lw_height_ratio,level_m,sigma_m,max_gap_min
Mouth,-0.90,117.50,CD,mouth.csv,0,tables,,,,,,,,,
Shaped,-0.90,117.40,CD,shaped.csv,10000,,shaped_learn.csv,,,,,,,,
Rec,-0.90,117.30,CD,rec.csv,20000,series,,,,,,,,,60
Harm,-0.90,117.20,CD,harm.csv,30000,harmonic,,,,,,,,,
Sec,,,CD,,40000,secondary,,Rec,40,50,0.9,0.9,,0.15,
Weir,,,CD,,50000,constant,,,,,,,2.40,,
"""


@pytest.fixture(scope="module")
def tide_dir(tmp_path_factory):
    d = tmp_path_factory.mktemp("tides")
    write_extremes(d / "mouth.csv", 0.0, 0, 5 * DAY)
    write_extremes(d / "shaped.csv", 10_000.0, 0, 5 * DAY)
    write_series(d / "shaped_learn.csv", 10_000.0, -20 * DAY, -1 * DAY)
    write_series(d / "rec.csv", 20_000.0, -0.5 * DAY, 5.5 * DAY)
    write_series(d / "harm.csv", 30_000.0, -31 * DAY, -1 * DAY)
    (d / "gauges.csv").write_text(INDEX.replace(",,shaped_learn.csv", ",shape,shaped_learn.csv", 1))
    return d


def test_every_method_builds_from_one_directory(tide_dir):
    """tables, shape, series, harmonic, secondary and constant rows give the right sources, in chainage order."""
    rt = load_tide_source(tide_dir)
    kinds = [type(s) for s in rt.sources]
    assert kinds == [TableSource, ShapeSource, SeriesSource, HarmonicSource, SecondarySource, ConstantSource]
    assert [s.method for s in rt.sources] == ["tables", "shape", "series", "harmonic", "secondary", "constant"]
    assert rt.sources[2].max_gap_s == 3600.0 and rt.sources[4].sigma_m == 0.15 and rt.sources[5].level_m == 2.4
    assert rt.sources[1].model.trained_on.startswith("shaped_learn.csv")
    np.testing.assert_array_equal(rt.chainages_m, [0, 10_000, 20_000, 30_000, 40_000, 50_000])


def test_river_over_mixed_sources_is_close_to_the_truth(tide_dir):
    """Between the tables, shape, series and harmonic gauges the level follows the true tide within 6 cm."""
    rt = load_tide_source(tide_dir)
    q_s = np.arange(1 * DAY, 4 * DAY, 900.0)
    q = to_ns(T0S + q_s)
    for s in (0.0, 5000.0, 10_000.0, 15_000.0, 20_000.0, 25_000.0, 30_000.0):
        r = rt.level(s, q)
        err = r.level_m - level(s, q_s)
        assert np.isfinite(r.level_m).all(), s
        assert np.sqrt(np.mean(err ** 2)) < 0.06, (s, np.sqrt(np.mean(err ** 2)))
        assert (r.uncertainty_m > 0).all()
    # the secondary port is the series gauge shifted by 40/50 min and scaled 0.9
    sec = rt.level(40_000.0, q).level_m
    assert np.isfinite(sec).all() and np.nanmax(sec) < 0.9 * np.nanmax(level(20_000.0, q_s)) + 0.01
    # towards the weir the level is blended at the same time: at the weir 2.40 m
    np.testing.assert_allclose(rt.level(50_000.0, q).level_m, 2.40)


def test_read_tide_tables_stays_tables_only(tide_dir, tmp_path):
    """read_tide_tables refuses rows with other methods (naming the row); the original 5-column format still reads."""
    with pytest.raises(InputFormatError, match=r"gauges.csv:3: gauge 'Shaped' uses method 'shape'"):
        read_tide_tables(tide_dir)
    write_extremes(tmp_path / "A.csv", 0.0, 0, 3 * DAY)
    write_extremes(tmp_path / "B.csv", 25_000.0, 0, 3 * DAY)
    (tmp_path / "gauges.csv").write_text("name,latitude_deg,longitude_deg,datum,file,chainage_m\n"
                                         "A,-0.9,117.5,CD,A.csv,0\nB,-0.9,117.3,CD,B.csv,25000\n")
    old = RiverTide(read_tide_tables(tmp_path))
    new = load_tide_source(tmp_path)
    q = to_ns(T0S + np.arange(0.5 * DAY, 2.5 * DAY, 600.0))
    np.testing.assert_array_equal(old.level(12_345.0, q).level_m, new.level(12_345.0, q).level_m)


def test_gauges_placed_on_the_directory_centreline(tmp_path):
    """Without chainage_m the gauges are projected onto centreline.csv; a gauge far off it is refused."""
    write_extremes(tmp_path / "A.csv", 0.0, 0, 3 * DAY)
    write_extremes(tmp_path / "B.csv", 11_000.0, 0, 3 * DAY)
    (tmp_path / "centreline.csv").write_text("latitude_deg,longitude_deg\n-0.9,117.5\n-0.9,117.4\n")
    (tmp_path / "gauges.csv").write_text("name,latitude_deg,longitude_deg,datum,file\n"
                                         "A,-0.9,117.5,CD,A.csv\nB,-0.9,117.4,CD,B.csv\n")
    rt = load_tide_source(tmp_path)
    assert rt.chainages_m[0] == pytest.approx(0.0, abs=0.5)
    assert rt.chainages_m[1] == pytest.approx(rt.centreline.length, abs=0.5)
    assert 11_000 < rt.centreline.length < 11_200  # 0.1° of longitude at the equator
    (tmp_path / "gauges.csv").write_text("name,latitude_deg,longitude_deg,datum,file\n"
                                         "A,-0.9,117.5,CD,A.csv\nB,-0.8,117.4,CD,B.csv\n")
    with pytest.raises(TideError, match="'B' lies 11.*m from the centreline"):
        load_tide_source(tmp_path)
    (tmp_path / "centreline.csv").unlink()
    with pytest.raises(TideError, match="no chainage_m and there is no centreline.csv"):
        load_tide_source(tmp_path)


@pytest.mark.parametrize("row, message", [
    ("X,0,0,CD,mouth.csv,0,tidal,,,,,,,,,", r"gauges.csv:2: method 'tidal' of gauge 'X' is not one of"),
    ("X,0,0,CD,mouth.csv,0,shape,,,,,,,,,", "needs exactly one of 'series'"),
    ("X,0,0,CD,,0,secondary,,,,,,,,,", "needs a 'reference'"),
    ("X,0,0,CD,,0,secondary,,Nowhere,,,,,,,", "reference 'Nowhere' of gauge 'X' is not a gauge"),
    ("X,0,0,CD,,0,constant,,,,,,,,,", "needs level_m"),
    ("X,0,0,CD,mouth.csv,0,constant,,,,,,,1.0,,", "takes no file"),
    ("X,0,0,CD,mouth.csv,0,tables,,,,,,,,-1,", "sigma_m -1.0 must be >= 0"),
    ("X,0,0,CD,mouth.csv,abc,tables,,,,,,,,,", "chainage_m 'abc' is not a number"),
])
def test_bad_gauge_rows_name_the_line(tmp_path, row, message):
    """Each malformed gauges.csv row raises InputFormatError naming the file, line, gauge and what is accepted."""
    header = INDEX.splitlines()[0]
    (tmp_path / "gauges.csv").write_text(header + "\n" + row + "\n")
    with pytest.raises(InputFormatError, match=message):
        read_gauge_index(tmp_path)


def test_unknown_column_and_reference_cycle(tmp_path):
    """An unknown column is refused (typos do not pass); two secondary ports of each other are a cycle."""
    (tmp_path / "gauges.csv").write_text("name,latitude_deg,longitude_deg,datum,file,methd\nA,0,0,CD,a.csv,series\n")
    with pytest.raises(InputFormatError, match="unknown column\\(s\\) methd"):
        read_gauge_index(tmp_path)
    (tmp_path / "gauges.csv").write_text("name,latitude_deg,longitude_deg,datum,file,method,reference\n"
                                         "A,0,0,CD,,secondary,B\nB,0,0,CD,,secondary,A\n")
    with pytest.raises(InputFormatError, match="in a circle \\(A → B → A\\)"):
        read_gauge_sources(tmp_path)


def test_single_files_load_as_their_source(tide_dir, tmp_path):
    """A lone extremes CSV → TableSource, a series CSV → SeriesSource, saved constants (.json) → HarmonicSource."""
    assert isinstance(load_tide_source(tide_dir / "mouth.csv"), TableSource)
    rec = load_tide_source(tide_dir / "rec.csv")
    assert isinstance(rec, SeriesSource) and rec.name == "rec"
    harm = load_tide_source(tide_dir).sources[3]
    harm.save(tmp_path / "harm.json")
    again = load_tide_source(tmp_path / "harm.json")
    assert isinstance(again, HarmonicSource)
    q = T0 + np.arange(0, 3600 * 6, 600).astype("timedelta64[s]")
    np.testing.assert_allclose(again.level(q), harm.level(q), atol=1e-12)


def test_datum_mismatch_warns(tmp_path):
    """A DIA-style file in NAP listed as CD without datum_shift_m: a warning names both datums; a shift silences it."""
    if not (SHARED_DATA / "tide" / "VLISSGN_ext.txt").exists():
        pytest.skip("Vlissingen DIA file not found")
    src = SHARED_DATA / "tide" / "VLISSGN_ext.txt"
    (tmp_path / "gauges.csv").write_text(f"name,latitude_deg,longitude_deg,datum,file\nV,51.44,3.60,CD,{src}\n")
    with pytest.warns(RiverdepthWarning, match="listed in datum 'CD' but .* above 'NAP'"):
        g = read_gauge_sources(tmp_path)[0]
    (tmp_path / "gauges.csv").write_text(f"name,latitude_deg,longitude_deg,datum,file,datum_shift_m\n"
                                         f"V,51.44,3.60,CD,{src},2.5\n")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        shifted = read_gauge_sources(tmp_path)[0]
    np.testing.assert_allclose(shifted.heights, g.heights + 2.5)


def test_series_csv_round_trip(tmp_path):
    """write_series_csv → read_series_file: times to the second, empty cells back as NaN."""
    t = T0 + np.arange(5) * np.timedelta64(10, "m")
    write_series_csv(tmp_path / "s.csv", t, [1.0, np.nan, 1.25, 1.5, 1.75], header_comment="test")
    s = read_series_file(tmp_path / "s.csv")
    np.testing.assert_array_equal(s.times, t)
    np.testing.assert_array_equal(np.isnan(s.levels_m), [False, True, False, False, False])


def test_shipped_examples_load():
    """tide_tables/: the Mahakam and Vlissingen examples load, with the Mahakam centreline, and each README names every
    file of its folder and shows a `riverdepth tide level` command on it."""
    mk = load_tide_source(ROOT / "tide_tables" / "mahakam_2006-08-02")
    assert [g.name for g in mk.gauges] == ["MuaraPegah", "TanjungDewa", "Samarinda"]
    assert mk.centreline is not None and mk.centreline.x.size == 37
    vl = load_tide_source(ROOT / "tide_tables" / "vlissingen_2019")
    assert vl.sources[0].method == "shape" and vl.sources[0].times.size == 1411
    for d in ("mahakam_2006-08-02", "vlissingen_2019"):
        folder = ROOT / "tide_tables" / d
        readme = (folder / "README.md").read_text()
        files = sorted(p.name for p in folder.iterdir() if p.name != "README.md")
        assert len(files) >= 3 and all(f"`{name}`" in readme for name in files), (d, files)  # every file documented
        assert f"riverdepth tide level tide_tables/{d}" in readme  # and how to use the folder
