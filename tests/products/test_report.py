"""Tests of riverdepth.products.report: one self-contained HTML file from an output folder's summary and figures."""

from __future__ import annotations

import base64
import json
import re
from html.parser import HTMLParser

import pandas as pd
import pytest

from riverdepth.products.report import render_report, write_report
from riverdepth.flags import Flag, rejecting_flags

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


class Report(HTMLParser):
    """What a report shows: per section id its text, tables (rows of cell text, header first) and images (alt →
    src); the tiles at the top as {label: value}."""

    def __init__(self, text):
        super().__init__()
        self.sections, self.tiles = {}, {}
        self._sec = self._cell = self._tile = None
        self._tag = []
        self.feed(text)

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "section":
            self._sec = self.sections.setdefault(a.get("id", "top"), {"text": "", "tables": [], "imgs": {}})
        elif tag == "table":
            self._sec["tables"].append([])
        elif tag == "tr":
            self._sec["tables"][-1].append([])
        elif tag in ("td", "th"):
            self._cell = ""
        elif tag == "img":
            self._sec["imgs"][a["alt"]] = a["src"]
        elif tag == "div" and a.get("class") == "tile":
            self._tile = []
        if tag not in ("img", "meta", "br"):
            self._tag.append(tag)

    def handle_endtag(self, tag):
        if tag in ("td", "th"):
            self._sec["tables"][-1][-1].append(self._cell.strip())
            self._cell = None
        elif tag == "div" and self._tile is not None and self._tag[-1] == "div":
            value, label = self._tile
            self.tiles[label] = value
            self._tile = None
        if self._tag:
            self._tag.pop()

    def handle_data(self, data):
        if self._sec is not None:
            self._sec["text"] += data
        if self._cell is not None:
            self._cell += data
        if self._tile is not None and self._tag and self._tag[-1] in ("b", "span"):
            self._tile.append(data)

    def rows(self, section, table=0):
        """The rows of a table as {header: cell}."""
        head, *body = self.sections[section]["tables"][table]
        return [dict(zip(head, r)) for r in body]


#: half a unit of the last printed digit (and a hair for binary rounding), by number of decimals
HALF = {d: 0.5 * 10.0 ** -d + 1e-9 for d in range(6)}


def num(text: str) -> float:
    """A number as the report prints it: thousands separators, a % (→ fraction) or a unit after it."""
    text = text.replace(",", "").strip()
    m = re.match(r"^([-+−]?[\d.]+)\s*(%?)", text)
    assert m, text
    value = float(m[1].replace("−", "-"))
    return value / 100 if m[2] else value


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
    assert out.read_text() == render_report(tmp_path, {**SUMMARY, "survey": "again"})
    assert [p.name for p in tmp_path.iterdir()] == ["report.html"]


#: what the report says in place of each section when the summary lacks it
SPARSE = {
    "pings": lambda r: (r.tiles["pings logged"] == "0" and r.tiles["usable (0)"] == "–"
                        and "0 pings: 0 positioned" in r.sections["counts"]["text"] and not r.rows("counts")),
    "passes": lambda r: r.tiles["passes"] == "0" and r.rows("passes") == [],
    "iho_s44": lambda r: (r.tiles["soundings meeting IHO order 1a"] == "–"
                          and [row["share meeting it"] for row in r.rows("iho")] == ["–"] * 4),
    "figures": lambda r: all(not s["imgs"] for s in r.sections.values()),
    "cd_height_pass_agreement": lambda r: (r.tiles["worst 5-km CD-height pass difference"] == "–"
                                           and "one pass only: no comparison." in r.sections["agreement"]["text"]),
}


@pytest.mark.parametrize("missing", sorted(SPARSE))
def test_report_survives_a_sparse_summary(tmp_path, missing):
    """A summary without one of its sections (an older or partial run) still renders a whole, well-formed report:
    every section's anchor, the missing part said as such, and the numbers of the parts present."""
    tiny_png(tmp_path / "figures" / "track_chart.png")
    s = {k: v for k, v in SUMMARY.items() if k != missing}
    html = render_report(tmp_path, s)
    p = parse(html)
    assert p.errors == 0 and not p.stack and html.rstrip().endswith("</html>")
    r = Report(html)
    assert {"processed", "counts", "passes", "tide", "approach", "agreement", "iho", "bed", "figures",
            "provenance"} <= set(r.sections)
    assert SPARSE[missing](r)
    for present in set(SPARSE) - {missing}:
        assert not SPARSE[present](r), present  # … and the sections that are there are not said missing
    if missing != "pings":
        assert r.tiles["pings logged"] == "1,000" and r.tiles["usable (950)"] == "95.0%"
        assert [(row["flag"], row["pings"]) for row in r.rows("counts")] == [("NO_DEPTH", "40"), ("NO_POSITION", "10"),
                                                                             ("STOPPED", "20")]
    if missing != "passes":
        assert [(row["pass"], row["pings"], row["duration"]) for row in r.rows("passes")] == [
            ("1 downstream", "600", "5 h 07 min")]
    if missing != "iho_s44":
        assert [row["share meeting it"] for row in r.rows("iho")] == ["10.0%", "90.0%", "100.0%", "100.0%"]
    if missing != "figures":
        assert set(r.sections["figures"]["imgs"]) == {"track_chart"}


def test_report_of_a_processed_day_states_its_summary(short_products):
    """The report of conftest.py's processed short day shows summary.json's numbers, to the digits it prints:
    the tiles, the counts and flags, the passes, the gauges, the nearest approaches (= nearest_approach.csv), the
    pass agreement, the IHO shares, the bed surface, the errors against truth and the input hashes; and it embeds
    exactly the PNGs of the output folder."""
    out = short_products.out
    s = json.loads((out / "summary.json").read_text())
    r = Report((out / "report.html").read_text())
    pings, total = s["pings"], s["pings"]["total"]

    # the tiles
    worst = max(abs(row["mean_m"]) for row in s["cd_height_pass_agreement"]["per_5km"])
    assert num(r.tiles["pings logged"]) == total
    assert num(r.tiles[f"usable ({pings['usable']:,})"]) == pytest.approx(pings["usable"] / total, abs=HALF[3])
    assert num(r.tiles["passes"]) == len(s["passes"]) == 2
    assert num(r.tiles["worst 5-km CD-height pass difference"]) == pytest.approx(worst, abs=HALF[3])
    assert num(r.tiles["soundings meeting IHO order 1a"]) == pytest.approx(s["iho_s44"]["accepted_soundings"]["1a"],
                                                                           abs=HALF[3])
    assert num(r.tiles["surveyed corridor gridded"]) == pytest.approx(s["grid"]["area_km2"]["surveyed"], abs=HALF[2])

    # counts and flags
    text = r.sections["counts"]["text"]
    said = re.search(r"([\d,]+) pings: ([\d,]+) positioned .* ([\d,]+) not positioned .*; ([\d,]+) usable .*; "
                     r"([\d,]+) carry a flag", text)
    assert said and [num(v) for v in said.groups()] == [total, pings["soundings_layer"], pings["rejected_layer"],
                                                        pings["usable"], pings["flagged"]]
    raised = {k: v for k, v in pings["per_flag"].items() if v}
    rows = r.rows("counts")
    assert [row["flag"] for row in rows] == list(raised) and len(rows) >= 5
    for row in rows:
        k = row["flag"]
        assert num(row["pings"]) == raised[k] and num(row["value"]) == s["flag_meanings"][k], k
        assert num(row["share"]) == pytest.approx(raised[k] / total, abs=HALF[4]), k
        assert row["effect"] == ("excluded" if Flag[k] & rejecting_flags(ppk=True) else "kept (qualifies)"), k
    quiet = [k for k, v in pings["per_flag"].items() if not v]
    assert f"Not raised on this day: {', '.join(quiet)}." in text

    # passes
    rows = r.rows("passes")
    assert [row["pass"] for row in rows] == list(s["passes"])
    for row, p in zip(rows, s["passes"].values()):
        assert num(row["pings"]) == p["pings"]
        assert [num(v) for v in row["chainage (km)"].split("–")] == pytest.approx(p["chainage_km"], abs=HALF[2])
        assert (row["start"], row["end"]) == tuple(p[k][:19].replace("T", " ") + " UTC" for k in ("start", "end"))

    # tide gauges and nearest approach
    assert [(row["gauge"], num(row["chainage (km)"]), num(row["high/low waters"])) for row in r.rows("tide")] == [
        (g["name"], pytest.approx(g["chainage_m"] / 1000, abs=HALF[3]), g["events"]) for g in s["gauges"]]
    approach = pd.read_csv(out / "nearest_approach.csv")
    rows = r.rows("approach")
    assert len(rows) == len(approach) == 10  # 4 gauges and the landmark, 2 passes
    for row, a in zip(rows, approach.itertuples()):
        assert (row["target"], row["kind"], row["pass"], row["side"]) == (a.target, a.kind, a.pass_name, a.side)
        assert num(row["distance (m)"]) == pytest.approx(a.distance_m, abs=HALF[0])
        assert num(row["boat chainage (km)"]) == pytest.approx(a.boat_chainage_m / 1000, abs=HALF[3])
        assert row["passed"] == ("only at the end of the pass" if a.at_pass_end else "abeam")

    # pass-to-pass agreement and IHO
    rows = r.rows("agreement")
    assert len(rows) == len(s["cd_height_pass_agreement"]["per_5km"]) == 2
    for row, a in zip(rows, s["cd_height_pass_agreement"]["per_5km"]):
        assert row["reach (km)"] == f"{a['from_km']:g}–{a['to_km']:g}" and num(row["bins"]) == a["bins"]
        for col, key in (("mean (m)", "mean_m"), ("std (m)", "std_m"), ("max |d| (m)", "max_abs_m")):
            assert num(row[col]) == pytest.approx(a[key], abs=HALF[3]), col
    shares = s["iho_s44"]["accepted_soundings"]
    assert [num(row["share meeting it"]) for row in r.rows("iho")] == [
        pytest.approx(shares[k], abs=HALF[3]) for k in ("exclusive", "special", "1a", "2")]
    assert f"Share of the {shares['n']:,} accepted soundings" in r.sections["iho"]["text"]

    # bed surface
    g = s["grid"]
    text = r.sections["bed"]["text"]
    assert (f"{g['cells']['surveyed']:,} cells, {g['area_km2']['surveyed']:.3f} km²; interpolated between passes: "
            f"{g['cells']['interpolated']:,} cells") in text
    assert f"{g['soundings_used']:,} soundings in {g['decimated_points']:,} bins" in text
    assert "Cross-sections at 3.00, 5.00 km." in text

    # errors against the truth
    rows = r.rows("truth")
    assert len(rows) == 7
    for row in rows:
        v = s["truth"][row["quantity"]]
        assert num(row["n"]) == v["n"], row
        for col, key in (("mean (m)", "mean_m"), ("RMS (m)", "rms_m"), ("max |e| (m)", "max_abs_m")):
            assert num(row[col]) == pytest.approx(v[key], abs=HALF[3]), (row, col)

    # provenance and figures
    hashes = s["provenance"]["input_sha256"]
    shown = {row["input"]: row["SHA-256"] for row in r.rows("provenance")}
    assert shown == {k: v[:16] + "…" for k, v in hashes.items()} and len(shown) >= 11
    embedded = {alt: src for sec in r.sections.values() for alt, src in sec["imgs"].items()}
    assert set(embedded) == set(s["figures"]) | {"profile"}
    for alt, src in embedded.items():
        path = out / (s["figures"].get(alt) or "profile.png")
        assert base64.b64decode(src.split(",", 1)[1]) == path.read_bytes(), alt


def test_report_labels_the_flags_as_the_pipeline_applied_them(messy_products):
    """On a PPK day with single-point fixes (the messy day's base outage) the report says GNSS_SINGLE
    excluded, as the pipeline's acceptance did, and every excluded flag's soundings are not accepted."""
    r = Report((messy_products.out / "report.html").read_text(encoding="utf-8"))
    effect = {row["flag"]: row["effect"] for row in r.rows("counts")}
    s = messy_products.result.soundings
    flags, accepted = s.qc_flags.to_numpy(), s.accepted.to_numpy(bool)
    assert effect["GNSS_SINGLE"] == "excluded" and effect["GNSS_FLOAT"] == "kept (qualifies)"
    for name, said in effect.items():
        raised = (flags & Flag[name]) != 0
        assert raised.any(), name
        assert (said == "excluded") == (not accepted[raised].any()), name
