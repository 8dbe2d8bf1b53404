"""Tests for riverdepth.tide.harmonic: UTide analysis of a series and prediction from its constants."""

from __future__ import annotations


import numpy as np
import pytest

from riverdepth.errors import InputFormatError, TideError
from riverdepth.tide import HarmonicSource, RiverTide, TableSource
from riverdepth.utc import to_ns, to_seconds
from tests.paths import SHARED_DATA

utide = pytest.importorskip("utide")
DATA = SHARED_DATA
T0 = np.datetime64("2024-01-01T00:00:00", "ns")
T0S = float(to_seconds(T0))
DEG_H = np.pi / 180 / 3600
CONST = {"M2": (28.9841042, 1.00, 40.0), "S2": (30.0, 0.35, 75.0), "K1": (15.0410686, 0.25, 150.0),
         "O1": (13.9430356, 0.18, 110.0), "M4": (57.9682084, 0.06, 200.0)}


def tide(t_s):
    h = np.full(np.shape(t_s), 2.0)
    for speed, amp, phase in CONST.values():
        h = h + amp * np.cos(speed * DEG_H * t_s - np.radians(phase))
    return h


@pytest.fixture(scope="module")
def month():
    ts = np.arange(0.0, 30 * 86400, 600.0)
    return HarmonicSource.from_series("G", to_ns(T0S + ts), tide(ts), latitude_deg=-0.9, datum="CD")


def test_a_month_of_series_predicts_the_next_ten_days(month):
    """30 days of a 5-constituent tide: UTide's prediction of the following 10 days is within 1.5 cm."""
    q_s = np.arange(30 * 86400, 40 * 86400, 600.0)
    err = month.level(to_ns(T0S + q_s)) - tide(q_s)
    print(f"harmonic prediction, 10 days after a month: RMS {np.sqrt(np.mean(err ** 2)):.4f} m, "
          f"max {np.max(np.abs(err)):.4f} m; {month.describe()}")
    assert np.max(np.abs(err)) < 0.015
    assert {"M2", "S2", "K1", "O1", "M4"} <= set(month.extra["constituents"])
    assert month.fit_rms_m < 0.01 and not month.bounded


def test_grid_interpolation_matches_direct_reconstruction(month):
    """The cached 10-min grid + cubic Lagrange stays within 0.1 mm of utide.reconstruct at arbitrary times."""
    rng = np.random.default_rng(5)
    q = to_ns(T0S + np.sort(rng.uniform(31 * 86400, 33 * 86400, 500)))
    direct = np.asarray(utide.reconstruct(q, month.coef, verbose=False, min_SNR=0)["h"])
    assert np.max(np.abs(month.level(q) - direct)) < 1e-4


def test_extremes_of_the_prediction(month):
    """Extremes of the prediction fall where the prediction is flat and alternate HW/LW."""
    te, he, ke = month.extremes(T0 + np.timedelta64(35, "D"), T0 + np.timedelta64(37, "D"))
    assert te.size >= 6 and (ke[1:] != ke[:-1]).all()
    d = month.level(te + np.timedelta64(5, "m")) - month.level(te - np.timedelta64(5, "m"))
    assert np.max(np.abs(d)) < 0.01
    np.testing.assert_allclose(month.level(te), he, atol=2e-3)


def test_save_and_load_constants(tmp_path, month):
    """Constants saved as JSON give the same prediction after loading; other JSON is refused."""
    month.save(tmp_path / "g.json")
    again = HarmonicSource.load(tmp_path / "g.json")
    q = to_ns(T0S + np.arange(50 * 86400, 51 * 86400, 900.0))
    np.testing.assert_allclose(again.level(q), month.level(q), atol=1e-12)
    assert again.name == "G" and again.datum == "CD" and again.sigma_m == pytest.approx(month.sigma_m)
    (tmp_path / "x.json").write_text("[1, 2]")
    with pytest.raises(InputFormatError, match="not riverdepth harmonic constants"):
        HarmonicSource.load(tmp_path / "x.json")


def test_needs_latitude_and_enough_data():
    """No latitude, or less than a day of data, raises TideError saying what is needed."""
    ts = np.arange(0.0, 10 * 86400, 600.0)
    with pytest.raises(TideError, match="latitude"):
        HarmonicSource.from_series("G", to_ns(T0S + ts), tide(ts), latitude_deg=float("nan"))
    with pytest.raises(TideError, match="at least a day"):
        HarmonicSource.from_series("G", to_ns(T0S + ts[:40]), tide(ts[:40]), latitude_deg=0.0)


def test_short_record_sigma_is_at_least_a_fifth_of_the_std(month):
    """Shorter than a year: the stated error is at least 0.2 × the series' standard deviation."""
    assert month.sigma_m == pytest.approx(max(month.fit_rms_m, 0.2 * month.series_std_m))


def test_harmonic_gauge_along_the_river(month):
    """A harmonic gauge next to a table gauge: events paired over the tables' window; at the table gauge exact."""
    te, he, ke = month.extremes(T0 + np.timedelta64(40, "D"), T0 + np.timedelta64(43, "D"))
    table = TableSource("B", te + np.timedelta64(90, "m"), he * 0.9, ke)
    rt = RiverTide([month, table], [0.0, 20_000.0])
    q = te[2] + np.arange(0, 24 * 60, 10).astype("timedelta64[m]")
    r = rt.level(10_000.0, q)
    assert np.isfinite(r.level_m).all()
    np.testing.assert_allclose(rt.level(20_000.0, q).level_m, table.level(q), atol=1e-12)
    # a query far from the tables extends the harmonic window but the table gauge limits the river there
    assert np.isnan(rt.level(10_000.0, T0 + np.timedelta64(100, "D")).level_m)


def test_vlissingen_january_harmonics():
    """Real Vlissingen 2019: UTide from January predicts February–December within 0.35 m RMS."""
    pre = DATA / "tide" / "VLISSGN_pre.txt"
    if not pre.exists():
        pytest.skip(f"{pre} not found")
    from riverdepth.io.tides import read_series_file

    s = read_series_file(pre)
    jan = s.times < np.datetime64("2019-01-31T23:00")
    h = HarmonicSource.from_series("V", s.times[jan], s.levels_m[jan], latitude_deg=s.latitude_deg)
    rest = np.flatnonzero(~jan)[::6]
    err = h.level(s.times[rest]) - s.levels_m[rest]
    rms = float(np.sqrt(np.mean(err ** 2)))
    print(f"Vlissingen UTide Jan → Feb–Dec (hourly): RMS {rms:.4f} m")
    assert 0.1 < rms < 0.35
