"""Every way a user gets a file or survey.toml wrong: one clear line naming the file/key, exit code 2, no traceback.

Each case starts from a valid short simulated survey, breaks one thing, runs ``riverdepth process`` and checks
the message. The messages themselves are the documentation of what a user sees.
"""

from __future__ import annotations

import os
import shutil

import pytest

from riverdepth.cli import main
from riverdepth.sim import SimConfig, simulate_day

SHORT = SimConfig(start_km=5.0, turn_km=1.0, end_km=5.0, stop_km=3.0, stop_minutes=2.0, idle_start_s=30.0,
                  idle_end_s=30.0, outage_start_km=4.5, outage_minutes=1.0)


@pytest.fixture(scope="module")
def base(tmp_path_factory):
    folder = tmp_path_factory.mktemp("good")
    simulate_day(folder, SHORT)
    return folder


@pytest.fixture
def survey(base, tmp_path):
    """A fresh copy of the valid survey to break."""
    folder = tmp_path / "s"
    shutil.copytree(base, folder)
    return folder


def _edit(folder, old, new):
    toml = folder / "survey.toml"
    text = toml.read_text()
    assert old in text, old
    toml.write_text(text.replace(old, new, 1))


def _garbage(path, n=4096):
    path.write_bytes(os.urandom(n).replace(b"$", b"#").replace(b"!", b"#"))


# (id, how to break the survey, fragments the one-line message must contain)
CASES = [
    ("missing-toml", lambda f: (f / "survey.toml").unlink(), ["survey.toml", "no such survey file"]),
    ("binary-toml", lambda f: _garbage(f / "survey.toml"), ["survey.toml"]),
    ("toml-syntax", lambda f: _edit(f, "[survey]", "[survey"), ["not valid TOML"]),
    ("unknown-section", lambda f: _edit(f, "[survey]", "[surveyy]\n[survey]"), ["unknown section [surveyy]"]),
    ("unknown-key", lambda f: _edit(f, "latency_s = 0.35", "latancy_s = 0.35"), ["unknown key sounder.latancy_s", "known in [sounder]"]),
    ("wrong-type", lambda f: _edit(f, "max_gap_s = 3.0", 'max_gap_s = "3 s"'), ["gnss.max_gap_s", "expected a number"]),
    ("latency-in-ms", lambda f: _edit(f, "latency_s = 0.35", "latency_s = 350"), ["sounder.latency_s", "in ms", "seconds"]),
    ("offsets-in-cm", lambda f: _edit(f, "transducer = [1.0, 0.3, 0.6]", "transducer = [150.0, 30.0, 60.0]"), ["vessel.transducer", "metres"]),
    ("offset-not-3d", lambda f: _edit(f, "transducer = [1.0, 0.3, 0.6]", "transducer = [1.0, 0.3]"), ["vessel.transducer", "[x, y, z]"]),
    ("crs-does-not-exist", lambda f: _edit(f, 'crs = "auto"', 'crs = "EPSG:999999"'), ["survey.crs", "EPSG:999999", "not a CRS"]),
    ("crs-geographic", lambda f: _edit(f, 'crs = "auto"', 'crs = "EPSG:4326"'), ["survey.crs", "projected CRS in metres"]),
    ("bad-date", lambda f: _edit(f, 'date = "2026-03-13"', 'date = "13/03/2026"'), ["survey.date", "YYYY-MM-DD"]),
    ("bad-choice", lambda f: _edit(f, 'beyond_gauges = "hold"', 'beyond_gauges = "extrapolate"'), ["tide.beyond_gauges", "hold, refuse"]),
    ("missing-required-key", lambda f: _edit(f, 'log = "raw/sounder.log"', ""), ["missing key sounder.log"]),
    ("missing-input-file", lambda f: (f / "raw" / "sounder.log").unlink(), ["sounder.log", "does not exist"]),
    ("no-gnss", lambda f: _edit(f, 'port_pos = "raw/gnss_port.pos"\nstarboard_pos = "raw/gnss_stbd.pos"\nnmea = "raw/nav.nmea"', ""), ["[gnss] needs port_pos"]),
    ("gnss-mode-without-model", lambda f: _edit(f, 'beyond_gauges = "hold"', 'beyond_gauges = "hold"\nmode = "gnss"'), ["tide.separation_model"]),
    ("negative-gap", lambda f: _edit(f, "max_gap_s = 3.0", "max_gap_s = -1.0"), ["gnss.max_gap_s", "> 0"]),
    ("depth-gate-inverted", lambda f: _edit(f, "max_depth_m = 60.0", "max_depth_m = 0.2"), ["qc.min_depth_m/max_depth_m"]),
    ("empty-sounder-log", lambda f: (f / "raw" / "sounder.log").write_text(""), ["sounder.log"]),
    ("binary-sounder-log", lambda f: _garbage(f / "raw" / "sounder.log"), ["sounder.log", "NMEA"]),
    ("sounder-log-without-depths", lambda f: shutil.copy(f / "raw" / "nav.nmea", f / "raw" / "sounder.log"), ["no DPT, DBT or DBS"]),
    ("sentence-not-in-log", lambda f: _edit(f, 'sentence = "DPT"', 'sentence = "DBS"'), ["sounder.sentence", "DBS", "DPT"]),
    ("garbage-pos", lambda f: _garbage(f / "raw" / "gnss_port.pos"), ["gnss_port.pos"]),
    ("empty-pos", lambda f: (f / "raw" / "gnss_port.pos").write_text(""), ["gnss_port.pos"]),
    ("xyz-pos", lambda f: (f / "raw" / "gnss_port.pos").write_text(
        "% (x/y/z-ecef=WGS84,Q=1:fix,2:float,3:sbas,4:dgps,5:single,6:ppp,ns=# of satellites)\n"
        "%  GPST                      x-ecef(m)      y-ecef(m)      z-ecef(m)   Q  ns\n"
        "2026/03/13 22:30:00.000  -2867000.0000  5547000.0000  -102000.0000   1  10\n"), ["gnss_port.pos", "llh"]),
    ("centreline-wrong-columns", lambda f: (f / "centreline.csv").write_text("a,b\n1,2\n3,4\n"), ["centreline.csv", "latitude_deg"]),
    ("centreline-elsewhere", lambda f: (f / "centreline.csv").write_text(
        "latitude_deg,longitude_deg\n-0.50,116.50\n-0.40,116.50\n"), ["does not reach the survey"]),
    ("tide-tables-missing-index", lambda f: (f / "tide_tables" / "gauges.csv").unlink(), ["tide_tables", "gauges.csv"]),
    ("tide-table-bad-kind", lambda f: (f / "tide_tables" / "Kuala.csv").write_text(
        "time_utc,kind,height_m\n2026-03-13T20:00Z,HIGH,2.5\n2026-03-14T02:00Z,LW,0.4\n"), ["Kuala.csv", "HW or LW"]),
    ("tide-tables-other-day", lambda f: [(p.write_text(p.read_text().replace("2026-03-1", "2025-03-1")))
                                         for p in (f / "tide_tables").glob("*.csv") if p.name != "gauges.csv"],
     ["tide tables cover", "2025-03", "survey runs"]),
]


@pytest.mark.parametrize("name, breaker, fragments", CASES, ids=[c[0] for c in CASES])
def test_bad_input_gives_one_clear_line(survey, capsys, name, breaker, fragments):
    """The broken survey exits 2 with one line on stderr that names what is wrong; never a traceback."""
    breaker(survey)
    code = main(["process", str(survey / "survey.toml"), "-o", str(survey / "out"), "-q"])
    err = capsys.readouterr().err
    assert code == 2, err
    assert "Traceback" not in err and err.count("\n") == 1, err
    assert err.startswith("riverdepth: error: ")
    for fragment in fragments:
        assert fragment in err, (fragment, err)


def test_at_least_25_cases():
    """The suite covers at least 25 distinct mistakes."""
    assert len({c[0] for c in CASES}) >= 25


def test_existing_outputs_are_kept(survey, capsys):
    """Refusing to overwrite leaves yesterday's products byte-identical."""
    assert main(["process", str(survey / "survey.toml"), "-o", str(survey / "out"), "-q"]) == 0
    before = (survey / "out" / "summary.json").read_bytes()
    assert main(["process", str(survey / "survey.toml"), "-o", str(survey / "out"), "-q"]) == 2
    assert "--overwrite" in capsys.readouterr().err
    assert (survey / "out" / "summary.json").read_bytes() == before
