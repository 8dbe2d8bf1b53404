"""The TIN method's fast paths against the implementation they replaced (kept here as the reference): scipy's
own barycentric transforms, one whole-day Delaunay and a per-piece point location; and the template's
cached columns and footprint-only depths against the plain formula."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
from scipy.spatial import Delaunay, cKDTree

from riverdepth.dredge import Template, tin_volumes
from riverdepth.dredge.pieces import piece_lattice, reach_pieces
from riverdepth.dredge.volumes import (
    _accepted,
    _barycentric_transforms,
    _lattice_records,
    _record,
    _tin_at,
    tidy_volumes,
)
from tests.dredge.beds import line_soundings
from tests.lines import line_of_heading

ROW = dict(axis_offset_m=5.0, bottom_width_m=30.0, required_depth_m=5.0, side_slope=3.0, advance_maintenance_m=0.5,
           allowable_overdepth_m=0.5)


def wavy(s, n):
    return 4.0 + 0.8 * np.sin(s / 37.0) + 0.5 * np.cos(n / 11.0) + 0.002 * n


def reference_tin_volumes(soundings, centreline, template, reach_m=100.0, lattice_m=1.0, near_m=5.0,
                          max_edge_m=np.inf, coverage_min=0.95):
    """tin_volumes as it was: one Delaunay of every accepted sounding, scipy's transform, per piece."""
    acc = _accepted(soundings)
    px, py = acc["x"].to_numpy(float), acc["y"].to_numpy(float)
    ox, oy = float(np.mean(px)), float(np.mean(py))
    pts = np.column_stack([px - ox, py - oy])
    tri = Delaunay(pts)
    z = acc["depth_cd_m"].to_numpy(float)
    tvu = acc["tvu_m"].to_numpy(float) if "tvu_m" in acc else None
    verts = pts[tri.simplices]
    usable = np.max(np.linalg.norm(verts - np.roll(verts, 1, axis=1), axis=2), axis=1) <= max_edge_m
    tree = cKDTree(pts)
    recs = []
    for _, p in reach_pieces(template, reach_m).iterrows():
        lat = piece_lattice(centreline, template, p, lattice_m)
        q = np.column_stack([lat.x - ox, lat.y - oy])
        simplex = tri.find_simplex(q)
        simplex[simplex >= 0] = np.where(usable[simplex[simplex >= 0]], simplex[simplex >= 0], -1)
        covered = simplex >= 0
        t = tri.transform[simplex[covered]]
        b2 = np.einsum("kij,kj->ki", t[:, :2], q[covered] - t[:, 2])
        bary = np.column_stack([b2, 1.0 - b2.sum(axis=1)])
        idx = tri.simplices[simplex[covered]]
        bed = np.full(lat.size, np.nan)
        bed[covered] = np.einsum("ki,ki->k", bary, z[idx])
        unc = None
        if tvu is not None:
            unc = np.full(lat.size, np.nan)
            unc[covered] = np.einsum("ki,ki->k", bary, tvu[idx])
        d, _ = tree.query(q, distance_upper_bound=near_m * (1 + 1e-9))
        surveyed = covered & (d <= near_m)
        for k, vol, lo, hi, sa, ia, area in _lattice_records(lat, "tin", bed, unc, surveyed, covered):
            recs.append(_record(p, "tin", k, vol, lo, hi, sa, ia, area))
    return tidy_volumes(recs, coverage_min)


def test_barycentric_transforms_equal_scipys():
    rng = np.random.default_rng(5)
    pts = np.r_[rng.uniform(-300, 300, (3000, 2)), [[0.0, 0.0], [1e-9, 1e-9], [2e-9, 2.0000001e-9]]]
    tri = Delaunay(pts)
    mine, ref = _barycentric_transforms(tri), tri.transform
    assert (np.isnan(mine) == np.isnan(ref)).all()
    ok = ~np.isnan(ref).any(axis=(1, 2))
    scale = np.abs(ref[ok]).max(axis=(1, 2), keepdims=True)
    assert (np.abs(mine[ok] - ref[ok]) / scale).max() < 1e-14  # measured: 6.7e-16


@pytest.fixture(scope="module")
def reach():
    """A 4 km line, soundings every 1.5 m along lines 6 m apart over all of it, a 600 m template in the middle
    (so the zone around the footprint holds a small share of the day's soundings)."""
    line = line_of_heading(lambda s: 40.0 + 10.0 * np.sin(s / 700.0), 4000.0, 50.0, 500000.0, 9900000.0)
    snd = line_soundings(line, wavy, (0.0, 4000.0), np.arange(-60.0, 61.0, 6.0), step=1.5, tvu=0.12)
    rng = np.random.default_rng(2)
    snd["x"] += rng.normal(0, 0.3, len(snd))  # off the exact lines: no cocircular soundings
    snd["y"] += rng.normal(0, 0.3, len(snd))
    snd.loc[rng.random(len(snd)) < 0.02, "accepted"] = False
    tpl = Template.from_rows([dict(from_chainage_m=1700.0, to_chainage_m=2000.0, **ROW),
                              dict(from_chainage_m=2000.0, to_chainage_m=2300.0, **{**ROW, "axis_offset_m": -3.0})])
    return line, snd, tpl


def _same(new, ref):
    assert list(new.columns) == list(ref.columns) and len(new) == len(ref)
    for c in new.columns:
        if pd.api.types.is_float_dtype(ref[c]):
            np.testing.assert_allclose(new[c].to_numpy(float), ref[c].to_numpy(float), rtol=1e-13, atol=1e-9)
        else:
            assert (new[c].astype(str) == ref[c].astype(str)).all(), c


def test_tin_volumes_equal_the_whole_day_tin(reach):
    line, snd, tpl = reach
    new, ref = tin_volumes(snd, line, tpl, reach_m=100.0), reference_tin_volumes(snd, line, tpl, reach_m=100.0)
    _same(new, ref)  # measured: 2.2e-16 relative
    assert new.volume_m3.sum() > 0


def test_the_zone_tin_is_taken_and_agrees_point_by_point(reach):
    line, snd, tpl = reach
    acc = _accepted(snd)
    pts = np.column_stack([acc.x - acc.x.mean(), acc.y - acc.y.mean()])
    lats = [piece_lattice(line, tpl, p, 1.0) for _, p in reach_pieces(tpl, 100.0).iterrows()]
    q = np.concatenate([np.column_stack([lat.x, lat.y]) for lat in lats]) - [acc.x.mean(), acc.y.mean()]
    tri, used, simplex, bary = _tin_at(pts, q)
    assert used.size < 0.4 * len(pts)  # the zone TIN was kept
    full = Delaunay(pts)
    s0 = full.find_simplex(q)
    assert (s0 >= 0).all() and (simplex >= 0).all()
    z = acc.depth_cd_m.to_numpy(float)
    t = full.transform[s0]
    b0 = np.einsum("kij,kj->ki", t[:, :2], q - t[:, 2])
    z0 = np.einsum("ki,ki->k", np.column_stack([b0, 1 - b0.sum(1)]), z[full.simplices[s0]])
    z1 = np.einsum("ki,ki->k", bary, z[used][tri.simplices[simplex]])
    np.testing.assert_allclose(z1, z0, rtol=0, atol=1e-12)
    # the same triangles, by their soundings
    assert (np.sort(used[tri.simplices[simplex]], axis=1) == np.sort(full.simplices[s0], axis=1)).all()


def test_uncovered_footprint_falls_back_to_the_whole_day(reach):
    """Part of the footprint beyond the soundings (their hull): the whole day's TIN, as before."""
    line, snd, tpl = reach
    part = snd[snd.chainage_m < 1900.0]
    new, ref = tin_volumes(part, line, tpl, reach_m=100.0), reference_tin_volumes(part, line, tpl, reach_m=100.0)
    _same(new, ref)
    assert (new.uncovered_share > 0.3).any()


def test_max_edge_and_no_tvu(reach):
    line, snd, tpl = reach
    thin = snd.drop(columns="tvu_m")
    thin = thin[~((thin.chainage_m > 1800) & (thin.chainage_m < 1830))]  # a gap the edge limit leaves uncovered
    new = tin_volumes(thin, line, tpl, max_edge_m=12.0)
    _same(new, reference_tin_volumes(thin, line, tpl, max_edge_m=12.0))
    assert new.volume_low_m3.isna().all()


def test_template_depths_equal_the_plain_formula(reach):
    line, _, tpl = reach
    rng = np.random.default_rng(3)
    s = rng.uniform(1500, 2500, (300, 7))
    n = rng.uniform(-60, 60, (300, 7))
    s[0, :3] = np.nan
    n[1, :2] = np.nan
    r = tpl.row_at(s)
    rows = tpl.rows
    for row in (None, 1):
        got = tpl.depths(s, n, row=row)
        rr = r if row is None else np.full(s.shape, row)
        for band, extra in (("required", 0.0), ("advance_maintenance", 0.5), ("allowable_overdepth", 1.0)):
            want = np.full(s.shape, np.nan)
            for i in range(s.shape[0]):
                for j in range(s.shape[1]):
                    k = rr[i, j]
                    if k < 0 or not np.isfinite(n[i, j]):
                        continue
                    a, b, m = rows.axis_offset_m[k], rows.bottom_width_m[k] / 2, rows.side_slope[k]
                    if abs(n[i, j] - a) <= b + (rows.required_depth_m[k] + 1.0) * m:
                        want[i, j] = rows.required_depth_m[k] + extra - max(0.0, abs(n[i, j] - a) - b) / m
            np.testing.assert_allclose(got[band], want, rtol=1e-14, atol=1e-14)
            assert got[band].shape == s.shape
    assert not tpl.col("side_slope").flags.writeable


def reference_section_profiles(cs, line_column="line"):
    """section_profiles as it was: a groupby per line."""
    ok = np.ones(len(cs), bool)
    for c in ("chainage_m", "offset_m", "depth_cd_m"):
        ok &= np.isfinite(cs[c].to_numpy(float))
    if "accepted" in cs:
        ok &= cs["accepted"].to_numpy(bool)
    cs = cs[ok]
    has_tvu = "tvu_m" in cs
    out = []
    for line, g in cs.groupby(line_column, sort=True):
        cols = {"depth_cd_m": ("depth_cd_m", "mean")}
        if has_tvu:
            cols["tvu_m"] = ("tvu_m", "mean")
        prof = g.groupby("offset_m", sort=True).agg(**cols)
        if len(prof) < 2:
            continue
        out.append({"line": line, "chainage_m": float(np.median(g["chainage_m"].to_numpy(float))),
                    "offset_m": prof.index.to_numpy(float), "depth_cd_m": prof["depth_cd_m"].to_numpy(float),
                    "tvu_m": prof["tvu_m"].to_numpy(float) if has_tvu else None})
    out.sort(key=lambda d: d["chainage_m"])
    return out


@pytest.mark.parametrize("tvu", [True, False])
def test_section_profiles_equal_the_per_line_groupby(tvu):
    from riverdepth.dredge.volumes import section_profiles
    rng = np.random.default_rng(8)
    k = 4000
    cs = pd.DataFrame({"survey_line": rng.choice([f"X{i:02d}" for i in range(40)], k),
                       "chainage_m": rng.normal(0, 2, k), "offset_m": np.round(rng.uniform(-50, 50, k), 0),
                       "depth_cd_m": rng.uniform(2, 9, k), "accepted": rng.random(k) > 0.05})
    cs["chainage_m"] += cs.survey_line.str[1:].astype(int) * 50.0
    cs.loc[cs.survey_line == "X07", "offset_m"] = 3.0  # one offset only: left out
    cs.loc[rng.random(k) < 0.01, "depth_cd_m"] = np.nan
    if tvu:
        cs["tvu_m"] = rng.uniform(0.05, 0.2, k)
    new, ref = section_profiles(cs, "survey_line"), reference_section_profiles(cs, "survey_line")
    assert [s["line"] for s in new] == [s["line"] for s in ref] and len(ref) == 39
    for a, b in zip(new, ref):
        assert a["chainage_m"] == b["chainage_m"]
        for c in ("offset_m", "depth_cd_m") + (("tvu_m",) if tvu else ()):
            assert np.array_equal(a[c], b[c])  # bit for bit: the same groups, summed in the same order
        assert (a["tvu_m"] is None) == (not tvu)
