"""Tests of riverdepth.products.report: one self-contained HTML file from an output folder's summary and figures."""

from __future__ import annotations

from html.parser import HTMLParser

import pytest

from riverdepth.products.report import render_report, write_report

SUMMARY = {
    "survey": "Test <river> & co", "crs": "EPSG:32750", "riverdepth_version": "0.1.0",
    "time_span": {"start": "2026-03-13T22:30:00.000", "end": "2026-03-14T07:50:11.000"},
    "pings": {"total": 1000, "usable": 950, "soundings_layer": 990, "rejected_layer": 10, "flagged": 60,
              "reconciles": True, "per_flag": {"NO_DEPTH": 40, "NO_POSITION": 10, "STOPPED": 20, "DEPTH_GATE": 0}},
    "flag_meanings": {"NO_DEPTH": 1, "NO_POSITION": 8, "STOPPED": 16, "DEPTH_GATE": 2},
    "passes": {"1 downstream": {"start": "2026-03-13T22:30:00", "end": "2026-03-14T03:36:36", "pings": 600,
                                "chainage_km": [0.9, 54.0]}},
    "cd_height_pass_agreement": {"passes": ["1 downstream", "2 upstream"],
                                 "per_5km": [{"from_km": 0.0, "to_km": 5.0, "mean_m": -0.02, "std_m": 0.01,
                                              "max_abs_m": 0.04, "bins": 9}]},
    "iho_s44": {"tvu": {"source": "riverdepth.soundings.tvu.estimate_tvu", "sounder": "0.03 m", "k": 1.96},
                "accepted_soundings": {"n": 950, "exclusive": 0.1, "special": 0.9, "1a": 1.0, "2": 1.0}},
    "figures": {"track_chart": "figures/track_chart.png"},
}


class Collect(HTMLParser):
    def __init__(self):
        super().__init__()
        self.ids, self.srcs, self.stack, self.errors = [], [], [], 0

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if "id" in a:
            self.ids.append(a["id"])
        if tag == "img":
            self.srcs.append(a.get("src", ""))
        if tag not in ("img", "meta", "br", "input"):
            self.stack.append(tag)

    def handle_endtag(self, tag):
        if not self.stack or self.stack.pop() != tag:
            self.errors += 1


def parse(text):
    p = Collect()
    p.feed(text)
    return p


def tiny_png(path):
    from riverdepth.products.plots import _pyplot

    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(2, 1))
    ax.plot([0, 1], [0, 1])
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path)
    plt.close(fig)


def test_report_is_self_contained_and_well_formed(tmp_path):
    """Figures are embedded as data URIs (nothing is fetched), tags balance, every section has its anchor."""
    tiny_png(tmp_path / "figures" / "track_chart.png")
    html = render_report(tmp_path, SUMMARY)
    p = parse(html)
    assert p.errors == 0 and not p.stack
    assert p.srcs and all(s.startswith("data:image/png;base64,") for s in p.srcs)
    assert "http://" not in html and "https://" not in html and "file:" not in html
    for section in ("processed", "counts", "passes", "tide", "approach", "agreement", "iho", "bed", "figures",
                    "provenance"):
        assert section in p.ids, section


def test_report_escapes_text_and_states_the_numbers(tmp_path):
    """The survey name is escaped; IHO shares, the flag counts and the worst CD-height difference appear;
    flags never raised are listed apart; a missing bed surface is said, not hidden."""
    html = render_report(tmp_path, SUMMARY)
    assert "Test &lt;river&gt; &amp; co" in html and "<river>" not in html
    assert "90.0%" in html and "100.0%" in html and "4.00%" in html  # IHO shares; NO_DEPTH 40 of 1000
    assert "0.020 m" in html  # worst 5-km mean |−0.02|
    assert "Not raised on this day: DEPTH_GATE" in html
    assert "No bed surface" in html
    assert "only at the end of the pass" not in html


def test_write_report_atomic(tmp_path):
    """write_report leaves only report.html (no temporary file) and can be redone."""
    out = tmp_path / "report.html"
    write_report(tmp_path, SUMMARY, out)
    write_report(tmp_path, {**SUMMARY, "survey": "again"}, out)
    assert "again" in out.read_text() and not list(tmp_path.glob(".*tmp-*"))


@pytest.mark.parametrize("missing", ["pings", "passes", "iho_s44", "figures", "cd_height_pass_agreement"])
def test_report_survives_a_sparse_summary(tmp_path, missing):
    """A summary without one of its sections (an older or partial run) still renders."""
    s = {k: v for k, v in SUMMARY.items() if k != missing}
    assert "</html>" in render_report(tmp_path, s)
