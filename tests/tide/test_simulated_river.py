"""Tide at the boat on the simulated river, against the simulator's truth, for gauges as tables, shapes and series."""

from __future__ import annotations


import numpy as np
import pandas as pd
import pytest

from riverdepth.io.tides import read_series_file, read_tide_tables
from riverdepth.tide import RiverTide, SeriesSource, ShapeSource, TableSource, learn_shape


@pytest.fixture(scope="module")
def day(full_sim):
    """The full default day (conftest.py, simulated once for the session): result, chainage, time, true tide."""
    res = full_sim
    pings = pd.read_csv(res.paths["pings"])
    t = pd.to_datetime(pings.time_utc, utc=True).dt.tz_localize(None).to_numpy("datetime64[ns]")
    chain = {g["name"]: g["chainage_m"] for g in res.stats["gauges"]}
    return res, pings.chainage_m.to_numpy(), t, pings.tide_m.to_numpy(), chain


def score(rt, s, t, truth):
    r = rt.level(s, t)
    e = r.level_m - truth
    assert np.isfinite(e).all()
    return float(np.sqrt(np.mean(e ** 2))), float(np.mean(np.abs(e) < 2 * r.uncertainty_m))


def test_tables_series_and_shapes_at_the_boat(day):
    """RMS at the boat: series gauges < 0.03 m < shapes learnt from 4 earlier days < sine tables < 0.15 m."""
    res, s, t, truth, chain = day
    tables = read_tide_tables(res.paths["tide_tables"])
    ch = [chain[g.name] for g in tables]
    rms_tables, cover_tables = score(RiverTide(tables, ch), s, t, truth)
    series = [SeriesSource.from_series(read_series_file(res.paths[f"tide_series_{g.name}"], g.name)) for g in tables]
    rms_series, cover_series = score(RiverTide(series, ch), s, t, truth)
    t_end = tables[0].times[0] - np.timedelta64(1, "D")
    t_learn = np.arange(t_end - np.timedelta64(4, "D"), t_end, np.timedelta64(10, "m")).astype("datetime64[ns]")
    shapes = [ShapeSource.from_gauge(g, learn_shape(t_learn, res.river.tide(chain[g.name], t_learn)))
              for g in tables]
    rt_shape = RiverTide(shapes, ch)
    rms_shape, cover_shape = score(rt_shape, s, t, truth)
    print(f"tide at the boat, RMS: tables {rms_tables:.4f} m, shape {rms_shape:.4f} m, series {rms_series:.4f} m; "
          f"|e| < 2σ: {cover_tables:.0%}, {cover_shape:.0%}, {cover_series:.0%}")
    assert rms_series < 0.03 < rms_shape < rms_tables < 0.15
    assert min(cover_tables, cover_series, cover_shape) > 0.75


def test_sine_tables_through_the_loader_equal_the_tables_only_engine(day):
    """The simulated tide tables through load_tide_source (placed on the centreline) give the pipeline's levels."""
    from riverdepth.centreline.line import Centreline
    from riverdepth.tide import load_tide_source

    res, s, t, truth, chain = day
    line = Centreline.read(res.paths["centreline"], "auto")
    rt = load_tide_source(res.paths["tide_tables"], centreline=line)
    assert all(isinstance(g, TableSource) for g in rt.gauges)
    for g in rt.gauges:  # the 50-m centreline places each gauge within 20 m of its true chainage
        assert abs(g.chainage_m - chain[g.name]) < 20.0
    gauges = read_tide_tables(res.paths["tide_tables"])
    ref = RiverTide(gauges, [g.chainage_m for g in rt.gauges]).level(s[::50], t[::50]).level_m
    np.testing.assert_array_equal(rt.level(s[::50], t[::50]).level_m, ref)
