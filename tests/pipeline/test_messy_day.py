"""A messy survey day (spikes, float and single fixes, clock step, duplicated stamps, garbage bytes,
truncated last line) processes to completion; the filters are scored against the simulator's truth."""

from __future__ import annotations

import pytest

from riverdepth.pipeline import process
from riverdepth.sim import SimConfig, simulate_day

SHORT = dict(start_km=8.0, turn_km=1.0, end_km=8.0, stop_km=4.0, stop_minutes=5.0, idle_start_s=60.0,
             idle_end_s=60.0, outage_start_km=6.5, outage_minutes=2.0)


@pytest.fixture(scope="module")
def messy(tmp_path_factory):
    folder = tmp_path_factory.mktemp("messy")
    simulate_day(folder, SimConfig.messy(**SHORT))
    return folder, process(folder / "survey.toml", folder / "out")


def test_filters_catch_bad_soundings_and_spare_good_ones(messy):
    """≥ 95 % of injected bad soundings carry the flag meant for them; ≤ 2 % of good ones get any filter flag."""
    q = messy[1].summary["truth"]["qc"]
    assert q["bad_pings"] > 1000
    assert q["caught_share"] >= 0.95, q["by_status"]
    assert q["good_flagged_share"] <= 0.02
    for kind in ("spike", "float_fix", "duplicate_time"):
        assert q["by_status"][kind]["n"] > 0, kind


def test_every_line_and_ping_reconciles(messy):
    """Garbage bytes and a truncated line are counted as unparseable, with line numbers; counts add up."""
    s = messy[1].summary
    snd = s["inputs"]["sounder"]
    assert snd["lines_reconcile"] and s["pings"]["reconciles"]
    assert snd["unparseable"] > 0 and snd["unparseable_first"][0]["line"] > 0
    assert s["pings"]["total"] == snd["sentences"]["DPT"]


def test_clock_step_is_found_and_repaired(messy):
    """The logger clock's 2-s step back is found, taken out, and the accuracy holds."""
    events = messy[1].summary["inputs"]["sounder"]["clock_events"]
    steps = [e for e in events if e["kind"] == "clock stepped back"]
    assert len(steps) == 1 and steps[0]["step_s"] == pytest.approx(-2.0, abs=0.05)
    t = messy[1].summary["truth"]
    assert t["bed_elevation"]["rms_m"] <= 1.2 * t["injected_vertical_noise_m"]["combined_m"]
    assert t["depth_cd"]["rms_m"] <= 0.15
