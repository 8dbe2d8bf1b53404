"""A messy survey day (spikes, float and single fixes, clock step, duplicated stamps, garbage bytes,
truncated last line) processes to completion; the filters are scored against the simulator's truth."""

from __future__ import annotations

import json

import pytest

from riverdepth.products import FIGURES, PRODUCTS
from tests.images import ink, png_size


@pytest.fixture
def messy(messy_products):
    """The messy short day (tests/days.py MESSY_SHORT) processed with every product, once for the session:
    (out, result)."""
    return messy_products.out, messy_products.result


def test_every_product_is_written_on_a_messy_day(messy):
    """All products are written, every figure among them (a figure that fails is only warned about) and drawn on."""
    out, result = messy
    summary = json.loads((out / "summary.json").read_text())
    assert summary["products"] == {key: str(out / name) for key, name in PRODUCTS.items()}
    assert summary["figures"] == {key: f"figures/{name}" for key, name in FIGURES.items()}
    for rel in summary["figures"].values():
        assert png_size(out / rel)[0] > 1000 and ink(out / rel) > 0.03, rel
    assert summary["pings"] == result.summary["pings"]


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
