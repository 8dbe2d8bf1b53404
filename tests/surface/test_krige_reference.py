"""The vectorised kriging (:func:`riverdepth.surface.grid.krige`) against the implementation it replaced (kept
here as the reference): same estimates, variances, weights to float round-off, on small inputs with several
passes, more neighbours than ``max_neighbours``, queries beyond the radius and values with NaN; and the
whole grid of :func:`grid_soundings` with either."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial import cKDTree

import riverdepth.surface.grid as grid_module
from riverdepth.surface.grid import GridParams, Variogram, grid_soundings, krige
from tests.surface.test_grid import arc, lines  # noqa: F401  (arc: the module's fixture)


def krige_reference(points, values, groups, query, variogram, *, neighbours=8, max_neighbours=24, radius=np.inf,
                    chunk=20000):
    """riverdepth.surface.grid.krige as of commit 5b15351 (full K × K pairwise, h ** exponent, no search bound)."""
    points = np.asarray(points, float)
    query = np.asarray(query, float)
    values = np.asarray(values, float)
    squeeze = values.ndim == 1
    values = values[:, None] if squeeze else values
    groups = np.asarray(groups)
    m = query.shape[0]
    idx_parts, dist_parts = [], []
    for grp in np.unique(groups):
        sel = np.flatnonzero(groups == grp)
        k = min(int(neighbours), sel.size)
        d, i = cKDTree(points[sel]).query(query, k=k)
        d, i = d.reshape(m, k), i.reshape(m, k)
        idx_parts.append(sel[np.minimum(i, sel.size - 1)])
        dist_parts.append(d)
    idx = np.concatenate(idx_parts, axis=1)
    dist = np.concatenate(dist_parts, axis=1)
    if idx.shape[1] > max_neighbours:
        keep = np.argpartition(dist, max_neighbours - 1, axis=1)[:, :max_neighbours]
        idx = np.take_along_axis(idx, keep, axis=1)
        dist = np.take_along_axis(dist, keep, axis=1)
    use = dist <= radius
    kk = idx.shape[1]
    est = np.full((m, values.shape[1]), np.nan)
    var = np.full(m, np.nan)
    weights = np.zeros((m, kk))

    def gamma(h):
        return variogram.nugget + variogram.slope * np.asarray(h, float) ** variogram.exponent

    for a in range(0, m, chunk):
        b = min(a + chunk, m)
        ii, uu = idx[a:b], use[a:b]
        has = uu.any(axis=1)
        px, py = points[ii, 0], points[ii, 1]
        dx = px[:, :, None] - px[:, None, :]
        dy = py[:, :, None] - py[:, None, :]
        A = np.empty((b - a, kk + 1, kk + 1))
        A[:, :kk, :kk] = gamma(np.sqrt(dx * dx + dy * dy))
        A[:, np.arange(kk), np.arange(kk)] = 0.0
        A[:, :kk, kk] = A[:, kk, :kk] = 1.0
        A[:, kk, kk] = 0.0
        rhs = np.ones((b - a, kk + 1))
        rhs[:, :kk] = gamma(np.hypot(px - query[a:b, None, 0], py - query[a:b, None, 1]))
        off = ~uu | ~has[:, None]
        if off.any():
            A[:, :kk, :][off] = 0.0
            A[:, :, :kk].transpose(0, 2, 1)[off] = 0.0
            r, c = np.nonzero(off)
            A[r, c, c] = 1.0
            rhs[:, :kk][off] = 0.0
            A[~has, kk, kk] = 1.0
        sol = np.linalg.solve(A, rhs[..., None])[..., 0]
        w = sol[:, :kk]
        weights[a:b] = w
        est[a:b] = np.einsum("ck,ckv->cv", w, values[ii])
        var[a:b] = np.maximum((sol * rhs).sum(1), 0.0)
        est[a:b][~has] = np.nan
        var[a:b][~has] = np.nan
    return (est[:, 0] if squeeze else est), var, weights, idx


def _scene(seed=3, n=1500, groups=5):
    """Points along ``groups`` noisy lines (passes) 40 m apart over a wavy bed; queries over and beyond them."""
    rng = np.random.default_rng(seed)
    g = rng.integers(0, groups, n)
    s = rng.uniform(0, 2000, n)
    nn = 40.0 * g + rng.normal(0, 3, n)
    z = 5 + 0.002 * s + 0.02 * nn + 0.3 * np.sin(s / 90) + rng.normal(0, 0.05, n)
    bed = 40 - z
    bed[rng.random(n) < 0.05] = np.nan  # a few without a bed elevation (no GNSS height)
    q = np.column_stack([rng.uniform(-300, 2300, 4000), rng.uniform(-400, 560, 4000)])
    return np.column_stack([s / 3.0, nn]), np.column_stack([z, bed]), g, q


@pytest.mark.parametrize("neighbours, max_neighbours, radius", [(6, 24, 120.0), (6, 12, 60.0), (4, 24, np.inf),
                                                                (8, 8, 500.0)])
def test_krige_matches_the_reference(neighbours, max_neighbours, radius):
    P, V, g, Q = _scene()
    V[:, 1] = np.where(np.isfinite(V[:, 1]), V[:, 1], 40 - V[:, 0])  # NaN values: next test
    v = Variogram(0.0014, 0.00039)
    kw = {"neighbours": neighbours, "max_neighbours": max_neighbours, "radius": radius}
    est, var, w, idx = krige(P, V, g, Q, v, **kw)
    r_est, r_var, r_w, r_idx = krige_reference(P, V, g, Q, v, **kw)
    assert np.array_equal(np.isnan(est), np.isnan(r_est)) and np.array_equal(np.isnan(var), np.isnan(r_var))
    assert np.isnan(est[:, 0]).any() == np.isfinite(radius)  # some queries beyond the radius: no estimate
    ok = np.isfinite(r_est)
    # measured: ≤ 8e-13 m in the estimate, ≤ 3e-13 m² in the variance, ≤ 5e-12 in a weight
    assert np.max(np.abs(est[ok] - r_est[ok])) < 1e-11
    assert np.nanmax(np.abs(var - r_var)) < 1e-11
    assert np.max(np.abs(w - r_w)) < 1e-10
    # the same neighbours within the radius in the same places; those beyond it (weight 0) may be other points
    near = np.hypot(*(P[r_idx] - Q[:, None, :]).transpose(2, 0, 1)) <= radius
    assert np.array_equal(idx[near], r_idx[near])


def test_a_value_beyond_the_radius_is_not_read():
    """The reference let a NaN value of a neighbour beyond the radius (weight 0) make the estimate NaN, and
    grid_soundings kriged such bed elevations again from the points with one (the same neighbours within the
    radius, so the same answer: test_grid_matches_the_grid_of_the_reference); now it is not read. A NaN value
    within the radius still gives NaN."""
    P, V, g, Q = _scene()
    v = Variogram(0.0014, 0.00039)
    kw = {"neighbours": 6, "max_neighbours": 24, "radius": 120.0}
    est, _, _, idx = krige(P, V, g, Q, v, **kw)
    r_est, _, _, r_idx = krige_reference(P, V, g, Q, v, **kw)
    near = np.hypot(*(P[r_idx] - Q[:, None, :]).transpose(2, 0, 1)) <= 120.0
    nan_near = (np.isnan(V[r_idx, 1]) & near).any(axis=1) & near.any(axis=1)
    assert np.array_equal(np.isnan(est[:, 1]), ~near.any(axis=1) | nan_near)
    only_far = np.isnan(r_est[:, 1]) & ~np.isnan(est[:, 1])
    assert only_far.sum() > 10 and not nan_near[only_far].any()
    ok = np.isfinite(r_est)
    assert np.max(np.abs(est[ok] - r_est[ok])) < 1e-11


def test_krige_chunking_and_threads_do_not_change_the_answer():
    P, V, g, Q = _scene(seed=5)
    v = Variogram(0.001, 0.0005)
    a = krige(P, V, g, Q, v, neighbours=6, radius=200.0)
    b = krige(P, V, g, Q, v, neighbours=6, radius=200.0, chunk=333, workers=1)
    for x, y in zip(a, b):
        assert np.array_equal(x, y, equal_nan=True)


def test_general_exponent_unchanged():
    """Only the exponent 1.5 takes the h·√h path; others still the power."""
    h = np.linspace(0, 300, 101)
    assert np.allclose(Variogram(0.01, 1e-3)(h), 0.01 + 1e-3 * h ** 1.5, rtol=1e-15, atol=0)
    assert np.array_equal(Variogram(0.01, 1e-3, exponent=1.2)(h), 0.01 + 1e-3 * h ** 1.2)


def test_grid_matches_the_grid_of_the_reference(arc, monkeypatch):  # noqa: F811
    """The bed surface of two passes over an analytic bed, with the reference kriging and with the new."""
    sd = lines(arc, lambda s, n: 6 + 0.01 * n + 0.4 * np.sin(s / 300), offsets=(-60.0, 0.0, 55.0), noise=0.03)
    sd.loc[sd.index[::7], "bed_elevation_m"] = np.nan
    p = GridParams(cell_m=10.0)
    new = grid_soundings(sd, arc, "EPSG:32750", p, tide_sigma_m=0.05)
    monkeypatch.setattr(grid_module, "krige", krige_reference)
    ref = grid_soundings(sd, arc, "EPSG:32750", p, tide_sigma_m=0.05)
    for name in ref.bands:
        a, b = new.bands[name], ref.bands[name]
        assert np.array_equal(np.isnan(a), np.isnan(b)), name
        # float32 bands: equal, or one float32 step apart (measured: none apart)
        assert np.nanmax(np.abs(a - b) / np.maximum(np.abs(b), 1)) <= 2 * np.finfo(np.float32).eps, name
    assert np.isfinite(new.bands["depth_cd_m"]).sum() > 1000
