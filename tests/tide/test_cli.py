"""Tests for the ``riverdepth tide`` commands (level, series, plot) on the shipped examples."""

from __future__ import annotations

import json

import numpy as np
import pytest

from riverdepth.cli import main
from riverdepth.tide import load_tide_source
from tests.images import ink, saved_from
from tests.paths import REPO

ROOT = REPO
MAHAKAM = ROOT / "tide_tables" / "mahakam_2006-08-02"
VLISSINGEN = ROOT / "tide_tables" / "vlissingen_2019"


def run(capsys, *argv):
    rc = main(list(map(str, argv)))
    out, err = capsys.readouterr()
    return rc, out, err


def test_level_at_a_chainage_prints_the_level_last(capsys):
    """The issue's command: Mahakam 41.543 km at 03:28Z; the last line is the level in m above CD (1.481)."""
    rc, out, _ = run(capsys, "tide", "level", MAHAKAM, "--chainage-km", "41.543", "--time", "2006-08-02T03:28:00Z")
    assert rc == 0
    last = out.strip().splitlines()[-1]
    expect = float(load_tide_source(MAHAKAM).level(41_543.0, "2006-08-02T03:28:00Z").level_m)
    assert float(last) == pytest.approx(expect, abs=5e-4) and last == f"{expect:.3f}"
    assert 1.44 < float(last) < 1.49
    assert "between MuaraPegah and TanjungDewa" in out and "uncertainty ±" in out


def test_level_at_a_position_and_json(capsys):
    """--at on TanjungDewa's own vertex: chainage = the gauge's, level = its curve; --json gives the details."""
    rc, out, _ = run(capsys, "tide", "level", MAHAKAM, "--at=-0.61657,117.29792", "--time", "2006-08-02T09:30:30Z",
                     "--json")
    assert rc == 0
    info = json.loads(out)
    assert info["chainage_m"] == pytest.approx(41_547.5, abs=0.2) and abs(info["offset_m"]) < 0.5
    assert info["level_m"] == pytest.approx(0.44, abs=2e-3)  # TanjungDewa's LW at 09:30:30Z
    assert info["flags"] == ["OK"] and info["uncertainty_m"] > 0 and info["datum"] == "CD"


def test_level_errors_are_one_line_exit_2(capsys):
    """No place for a multi-gauge source, a time outside the tables, a bad --at: one line on stderr, exit 2."""
    for argv, msg in ((("--time", "2006-08-02T05:00Z"), "say where with --chainage-km KM or --at"),
                      (("--chainage-km", "20", "--time", "2007-01-01T00:00Z"), "no tide at chainage 20.000 km"),
                      (("--at", "north", "--time", "2006-08-02T05:00Z"), "is not LAT,LON")):
        rc, out, err = run(capsys, "tide", "level", MAHAKAM, *argv)
        assert rc == 2 and msg in err and len(err.strip().splitlines()) == 1


def test_level_from_single_files(capsys):
    """A single gauge file (CSV extremes) needs no place; beyond the gauges --beyond refuse gives no level."""
    rc, out, _ = run(capsys, "tide", "level", VLISSINGEN / "Vlissingen.csv", "--time", "2019-01-01T03:05Z")
    assert rc == 0 and float(out.strip().splitlines()[-1]) == pytest.approx(-1.33)
    rc, _, err = run(capsys, "tide", "level", MAHAKAM, "--chainage-km", "80", "--time", "2006-08-02T06:00Z",
                     "--beyond", "refuse")
    assert rc == 2 and "BEYOND_GAUGES" in err


def test_series_to_stdout_and_file(capsys, tmp_path):
    """tide series writes time,level_m every step (end included), equal to RiverTide; -o refuses to overwrite."""
    args = ["tide", "series", MAHAKAM, "--chainage-km", "20", "--start", "2006-08-02T04:00Z", "--end",
            "2006-08-02T06:00Z", "--step", "10min"]
    rc, out, _ = run(capsys, *args)
    lines = out.strip().splitlines()
    assert rc == 0 and lines[0] == "time,level_m" and len(lines) == 14
    t = np.array([ln.split(",")[0].rstrip("Z") for ln in lines[1:]], "datetime64[ns]")
    v = np.array([float(ln.split(",")[1]) for ln in lines[1:]])
    np.testing.assert_allclose(v, load_tide_source(MAHAKAM).level(20_000.0, t).level_m, atol=6e-5)
    rc, out, _ = run(capsys, *args, "-o", tmp_path / "s.csv")
    assert rc == 0 and (tmp_path / "s.csv").read_text().count("\n") == 15  # comment + header + 13 rows
    rc, _, err = run(capsys, *args, "-o", tmp_path / "s.csv")
    assert rc == 2 and "--overwrite" in err
    rc, _, err = run(capsys, *args[:-1], "ten minutes")
    assert rc == 2 and "not a duration" in err


def test_plot_draws_the_gauges_and_places(capsys, tmp_path, drawn_figures):
    """tide plot draws each gauge's curve over the UTC day of the tables (every 5 min), its high/low waters, and the
    level at each --chainage-km, into a PNG of that figure; it refuses to overwrite without --overwrite."""
    import matplotlib.dates as mdates

    out_png = tmp_path / "tide.png"
    rc, out, _ = run(capsys, "tide", "plot", MAHAKAM, "--chainage-km", "20", "--chainage-km", "50", "-o", out_png)
    assert rc == 0 and out.strip() == f"wrote {out_png}"
    (fig,) = drawn_figures
    assert saved_from(out_png, fig, 120) and ink(out_png) > 0.03
    src = load_tide_source(MAHAKAM)
    t = np.datetime64("2006-08-02T00:00", "ns") + np.arange(0, 24 * 60 + 1, 5).astype("timedelta64[m]")
    ax = fig.axes[0]
    curves = [ln for ln in ax.lines if ln.get_linestyle() == "-" and ln.get_marker() == "None"]
    assert [ln.get_label() for ln in curves] == [f"{g.name} (tables, {c / 1000:.1f} km)"
                                                 for g, c in zip(src.sources, src.chainages_m)]
    for ln, g in zip(curves, src.sources):
        x = np.array(mdates.date2num(ln.get_xdata()))
        np.testing.assert_allclose(x, mdates.date2num(t), atol=1e-9)
        np.testing.assert_allclose(ln.get_ydata(), g.level(t), atol=1e-9)
    extremes = [ln for ln in ax.lines if ln.get_marker() == "o"]
    assert len(extremes) == len(src.sources)
    for ln, g in zip(extremes, src.sources):
        te, he, _ = g.extremes(t[0], t[-1])
        assert len(te) >= 3 and np.allclose(ln.get_ydata(), he)
    places = [ln for ln in ax.lines if ln.get_linestyle() == "--"]
    assert [ln.get_label() for ln in places] == ["at chainage 20.000 km", "at chainage 50.000 km"]
    for ln, km in zip(places, (20.0, 50.0)):
        np.testing.assert_allclose(ln.get_ydata(), src.level(km * 1000.0, t).level_m, atol=1e-9)
    rc, _, err = run(capsys, "tide", "plot", MAHAKAM, "-o", out_png)
    assert rc == 2 and err == f"riverdepth: error: {out_png}: exists; pass --overwrite to replace it\n"
    rc, _, _ = run(capsys, "tide", "plot", VLISSINGEN, "--date", "2019-09-02", "-o", out_png, "--overwrite")
    assert rc == 0
    fig = drawn_figures[-1]
    assert saved_from(out_png, fig, 120) and fig.axes[0].get_xlabel() == "2019-09-02 (UTC)"


def test_tide_without_subcommand_prints_help(capsys):
    """`riverdepth tide` alone prints its help (listing level, series, plot) and exits 1."""
    rc, out, _ = run(capsys, "tide")
    assert rc == 1 and "level" in out and "series" in out and "plot" in out
