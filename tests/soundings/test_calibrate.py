"""Tests for riverdepth.soundings.calibrate: sound speed (published check values), bar check, latency, dead reckoning."""

from __future__ import annotations

import warnings

import numpy as np
import pytest

from riverdepth.soundings import calibrate
from riverdepth.config import load_config
from riverdepth.errors import ConfigError
from riverdepth.flags import REJECTING
from riverdepth.pipeline import process
from riverdepth.position.dead_reckoning import dead_reckon
from riverdepth.sim import simulate_day
from tests.days import SHORT

T0 = np.datetime64("2026-03-14T00:00", "ns")
# SHORT (tests/days.py), ~1.3 h near the mouth: waves (heave 0.15 m) and a sloping, duned bed; sounder latency 0.35 s
# the effective latency of the simulated logger: 0.35 s plus the mean of its 0–5 ms jitter
TRUE_LATENCY = SHORT.sounder_latency_s + SHORT.sounder_jitter_s / 2


def _sec(x):
    return T0 + np.round(np.asarray(x, float) * 1e9).astype("timedelta64[ns]")


@pytest.mark.parametrize("t, s, d, expected", [(25.0, 35.0, 1000.0, 1550.744),   # Mackenzie's own check value
                                               (10.0, 30.0, 10.0, 1483.78),       # published table, S = 30
                                               (20.0, 30.0, 1000.0, 1532.24)])
def test_mackenzie_check_values(t, s, d, expected):
    """Mackenzie (1981) reproduces its check value and tabulated speeds to the printed digits."""
    assert float(calibrate.sound_speed(t, s, d, equation="mackenzie")) == pytest.approx(expected, abs=6e-3)


@pytest.mark.parametrize("t, s, d, expected", [(8.0, 34.0, 1000.0, 1497.7), (10.0, 30.0, 10.0, 1483.85),
                                               (0.0, 30.0, 10.0, 1442.55), (30.0, 30.0, 2000.0, 1573.47),
                                               (20.0, 0.0, 0.0, 1482.3)])  # pure water at 20 °C
def test_coppens_check_values(t, s, d, expected):
    """Coppens (1981) matches published values, and fresh water at 20 °C (1482.3 m/s) within 0.1 m/s."""
    assert float(calibrate.sound_speed(t, s, d)) == pytest.approx(expected, abs=0.06 if s else 0.1)


def test_sound_speed_validity_and_arrays():
    """Outside the equation's range is a ConfigError naming value and range; arrays broadcast, NaN passes."""
    with pytest.raises(ConfigError, match=r"salinity_psu = 0 .*25\.\.40.*coppens"):
        calibrate.sound_speed(20.0, 0.0, 5.0, equation="mackenzie")
    with pytest.raises(ConfigError, match="temperature_c = 50"):
        calibrate.sound_speed(50.0, 0.0)
    with pytest.raises(ConfigError, match="unesco"):
        calibrate.sound_speed(10.0, 0.0, equation="unesco")
    c = calibrate.sound_speed([5.0, 28.0, np.nan], 0.5, [2.0, 2.0, 2.0])
    assert c.shape == (3,) and np.isnan(c[2]) and c[0] < c[1]


def test_correct_sound_speed_and_bar_check():
    """Depth scales with actual/nominal speed; a bar check recovers scale and index offset and the speed."""
    assert float(calibrate.correct_sound_speed(10.0, 1500.0, 1450.0)) == pytest.approx(10 * 1450 / 1500)
    with pytest.raises(ConfigError, match="> 0"):
        calibrate.correct_sound_speed(10.0, 0.0, 1450.0)
    rng = np.random.default_rng(2)
    bar = np.repeat([2.0, 4.0, 6.0, 8.0, 10.0], 4)
    nominal, actual, index = 1500.0, 1482.0, 0.05
    readings = (bar - index) * nominal / actual + rng.normal(0, 0.005, bar.size)
    fit = calibrate.bar_check(bar, readings, nominal_c=nominal)
    assert fit.scale == pytest.approx(actual / nominal, abs=4 * fit.scale_sd)
    assert fit.index_m == pytest.approx(index, abs=4 * fit.index_sd)
    assert fit.sound_speed_ms == pytest.approx(actual, abs=3.0)
    assert fit.rms_m < 0.01 and fit.correct(readings) == pytest.approx(bar, abs=0.02)
    exact = calibrate.bar_check([2.0, 6.0], [2.1, 6.3])
    assert exact.scale == pytest.approx(4.0 / 4.2) and np.isnan(exact.scale_sd)
    with pytest.raises(ConfigError, match="2 or more different"):
        calibrate.bar_check([3.0, 3.0], [3.1, 3.1])


def _heave_day(offset, n=6000, seed=1):
    """Pings at 5 Hz with 8-cm waves; depths taken at the true time, positions read `offset` s late."""
    rng = np.random.default_rng(seed)
    t = np.arange(n) / 5.0
    heave = lambda x: 0.08 * np.sin(2 * np.pi * x / 3.7) + 0.04 * np.sin(2 * np.pi * x / 5.3 + 1.0)  # noqa: E731
    bed = 40.0 - 0.3 * np.sin(2 * np.pi * t / 60.0)
    height = 50.0 + heave(t) + rng.normal(0, 0.01, n)           # GNSS height at the processed ping time
    depth = 50.0 + heave(t - offset) - bed + rng.normal(0, 0.02, n)  # the sounder saw the transducer at t − offset
    return _sec(t), depth, height


@pytest.mark.parametrize("offset", [-0.4, 0.0, 0.27])
def test_latency_from_heave_synthetic(offset):
    """Depths late by `offset` s against the heave in the GNSS heights: recovered within 0.01 s, with an honest σ."""
    t, depth, height = _heave_day(offset)
    est = calibrate.estimate_latency(t, depth, height, method="heave")
    assert est.method == "heave" and not est.at_edge
    assert est.offset_s == pytest.approx(offset, abs=0.01)
    assert 0 < est.uncertainty_s < 0.01 and abs(est.offset_s - offset) < 5 * est.uncertainty_s + 2e-3


def test_latency_from_passes_synthetic():
    """Two passes in opposite directions along one line over a duned bed: the offset that aligns them."""
    rng = np.random.default_rng(3)
    offset = 0.22
    t = np.arange(0, 600, 0.2)
    s_up = 1000 + 3.0 * t
    s_down = s_up[-1] + 50 - 3.3 * t
    bed = lambda s: -6.0 + 0.5 * np.sin(2 * np.pi * s / 75.0) + 0.2 * np.sin(2 * np.pi * s / 31.0)  # noqa: E731
    time = _sec(np.r_[t, t + 700.0])
    chain = np.r_[s_up, s_down]                                 # where the processing puts each ping
    true_s = np.r_[1000 + 3.0 * (t - offset), s_up[-1] + 50 - 3.3 * (t - offset)]
    depth = -bed(true_s) + rng.normal(0, 0.03, chain.size)
    passes = np.r_[np.full(t.size, 1), np.full(t.size, 2)]
    est = calibrate.estimate_latency(time, depth, np.zeros(chain.size), chainage=chain,
                                     offset=rng.normal(0, 0.5, chain.size), passes=passes)
    assert est.method == "passes" and est.n > 1000
    assert est.offset_s == pytest.approx(offset, abs=0.01)
    with pytest.raises(ConfigError, match="heave"):
        calibrate.estimate_latency(time, depth, np.zeros(chain.size), chainage=chain, offset=np.r_[t * 0, t * 0 + 50],
                                   passes=passes, method="passes")


def _usable(result):
    s = result.soundings
    return s, (s.qc_flags.to_numpy() & REJECTING) == 0


def _process_with_latency(folder, latency):
    cfg = load_config(folder / "survey.toml")
    cfg = cfg.replace("sounder", latency_s=latency)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        return _usable(process(cfg))


@pytest.mark.parametrize("configured", [0.05, 0.65])
def test_latency_recovered_on_the_simulator(short_with_latency, configured):
    """A sim processed with sounder.latency_s wrong by ∓0.3 s: the estimate gives back the true 0.35 s ± 0.05 s."""
    s, usable = _usable(short_with_latency(configured))
    est = calibrate.estimate_latency(s.time, s.depth_raw_m, s.transducer_height_m, usable=usable,
                                     chainage=s.chainage_m, offset=s.offset_m, passes=s["pass"])
    assert est.method == "heave"   # the two passes run on separate lines
    assert configured + est.offset_s == pytest.approx(TRUE_LATENCY, abs=0.05)
    assert est.uncertainty_s < 0.02


def test_latency_from_passes_on_the_simulator(tmp_path):
    """Calm water, both passes on the centreline over 0.6 m dunes (a patch test): passes give the latency ± 0.05 s."""
    cfg = SHORT.replace(line_offset_fraction=0.001, heave_rough_m=0.0, heave_calm_m=0.0, dune_amplitude_m=0.6, seed=3)
    simulate_day(tmp_path, cfg)
    s, usable = _process_with_latency(tmp_path, 0.05)
    est = calibrate.estimate_latency(s.time, s.depth_raw_m, s.transducer_height_m, usable=usable,
                                     chainage=s.chainage_m, offset=s.offset_m, passes=s["pass"])
    assert est.method == "passes"
    assert 0.05 + est.offset_s == pytest.approx(TRUE_LATENCY, abs=0.05)


def test_dead_reckoning_bridges_short_gaps_only():
    """From the last fix at 2 m/s due east: positions along the line up to max_bridge_s, then none."""
    ts = _sec([0.0, 1.0, 2.0, 10.0])
    x, y = np.array([0.0, 2.0, 4.0, 20.0]), np.zeros(4)
    speed, course = np.full(4, 2.0), np.full(4, 90.0)
    q = _sec([-1.0, 1.0, 2.5, 4.0, 5.5, 10.0, 11.0])
    xq, yq, ok = dead_reckon(ts, x, y, speed, course, q, max_bridge_s=3.0)
    assert ok.tolist() == [False, True, True, True, False, True, True]
    assert xq[ok] == pytest.approx([2.0, 5.0, 8.0, 20.0, 22.0])
    assert yq[ok] == pytest.approx(0.0, abs=1e-12) and np.isnan(xq[~ok]).all()
    north = dead_reckon(ts[:1], [0.0], [0.0], [1.5], [0.0], _sec([2.0]), 5.0)
    assert north[1][0] == pytest.approx(3.0) and north[0][0] == pytest.approx(0.0, abs=1e-12)
