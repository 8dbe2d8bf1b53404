"""Tests of riverdepth.dredge.volumes against hand formulas: a flat bed in a trapezoidal template, on a straight
reach and on an arc; coverage holes; the ±U range; non-pay."""

from __future__ import annotations

import numpy as np
import pytest

from riverdepth.dredge import (
    CATEGORIES,
    Template,
    aea_volumes,
    grid_volumes,
    non_pay_volumes,
    tin_volumes,
)
from tests.dredge.beds import analytic_grid, line_soundings, section_soundings
from tests.lines import line_of_heading

W, D, M, AM, AO, AXIS = 40.0, 5.0, 3.0, 0.5, 0.5, 10.0
BED = 4.0  # flat bed 1 m above the required depth
ROW = dict(axis_offset_m=AXIS, bottom_width_m=W, required_depth_m=D, side_slope=M, advance_maintenance_m=AM,
           allowable_overdepth_m=AO)


def trapezoid(t):
    """Cross-section area (m²) above a template bottom ``t`` m below a flat bed: bottom W, slopes M → W·t + M·t²."""
    return W * t + M * t * t


def exact_areas(bed=BED):
    """End area of each category for a flat bed at depth ``bed`` (all above CD-level footprint edges)."""
    t_req, t_am, t_ao = D - bed, D + AM - bed, D + AM + AO - bed
    return {"required": trapezoid(t_req), "advance_maintenance": trapezoid(t_am) - trapezoid(t_req),
            "allowable_overdepth": trapezoid(t_ao) - trapezoid(t_am)}


def flat(s, n):
    return np.full(np.shape(s), BED)


def totals(v, method):
    t = v[(v.level == "total") & (v.method == method)].set_index("category")
    return t


@pytest.fixture(scope="module")
def straight():
    """A straight line heading 60° (cells not aligned with the channel), a 1 km template row at 500–1500 m."""
    line = line_of_heading(lambda s: 0 * s + 60.0, 3000.0, 50.0, 500000.0, 9900000.0)
    return line, Template.from_rows([dict(from_chainage_m=500.0, to_chainage_m=1500.0, **ROW)])


def _bounds(line, s0, s1, n0, n1):
    s, n = np.meshgrid(np.linspace(s0, s1, 60), [n0, n1])
    x, y = line.point_at(s.ravel(), n.ravel(), extend=True)
    return x.min(), y.min(), x.max(), y.max()


def test_hand_formula():
    """Required: bottom 40 m + slopes 3:1 over 1 m → 43 m²; the bands are the differences of trapezoids."""
    a = exact_areas()
    assert a == {"required": 43.0, "advance_maintenance": pytest.approx(23.75), "allowable_overdepth": 25.25}


def test_flat_bed_straight_three_methods_within_a_tenth_of_a_percent(straight):
    line, tpl = straight
    exact = {k: 1000.0 * a for k, a in exact_areas().items()}  # 43 000, 23 750, 25 250 m³
    grid = analytic_grid(line, flat, _bounds(line, 400, 1600, -100, 120), 1.0, uncertainty=0.1)
    g = totals(grid_volumes(grid, line, tpl), "grid")
    snd = line_soundings(line, flat, (450, 1550), np.arange(-40.0, 61.0, 5.0), step=2.0, tvu=0.1)
    t = totals(tin_volumes(snd, line, tpl), "tin")
    xs = section_soundings(flat, np.arange(500.0, 1501.0, 50.0), (-40.0, 60.0), 1.0)
    a = totals(aea_volumes(xs, tpl), "aea")
    for k in CATEGORIES:
        # measured: grid and tin ≤ 2.0e-5 (1 m cells / lattice on the slopes' kinks), aea exact (linear profiles)
        assert g.volume_m3[k] == pytest.approx(exact[k], rel=5e-5), k
        assert t.volume_m3[k] == pytest.approx(exact[k], rel=5e-5), k
        assert a.volume_m3[k] == pytest.approx(exact[k], rel=1e-9), k
        assert a.prismoidal_correction_m3[k] == pytest.approx(0.0, abs=1e-6)
    # footprint 2·(20 + 6·3) = 76 m wide, 1 km long; fully surveyed
    for tab in (g, t, a):
        assert tab.area_m2["required"] == pytest.approx(76000.0, rel=2e-4)
        assert (tab.uncovered_share.abs() < 1e-9).all() and tab.coverage_ok.all()
    # ±U = 0.1 m everywhere: required = W·t + M·t² at t = 1 ∓ 0.1 (the bands shift with it)
    assert g.volume_high_m3["required"] == pytest.approx(1000 * trapezoid(1.1), rel=5e-5)  # measured 1.7e-5
    assert g.volume_low_m3["required"] == pytest.approx(1000 * trapezoid(0.9), rel=5e-5)
    assert t.volume_low_m3["required"] == pytest.approx(1000 * trapezoid(0.9), rel=5e-5)
    assert np.isnan(a.volume_low_m3["required"])  # no tvu_m on the sections: no range
    # reach pieces of 100 m: ten of them, each a tenth
    reach = grid_volumes(grid, line, tpl)
    req = reach[(reach.level == "reach") & (reach.category == "required")]
    assert len(req) == 10 and np.allclose(req.volume_m3, 4300.0, rtol=5e-4)


@pytest.fixture(scope="module")
def arc():
    """An arc of radius 1 km turning left (κ = +1e-3 /m), heading 90° at the mouth; axis 30 m to the left
    (the inner bank)."""
    radius = 1000.0
    line = line_of_heading(lambda s: 90.0 - np.degrees(s / radius), 1500.0, 2.0, 500000.0, 9900000.0)
    tpl = Template.from_rows([dict(from_chainage_m=300.0, to_chainage_m=1200.0, **{**ROW, "axis_offset_m": 30.0})])
    return line, tpl, 1.0 / radius


def test_arc_grid_exact_and_aea_over_counts_the_inner_bank(arc):
    """On the arc the plan area element is (1 − κ n) ds dn (p = c(s) + n N(s), dN/ds = −κ T), so for a cross-section
    uniform along s and symmetric about the axis a: V = L · A · (1 − κ a). With a = +30 m on the inner (left) bank,
    V is 3 % below L·A; AEA with chainage-based L counts L·A, i.e. over by 1/(1 − κa) − 1 = 3.09 %."""
    line, tpl, kappa = arc
    exact = {k: 900.0 * a * (1 - kappa * 30.0) for k, a in exact_areas().items()}
    grid = analytic_grid(line, flat, _bounds(line, 250, 1250, -30, 90), 1.0)
    g = totals(grid_volumes(grid, line, tpl), "grid")
    xs = section_soundings(flat, np.arange(300.0, 1201.0, 50.0), (-20.0, 80.0), 1.0)
    a = totals(aea_volumes(xs, tpl), "aea")
    for k in CATEGORIES:
        assert g.volume_m3[k] == pytest.approx(exact[k], rel=1e-4), k       # measured ≤ 3.8e-5
        over = a.volume_m3[k] / exact[k] - 1
        assert over == pytest.approx(1 / (1 - kappa * 30.0) - 1, rel=1e-6), k  # +3.09 %: inner bank over-counted
    # the plan area of the footprint is smaller by the same factor; AEA's area is L × width
    assert g.area_m2["required"] == pytest.approx(900 * 76 * 0.97, rel=3e-4)  # measured 1.5e-4
    assert a.area_m2["required"] == pytest.approx(900 * 76)


def test_sloping_bed_tin_linear_and_prismoidal_exact(straight):
    """Bed deepening along the reach, 4.0 m at 500 m to 4.5 m at 1500 m (linear in x, y: the TIN reproduces it):
    required t = 1 − 0.0005·(s − 500), V = ∫ W·t + M·t² ds = 40·750 + 3·583.33 = 31 750 m³. A(s) is quadratic
    in s, so the prismoidal formula is exact and AEA over-counts by Σ L³·M·0.0005²/6 = 20 · 50³·3·2.5e-7/6."""
    line, tpl = straight

    def ramp(s, n):
        return 4.0 + 0.0005 * (np.asarray(s) - 500.0) + 0 * np.asarray(n)
    exact = 40 * 750 + 3 * 1000 * (1 - 0.5 + 0.25 / 3)
    snd = line_soundings(line, ramp, (450, 1550), np.arange(-40.0, 61.0, 5.0), step=2.0)
    t = totals(tin_volumes(snd, line, tpl), "tin")
    assert t.volume_m3["required"] == pytest.approx(exact, rel=5e-5)
    grid = analytic_grid(line, ramp, _bounds(line, 400, 1600, -100, 120), 1.0)
    assert totals(grid_volumes(grid, line, tpl), "grid").volume_m3["required"] == pytest.approx(exact, rel=5e-5)
    a = totals(aea_volumes(section_soundings(ramp, np.arange(500.0, 1501.0, 50.0), (-40.0, 60.0), 0.5), tpl), "aea")
    assert a.volume_m3["required"] - exact == pytest.approx(20 * 50 ** 3 * 3 * 0.0005 ** 2 / 6, rel=1e-6)
    assert a.volume_m3["required"] + a.prismoidal_correction_m3["required"] == pytest.approx(exact, rel=1e-9)


def test_hole_in_the_grid_is_uncovered_by_its_share():
    """A 100 m × 20 m hole in a 1 km × 76 m footprint (cells aligned with the channel) → 2000/76000 uncovered;
    its piece 2000/7600; the volume is that of the covered part only."""
    line = line_of_heading(lambda s: 0 * s + 90.0, 2000.0, 100.0, 500000.0, 9900000.0)
    tpl = Template.from_rows([dict(from_chainage_m=500.0, to_chainage_m=1500.0, **ROW)])

    def hole(s, n):
        return (s >= 800) & (s < 900) & (n >= 0) & (n < 20)
    grid = analytic_grid(line, flat, (500300.0, 9899850.0, 501700.0, 9900150.0), 1.0, hole=hole, coverage=2.0)
    v = grid_volumes(grid, line, tpl)
    tot = totals(v, "grid")
    assert tot.uncovered_share["required"] == pytest.approx(2000 / 76000, abs=1e-12)
    assert tot.interpolated_share["required"] == pytest.approx(1 - 2000 / 76000, abs=1e-12)
    assert tot.coverage_ok["required"]  # 97.4 % ≥ 95 %
    piece = v[(v.level == "reach") & (v.from_chainage_m == 800.0) & (v.category == "required")].iloc[0]
    assert piece.uncovered_share == pytest.approx(2000 / 7600, abs=1e-12) and not piece.coverage_ok
    # the hole lies on the flat bottom (n = 0…20 of the 40 m bottom about the axis at +10): 20 m × 100 m × 1 m missing
    assert tot.volume_m3["required"] == pytest.approx(43000.0 - 2000.0, rel=1e-9)


def test_template_row_beyond_the_grid_is_not_ok():
    line = line_of_heading(lambda s: 0 * s + 90.0, 2000.0, 100.0, 500000.0, 9900000.0)
    tpl = Template.from_rows([dict(from_chainage_m=500.0, to_chainage_m=1000.0, **ROW),
                              dict(from_chainage_m=1700.0, to_chainage_m=1900.0, **ROW)])
    grid = analytic_grid(line, flat, (500300.0, 9899850.0, 501600.0, 9900150.0), 1.0)
    v = grid_volumes(grid, line, tpl)
    rows = v[(v.level == "row") & (v.category == "required")].set_index("row")
    assert rows.coverage_ok[0] and rows.uncovered_share[0] == pytest.approx(0.0, abs=1e-12)
    assert not rows.coverage_ok[1] and rows.uncovered_share[1] == pytest.approx(1.0)
    assert rows.volume_m3[1] == 0.0 and rows.area_m2[1] == pytest.approx(200 * 76)
    assert not totals(v, "grid").coverage_ok["required"]  # 15 200 of 53 200 m² uncovered


def test_tin_outside_hull_and_aea_gaps_are_uncovered(straight):
    line, tpl = straight
    # TIN lines only from 500 to 1000 m: the upper half of the row is outside the hull
    snd = line_soundings(line, flat, (450, 1000), np.arange(-40.0, 61.0, 5.0), step=2.0)
    t = totals(tin_volumes(snd, line, tpl), "tin")
    assert t.uncovered_share["required"] == pytest.approx(0.5, abs=2e-3)
    assert t.volume_m3["required"] == pytest.approx(21500.0, rel=2e-3) and np.isnan(t.volume_low_m3["required"])
    # sections every 50 m but one 200 m gap (> 2 × the median spacing): that stretch is uncovered
    ch = np.r_[np.arange(500.0, 801.0, 50.0), np.arange(1000.0, 1501.0, 50.0)]
    a = totals(aea_volumes(section_soundings(flat, ch, (-40.0, 60.0), 1.0), tpl), "aea")
    assert a.uncovered_share["required"] == pytest.approx(0.2, abs=1e-12)
    assert a.volume_m3["required"] == pytest.approx(0.8 * 43000.0, rel=1e-9) and not a.coverage_ok["required"]


def test_prismoidal_correction_of_a_changing_section(straight):
    """Bed depth linear along s from 4 m to 3 m between two sections 100 m apart: A(s) = W·t + M·t², t = 1 … 2
    is quadratic in s, so the prismoidal formula is exact and AEA over-estimates by L·M·Δt²/6."""
    _, tpl = straight

    def ramp(s, n):
        return 4.0 - (np.asarray(s) - 500.0) / 100.0 + 0 * np.asarray(n)
    xs = section_soundings(ramp, [500.0, 600.0], (-40.0, 60.0), 0.5)
    v = aea_volumes(xs, tpl)
    req = v[(v.level == "reach") & (v.category == "required") & (v.from_chainage_m == 500.0)].iloc[0]
    exact = 100.0 * (W * 1.5 + M * (8 - 1) / 3)   # ∫ W t + M t² dt over t = 1…2, times L = 100 m
    assert req.volume_m3 == pytest.approx(100.0 * (trapezoid(1) + trapezoid(2)) / 2, rel=1e-9)
    assert req.volume_m3 + req.prismoidal_correction_m3 == pytest.approx(exact, rel=1e-9)
    assert req.prismoidal_correction_m3 == pytest.approx(-100.0 * M * 1.0 / 6, rel=1e-9)


def test_non_pay_is_the_cut_below_the_overdepth(straight):
    """Before: the flat bed at 4 m; after: 6.5 m over the whole footprint. Non-pay t = max(0, 6.5 − max(4, d_ao)):
    0.5 m under the bottom width (d_ao = 6 m); on each slope (u = |n − a| − b) 0.5 + u/M up to u = M·(6 − 4) = 6 m,
    then 2.5 m to the footprint edge u = 18 m: per metre W·0.5 + 2·(0.5·6 + 6²/(2M) + 12·2.5) = 98 m²."""
    line, tpl = straight
    b = _bounds(line, 400, 1600, -100, 120)
    before = analytic_grid(line, flat, b, 1.0)
    after = analytic_grid(line, lambda s, n: np.full(np.shape(s), 6.5), b, 1.0)
    v = totals(non_pay_volumes(before, after, line, tpl), "grid")
    per_m = W * 0.5 + 2 * (0.5 * 6 + 36 / (2 * M) + 12 * 2.5)
    assert per_m == 98.0
    assert v.volume_m3["non_pay"] == pytest.approx(1000 * per_m, rel=1e-4)  # measured 1e-5
    assert v.coverage_ok["non_pay"] and v.surveyed_share["non_pay"] == pytest.approx(1.0)
