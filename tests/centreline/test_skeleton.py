"""Tests for riverdepth.centreline.skeleton: centrelines of river polygons and bank lines against known truths."""

from __future__ import annotations

import numpy as np
import pytest
import shapely

from riverdepth.centreline.line import Centreline
from riverdepth.errors import CentrelineError

CRS = "EPSG:32750"


@pytest.fixture(scope="module")
def sim_river():
    """The simulator's true river (55 km, width 900 → 450 m, a 300 m narrows) and its banks every 25 m."""
    from riverdepth.sim.river import River
    from riverdepth.sim import SimConfig

    river = River(SimConfig())
    s = np.arange(0.0, river.length_m + 1.0, 25.0)
    w = river.width(s)
    return river, river.to_xy(s, w / 2), river.to_xy(s, -w / 2)


def errors_against(river, line):
    """|offset| of the line from the true centreline every 10 m, divided by the width there."""
    s, n = river.to_sn(*line.point_at(np.arange(0.0, line.length, 10.0)))
    return s, np.abs(n), np.abs(n) / river.width(s)


def test_banks_of_the_simulated_river(sim_river):
    """Between the two banks the centreline is within 1 % of the width of the truth, end to end."""
    river, left, right = sim_river
    line = Centreline.from_banks(right, left, CRS)  # the right bank given first: chainage from its start
    s, n, ratio = errors_against(river, line)
    assert ratio.max() < 0.01 and np.sqrt(np.mean(n**2)) < 1.5
    assert s[0] < 20.0 and s[-1] > river.length_m - 20.0  # from the mouth to the head
    assert abs(line.length - river.length_m) < 20.0


def test_banks_drawn_in_opposite_directions(sim_river):
    """A bank drawn head to mouth is turned round; the line starts where the first bank starts."""
    river, left, right = sim_river
    line = Centreline.from_banks((left[0][::-1], left[1][::-1]), right, CRS)
    s, _, ratio = errors_against(river, line)
    assert ratio.max() < 0.01
    assert s[0] > river.length_m - 20.0  # the first bank starts at the head


def test_polygon_with_an_island_and_mouth(sim_river):
    """A river polygon with an island: islands are filled, so the line is the river's (< 1 % of the width;
    < 3 % in the last km, continued straight to the polygon's edge)."""
    river, left, right = sim_river
    poly = shapely.Polygon(np.concatenate([np.c_[right], np.c_[left][::-1]]))
    ix, iy = river.to_xy(np.array([20000.0, 20400.0, 20400.0, 20000.0]), np.array([-60.0, -60.0, 60.0, 60.0]))
    with_island = poly.difference(shapely.Polygon(np.c_[ix, iy]))
    line = Centreline.from_polygon(with_island, CRS, mouth=river.point_at(0.0))
    s, _, ratio = errors_against(river, line)
    assert s[0] < 100.0 and s[-1] > river.length_m - 100.0
    inner = (s > 1000.0) & (s < river.length_m - 1000.0)
    assert ratio[inner].max() < 0.01 and ratio.max() < 0.03


def test_rectangle_centreline_is_its_axis():
    """A 2000 × 200 m rectangle: the line runs along y = 100 from one short side to the other (±1 m)."""
    line = Centreline.from_polygon(shapely.box(0.0, 0.0, 2000.0, 200.0), CRS, mouth=(0.0, 100.0))
    np.testing.assert_allclose(line.y, 100.0, atol=1.0)
    assert line.x[0] == pytest.approx(0.0, abs=1.0) and line.x[-1] == pytest.approx(2000.0, abs=1.0)


def test_skeleton_errors():
    """A non-polygon, an empty polygon and a degenerate bank raise CentrelineError naming the problem."""
    with pytest.raises(CentrelineError, match="expected a shapely Polygon"):
        Centreline.from_polygon("river", CRS)
    with pytest.raises(CentrelineError, match="empty or zero area"):
        Centreline.from_polygon(shapely.Polygon(), CRS)
    with pytest.raises(CentrelineError, match="first bank: needs at least 2"):
        Centreline.from_banks(([0.0], [0.0]), ([0.0, 1.0], [5.0, 5.0]), CRS)
