"""Tests for riverdepth.tide.shape: rise/fall shapes learnt from a series, applied between table extremes."""

from __future__ import annotations


import numpy as np
import pytest

from riverdepth.tide import ShapeModel, ShapeSource, TableSource, find_extremes, learn_shape
from riverdepth.tide.shape import table_events_over
from riverdepth.utc import to_ns, to_seconds
from tests.paths import SHARED_DATA

DATA = SHARED_DATA
T0 = np.datetime64("2024-01-01T00:00:00", "ns")
T0S = float(to_seconds(T0))
DEG_H = np.pi / 180 / 3600  # deg/h → rad/s
CONST = {"M2": (28.9841042, 1.00, 0.0), "S2": (30.0, 0.35, 30.0), "M4": (57.9682084, 0.15, -70.0),
         "MS4": (58.9841042, 0.08, -40.0)}


def tide(t_s, constituents=CONST, mean=1.5):
    """Sum of cosines (t in s since T0)."""
    h = np.full(np.shape(t_s), mean, float)
    for speed, amp, phase in constituents.values():
        h = h + amp * np.cos(speed * DEG_H * t_s - np.radians(phase))
    return h


def tables_of(t0_s, t1_s, constituents=CONST, **kw):
    """The true high/low waters between t0 and t1 (1-min grid + parabola), as a TableSource."""
    tg = np.arange(t0_s, t1_s, 60.0)
    ev = find_extremes(tg, tide(tg, constituents), max_gap_s=120.0, **kw)
    return TableSource("G", to_ns(T0S + ev.t), ev.h, ev.kinds)


def series_of(t0_s, t1_s, constituents=CONST, step=600.0):
    ts = np.arange(t0_s, t1_s, step)
    return to_ns(T0S + ts), tide(ts, constituents)


def rms(x):
    return float(np.sqrt(np.nanmean(np.asarray(x) ** 2)))


def test_pure_sine_tide_learns_the_sine():
    """M2 only: every half-wave is a sine, so the learnt shape is the sine half-wave to 1 mm."""
    m2 = {"M2": CONST["M2"]}
    t, h = series_of(0, 20 * 86400, m2)
    model = learn_shape(t, h)
    later = tables_of(25 * 86400, 35 * 86400, m2)
    shape = ShapeSource("G", later.times, later.heights, later.kinds, model)
    q = to_ns(T0S + np.arange(26 * 86400, 34 * 86400, 600.0))
    assert np.nanmax(np.abs(shape.level(q) - later.level(q))) < 1e-3
    assert model.cv_rms_m < 1e-3


def test_asymmetric_tide_shape_from_a_month_beats_the_sine():
    """M2+S2 with M4, MS4 overtides: a month of series gives shapes that cut the sine's error by > 3× next month."""
    t, h = series_of(0, 30 * 86400)
    train_tables = tables_of(-86400, 31 * 86400)
    model = learn_shape(t, h, table_events_over(train_tables, t[0], t[-1]), trained_on="month 1")
    later = tables_of(31 * 86400, 62 * 86400)
    shape = ShapeSource("G", later.times, later.heights, later.kinds, model)
    q_s = np.arange(32 * 86400, 61 * 86400, 600.0)
    q = to_ns(T0S + q_s)
    truth = tide(q_s)
    e_sine, e_shape = rms(later.level(q) - truth), rms(shape.level(q) - truth)
    print(f"sine {e_sine:.4f} m, shape {e_shape:.4f} m RMS; {model.describe()}")
    assert e_sine > 0.05
    assert e_shape < e_sine / 3 and e_shape < 0.03
    # the stated error is the cross-validated one and it is honest to within a factor 3
    assert shape.sigma_m == max(model.cv_rms_m, 0.01) and e_shape < 3 * model.cv_rms_m + 0.005
    # the curve still passes through every extreme of the tables
    np.testing.assert_allclose(shape.level(later.times[1:-1]), later.heights[1:-1], atol=1e-9)


def test_few_half_waves_give_the_mean_shape_only():
    """Two days of series (≈4 half-waves per phase): only the constant predictor is used (P = 1)."""
    t, h = series_of(0, 2 * 86400)
    model = learn_shape(t, h)
    for fit in model.phases.values():
        if fit is not None:
            assert fit.p == 1 and fit.n_halfwaves < 10
    assert model.phases["agger_rise"] is None


def test_coefficients_never_leave_the_training_range():
    """Tables with twice the training range: the shape coefficients are clipped to those seen in training."""
    t, h = series_of(0, 30 * 86400)
    model = learn_shape(t, h)
    big = tables_of(31 * 86400, 40 * 86400, {k: (s, 2 * a, p) for k, (s, a, p) in CONST.items()})
    c = model.coefficients(big.events)
    fit = model.phases["rise"]
    rise = big.events.kinds[1:] == "HW"
    assert np.all(c[rise, :fit.k] >= fit.c_lo - 1e-12) and np.all(c[rise, :fit.k] <= fit.c_hi + 1e-12)


def test_save_and_load_round_trip(tmp_path):
    """A saved model (JSON) loads back and gives the same levels; a wrong file is refused."""
    t, h = series_of(0, 30 * 86400)
    model = learn_shape(t, h, trained_on="round trip")
    model.save(tmp_path / "shape.json")
    again = ShapeModel.load(tmp_path / "shape.json")
    later = tables_of(31 * 86400, 35 * 86400)
    q = to_ns(T0S + np.arange(32 * 86400, 34 * 86400, 300.0))
    a = ShapeSource("G", later.times, later.heights, later.kinds, model).level(q)
    b = ShapeSource("G", later.times, later.heights, later.kinds, again).level(q)
    np.testing.assert_allclose(a, b, atol=1e-12)
    assert again.trained_on == "round trip" and again.cv_rms_m == model.cv_rms_m
    (tmp_path / "bad.json").write_text('{"format": "something else"}')
    from riverdepth.errors import InputFormatError

    with pytest.raises(InputFormatError, match="not a riverdepth shape model"):
        ShapeModel.load(tmp_path / "bad.json")


def test_double_low_water_phases_are_learnt():
    """A tide with a double low water (LW1, AG, LW2 in the tables): the agger phases are learnt and applied."""
    dlw = {"M2": (28.9841042, 1.0, 0.0), "M4": (57.9682084, 0.5, 0.0), "S2": (30.0, 0.1, 10.0)}
    t, h = series_of(0, 30 * 86400, dlw)
    train = tables_of(-86400, 31 * 86400, dlw, double_low_water=True)
    assert "AG" in set(train.kinds)
    model = learn_shape(t, h, table_events_over(train, t[0], t[-1]))
    assert model.phases["agger_rise"] is not None and model.phases["agger_fall"] is not None
    later = tables_of(31 * 86400, 45 * 86400, dlw, double_low_water=True)
    q_s = np.arange(32 * 86400, 44 * 86400, 600.0)
    truth = tide(q_s, dlw)
    shape = ShapeSource("G", later.times, later.heights, later.kinds, model)
    assert rms(shape.level(to_ns(T0S + q_s)) - truth) < 0.5 * rms(later.level(to_ns(T0S + q_s)) - truth)


def test_vlissingen_january_shapes_score_february_to_december():
    """Real Vlissingen 2019: shapes learnt from January miss the official series by <= 0.10 m RMS Feb–Dec (sine: > 0.3 m)."""
    ext, pre = DATA / "tide" / "VLISSGN_ext.txt", DATA / "tide" / "VLISSGN_pre.txt"
    if not (ext.exists() and pre.exists()):
        pytest.skip(f"Vlissingen DIA files not found under {DATA / 'tide'}")
    from riverdepth.io.tides import read_extremes_file, read_series_file

    g = read_extremes_file(ext)
    s = read_series_file(pre)
    jan = s.times < np.datetime64("2019-01-31T23:00")
    table = TableSource.from_gauge(g)
    model = learn_shape(s.times[jan], s.levels_m[jan], table_events_over(table, s.times[0], s.times[jan][-1]))
    shape = ShapeSource.from_gauge(g, model)
    rest = ~jan
    e_shape = shape.level(s.times[rest]) - s.levels_m[rest]
    e_sine = table.level(s.times[rest]) - s.levels_m[rest]
    print(f"Vlissingen Feb–Dec: sine {rms(e_sine):.4f} m, shape {rms(e_shape):.4f} m (max {np.nanmax(np.abs(e_shape)):.3f})")
    assert rms(e_sine) > 0.3
    assert rms(e_shape) <= 0.10
    assert np.isfinite(e_shape).mean() > 0.999
