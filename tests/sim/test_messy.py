"""Tests of the messy-day simulator (riverdepth.sim.messy): every injection is where truth says, nothing else moves."""

from __future__ import annotations

import json

import numpy as np
import pandas as pd
import pytest

from riverdepth.errors import ConfigError
from riverdepth.io.nmea import read_nmea
from riverdepth.sim import SimConfig, simulate_day, vessel_to_enu
from tests.days import MESSY_SHORT, SHORT, digest

# SHORT and MESSY_SHORT (tests/days.py): the short day of the pipeline tests, and the same with the messy knobs.
# sha256 over (relative path, bytes) of every file SHORT writes, recorded before the messy knobs existed;
# an intended change to the default day must update it
SHORT_DIGEST = "ea9988bd65e5fa2c8f24236db9b1eae049a0d76d17a28302a258af5befe44cc4"


@pytest.fixture
def messy(messy_sim):
    return messy_sim


@pytest.fixture(scope="module")
def truth(messy_sim):
    return pd.read_csv(messy_sim.paths["pings"]), json.loads(messy_sim.paths["truth_json"].read_text())


def _dpt_records(path):
    """(logger stamps, DPT depth, 1-based line) of every intact DPT line, read byte-wise around the garbage."""
    stamps, depths, lines = [], [], []
    for i, raw in enumerate(path.read_bytes().split(b"\n"), 1):
        if raw[-3:-2] == b"*" and b" $SDDPT," in raw:
            stamp, sentence = raw.decode("ascii").split(" ", 1)
            f = sentence[1:sentence.index("*")].split(",")
            stamps.append(stamp.rstrip("Z"))
            depths.append(float(f[1]) if f[1] else np.nan)
            lines.append(i)
    return np.array(stamps, "datetime64[ns]"), np.array(depths), np.array(lines)


def _pos(path):
    df = pd.read_csv(path, sep=r"\s+", comment="%", header=None)
    t = pd.to_datetime(df[0] + " " + df[1], format="%Y/%m/%d %H:%M:%S.%f").to_numpy("datetime64[ns]")
    return t, df


def test_default_day_is_byte_identical(short_day):
    """With the messy knobs off the simulator writes exactly the bytes it wrote before they existed."""
    assert not SHORT.is_messy and MESSY_SHORT.is_messy
    assert digest(short_day) == SHORT_DIGEST


def test_messy_constructor_and_knob_checks():
    """SimConfig.messy() turns the injections on over the defaults; bad knobs are one clear ConfigError."""
    m = SimConfig.messy(seed=5)
    assert m.seed == 5 and m.spike_fraction == 0.005 and m.outage_mode == "single" and m.clock_jumps
    assert SimConfig().replace(spike_fraction=0.01).is_messy
    for bad, match in (({"outage_mode": "gone"}, "'missing' or 'single'"), ({"clock_jumps": ((1.5, 2.0),)}, "fraction"),
                       ({"spike_shallower": (0.5, 0.2)}, "low <= high"), ({"garbage_bytes": -1}, ">= 0")):
        with pytest.raises(ConfigError, match=match):
            SimConfig.messy(**bad)


def test_one_injection_changes_only_its_own_lines(short_sim, tmp_path):
    """Spikes alone: GNSS files and truth positions identical to the default day; only spike pings' depths differ."""
    base = short_sim
    spiky = simulate_day(tmp_path / "spiky", SHORT.replace(spike_fraction=0.01))
    for key in ("port_pos", "stbd_pos", "nmea", "centreline"):
        assert base.paths[key].read_bytes() == spiky.paths[key].read_bytes(), key
    _, d0, _ = _dpt_records(base.paths["sounder"])
    _, d1, _ = _dpt_records(spiky.paths["sounder"])
    status = pd.read_csv(spiky.paths["pings"]).status.to_numpy()
    changed = ~((d0 == d1) | (np.isnan(d0) & np.isnan(d1)))
    assert changed.any() and np.array_equal(changed, status == "spike")


def test_every_ping_survives_the_damage(messy, truth):
    """Garbage and truncation hit only DBT lines: every DPT ping is in the log and the reader accounts every line."""
    pings, meta = truth
    nm = read_nmea(messy.paths["sounder"])
    assert nm.counts["DPT"] == len(pings) == meta["counts"]["pings"]
    assert nm.counts["DBT"] == len(pings) - 2 and nm.reconcile()
    g, tl = meta["messy"]["garbage"], meta["messy"]["truncated_last_line"]
    assert nm.unparseable_count == g["lines"][1] - g["lines"][0] + 1 + 1
    data = messy.paths["sounder"].read_bytes()
    block = data[g["byte_range"][0]:g["byte_range"][1]]
    assert len(block) == g["bytes"] == 4096 and b"$" not in block and b"!" not in block
    assert not data.endswith(b"\n") and data.count(b"\n") + 1 == tl["line"] == nm.total_lines
    assert len(data.rsplit(b"\n", 1)[1]) == tl["kept_chars"] < tl["original_chars"]


def _true_depth(res, pings):
    tr, c = res.track, res.config
    _, _, u = vessel_to_enu(c.transducer, tr.heading, tr.pitch, tr.roll)
    return tr.z + u - pings.bed_elevation_m.to_numpy()


def test_spikes_shallower_by_the_stated_fraction(messy, truth):
    """Spike pings read 20–80 % shallower than the true depth, in bursts of ≤ 5; good pings are within noise."""
    pings, meta = truth
    _, depth, _ = _dpt_records(messy.paths["sounder"])
    d_true = _true_depth(messy, pings)
    spike = (pings.status == "spike").to_numpy()
    frac = 1 - depth[spike] / d_true[spike]
    assert frac.min() >= 0.2 - 0.01 and frac.max() <= 0.8 + 0.01
    assert 0.002 < spike.mean() < 0.01 and spike.sum() == meta["messy"]["spikes"]["pings"]
    runs = np.diff(np.flatnonzero(np.diff(np.r_[0, spike.astype(int), 0])))[::2]
    assert np.percentile(runs, 95) <= 5
    good = (pings.status == "good").to_numpy()
    assert np.abs(depth[good] - d_true[good]).max() < 6 * SHORT.sounder_noise_m


def test_float_and_single_epochs_in_the_pos_files(messy, truth):
    """Q=2 stretches of 1–3 min where truth lists them, with dm errors and large sdu; the outage is Q=5, metres."""
    pings, meta = truth
    t, df = _pos(messy.paths["port_pos"])
    q, sdu = df[5].to_numpy(), df[9].to_numpy()
    assert np.all(np.diff(t) == np.timedelta64(1, "s"))  # single-point epochs: no epoch is missing
    spans = meta["messy"]["float_fixes"]
    assert len(spans) == 4
    flt = np.zeros(t.size, bool)
    for sp in spans:
        a, b = (np.datetime64(sp[k].rstrip("Z"), "ns") + np.timedelta64(18, "s") for k in ("first_epoch_utc", "last_epoch_utc"))
        sel = (t >= a) & (t <= b)
        assert sel.sum() == sp["epochs"] and 60 <= sp["epochs"] <= 181
        flt |= sel
    assert np.array_equal(q == 2, flt)
    assert (q == 5).sum() == meta["base_outage"]["single_epochs"] == 179
    assert set(np.unique(q)) == {1, 2, 5}
    assert sdu[q == 2].min() >= 0.15 and sdu[q == 5].min() >= 2.0 and sdu[q == 1].max() < 0.04
    # heights against the true antenna height at those epochs
    tr, c = messy.track, messy.config
    _, _, au = vessel_to_enu(c.port_antenna, tr.heading, tr.pitch, tr.roll)
    k = np.searchsorted(tr.time, t - np.timedelta64(18, "s"))
    err = df[4].to_numpy() - (tr.z + au)[k]
    rms = {code: float(np.sqrt(np.mean(err[q == code] ** 2))) for code in (1, 2, 5)}
    assert rms[1] < 0.04 and 0.08 < rms[2] < 0.6 and rms[5] > 1.0
    # the pings positioned from those epochs carry the status
    st = pings.status.to_numpy()
    assert (st == "float_fix").sum() == meta["messy"]["statuses"]["float_fix"]["pings"] > 1000
    assert (st == "single_fix").sum() > 800


def test_clock_jump_and_duplicated_stamps(messy, truth):
    """The logger clock steps back 2 s once, for the rest of the day; 6 stamps repeat the previous one; truth has their lines."""
    pings, meta = truth
    stamps, _, lines = _dpt_records(messy.paths["sounder"])
    true_t = pd.to_datetime(pings.time_utc.str.rstrip("Z")).to_numpy("datetime64[ns]")
    lag = (stamps - true_t) / np.timedelta64(1, "s") - SHORT.sounder_latency_s
    (jump,) = meta["messy"]["clock_jumps"]
    i = jump["ping"]
    assert jump["step_s"] == -2.0 and lines[i] == jump["line"]
    dup = np.array([d["ping"] for d in meta["messy"]["duplicate_stamps"]])
    others = np.setdiff1d(np.arange(lag.size), dup)
    before, after = others[others < i], others[others >= i]
    assert lag[before].min() >= 0 and lag[before].max() <= SHORT.sounder_jitter_s + 1e-3
    assert lag[after] + 2.0 == pytest.approx(np.full(after.size, 0.0025), abs=0.003)
    step = np.diff(stamps) / np.timedelta64(1, "s")
    assert np.flatnonzero(step < 0).tolist() == [i - 1] and step[i - 1] == pytest.approx(-1.8, abs=0.01)
    assert dup.size == 6 and np.flatnonzero(step == 0).tolist() == sorted((dup - 1).tolist())
    assert [lines[k] for k in dup] == [d["line"] for d in meta["messy"]["duplicate_stamps"]]
    assert set(pings.status.to_numpy()[dup]) == {"duplicate_time"}


def test_messy_day_processes_to_completion(messy_products, truth):
    """The pipeline takes the messy day end to end and still accounts for every ping."""
    res = messy_products.result
    s = res.summary["pings"]
    assert s["total"] == len(truth[0]) and s["soundings_layer"] + s["rejected_layer"] == s["total"]
    assert res.summary["inputs"]["sounder"]["lines_reconcile"]
