"""Tests of riverdepth.sim: the truth is self-consistent and the raw files are real formats."""

from __future__ import annotations

import json
import tomllib

import numpy as np
import pandas as pd
import pytest

from riverdepth.errors import ConfigError
from riverdepth.io.nmea import checksum
from riverdepth.io.tides import read_tide_tables
from riverdepth.sim import River, SimConfig, simulate_day, vessel_to_enu
from tests.days import SHORT

# conftest.py's session days: the short day (SHORT of tests/days.py, ~1.3 h in the rough reach near the mouth:
# downstream km 8 → 1 with a 5-min stop and a 2-min base outage, back up to km 8) and the full default day.


@pytest.fixture
def short(short_sim):
    return short_sim


@pytest.fixture
def full(full_sim):
    return full_sim


@pytest.fixture(scope="module")
def full_pings(full_sim):
    return pd.read_csv(full_sim.paths["pings"])


def _read_pos(path):
    df = pd.read_csv(path, sep=r"\s+", comment="%", header=None)
    t = pd.to_datetime(df[0] + " " + df[1], format="%Y/%m/%d %H:%M:%S.%f").to_numpy("datetime64[ns]")
    return t, df


def _sounder(path):
    """(logger stamps, DPT depths with NaN for empty) and the raw DPT/DBT field lists."""
    stamps, dpt, dbt = [], [], []
    with open(path, encoding="ascii") as fh:
        for line in fh:
            stamp, sentence = line.rstrip("\n").split(" ", 1)
            fields = sentence[1:sentence.index("*")].split(",")
            (dpt if fields[0] == "SDDPT" else dbt).append(fields)
            if fields[0] == "SDDPT":
                stamps.append(stamp)
    t = pd.to_datetime(stamps, format="%Y-%m-%dT%H:%M:%S.%fZ").to_numpy("datetime64[ns]")
    d = np.array([float(f[1]) if f[1] else np.nan for f in dpt])
    return t, d, dpt, dbt


def _transducer_truth(res):
    tr, c = res.track, res.config
    e, n, u = vessel_to_enu(c.transducer, tr.heading, tr.pitch, tr.roll)
    return tr.x + e, tr.y + n, tr.z + u


def _events(res):
    return {k: [np.datetime64(v[0].rstrip("Z"), "ns"), np.datetime64(v[1].rstrip("Z"), "ns")]
            for k, v in res.stats["events"].items()}


def test_deterministic_same_bytes(short, tmp_path):
    """The same seed writes byte-identical files; another seed changes the noise."""
    again = simulate_day(tmp_path / "again", SHORT)
    files = sorted(p.relative_to(short.outdir) for p in short.outdir.rglob("*") if p.is_file())
    assert files == sorted(p.relative_to(again.outdir) for p in again.outdir.rglob("*") if p.is_file())
    assert len(files) >= 15
    for f in files:
        assert (short.outdir / f).read_bytes() == (again.outdir / f).read_bytes(), f
    other = simulate_day(tmp_path / "other", SHORT.replace(seed=7))
    assert (other.outdir / "raw" / "sounder.log").read_bytes() != (short.outdir / "raw" / "sounder.log").read_bytes()


def test_nmea_checksums_crlf_and_sentences(full):
    """Every nav line ends CRLF with a valid checksum; GGA/RMC/ZDA once a second; dates cross midnight."""
    raw = full.paths["nmea"].read_bytes()
    assert raw.endswith(b"\r\n") and raw.count(b"\n") == raw.count(b"\r\n")
    lines = raw.decode("ascii").split("\r\n")[:-1]
    for ln in lines:
        body, hh = ln[1:].split("*")
        assert ln[0] == "$" and int(hh, 16) == checksum(body), ln
    kinds = [ln[1:6] for ln in lines]
    assert kinds[:3] == ["GPGGA", "GPRMC", "GPZDA"] and len(lines) % 3 == 0
    n = len(lines) // 3
    assert n == full.stats["gnss"]["nmea_epochs"] and kinds.count("GPGGA") == n
    gga = [ln.split(",") for ln in lines[0::3]]
    assert {g[6] for g in gga} == {"2"}
    assert all(8 <= int(g[7]) <= 14 and 0.5 <= float(g[8]) <= 1.3 and g[11] == "50.0" for g in gga)
    secs = np.array([int(g[1][:2]) * 3600 + int(g[1][2:4]) * 60 + float(g[1][4:]) for g in gga])
    assert set(np.mod(np.diff(secs), 86400)) == {1.0}
    zda_days = {ln.split(",")[2] for ln in lines[2::3]}
    assert zda_days == {"13", "14"}
    rmc = [ln.split(",") for ln in lines[1::3]]
    assert {r[9] for r in rmc} == {"130326", "140326"} and {r[2] for r in rmc} == {"A"}


def test_pos_epochs_and_outage(full):
    """.pos: whole GPST seconds 1 s apart except one 600 s gap during the moving downstream pass."""
    out = full.stats["base_outage"]
    t0 = np.datetime64(out["last_epoch_before_utc"].rstrip("Z"), "ns")
    t1 = np.datetime64(out["first_epoch_after_utc"].rstrip("Z"), "ns")
    tp, dfp = _read_pos(full.paths["port_pos"])
    ts, dfs = _read_pos(full.paths["stbd_pos"])
    assert np.array_equal(tp, ts)
    assert tp[0] == full.track.time[0] + np.timedelta64(18, "s")  # GPST = UTC + 18 s
    assert np.all(tp.astype("datetime64[s]") == tp)
    gaps = np.diff(tp) / np.timedelta64(1, "s")
    assert set(gaps) == {1.0, 600.0} and (gaps == 600.0).sum() == 1
    i = int(np.flatnonzero(gaps == 600.0)[0])
    assert tp[i] - np.timedelta64(18, "s") == t0 and tp[i + 1] - np.timedelta64(18, "s") == t1
    ev = _events(full)
    assert ev["downstream_pass"][0] < t0 and t1 < ev["stop"][0]
    tr = full.track
    during = (tr.time >= t0) & (tr.time <= t1)
    assert tr.speed[during].min() > 2.5
    for df in (dfp, dfs):
        assert set(df[5]) == {1} and df[6].between(10, 16).all() and df[14].between(10, 99).all()
        assert df[7].between(0.006, 0.016).all() and df[9].between(0.012, 0.032).all()


def test_ping_counts_and_logger_stamps(short):
    """One DPT and one DBT per ping, same stamp, = truth rows; stamps = true time + 0.35 s + 0–5 ms."""
    t_log, d, dpt, dbt = _sounder(short.paths["sounder"])
    pings = pd.read_csv(short.paths["pings"])
    assert len(dpt) == len(dbt) == len(pings) == short.stats["counts"]["pings"] == short.track.time.size
    assert list(pings["ping"]) == list(range(len(pings)))
    t_true = pd.to_datetime(pings["time_utc"], format="%Y-%m-%dT%H:%M:%S.%fZ").to_numpy("datetime64[ns]")
    assert np.array_equal(t_true, short.track.time)
    assert set(np.diff(t_true) / np.timedelta64(1, "ms")) == {200.0}
    lag = (t_log - t_true) / np.timedelta64(1, "ms")
    assert lag.min() >= 350.0 and lag.max() <= 355.0
    # DBT feet/metres/fathoms agree with the DPT depth
    for a, b in zip(dpt[::97], dbt[::97]):
        assert b[3] == a[1] and b[2] == "f" and b[4] == "M" and b[6] == "F" and a[2] == "0.00"
        if a[1]:
            assert abs(float(b[1]) * 0.3048 - float(a[1])) < 0.005 and abs(float(b[5]) * 1.8288 - float(a[1])) < 0.01


def test_truth_identities(full_pings, full):
    """depth_cd = cd − bed, water_surface = cd + tide, depth_surface = surface − bed; river truth agrees."""
    p = full_pings
    assert np.allclose(p.depth_cd_m, p.cd_height_m - p.bed_elevation_m, atol=2e-4)
    assert np.allclose(p.water_surface_m, p.cd_height_m + p.tide_m, atol=2e-4)
    assert np.allclose(p.depth_surface_m, p.water_surface_m - p.bed_elevation_m, atol=2e-4)
    r, sub = full.river, p.iloc[::53]
    t = full.track.time[sub.index]
    assert np.allclose(r.tide(sub.chainage_m.to_numpy(), t), sub.tide_m, atol=2e-4)
    assert np.allclose(r.bed_elevation(sub.x_m.to_numpy(), sub.y_m.to_numpy()), sub.bed_elevation_m, atol=1e-3)
    s, n = r.to_sn(sub.x_m.to_numpy(), sub.y_m.to_numpy())
    assert np.allclose(s, sub.chainage_m, atol=2e-3) and np.allclose(n, sub.offset_m, atol=2e-3)


def test_sounder_noise_of_good_pings(full, full_pings):
    """Good pings: sounder − (transducer height − bed) has mean ≈ 0 and std ≈ 0.03 m."""
    _, d, _, _ = _sounder(full.paths["sounder"])
    _, _, zt = _transducer_truth(full)
    good = (full_pings.status == "good").to_numpy()
    resid = d[good] - (zt[good] - full_pings.bed_elevation_m.to_numpy()[good])
    assert abs(resid.mean()) < 0.002
    assert 0.028 < resid.std() < 0.032  # 0.03 white noise + 0.01 m quantisation (0.003 m)


def test_faults_dropouts_and_second_echoes(full, full_pings):
    """Dropouts (~0.5 %, empty or 0.00 in DPT and DBT) and second echoes (×2, bursts, only km 0–8)."""
    _, d, dpt, dbt = _sounder(full.paths["sounder"])
    st = full_pings.status.to_numpy()
    drop = st == "dropout"
    assert 0.003 < drop.mean() < 0.008
    assert all((dpt[i][1] in ("", "0.00")) and dbt[i][3] == dpt[i][1] for i in np.flatnonzero(drop))
    assert 0 < np.sum(d[drop] == 0.0) < 0.3 * drop.sum()
    assert np.all(np.isfinite(d[~drop]) & (d[~drop] > 0.5))
    echo = st == "second_echo"
    assert full_pings.chainage_m[echo].max() < 8000.0
    rough = (full_pings.chainage_m < 7500).to_numpy() & ~drop
    assert 0.015 < echo[rough].mean() < 0.05
    _, _, zt = _transducer_truth(full)
    ratio = d[echo] / (zt[echo] - full_pings.bed_elevation_m.to_numpy()[echo])
    assert abs(np.median(ratio) - 2.0) < 0.01 and np.all(np.abs(ratio - 2.0) < 0.1)
    starts = np.flatnonzero(np.diff(echo.astype(int)) == 1)
    assert echo.sum() / starts.size > 4  # in bursts, not single pings
    assert full.stats["counts"]["second_echo"] == echo.sum() and full.stats["counts"]["dropout"] == drop.sum()


def test_tide_tables_are_true_extremes(full):
    """Table HW/LW are local extrema of the true level, to the minute and cm, alternating, spanning ±1 day."""
    gauges = read_tide_tables(full.paths["tide_tables"])
    r = full.river
    assert [g.name for g in gauges] == [g.name for g in r.gauges] and len(gauges) >= 4
    ten = np.timedelta64(10, "m")
    for g, sg in zip(gauges, r.gauges):
        assert g.datum == "CD" and np.isnan(g.chainage_m)
        assert abs(g.latitude_deg - sg.latitude_deg) < 1e-6 and abs(g.longitude_deg - sg.longitude_deg) < 1e-6
        assert np.all(g.times.astype("datetime64[m]") == g.times)
        assert all(a != b for a, b in zip(g.kinds[:-1], g.kinds[1:]))
        h0 = r.tide(sg.chainage_m, g.times)
        assert np.all(np.abs(h0 - g.heights) <= 0.0051)
        sign = np.where(g.kinds == "HW", 1.0, -1.0)
        for dt in (np.timedelta64(1, "m"), ten):
            assert np.all(sign * (h0 - r.tide(sg.chainage_m, g.times - dt)) > 0)
            assert np.all(sign * (h0 - r.tide(sg.chainage_m, g.times + dt)) >= 0)
        assert g.times[0] < full.track.time[0] - np.timedelta64(12, "h")
        assert g.times[-1] > full.track.time[-1] + np.timedelta64(12, "h")
        ser = pd.read_csv(full.outdir / "truth" / "tide_series" / f"{g.name}.csv")
        ts = pd.to_datetime(ser.time_utc, format="%Y-%m-%dT%H:%MZ").to_numpy("datetime64[ns]")
        assert set(np.diff(ts) / ten) == {1.0}
        assert np.allclose(r.tide(sg.chainage_m, ts), ser.level_m, atol=6e-5)


def test_tide_lag_and_asymmetry(full):
    """The tide at the last gauge lags the first by 2–3.5 h (series and HW/LW mean); the rise is shorter upstream."""
    g = read_tide_tables(full.paths["tide_tables"])
    lags = []
    for kind in ("HW", "LW"):
        a, b = g[0].times[g[0].kinds == kind], g[-1].times[g[-1].kinds == kind]
        lags.append([(b[b > t][0] - t) / np.timedelta64(1, "h") for t in a[:-1]])
    assert all(1.0 < lag < 4.0 for lag in np.ravel(lags))
    assert 2.0 < np.mean(lags) < 3.5 and np.mean(lags[0]) < np.mean(lags[1])  # HW travels faster than LW
    r, t = full.river, np.arange(full.track.time[0] - np.timedelta64(1, "D"), full.track.time[-1],
                                 np.timedelta64(1, "m")).astype("datetime64[ns]")
    a = r.tide(r.gauges[0].chainage_m, t)
    cc = [np.corrcoef(a, r.tide(r.gauges[-1].chainage_m, t + np.timedelta64(m, "m")))[0, 1] for m in range(0, 300, 2)]
    assert 2.0 < 2 * np.argmax(cc) / 60.0 < 3.5
    d = np.diff(g[-1].times) / np.timedelta64(1, "h")
    rise, fall = d[g[-1].kinds[:-1] == "LW"].mean(), d[g[-1].kinds[:-1] == "HW"].mean()
    assert fall - rise > 1.0
    level = full.river.tide(np.linspace(0, full.river.length_m, 12)[:, None],
                            np.arange("2026-01-01", "2027-01-01", np.timedelta64(30, "m"), dtype="datetime64[ns]"))
    assert (level < 0).mean() < 0.005  # CD near lowest astronomical tide


def test_sine_halfwave_between_gauge_extremes_is_moderate(full):
    """A sine half-wave between rounded gauge extremes misses the truth by 0.02–0.12 m RMS over the day."""
    t = np.arange(full.track.time[0], full.track.time[-1], np.timedelta64(1, "m"))
    for g, sg in zip(read_tide_tables(full.paths["tide_tables"]), full.river.gauges):
        ts, tx = (t - t[0]) / np.timedelta64(1, "s"), (g.times - t[0]) / np.timedelta64(1, "s")
        i = np.searchsorted(tx, ts, side="right") - 1
        ti, tj, hi, hj = tx[i], tx[i + 1], g.heights[i], g.heights[i + 1]
        sine = 0.5 * (hi + hj) + 0.5 * (hj - hi) * np.sin(2 * np.pi * (ts - 0.5 * (ti + tj)) / (2 * (tj - ti)))
        err = sine - full.river.tide(sg.chainage_m, t)
        assert 0.02 < np.sqrt(np.mean(err**2)) < 0.12 and np.abs(err).max() < 0.3, g.name


def test_river_geometry_width_narrows_and_centreline(full):
    """Width 900 m → ~450 m with a 300 m narrows at km 32; centreline.csv vertices every 50 m."""
    r = full.river
    s = np.arange(0.0, r.length_m + 1, 100.0)
    w = r.width(s)
    assert abs(w[0] - 900.0) < 1.0 and 420.0 < w[-1] < 480.0
    reach = (s > 26000) & (s < 38000)
    assert abs(w[reach].min() - 300.0) < 1.0 and abs(s[reach][np.argmin(w[reach])] - 32000.0) < 300.0
    assert w[(s > 36000)].min() > 430.0 and w[(s < 28000)].min() > 600.0
    cl = pd.read_csv(full.paths["centreline"])
    assert list(cl.columns) == ["name", "latitude_deg", "longitude_deg"]
    assert cl.name.iloc[0] == "Mouth" and cl.name.iloc[-1] == "Head" and len(cl) == 1101
    x, y = r.projector.forward(cl.longitude_deg, cl.latitude_deg)
    assert np.allclose(np.hypot(np.diff(x), np.diff(y)), 50.0, atol=0.02)
    assert abs(cl.longitude_deg.mean() - 117.3) < 0.1 and abs(cl.latitude_deg.mean() + 0.9) < 0.1
    true = pd.read_csv(full.paths["centreline_true"])
    assert np.allclose(np.diff(true.chainage_m), 10.0) and true.chainage_m.iloc[-1] == r.length_m


def test_bed_features(full, full_pings):
    """Dredged channel flat at −8.0 m CD (km 0–25), shoal to −4.5 m at km 12.5, scour ~−15 m in the narrows."""
    r = full.river
    s = np.arange(1000.0, 24000.0, 10.0)
    s = s[np.abs(s - 12500.0) > 1500.0]
    zc = r.bed_cd(s, r.channel_centre(s))
    assert np.mean(np.isclose(zc, -8.0, atol=1e-9)) > 0.9 and zc.max() <= -8.0 + 1e-3
    assert np.isclose(r.bed_cd(12500.0, r.channel_centre(12500.0)), -4.5, atol=0.01)
    outside = r.bed_cd(s, r.channel_centre(s) + 0.5 * r.config.channel_width_m + 50.0)  # natural bed: a cut
    assert outside.max() < -5.0 and outside.min() > -8.0 and outside.mean() > -7.5
    sn = np.arange(31000.0, 33000.0, 10.0)
    assert -16.0 < r.bed_cd(sn, 0.0 * sn).min() < -14.0
    good = full_pings.status == "good"
    depth = full_pings.depth_cd_m[good]
    assert 2.5 < depth.min() and depth.max() < 15.5 and depth.quantile(0.99) > 10.0


def test_passes_speed_stop_and_lines(full):
    """Downstream/upstream lines differ by >100 m; ~7 kn cruise; a 30 min stop drifting < 0.3 m/s, bow held."""
    tr, ev = full.track, _events(full)
    dn = (tr.time > ev["downstream_pass"][0]) & (tr.time < ev["u_turn"][0]) & (tr.speed > 1.0)
    up = (tr.time > ev["upstream_pass"][0]) & (tr.time < ev["upstream_pass"][1]) & (tr.speed > 1.0)
    assert tr.n[dn].mean() < 0 < tr.n[up].mean() and tr.n[up].mean() - tr.n[dn].mean() > 100.0
    assert tr.s[dn].max() > 53000 and tr.s[dn].min() < 1500 and tr.s[up].max() > 53000
    cruise = tr.speed[dn | up]
    assert 3.1 < np.percentile(cruise, 5) and np.percentile(cruise, 95) < 4.1 and abs(np.median(cruise) - 3.6) < 0.2
    assert np.abs(np.gradient(tr.speed, tr.t_s)).max() < 0.1
    stop = (tr.time >= ev["stop"][0]) & (tr.time <= ev["stop"][1])
    assert (ev["stop"][1] - ev["stop"][0]) == np.timedelta64(30, "m")
    assert tr.speed[stop].max() < 0.3 and abs(tr.s[stop].mean() - 30000.0) < 20.0
    assert np.ptp(np.unwrap(tr.heading[stop])) < np.deg2rad(5.0)
    assert 9.0 < full.stats["duration_h"] < 10.0
    assert np.rad2deg(np.abs(tr.roll).max()) <= 2.0 + 1e-9 and np.rad2deg(np.abs(tr.pitch).max()) <= 0.5 + 1e-9
    rough, calm = tr.s < 7000, tr.s > 9000
    assert 0.1 < np.abs(tr.heave[rough]).max() <= 0.15 and np.abs(tr.heave[calm]).max() <= 0.02


def test_two_antennas_give_heading_roll_and_transducer(full, full_pings):
    """From the .pos files: heading = azimuth(S − P) − 90°, roll from the baseline tilt, transducer within 5 cm."""
    r, tr, c = full.river, full.track, full.config
    tp, dp = _read_pos(full.paths["port_pos"])
    _, ds = _read_pos(full.paths["stbd_pos"])
    idx = ((tp - np.timedelta64(18, "s") - tr.time[0]) / np.timedelta64(200, "ms")).astype(int)
    (px, py), (sx, sy) = r.projector.forward(dp[3], dp[2]), r.projector.forward(ds[3], ds[2])
    be, bn, bu = sx - px, sy - py, ds[4].to_numpy() - dp[4].to_numpy()
    heading = np.arctan2(be, bn) - np.pi / 2
    roll = -np.arctan2(bu, np.hypot(be, bn))  # starboard down positive: the starboard antenna is lower
    dh = np.angle(np.exp(1j * (heading - tr.heading[idx])))
    assert np.rad2deg(np.sqrt(np.mean(dh**2))) < 0.3
    assert np.rad2deg(np.sqrt(np.mean((roll - tr.roll[idx]) ** 2))) < 0.6
    # transducer from the antenna midpoint (lever arm relative to it), pitch ignored
    mid = np.array(c.transducer) - 0.5 * (np.array(c.port_antenna) + np.array(c.starboard_antenna))
    e, n, u = vessel_to_enu(mid, heading, 0.0, roll)
    xt, yt = 0.5 * (px + sx) + e, 0.5 * (py + sy) + n
    zt = 0.5 * (dp[4].to_numpy() + ds[4].to_numpy()) + u
    xt_true, yt_true, zt_true = _transducer_truth(full)
    assert np.sqrt(np.mean((xt - xt_true[idx]) ** 2 + (yt - yt_true[idx]) ** 2)) < 0.05
    assert np.sqrt(np.mean((zt - zt_true[idx]) ** 2)) < 0.05
    assert np.allclose(full_pings.x_m[idx], xt_true[idx], atol=1e-3)


def test_gnss_noise_levels_and_common_part(full):
    """.pos errors: ~1 cm horizontal, ~2 cm vertical per antenna, ~70 % of the variance shared."""
    r, tr, c = full.river, full.track, full.config
    errs = []
    for key, off in (("port_pos", c.port_antenna), ("stbd_pos", c.starboard_antenna)):
        t, df = _read_pos(full.paths[key])
        idx = ((t - np.timedelta64(18, "s") - tr.time[0]) / np.timedelta64(200, "ms")).astype(int)
        e, n, u = vessel_to_enu(off, tr.heading[idx], tr.pitch[idx], tr.roll[idx])
        x, y = r.projector.forward(df[3], df[2])
        errs.append(np.column_stack([x - tr.x[idx] - e, y - tr.y[idx] - n, df[4] - tr.z[idx] - u]))
    for err in errs:
        assert np.all(np.abs(err.mean(axis=0)) < [0.005, 0.005, 0.01])
        assert np.allclose(err.std(axis=0), [0.010, 0.010, 0.020], rtol=0.25)
    corr = [np.corrcoef(errs[0][:, k], errs[1][:, k])[0, 1] for k in range(3)]
    assert all(0.6 < cc < 0.8 for cc in corr)


def test_antenna_heights_see_squat(full):
    """Mean antenna height above the true water surface is 2.8 m − squat (c·V²) when moving, 2.8 m stopped."""
    tr, c = full.track, full.config
    t, df = _read_pos(full.paths["port_pos"])
    idx = ((t - np.timedelta64(18, "s") - tr.time[0]) / np.timedelta64(200, "ms")).astype(int)
    above = df[4].to_numpy() - tr.water_surface[idx]
    fast, slow = tr.speed[idx] > 3.0, tr.speed[idx] < 0.2
    # tolerances: 3 and 4 standard errors of the mean of the correlated (tau 150 s) GNSS height noise
    assert abs(above[slow].mean() - 2.8) < 0.015
    assert abs(above[fast].mean() - (2.8 - c.squat_coefficient * np.mean(tr.speed[idx][fast] ** 2))) < 0.006


def test_vessel_to_enu_conventions():
    """Heading clockwise from north, pitch bow up, roll starboard down: analytic cases."""
    e, n, u = vessel_to_enu((1.0, 0.0, 0.0), np.deg2rad(90.0), 0.0, 0.0)
    assert np.allclose([e, n, u], [1.0, 0.0, 0.0])
    e, n, u = vessel_to_enu((0.0, 1.0, 0.0), 0.0, 0.0, np.deg2rad(30.0))
    assert np.allclose([e, n, u], [np.cos(np.pi / 6), 0.0, -0.5])
    e, n, u = vessel_to_enu((1.0, 0.0, 0.0), 0.0, np.deg2rad(30.0), 0.0)
    assert np.allclose([e, n, u], [0.0, np.cos(np.pi / 6), 0.5])
    e, n, u = vessel_to_enu((0.0, 0.0, 1.0), np.deg2rad(37.0), 0.0, 0.0)
    assert np.allclose([e, n, u], [0.0, 0.0, -1.0])


def test_survey_toml_and_truth_json(short):
    """survey.toml parses with the documented keys and paths that exist; truth.json holds the knobs."""
    cfg = tomllib.loads(short.paths["survey"].read_text())
    assert cfg["survey"]["crs"] == "auto" and cfg["survey"]["date"] == "2026-03-13"
    assert cfg["sounder"] == {"log": "raw/sounder.log", "latency_s": 0.35, "sentence": "DPT"}
    assert cfg["vessel"]["port_antenna"] == [0.0, -1.2, -2.8] and cfg["vessel"]["transducer"] == [1.0, 0.3, 0.6]
    assert cfg["vessel"]["squat_coefficient"] == 0.006 and cfg["tide"]["beyond_gauges"] == "hold"
    named = {"port_pos": cfg["gnss"]["port_pos"], "stbd_pos": cfg["gnss"]["starboard_pos"], "nmea": cfg["gnss"]["nmea"],
             "sounder": cfg["sounder"]["log"], "centreline": cfg["centreline"]["file"],
             "tide_tables": cfg["tide"]["tables"], "pings": cfg["truth"]["dir"] + "/pings.csv"}
    for role, rel in named.items():  # the files the simulator wrote for those roles, relative to survey.toml
        assert short.outdir / rel == short.paths[role], role
        assert short.paths[role].is_file() or role == "tide_tables" and (short.paths[role] / "gauges.csv").is_file()
    truth = json.loads(short.paths["truth_json"].read_text())
    assert truth["seed"] == 2026 and truth["crs"] == "EPSG:32750" and truth["river_length_m"] == 55000.0
    assert truth["sounder"]["latency_s"] == 0.35 and truth["vessel"]["squat_coefficient"] == 0.006
    assert [g["chainage_m"] for g in truth["gauges"]] == [500.0, 17000.0, 34000.0, 52000.0]
    assert truth["base_outage"]["gap_s"] == SHORT.outage_minutes * 60 == 120.0
    assert sum(truth["counts"][k] for k in ("good", "dropout", "second_echo")) == truth["counts"]["pings"]
    assert not list(short.outdir.rglob(".*tmp-*"))  # atomic writes left no temporaries


def test_config_validation(tmp_path):
    """Bad knobs raise ConfigError naming the knob; meanders that self-intersect are refused."""
    with pytest.raises(ConfigError, match="stop_km"):
        SimConfig(stop_km=60.0)
    with pytest.raises(ConfigError, match="start_utc"):
        SimConfig(start_utc="yesterday")
    with pytest.raises(ConfigError, match="meanders"):
        River(SimConfig(meanders=((2000.0, 1.2, 0.0),)))
    with pytest.raises(ConfigError, match="nonsense"):
        SimConfig().replace(nonsense=1)
    with pytest.raises(ConfigError, match="outage_start_km"):
        simulate_day(tmp_path / "day", SHORT.replace(outage_start_km=3.5))
    assert not (tmp_path / "day").exists()  # refused before writing anything
