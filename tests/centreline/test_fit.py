"""Tests for riverdepth.centreline.fit: centrelines fitted to survey tracks, against known true centrelines."""

from __future__ import annotations

import numpy as np
import pytest

from riverdepth.centreline.line import Centreline
from riverdepth.centreline.fit import split_passes
from riverdepth.errors import CentrelineError
from tests.lines import meander

CRS = "EPSG:32750"


def survey_track(truth, rng, c0=200.0, c1=11800.0, off=80.0, step=3.0):
    """Up at −off, a 600-point stop, a U-turn of radius off at c1, down at +off; 1 m noise; a NaN gap."""
    up = np.arange(c0, c1, step)
    ux, uy = truth.point_at(up, -off)
    k = up.size // 3
    ux = np.concatenate([ux[:k], np.full(600, ux[k]), ux[k:]])
    uy = np.concatenate([uy[:k], np.full(600, uy[k]), uy[k:]])
    cx, cy = truth.point_at(c1)
    az = np.radians(truth.direction_at(c1))
    fx, fy = np.sin(az), np.cos(az)  # forward; left normal is (-fy, fx)
    a = np.linspace(0.0, np.pi, 60)
    tx = cx - off * np.cos(a) * -fy + off * np.sin(a) * fx
    ty = cy - off * np.cos(a) * fx + off * np.sin(a) * fy
    dx, dy = truth.point_at(np.arange(c1, c0, -step), off)
    x = np.concatenate([ux, tx, dx]) + rng.normal(0, 1.0, ux.size + tx.size + dx.size)
    y = np.concatenate([uy, ty, dy]) + rng.normal(0, 1.0, ux.size + tx.size + dx.size)
    x[5000:5100] = np.nan  # a 300 m gap in the down pass
    y[5000:5100] = np.nan
    return x, y


def offsets_between(fit, truth, lo, hi):
    """|offset| of the fitted vertices from the truth and of the truth (every 10 m in lo..hi) from the fit."""
    _, n_fit, _ = truth.locate(fit.x, fit.y)
    _, n_tr, b_tr = fit.locate(*truth.point_at(np.arange(lo, hi, 10.0)))
    return np.abs(n_fit), np.abs(n_tr), b_tr


def test_fit_recovers_meandering_centreline():
    """Two passes at ±80 m with a stop, a U-turn and a gap: the fit is within 20 m of the truth (RMS < 5 m)."""
    truth = meander()
    x, y = survey_track(truth, np.random.default_rng(5))
    fit = Centreline.fit(x, y, CRS, smooth_m=300.0)  # bends of 1.3 km wavelength: a shorter window
    n_fit, n_tr, b_tr = offsets_between(fit, truth, 250.0, 11600.0)
    assert n_fit.max() < 20.0 and n_tr.max() < 20.0
    assert np.sqrt(np.mean(n_fit**2)) < 5.0 and np.sqrt(np.mean(n_tr**2)) < 5.0
    assert not b_tr.any()
    # oriented like the first pass (upstream): chainage on the fit grows with the true chainage
    c_tr, _, _ = fit.locate(*truth.point_at(np.arange(250.0, 11600.0, 10.0)))
    assert np.all(np.diff(c_tr) > 0)
    c_fit, _, _ = truth.locate(fit.x[[0, -1]], fit.y[[0, -1]])
    assert c_fit[0] < 300 and c_fit[-1] > 11500


def test_fit_report_says_how_far_the_passes_are():
    """The report lists both passes, their directions and median offsets ≈ ∓80 m, and why iterating stopped."""
    truth = meander()
    fit = Centreline.fit(*survey_track(truth, np.random.default_rng(5)), CRS, smooth_m=300.0)
    rep = fit.fit_report
    assert [p["direction"] for p in rep["passes"]] == ["upstream", "downstream"]
    np.testing.assert_allclose([p["median_offset_m"] for p in rep["passes"]], [-80.0, 80.0], atol=5.0)
    # 1 m noise per position: the iteration stops at the noise level (a tenth of a metre), not at 0.05 m
    assert rep["last_shift_m"] < 0.2 and rep["iterations"] < 8 and "noise" in rep["stopped_by"]
    assert rep["vertices"] == fit.x.size < rep["vertices_before_simplify"]
    rev = fit.reversed().fit_report
    assert [p["direction"] for p in rev["passes"]] == ["downstream", "upstream"]
    assert rev["passes"][0]["median_offset_m"] == -rep["passes"][0]["median_offset_m"]


def test_fit_simplified_within_tolerance():
    """The simplified line stays within the tolerance of the smooth line it came from (vertices every 5 m)."""
    truth = meander(6000.0)
    x, y = survey_track(truth, np.random.default_rng(9), c1=5800.0)
    fine = Centreline.fit(x, y, CRS, smooth_m=300.0, tolerance=1e-6)
    coarse = Centreline.fit(x, y, CRS, smooth_m=300.0, tolerance=0.5)
    _, n, _ = fine.locate(coarse.x, coarse.y)
    _, n2, _ = coarse.locate(fine.x, fine.y)
    assert coarse.x.size < fine.x.size / 3
    assert np.abs(n).max() < 0.5 + 0.1 and np.abs(n2).max() < 0.5 + 0.1  # + what iterating moves


def test_fit_orientation_follows_first_pass():
    """A day that starts going upstream gives a mouth→upstream line; one that starts downstream, the reverse."""
    truth = meander(6000.0)
    up_first = Centreline.fit(*survey_track(truth, np.random.default_rng(6), c1=5800.0), CRS, smooth_m=300.0)
    down_first = Centreline.fit(*survey_track(truth.reversed(), np.random.default_rng(7), c1=5800.0), CRS,
                                smooth_m=300.0)
    c_u, _, _ = truth.locate(up_first.x[[0, -1]], up_first.y[[0, -1]])
    c_d, _, _ = truth.locate(down_first.x[[0, -1]], down_first.y[[0, -1]])
    assert c_u[0] < c_u[1] and c_d[0] > c_d[1]


def test_fit_single_pass_follows_it():
    """One pass along a straight river at offset +30 m gives a line 30 m off the centre (nothing to centre on)."""
    truth = Centreline([0.0, 5000.0], [0.0, 0.0], CRS)
    c = np.arange(0.0, 5000.0, 2.0)
    x, y = truth.point_at(c, 30.0)
    fit = Centreline.fit(x, y, CRS)
    np.testing.assert_allclose(fit.y, 30.0, atol=1e-6)
    np.testing.assert_allclose(fit.x[[0, -1]], [0.0, 4998.0], atol=1e-6)  # ends at the first/last point


def test_round_trips_stop_and_sideways_detour_do_not_pull_the_line():
    """Two round trips on a straight river at ±60 m, a 20-min stop and a 300 m detour sideways: line at y = 0 ± 1 m."""
    rng = np.random.default_rng(11)
    legs = []
    for k in range(2):  # per round trip: up at -60, down at +60
        up = np.arange(0.0, 8000.0, 2.0)
        legs += [np.c_[up, np.full(up.size, -60.0 + 5 * k)], np.c_[up[::-1], np.full(up.size, 60.0 - 5 * k)]]
    up = legs[0]
    i = np.searchsorted(up[:, 0], 3000.0)
    detour = np.r_[np.c_[np.full(150, 3000.0), np.linspace(-60.0, -360.0, 150)],
                   np.c_[np.full(150, 3000.0), np.linspace(-360.0, -60.0, 150)]]
    stop = np.c_[np.full(1200, 5000.0), np.full(1200, -60.0)]
    j = np.searchsorted(up[:, 0], 5000.0)
    legs[0] = np.concatenate([up[:i], detour, up[i:j], stop, up[j:]])
    xy = np.concatenate(legs) + rng.normal(0.0, 0.3, (sum(len(leg) for leg in legs), 2))
    fit = Centreline.fit(500000.0 + xy[:, 0], 9900000.0 + xy[:, 1], CRS)
    inner = (fit.x > 500000.0 + 600) & (fit.x < 500000.0 + 7400)
    assert np.abs(fit.y[inner] - 9900000.0).max() < 1.0
    assert len(fit.fit_report["passes"]) == 4


def test_several_tracks_give_the_line_of_one():
    """An up track and a down track given separately (track ids) fit the same line as one round trip."""
    truth = meander(6000.0)
    rng = np.random.default_rng(12)
    c = np.arange(100.0, 5900.0, 3.0)
    ux, uy = truth.point_at(c, -70.0)
    dx, dy = truth.point_at(c[::-1], 70.0)
    x = np.concatenate([ux, dx]) + rng.normal(0, 0.5, 2 * c.size)
    y = np.concatenate([uy, dy]) + rng.normal(0, 0.5, 2 * c.size)
    # the down track stored first, the up track second, as two files would be
    order = np.r_[np.arange(c.size, 2 * c.size), np.arange(c.size)]
    ids = np.r_[np.zeros(c.size), np.ones(c.size)]
    fit = Centreline.fit(x[order], y[order], CRS, smooth_m=300.0, track=ids)
    n_fit, n_tr, _ = offsets_between(fit, truth, 300.0, 5700.0)
    assert n_fit.max() < 6.0 and n_tr.max() < 6.0
    assert fit.fit_report["tracks"] == 2 and len(fit.fit_report["passes"]) == 2


@pytest.fixture(scope="module")
def sim_day():
    """The simulator's river and boat (1 Hz: down, a stop, U-turn, up) with a 2.2 km GNSS gap, and the fit."""
    from riverdepth.sim.boat import simulate_track
    from riverdepth.sim.river import River
    from riverdepth.sim import SimConfig

    cfg = SimConfig(sounder_hz=1.0)
    river = River(cfg)
    tr = simulate_track(river, cfg, np.random.default_rng(3))
    x, y = tr.x.copy(), tr.y.copy()
    gap = (tr.s < 44000) & (tr.s > 41800) & (np.arange(x.size) < x.size // 2)  # downstream pass
    x[gap] = np.nan
    return river, tr, x, y, Centreline.fit(x, y, river.crs)


def test_simulated_day_within_a_tenth_of_the_width(sim_day):
    """The simulated day's track, fitted: the line is within 0.1 × the width of the true centreline everywhere."""
    river, _, _, _, fit = sim_day
    s, n = river.to_sn(*fit.point_at(np.arange(0.0, fit.length, 10.0)))
    ratio = np.abs(n) / river.width(s)
    assert ratio.max() < 0.05  # the issue asks < 0.1; the passes' own asymmetric weaving gives ~0.02
    assert np.sqrt(np.mean(n**2)) < 8.0
    assert s.min() < 1300 and s.max() > 53900  # from the U-turn (km 1, less a turning radius) to km 54


def test_simulated_day_passes_agree_on_cross_sections(sim_day):
    """On the fitted line, the down and up passes give the same chainage (< 5 m) on each true cross-section."""
    river, tr, x, y, fit = sim_day
    chain, _, beyond = fit.locate(x, y, time=tr.t_s)
    t_turn = tr.events["u_turn"]
    down = (tr.time < t_turn[0]) & (tr.speed > 1.0) & ~beyond & np.isfinite(chain)
    up = (tr.time > t_turn[1]) & (tr.speed > 1.0) & ~beyond & np.isfinite(chain)
    order = np.argsort(tr.s[up])
    inside = (tr.s[down] > tr.s[up].min()) & (tr.s[down] < tr.s[up].max())
    diff = chain[down][inside] - np.interp(tr.s[down][inside], tr.s[up][order], chain[up][order])
    assert np.abs(diff).max() < 5.0 and np.sqrt(np.mean(diff**2)) < 2.0


def test_split_passes_ignores_stop_and_jitter():
    """A stop with jitter and a 100 m back-step do not split a pass; a 1 km return does, at the apex."""
    rng = np.random.default_rng(8)
    s = np.concatenate([np.arange(0.0, 3000.0, 3.0), 3000.0 + rng.normal(0, 2.0, 500),
                        np.arange(3000.0, 2900.0, -3.0), np.arange(2900.0, 6000.0, 3.0),
                        np.arange(6000.0, 5000.0, -3.0)])
    pid = split_passes(s, 300.0)
    assert pid.max() == 1
    assert s[np.flatnonzero(np.diff(pid))[0] + 1] == pytest.approx(s.max())


def test_fit_too_short_raises():
    """A track with no extent along the river raises CentrelineError."""
    with pytest.raises(CentrelineError, match="spans only"):
        Centreline.fit([0.0, 1.0, 2.0, np.nan], [0.0, 0.0, 0.0, 0.0], CRS)


@pytest.mark.parametrize("kw, match", [({"spacing": 0.0}, "spacing = 0.0"), ({"tolerance": -1.0}, "tolerance = -1.0"),
                                       ({"track": [1, 2]}, "track has 2 values for 4 positions")])
def test_fit_bad_arguments_raise(kw, match):
    """Bad spacing/tolerance or a track array of the wrong length raise CentrelineError naming them."""
    with pytest.raises(CentrelineError, match=match):
        Centreline.fit([0.0, 100.0, 200.0, 300.0], [0.0, 0.0, 0.0, 0.0], CRS, **kw)


def test_short_track_much_shorter_than_the_smoothing_window():
    """A 400 m curved track (R = 600 m, 0.3 m noise) fits within 1 m although smooth_m is 1000 m."""
    rng = np.random.default_rng(13)
    th = np.linspace(0.0, 400.0 / 600.0, 140)
    x = 600000.0 + 600.0 * np.cos(th) + rng.normal(0, 0.3, th.size)
    y = 9990000.0 + 600.0 * np.sin(th) + rng.normal(0, 0.3, th.size)
    fit = Centreline.fit(x, y, CRS)
    r = np.hypot(fit.x - 600000.0, fit.y - 9990000.0)
    assert np.abs(r - 600.0).max() < 1.0 and fit.length > 390.0
