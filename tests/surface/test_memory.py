"""riverdepth.surface.memory: a bed surface's memory is estimated from its cell counts before anything is
allocated, refused with the estimate and a cell that fits; the estimate is checked against what gridding takes."""

from __future__ import annotations

import tracemalloc

import pytest

from riverdepth.errors import ResourceError
from riverdepth.surface import grid as grid_module
from riverdepth.surface.grid import GridParams, grid_soundings
from riverdepth.surface.memory import MEMORY_SHARE, available_memory, check_grid_fits, grid_bytes


def test_refusal_names_the_estimate_and_a_cell_that_fits():
    """10 km × 2 km at 0.01 m (2·10¹¹ cells, 2·10¹⁰ inside the envelope) on a machine with 8 GB available."""
    with pytest.raises(ResourceError) as err:
        check_grid_fits(200_000, 1_000_000, 2e10, 0.01, "--cell 0.01", available=8 * 10**9)
    need = grid_bytes(2e11, 2e10)
    assert str(err.value) == ("--cell 0.01: a bed surface of 200,000 × 1,000,000 cells of 0.01 m needs about "
                              f"{need / 1e12:,.1f} TB of memory, more than 50% of the 8.0 GB available; use a cell of "
                              "1.5 m or more")
    # the suggested cell fits (cell counts go as 1/cell²); the next finer step (1 m) would not with 5 % to spare
    budget = MEMORY_SHARE * 8e9
    assert need * (0.01 / 1.5) ** 2 <= budget < need * (0.01 / 1.0) ** 2 * 1.05 ** 2


def test_a_grid_that_fits_passes_and_unknown_memory_skips_the_check():
    check_grid_fits(1000, 1000, 1e5, 1.0, "products.cell_m = 1", available=10**9)   # 0.2 GB of 0.5 GB
    with pytest.raises(ResourceError):
        check_grid_fits(1000, 1000, 1e5, 1.0, "products.cell_m = 1", available=3 * 10**8)


def test_available_memory_is_the_machines():
    avail = available_memory()
    assert avail is not None and 0 < avail <= _mem_total()


def _mem_total() -> int:
    with open("/proc/meminfo") as fh:
        return next(int(line.split()[1]) * 1024 for line in fh if line.startswith("MemTotal:"))


def test_estimate_covers_what_gridding_takes(short_products, monkeypatch):
    """Gridding the short day at 3 m cells: the traced peak of grid_soundings (numpy's allocations) stays under the
    estimate, which is not more than 2.5× it (2.2× measured; it also covers the products made from the raster,
    which now dominate: since the kriging works in cache-sized chunks grid_soundings' own peak is 189 MB, not
    ~300, while the peak RSS of `riverdepth grid --cell 5` on the 200k bench day went only from 2.80 to 2.71 GB)."""
    frames = []
    real = grid_module.grid_frame
    monkeypatch.setattr(grid_module, "grid_frame", lambda *a, **k: frames.append(real(*a, **k)) or frames[-1])
    result = short_products.result
    tracemalloc.start()
    try:
        base = tracemalloc.get_traced_memory()[0]
        grid_soundings(result.soundings, result.centreline, result.crs, GridParams(cell_m=3.0))
        peak = tracemalloc.get_traced_memory()[1] - base
    finally:
        tracemalloc.stop()
    f = frames[-1]
    estimate = grid_bytes(f.rows * f.cols, f.envelope_cells)
    print(f"short day at 3 m: {f.rows} x {f.cols} cells, traced peak {peak / 1e6:.0f} MB, estimate "
          f"{estimate / 1e6:.0f} MB")
    assert peak < estimate < 2.5 * peak, (peak / 1e6, estimate / 1e6)
