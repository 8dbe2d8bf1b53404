"""The simulator's dredging survey (SimConfig.dredge_survey_km): plan files, template, true volumes and the
boat on the planned lines; and survey lines found on the processed day."""

from __future__ import annotations

import json

import numpy as np
import pandas as pd
import pytest
import shapely

from riverdepth.centreline.line import Centreline
from riverdepth.errors import ConfigError
from riverdepth.pipeline import process
from riverdepth.sim import River, SimConfig, simulate_day
from riverdepth.sim.dredge import TEMPLATE_COLUMNS, template_rows, template_volumes
from riverdepth.soundings.lines import read_plan, split_lines
from tests.days import SHORT

#: the short day with a dredging survey of a 0.5-km reach (km 5.0–5.5) on its upstream pass: 11 cross lines, 3 long
DREDGE_SHORT = SHORT.replace(dredge_survey_km=(5.0, 5.5))


@pytest.fixture(scope="module")
def dredge_sim(tmp_path_factory):
    return simulate_day(tmp_path_factory.mktemp("dredge-day") / "survey", DREDGE_SHORT)


def test_default_days_have_no_plan(short_sim):
    assert not (short_sim.outdir / "plan").exists()
    assert "dredge_survey" not in json.loads(short_sim.paths["truth_json"].read_text())
    assert SimConfig().dredge_survey_km is None and SimConfig.demo().dredge_survey_km == (10.0, 15.0)


def test_plan_files_and_truth(dredge_sim):
    out = dredge_sim.outdir
    meta = json.loads((out / "truth" / "truth.json").read_text())["dredge_survey"]
    assert meta["knobs"]["dredge_survey_km"] == [5.0, 5.5] and meta["knobs"]["cross_spacing_m"] == 50.0
    assert meta["planned_lines"] == {"cross": 11, "long": 3}
    plan = read_plan(out / "plan" / "lines.geojson")
    assert list(plan.kind) == ["cross"] * 11 + ["long"] * 3
    assert list(plan.name[:2]) == ["XS 5+000", "XS 5+050"] and set(plan.name[11:]) == {"L axis", "L left toe",
                                                                                       "L right toe"}
    csv_plan = read_plan(out / "plan" / "lines.csv")
    assert list(csv_plan.name) == list(plan.name)
    for a, b in zip(csv_plan.geometry, plan.geometry):
        assert a.equals_exact(b, 1e-7)
    truth = pd.read_csv(out / "truth" / "lines.csv")
    assert list(truth.name) == list(plan.name)
    assert (truth.time_start_utc < truth.time_end_utc).all() and truth.time_start_utc.is_monotonic_increasing


def test_boat_runs_on_the_planned_lines(dredge_sim):
    tr, river = dredge_sim.track, dredge_sim.river
    plan = read_plan(dredge_sim.outdir / "plan" / "lines.geojson").to_crs(river.crs)
    for ln, geom in zip(tr.lines, plan.geometry):
        k = slice(ln["ping_first"], ln["ping_last"] + 1)
        if ln["kind"] == "cross":
            assert np.abs(tr.s[k] - ln["s"][0]).max() < 0.5, ln["name"]   # a cross line is one chainage
            span = np.ptp(tr.n[k])
            assert abs(span - abs(ln["n"][-1] - ln["n"][0])) < 5.0         # ... end to end (± the wobble along it)
        else:
            n_plan = np.interp(tr.s[k], np.sort(ln["s"]), ln["n"][np.argsort(ln["s"])])
            assert np.abs(tr.n[k] - n_plan).max() < 3.0, ln["name"]        # steering wobble only
        d = shapely.distance(shapely.points(tr.x[k], tr.y[k]), geom)
        assert d.max() < 3.0, ln["name"]
        v = tr.speed[k]
        assert 1.4 < v.min() and v.max() < 3.0 and 1.7 < v.mean() < 2.7, ln["name"]   # 2.2 m/s ± current


def test_cross_lines_reach_beyond_the_tops_of_slope(dredge_sim):
    river, c = dredge_sim.river, dredge_sim.config
    for ln in dredge_sim.track.lines:
        if ln["kind"] != "cross":
            continue
        s = ln["s"][0]
        n = np.linspace(min(ln["n"]), max(ln["n"]), 400)
        cut = river.channel_cut_cd(s, n) < river.natural_bed_cd(s, n)
        assert cut.any() and not cut[:5].any() and not cut[-5:].any()   # the whole cut, and natural bed at both ends
        axis = float(river.channel_centre(s))
        assert min(ln["n"]) < axis - 0.5 * c.channel_width_m - c.cross_run_in_m
        assert max(ln["n"]) > axis + 0.5 * c.channel_width_m + c.cross_run_in_m


def test_template_rows_match_the_channel(dredge_sim):
    out, river = dredge_sim.outdir, dredge_sim.river
    rows = pd.read_csv(out / "template.csv")
    assert tuple(rows.columns) == TEMPLATE_COLUMNS
    assert rows.from_chainage_m.iloc[0] == 5000.0 and rows.to_chainage_m.iloc[-1] == 5500.0
    assert (rows.from_chainage_m.iloc[1:].to_numpy() == rows.to_chainage_m.iloc[:-1].to_numpy()).all()
    for r in rows.itertuples():
        s = np.linspace(r.from_chainage_m, r.to_chainage_m, 101)
        assert abs(r.axis_offset_m - river.channel_centre(s).mean()) < 0.02
    assert (rows.bottom_width_m == 150.0).all() and (rows.side_slope == 5.0).all()
    assert (rows.required_depth_m == 7.5).all() and (rows.advance_maintenance_m == 0.5).all()
    assert (rows.allowable_overdepth_m == 0.5).all()
    # riverdepth's convention: the offset of the channel axis located on the survey's centreline (centreline.csv)
    cl = pd.read_csv(out / "centreline.csv")
    line = Centreline.from_lonlat(cl.longitude_deg.to_numpy(), cl.latitude_deg.to_numpy(), river.crs)
    s = 0.5 * (rows.from_chainage_m + rows.to_chainage_m).to_numpy()
    x, y = river.to_xy(s, rows.axis_offset_m.to_numpy())
    _, n, _ = line.locate(x, y)
    assert np.allclose(n, rows.axis_offset_m, atol=0.5) and (n < 0).all()   # right of the centreline


def test_flat_bed_volume_is_the_prism():
    c = SHORT.replace(dredge_survey_km=(5.0, 6.0), template_step_m=250.0)
    river = River(c)
    rows = template_rows(river, c)
    h = 1.0                                           # flat bed 1 m above the required depth
    def flat(s, n):
        return np.full(np.shape(s), -c.required_depth_m + h)
    area = 150.0 * h + 5.0 * h * h                    # bottom width × h + two slope triangles
    plain = template_volumes(flat, rows)
    assert np.allclose(plain.volume_above_required_m3, area * 100.0, rtol=1e-3)
    assert np.allclose(plain.area_above_required_m2, (150.0 + 2 * 5.0 * h) * 100.0, atol=100.0)  # ± a 1-m cell
    assert np.allclose(plain.shoalest_depth_cd_m, c.required_depth_m - h)
    # the design level (+0.5 m) and the overdepth limit (+1.0 m) below: taller prisms
    for col, hh in (("volume_above_design_m3", h + 0.5), ("volume_above_overdepth_m3", h + 1.0)):
        assert np.allclose(plain[col], (150.0 * hh + 5.0 * hh * hh) * 100.0, rtol=1e-3)
    # with the plan-area factor of the bends: ∫(1 + κ n) dn ds = A (L + axis · Δazimuth) for an axis fixed per bin
    bent = template_volumes(flat, rows, curvature=river.curvature)
    r = np.clip(np.searchsorted(rows.from_chainage_m, bent.from_chainage_m, "right") - 1, 0, len(rows) - 1)
    axis = rows.axis_offset_m.to_numpy()[r]
    dpsi = river.azimuth(bent.to_chainage_m.to_numpy()) - river.azimuth(bent.from_chainage_m.to_numpy())
    assert np.allclose(bent.volume_above_required_m3, area * (100.0 + axis * dpsi), rtol=1e-3)
    assert not np.allclose(bent.volume_above_required_m3, plain.volume_above_required_m3, rtol=1e-3)


def test_truth_volumes_of_the_day(dredge_sim):
    vols = pd.read_csv(dredge_sim.paths["dredge_volumes"])
    assert vols.from_chainage_m.iloc[0] == 5000.0 and vols.to_chainage_m.iloc[-1] == 5500.0 and len(vols) == 5
    assert (vols.volume_above_required_m3 <= vols.volume_above_design_m3).all()
    assert (vols.volume_above_design_m3 <= vols.volume_above_overdepth_m3).all()
    # the channel bed is at -8 m CD (0.5 m below the required depth, at the design depth): the overdepth prism
    # holds about the bottom width × 0.5 m per metre
    assert np.allclose(vols.volume_above_overdepth_m3, 150.0 * 0.5 * 100.0, rtol=0.25)


def test_survey_lines_found_on_the_processed_day(dredge_sim):
    res = process(dredge_sim.outdir / "survey.toml")
    plan = read_plan(dredge_sim.outdir / "plan" / "lines.geojson")
    tab = split_lines(res.epochs, res.centreline, plan=plan).table
    truth = pd.read_csv(dredge_sim.paths["truth_lines"])
    followed = tab[tab.planned_line != ""]
    assert sorted(followed.planned_line) == sorted(truth.name)           # every planned line, once
    got = followed.merge(truth, left_on="planned_line", right_on="name")
    assert (got.line_kind == got.kind).all()
    cross = got[got.kind == "cross"]
    assert np.abs(0.5 * (cross.chainage_start_m + cross.chainage_end_m) - cross.chainage_from_m).max() < 3.0
    # the long passes are long lines that follow no planned line
    rest = tab[tab.planned_line == ""]
    assert (rest.line_kind == "long").all() and rest.length_m.sum() > 12000


def test_dredge_knobs_are_checked():
    with pytest.raises(ConfigError, match="dredge_survey_km"):
        SHORT.replace(dredge_survey_km=(7.8, 9.0))
    with pytest.raises(ConfigError, match="long_lines"):
        SHORT.replace(dredge_survey_km=(5.0, 5.5), long_lines=("left_toe", "right_toe"))
    with pytest.raises(ConfigError, match="line_turn_speed_ms"):
        SHORT.replace(dredge_survey_km=(5.0, 5.5), line_turn_speed_ms=0.5)


def test_dredging_survey_alone_is_the_demo_s_reach_on_a_short_day():
    """SimConfig.dredging_survey(): the demo's dredging knobs with the day placed about the reach (idle at its head,
    down to half a km below it, the reach's lines, back up), no base outage; its planned lines are the demo's, line
    for line (the same cross-sections and long lines); another reach places the day about it."""
    from riverdepth.sim.boat import _lines
    from riverdepth.sim.dredge import plan_dredge_survey

    c, demo = SimConfig.dredging_survey(), SimConfig.demo()
    assert c.dredge_survey_km == demo.dredge_survey_km == (10.0, 15.0)
    assert (c.start_km, c.turn_km, c.end_km, c.stop_km) == (15.5, 9.5, 15.5, 12.5)
    assert c.outage_start_km is None and c.after_days == 0.0
    assert SimConfig.dredging_survey(after_days=30).replace(after_days=0.0) == c
    river = River(c)
    plans = [plan_dredge_survey(river, k, lambda s, k=k: _lines(river, k, np.asarray(s, float))[1]) for k in (c, demo)]
    a, b = (p.lines for p in plans)
    assert [ln.name for ln in a] == [ln.name for ln in b] and len(a) == 101 + 3
    for la, lb in zip(a, b):
        assert la.kind == lb.kind and np.allclose(la.s, lb.s) and np.allclose(la.n, lb.n)
    other = SimConfig.dredging_survey(dredge_survey_km=(11.5, 13.5))
    assert (other.start_km, other.turn_km, other.end_km) == (14.0, 11.0, 14.0)


def test_simulate_dredging_survey_cli(tmp_path, monkeypatch, capsys):
    """`riverdepth simulate DIR --dredging-survey [--after-days N]` writes SimConfig.dredging_survey's day (the
    simulation itself replaced here: its knobs are what is checked); with --messy it is refused in one line."""
    import types

    import riverdepth.cli as cli
    import riverdepth.sim as sim

    got = []  # the command imports simulate_day from riverdepth.sim when it runs
    monkeypatch.setattr(sim, "simulate_day", lambda folder, config: got.append(config) or types.SimpleNamespace(
        stats={}))
    assert cli.main(["simulate", str(tmp_path / "a"), "--dredging-survey", "--after-days", "30", "-q"]) == 0
    assert got == [SimConfig.dredging_survey(after_days=30.0)]
    assert cli.main(["simulate", str(tmp_path / "b"), "--dredging-survey", "--messy"]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("riverdepth: error: --messy and --dredging-survey: give one") and "\n" not in err
    with pytest.raises(SystemExit):
        cli.main(["simulate", "--help"])
    assert "--dredging-survey" in capsys.readouterr().out
