"""Figures of a survey day (matplotlib, Agg backend: works without a display).

matplotlib is imported inside the drawing functions, never at ``import riverdepth``: it is the heaviest
import of all and picks a backend, which a notebook should choose for itself before the first figure.

Maps are drawn at true scale (equal axes in the projected CRS) with a scale bar and a grid-north arrow;
times are UTC; depths below chart datum point down. Depth colours are the classes of
:mod:`riverdepth.products.styles`, the same as the QGIS styles. Every function writes one PNG atomically and
returns nothing; inputs are plain arrays and DataFrames so a notebook can call them too.
"""

from __future__ import annotations

import math
import struct
import sys
import zlib
from pathlib import Path

import numpy as np
import pandas as pd
from scipy.ndimage import maximum_filter1d, minimum_filter1d, uniform_filter

from ..errors import TideError
from ..io.atomic import atomic_path
from ..tide import GaugeSource, RiverTide
from ..tide.query import day_of
from ..utc import seconds_since
from .styles import DEPTH_BOUNDS, DEPTH_COLOURS, PASS_COLOURS

__all__ = ["plot_profile", "plot_cd_height", "plot_track_chart", "plot_speed_heading", "plot_velocity_vectors",
           "plot_water_level", "plot_gauge_tides", "plot_cross_sections", "plot_bed_map", "plot_bed_strip",
           "velocity_vectors", "plot_tide_day"]

_DPI = 130


def _pyplot():
    import matplotlib  # matplotlib on first drawing (module docstring)

    if "matplotlib.pyplot" not in sys.modules:  # pyplot loaded: a notebook or script chose its backend; keep it
        matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt  # matplotlib on first drawing (module docstring)

    return plt


def _save(fig, path) -> None:
    """Draw ``fig`` once with Agg at ``_DPI``, write it as PNG (atomically, :func:`_png`), then close it.

    Not ``savefig``: after a ``tight_layout`` it draws the figure twice (a layout pass, then the drawing); a
    figure with a live layout engine (constrained) still gets that pass.
    """
    from matplotlib.backends.backend_agg import FigureCanvasAgg  # matplotlib on first drawing (module docstring)
    from matplotlib.layout_engine import PlaceHolderLayoutEngine  # matplotlib on first drawing (module docstring)

    plt = _pyplot()
    fig.set_dpi(_DPI)
    canvas = fig.canvas if isinstance(fig.canvas, FigureCanvasAgg) else FigureCanvasAgg(fig)
    engine = fig.get_layout_engine()
    if engine is not None and not isinstance(engine, PlaceHolderLayoutEngine):
        fig.draw_without_rendering()  # as savefig: the layout engine converges over two passes
    canvas.draw()
    data = _png(np.asarray(canvas.buffer_rgba()), _DPI)
    with atomic_path(path, suffix=".png") as tmp:
        Path(tmp).write_bytes(data)
    plt.close(fig)


def _png(rgba: np.ndarray, dpi: float) -> bytes:
    """PNG bytes of an (h, w, 4) uint8 image: every row with the "Up" filter (one numpy subtraction) and zlib
    level 3. Lossless like matplotlib's PNG (through Pillow, whose per-row adaptive filter choice takes ~5× as
    long: 0.1 s for a 1700 × 1300 figure), and about as small; with its dpi (pHYs) and Software note."""
    h, w, c = rgba.shape
    flat = np.ascontiguousarray(rgba, dtype=np.uint8).reshape(h, w * c)
    raw = np.empty((h, 1 + w * c), np.uint8)
    raw[:, 0] = 2  # filter type Up: each byte minus the one above (mod 256)
    raw[0, 1:] = flat[0]
    np.subtract(flat[1:], flat[:-1], out=raw[1:, 1:])

    def chunk(kind: bytes, body: bytes) -> bytes:
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))

    ppm = int(dpi / 0.0254 + 0.5)
    return b"".join([b"\x89PNG\r\n\x1a\n", chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 6, 0, 0, 0)),
                     chunk(b"pHYs", struct.pack(">IIB", ppm, ppm, 1)),
                     chunk(b"tEXt", b"Software\x00" + f"Matplotlib version{_mpl_version()}, riverdepth".encode()),
                     chunk(b"IDAT", zlib.compress(raw.tobytes(), 3)), chunk(b"IEND", b"")])


def _mpl_version() -> str:
    import matplotlib  # matplotlib on first drawing (module docstring)

    return matplotlib.__version__


def _thin(x, y, groups=None, *, cells: tuple[int, int]) -> np.ndarray:
    """Indices (ascending) of the first point of each group in each cell of a ``cells`` (across × up) lattice
    over the finite points' range; the others dropped. A deterministic decimation of a dense point cloud to
    what the pixels can show: with a lattice as fine as the figure's pixels (``_lattice``), dots 1–2 px wide
    cover the same pixels as all of them would, but the drawing no longer grows with the count."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    ok = np.flatnonzero(np.isfinite(x) & np.isfinite(y))
    nx, ny = int(cells[0]), int(cells[1])
    if ok.size <= nx:  # fewer points than a row of pixels: nothing to gain
        return ok

    def cell(v, n):
        lo, span = v.min(), np.ptp(v)
        return np.minimum(((v - lo) * (n / span if span > 0 else 0.0)).astype(np.int64), n - 1)

    key = cell(x[ok], nx) * ny + cell(y[ok], ny)
    if groups is not None:
        key += np.unique(np.asarray(groups)[ok], return_inverse=True)[1].astype(np.int64) * (nx * ny)
    first = np.unique(key, return_index=True)[1]
    return ok[np.sort(first)]


def _m4(x, ys, bins: int) -> np.ndarray:
    """Indices (ascending) of the first, last, lowest and highest point of each ``y`` of ``ys`` in each of ``bins``
    equal bins of the sorted ``x``: a line or band through these covers the same pixels as through all points
    when the bins are no wider than a pixel (M4 decimation), but its drawing no longer grows with the count."""
    x = np.asarray(x, float)
    if x.size <= 4 * bins:
        return np.arange(x.size)
    span = x[-1] - x[0]
    b = np.minimum(((x - x[0]) * (bins / span if span > 0 else 0.0)).astype(np.int64), bins - 1)
    start = np.flatnonzero(np.r_[True, b[1:] != b[:-1]])
    keep = [start, np.r_[start[1:] - 1, x.size - 1]]
    for y in ys:
        order = np.lexsort((np.asarray(y, float), b))  # by bin, then value: NaN last
        first = np.searchsorted(b[order], b[start])
        keep += [order[first], order[np.r_[first[1:] - 1, x.size - 1]]]
    return np.unique(np.concatenate(keep))


def _lattice(fig) -> tuple[int, int]:
    """The figure's size in pixels at ``_DPI``: a lattice for :func:`_thin` no coarser than any axes' pixels."""
    w, h = fig.get_size_inches()
    return int(w * _DPI), int(h * _DPI)


def _pass_colour(i: int) -> str:
    return PASS_COLOURS[(int(i) - 1) % len(PASS_COLOURS)] if int(i) > 0 else "0.4"


def _depth_cmap():
    """Colour map and norm of the depth classes: 0–20 m inside, drying heights and > 20 m as extensions."""
    from matplotlib.colors import BoundaryNorm, ListedColormap  # matplotlib on first drawing (module docstring)

    cmap = ListedColormap(DEPTH_COLOURS[1:-1], name="riverdepth_depth").with_extremes(
        under=DEPTH_COLOURS[0], over=DEPTH_COLOURS[-1], bad="none")
    return cmap, BoundaryNorm(DEPTH_BOUNDS[1:-1], cmap.N)


def _depth_colorbar(fig, mappable, ax, **kw):
    cb = fig.colorbar(mappable, ax=ax, extend="both", ticks=DEPTH_BOUNDS[1:-1], **kw)
    cb.set_label("depth below chart datum (m); below 0: dries")
    cb.ax.invert_yaxis()
    cb.ax.tick_params(labelsize=8)
    return cb


def _break_gaps(x, *ys, step: float):
    """Insert NaN where consecutive ``x`` are more than 1.5 ``step`` apart, so lines do not bridge gaps."""
    x = np.asarray(x, float)
    cut = np.flatnonzero(np.diff(x) > 1.5 * step) + 1
    out = [np.insert(x, cut, np.nan)]
    for y in ys:
        out.append(np.insert(np.asarray(y, float), cut, np.nan))
    return out


def _time_axis(ax, label: str = "time (UTC)") -> None:
    import matplotlib.dates as mdates  # matplotlib on first drawing (module docstring)

    ax.xaxis.set_major_locator(mdates.AutoDateLocator(minticks=5, maxticks=12))
    ax.xaxis.set_major_formatter(mdates.DateFormatter("%H:%M"))
    ax.set_xlabel(label)


def _utc(t) -> np.ndarray:
    """datetime64[ns] UTC (naive) for matplotlib."""
    t = pd.to_datetime(pd.Series(t))
    if t.dt.tz is not None:
        t = t.dt.tz_convert("UTC").dt.tz_localize(None)
    return t.to_numpy("datetime64[ns]")


def _day_label(t) -> str:
    t = _utc(t)
    t = t[~np.isnat(t)]
    if not t.size:
        return "time (UTC)"
    d0, d1 = str(t.min())[:10], str(t.max())[:10]
    return f"time (UTC) {d0}" + (f" → {d1[5:]}" if d1 != d0 else "")


# ------------------------------------------------------------------------------------------- map furniture


def _km_formatter(axis):
    """Tick labels in km with as many decimals as the tick spacing needs (50 m ticks: 0.05 km)."""
    from matplotlib.ticker import FuncFormatter  # matplotlib on first drawing (module docstring)

    def label(v, _pos):
        ticks = np.asarray(axis.get_major_locator()(), float)
        step = float(np.min(np.diff(ticks))) if ticks.size > 1 else 1000.0
        decimals = int(np.clip(np.ceil(-np.log10(step / 1000.0) - 1e-9), 0, 3))
        return f"{v / 1000:,.{decimals}f}"

    return FuncFormatter(label)


def _km_axes(ax, crs_name: str = "") -> None:
    ax.xaxis.set_major_formatter(_km_formatter(ax.xaxis))
    ax.yaxis.set_major_formatter(_km_formatter(ax.yaxis))
    ax.set_xlabel(f"easting (km{', ' + crs_name if crs_name else ''})")
    ax.set_ylabel("northing (km)")
    ax.set_aspect("equal", adjustable="box")
    ax.grid(alpha=0.25, lw=0.5)


def _nice_length(span: float) -> float:
    """A round length (1, 2 or 5 × 10^k m) near a fifth of ``span``."""
    target = max(span / 5.0, 1e-6)
    k = 10 ** np.floor(np.log10(target))
    return float(min((1, 2, 5, 10), key=lambda m: abs(m * k - target)) * k)


def _scale_bar(ax, *, loc=(0.04, 0.05)) -> None:
    """Alternating black/white scale bar in data units (metres) at axes fraction ``loc``."""
    from matplotlib.patches import Rectangle  # matplotlib on first drawing (module docstring)

    x0, x1 = ax.get_xlim()
    y0, y1 = ax.get_ylim()
    length = _nice_length(x1 - x0)
    bx, by = x0 + loc[0] * (x1 - x0), y0 + loc[1] * (y1 - y0)
    h = 0.012 * (y1 - y0)
    for i in range(4):
        ax.add_patch(Rectangle((bx + i * length / 4, by), length / 4, h, facecolor="k" if i % 2 == 0 else "w",
                               edgecolor="k", lw=0.8, zorder=20))
    unit, div = ("km", 1000.0) if length >= 1000 else ("m", 1.0)
    for frac in (0, 0.5, 1):
        ax.text(bx + frac * length, by + 1.8 * h, f"{frac * length / div:g}", ha="center", va="bottom", fontsize=7,
                zorder=20, bbox={"facecolor": "white", "alpha": 0.6, "lw": 0, "pad": 0.5})
    ax.text(bx + length + 0.01 * (x1 - x0), by, unit, ha="left", va="bottom", fontsize=7, zorder=20)


def _north_arrow(ax, convergence_deg: float | None = None, *, loc=(0.95, 0.86)) -> None:
    """Grid-north arrow at axes fraction ``loc``; the note gives true north relative to grid north."""
    ax.annotate("", xy=(loc[0], loc[1] + 0.09), xytext=(loc[0], loc[1]), xycoords="axes fraction",
                arrowprops={"arrowstyle": "-|>,head_width=0.35,head_length=0.7", "lw": 1.6, "color": "k"}, zorder=20)
    ax.text(loc[0], loc[1] + 0.1, "N", transform=ax.transAxes, ha="center", va="bottom", fontsize=10,
            fontweight="bold", zorder=20)
    note = "grid north"
    if convergence_deg is not None and np.isfinite(convergence_deg):
        note += f"\ntrue N {convergence_deg:+.2f}°"
    ax.text(loc[0], loc[1] - 0.01, note, transform=ax.transAxes, ha="center", va="top", fontsize=6.5, zorder=20)


def _map_figsize(x, y, width: float = 14.0, extra: float = 1.6, side: float = 3.2,
                 frac: float = 0.04) -> tuple[float, float]:
    """Figure size whose map axes fit the data's aspect: ``width`` wide (height clamped to 5–11 in) for a
    wide extent; for a tall one (a track running north–south) 11 in high and only as wide as the map at
    that height plus ``side`` for the labels and colour bar (at least 7 in), so that no half stays blank."""
    ext = _padded_extent(x, y, frac)
    ratio = (ext[3] - ext[2]) / (ext[1] - ext[0]) if ext is not None else 0.6
    height = 0.82 * width * ratio + extra
    if height <= 11.0:
        return width, float(max(height, 5.0))
    return float(np.clip((11.0 - extra) / ratio + side, 7.0, width)), 11.0


def _padded_extent(x, y, frac: float = 0.04):
    """(x0, x1, y0, y1) around the finite points with a margin of ``frac`` of the span (at least 50 m);
    None without points. The same extent sizes the figure (:func:`_map_figsize`) and sets the limits."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    ok = np.isfinite(x) & np.isfinite(y)
    if not ok.any():
        return None
    x0, x1, y0, y1 = x[ok].min(), x[ok].max(), y[ok].min(), y[ok].max()
    px, py = max((x1 - x0) * frac, 50.0), max((y1 - y0) * frac, 50.0)
    return x0 - px, x1 + px, y0 - py, y1 + py


def _pad_limits(ax, x, y, frac: float = 0.04) -> None:
    """Limits around the points, widened to the axes' shape so that an equal-aspect map fills the axes."""
    ext = _padded_extent(x, y, frac)
    if ext is None:
        return
    x0, x1, y0, y1 = ext
    w, h = ax.figure.get_size_inches() * np.array(ax.get_position(original=True).size)  # the space given
    want = h / w  # data height per data width that fills the axes at equal scale
    if (y1 - y0) / (x1 - x0) < want:
        grow = want * (x1 - x0) - (y1 - y0)
        y0, y1 = y0 - grow / 2, y1 + grow / 2
    else:
        grow = (y1 - y0) / want - (x1 - x0)
        x0, x1 = x0 - grow / 2, x1 + grow / 2
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)


def _fit_map(fig, ax, x, y, frac: float = 0.04) -> None:
    """Lay the figure out and fit the map's limits to the axes' final shape, twice (the new limits change
    the tick labels, which change the layout): an equal-aspect map then fills its axes, no side blank."""
    for _ in range(2):
        fig.tight_layout()
        _pad_limits(ax, x, y, frac)


def _draw_reference(ax, centreline=None, stations=None, gauges=None, landmarks=None, *, station_every_km=5.0):
    """Centreline (dashed), km posts, gauges (triangles) and landmarks (stars) on a map axis."""
    if centreline is not None:
        ax.plot(centreline.x, centreline.y, ls="--", lw=0.8, color="#1b4f8a", label="centreline", zorder=2)
    if stations is not None and len(stations):
        st = stations[np.isclose(np.mod(stations["chainage_m"] / 1000.0, station_every_km), 0, atol=1e-6)
                      | np.isclose(np.mod(stations["chainage_m"] / 1000.0, station_every_km), station_every_km, atol=1e-6)]
        ax.plot(st["x"], st["y"], "s", ms=3.5, mfc="white", mec="#1b4f8a", mew=0.8, zorder=6)
        for r in st.itertuples():
            ax.annotate(f"km {r.chainage_m / 1000:g}", (r.x, r.y), xytext=(3, 3), textcoords="offset points",
                        fontsize=7, color="#1b4f8a", zorder=7)
    for frame, marker, colour, what in ((gauges, "^", "#e31a1c", "tide gauge"), (landmarks, "*", "#ff7f00", "landmark")):
        if frame is None or not len(frame):
            continue
        ax.plot(frame["x"], frame["y"], marker, ms=8 if marker == "^" else 10, mfc=colour, mec="k", mew=0.6,
                ls="none", label=what, zorder=8)
        for r in frame.itertuples():
            ax.annotate(r.name, (r.x, r.y), xytext=(5, -9), textcoords="offset points", fontsize=8, color="k",
                        fontweight="bold", zorder=9,
                        bbox={"facecolor": "white", "alpha": 0.7, "lw": 0, "pad": 0.6})


# ------------------------------------------------------------------------------------------- along the river


def plot_profile(profile, gauges, path, *, title: str = "", cd_profile=None, along_lines: bool = False) -> None:
    """Depth below chart datum against chainage, one line per pass (median per bin, min–max band);
    ``along_lines`` (an area survey): against the distance along each survey line, one line per survey line.

    With ``cd_profile`` a second panel shows the CD ellipsoidal height from the GNSS water surface per pass,
    the check that the tide correction worked (passes should agree).
    """
    plt = _pyplot()
    rows = 2 if cd_profile is not None and len(cd_profile) else 1
    fig, axes = plt.subplots(rows, 1, figsize=(12, 4.2 * rows + 0.6), sharex=True, squeeze=False,
                             gridspec_kw={"height_ratios": [2.2, 1][:rows]})
    ax = axes[0, 0]
    for i, (name, grp) in enumerate(profile.groupby("group", sort=True), start=1):
        c = _pass_colour(i)
        step = float(np.median(np.diff(grp.chainage_m))) / 1000 if len(grp) > 1 else 1.0
        km, lo, hi, med = _break_gaps(grp.chainage_m / 1000, grp.depth_cd_m_min, grp.depth_cd_m_max,
                                      grp.depth_cd_m_median, step=step)
        ax.fill_between(km, lo, hi, color=c, alpha=0.15, lw=0)
        ax.plot(km, med, color=c, lw=1.2, label=f"{name} (median per bin)" if along_lines
                else f"pass {name} (median per bin, min–max shaded)")
    ax.invert_yaxis()
    ax.set_ylabel("depth below chart datum (m)")
    ax.axhline(0, color="0.3", lw=0.8)
    ax.grid(alpha=0.3)
    for g in gauges:
        for a in axes[:, 0]:
            a.axvline(g.chainage_m / 1000, color="0.5", ls=":", lw=1)
        ax.annotate(g.name, (g.chainage_m / 1000, 0), xytext=(3, -3), textcoords="offset points",
                    fontsize=8, color="0.3", va="top", rotation=90)
    if not len(profile):
        ax.text(0.5, 0.5, "no accepted soundings on a survey line: no profile", transform=ax.transAxes,
                ha="center", va="center", fontsize=11, color="0.3")
    if ax.get_legend_handles_labels()[0]:  # a survey whose lines are all too short to draw has none
        ax.legend(loc="lower right", fontsize=9 if not along_lines else 7, framealpha=0.9,
                  ncol=1 if not along_lines else 3)
    ax.set_title(title or "Depth below chart datum along the river", fontsize=11)
    if rows == 2:
        ax2 = axes[1, 0]
        for i, (name, grp) in enumerate(cd_profile.groupby("group", sort=True), start=1):
            step = float(np.median(np.diff(grp.chainage_m))) / 1000 if len(grp) > 1 else 1.0
            km, med = _break_gaps(grp.chainage_m / 1000, grp.cd_height_m_median, step=step)
            ax2.plot(km, med, ".-", ms=3, lw=0.8, color=_pass_colour(i), label=name if along_lines else f"pass {name}")
        ax2.set_ylabel("CD height (m, ellipsoidal)")
        ax2.grid(alpha=0.3)
        if not along_lines:
            ax2.legend(fontsize=8, loc="upper left")
        ax2.set_title("Chart datum from the GNSS water surface minus the modelled tide", fontsize=10)
    axes[-1, 0].set_xlabel("distance along the survey line from its start (km)" if along_lines
                           else "chainage from the mouth (km)")
    fig.tight_layout()
    _save(fig, path)


def plot_cd_height(cd_profile, path, *, gauges=(), title: str = "") -> None:
    """CD ellipsoidal height per pass against chainage (GNSS water surface − modelled tide), and the
    pass-to-pass difference per bin: the check of the tide correction."""
    plt = _pyplot()
    fig, (ax, ax2) = plt.subplots(2, 1, figsize=(12, 6.6), sharex=True, gridspec_kw={"height_ratios": [1.6, 1]})
    groups = list(cd_profile.groupby("group", sort=True))
    step = 1.0
    for i, (name, grp) in enumerate(groups, start=1):
        step = float(np.median(np.diff(grp.chainage_m))) / 1000 if len(grp) > 1 else 1.0
        km, lo, hi, med = _break_gaps(grp.chainage_m / 1000, grp.cd_height_m_min, grp.cd_height_m_max,
                                      grp.cd_height_m_median, step=step)
        ax.fill_between(km, lo, hi, color=_pass_colour(i), alpha=0.12, lw=0)
        ax.plot(km, med, ".-", ms=3, lw=1, color=_pass_colour(i), label=f"pass {name}")
    ax.set_ylabel("CD height (m, ellipsoidal)")
    ax.grid(alpha=0.3)
    ax.set_title(title or "Chart datum height from the GNSS water surface minus the modelled tide", fontsize=11)
    if len(groups) >= 2:
        a = groups[0][1].set_index("chainage_m").cd_height_m_median
        b = groups[1][1].set_index("chainage_m").cd_height_m_median
        d = (a - b).dropna()
        ax2.axhspan(-0.05, 0.05, color="0.85", lw=0, label="±0.05 m")
        dk, dv = _break_gaps(d.index.to_numpy() / 1000, d.to_numpy(), step=step)
        ax2.plot(dk, dv, ".-", ms=3, lw=1, color="k", label=f"pass {groups[0][0]} − pass {groups[1][0]}")
        ax2.axhline(0, color="0.3", lw=0.8)
        if len(d):
            ax2.text(0.99, 0.95, f"mean {d.mean():+.3f} m, RMS {np.sqrt(np.mean(d ** 2)):.3f} m, "
                                 f"max |d| {np.abs(d).max():.3f} m ({len(d)} bins)",
                     transform=ax2.transAxes, ha="right", va="top", fontsize=8)
        ax2.legend(fontsize=8, loc="lower left")
    else:
        ax2.text(0.5, 0.5, "one pass only: no pass-to-pass check", transform=ax2.transAxes, ha="center")
    ax2.set_ylabel("difference (m)")
    ax2.grid(alpha=0.3)
    for g in gauges:
        for a_ in (ax, ax2):
            a_.axvline(g.chainage_m / 1000, color="0.5", ls=":", lw=1)
        ax.annotate(g.name, (g.chainage_m / 1000, 1), xycoords=("data", "axes fraction"), xytext=(3, -3),
                    textcoords="offset points", fontsize=8, color="0.3", va="top", rotation=90)
    ax2.set_xlabel("chainage from the mouth (km)")
    ax.legend(fontsize=8, loc="lower right", title="median per bin, min–max shaded", title_fontsize=7)
    fig.tight_layout()
    _save(fig, path)


# ------------------------------------------------------------------------------------------- maps


def _runs(mask) -> list[tuple[int, int]]:
    """(start, stop) index pairs of the runs of True in ``mask``."""
    m = np.asarray(mask, bool)
    edges = np.flatnonzero(np.diff(np.r_[0, m.astype(np.int8), 0]))
    return [(int(a), int(b)) for a, b in edges.reshape(-1, 2)]


def _time_coloured_track(x, y, tnum, drawn, *, cmap, **kw):
    """LineCollection of the track ``x``, ``y``: segment i (epoch i → i + 1, where ``drawn[i]``) coloured by
    ``tnum[i]`` on ``cmap``. The colour map has ``N`` colours, so each run of consecutive segments that fall
    on one colour is drawn as one polyline: the picture of one path per epoch (the colours, the colour bar's
    range), from a few hundred paths instead of tens of thousands."""
    import matplotlib  # matplotlib on first drawing (module docstring)
    from matplotlib.collections import LineCollection  # matplotlib on first drawing (module docstring)
    from matplotlib.colors import Normalize  # matplotlib on first drawing (module docstring)

    cmap = matplotlib.colormaps[cmap] if isinstance(cmap, str) else cmap
    seg = np.flatnonzero(drawn)
    tseg = np.asarray(tnum, float)[seg]
    if not seg.size:
        lc = LineCollection([], cmap=cmap, **kw)
        lc.set_array(tseg)
        return lc
    norm = Normalize(tseg.min(), tseg.max())
    level = np.minimum((np.asarray(norm(tseg)) * cmap.N).astype(int), cmap.N - 1)  # as Colormap.__call__
    start = np.flatnonzero(np.r_[True, (np.diff(seg) != 1) | (np.diff(level) != 0)])
    stop = np.r_[start[1:], seg.size]
    lines = [np.column_stack([x[seg[a]:seg[b - 1] + 2], y[seg[a]:seg[b - 1] + 2]]) for a, b in zip(start, stop)]
    lc = LineCollection(lines, cmap=cmap, norm=norm, **kw)
    lc.set_array(tseg[start])
    return lc


def plot_track_chart(epochs, path, *, centreline=None, stations=None, gauges=None, landmarks=None,
                     convergence_deg=None, crs_name: str = "", title: str = "", stop_speed: float | None = 0.5) -> None:
    """Track chart at true scale: the boat's track coloured by time over the centreline, km posts, gauges
    and landmarks; an arrow per pass shows its direction, stops of 2 min or more are marked; scale bar and
    grid-north arrow."""
    plt = _pyplot()
    import matplotlib.dates as mdates  # matplotlib on first drawing (module docstring)

    e = epochs[np.isfinite(epochs.x) & np.isfinite(epochs.y)]
    t = _utc(e.time)
    tnum = mdates.date2num(t)
    x, y = e.x.to_numpy(), e.y.to_numpy()
    sec = seconds_since(t, t[0])
    gap = np.r_[False, np.diff(sec) > 10]  # do not draw across outages
    ref_x = np.r_[x, centreline.x if centreline is not None else []]
    ref_y = np.r_[y, centreline.y if centreline is not None else []]
    fig, ax = plt.subplots(figsize=_map_figsize(ref_x, ref_y))
    lc = _time_coloured_track(x, y, tnum, ~gap[1:], cmap="plasma", linewidths=1.6, zorder=4)
    ax.add_collection(lc)
    _draw_reference(ax, centreline, stations, gauges, landmarks)
    npass = max(int(e["pass"].max()), 1)
    for p, grp in e.groupby("pass"):
        if p <= 0 or len(grp) < 40:
            continue
        gx, gy = grp.x.to_numpy(), grp.y.to_numpy()
        for frac in (0.2, 0.8) if npass == 1 else ((p / (npass + 1)),):
            k = int(np.clip(frac * len(grp), 10, len(grp) - 11))
            ax.annotate("", xy=(gx[k + 10], gy[k + 10]), xytext=(gx[k - 10], gy[k - 10]),
                        arrowprops={"arrowstyle": "-|>,head_width=0.45,head_length=0.9", "color": _pass_colour(p),
                                    "lw": 1.4}, zorder=10)
            ax.annotate(f"pass {int(p)}", (gx[k], gy[k]), xytext=(0, 14 if p % 2 else -18), textcoords="offset points",
                        fontsize=9, fontweight="bold", ha="center", color=_pass_colour(p), zorder=10,
                        bbox={"facecolor": "white", "alpha": 0.85, "lw": 0, "pad": 1})
    if stop_speed is not None and "speed_ms" in e:
        for a, b in _runs(np.nan_to_num(e.speed_ms.to_numpy(float), nan=np.inf) < stop_speed):
            if sec[b - 1] - sec[a] >= 120:
                ax.plot(x[a:b].mean(), y[a:b].mean(), "o", ms=7, mfc="white", mec="k", mew=1.2, zorder=11)
                nth = sum(1 for _ in ax.texts if _.get_text().startswith("stop "))
                ax.annotate(f"stop {(sec[b - 1] - sec[a]) / 60:.0f} min\n{str(t[a])[11:16]} UTC",
                            (x[a:b].mean(), y[a:b].mean()), xytext=(6, -24 if nth % 2 == 0 else 10),
                            textcoords="offset points", fontsize=7,
                            zorder=11, bbox={"facecolor": "white", "alpha": 0.8, "lw": 0, "pad": 0.8})
    _km_axes(ax, crs_name)
    _pad_limits(ax, ref_x, ref_y)
    _north_arrow(ax, convergence_deg)
    cb = fig.colorbar(lc, ax=ax, fraction=0.025, pad=0.01)
    cb.ax.yaxis.set_major_formatter(mdates.DateFormatter("%H:%M"))
    cb.set_label(_day_label(e.time))
    if ax.get_legend_handles_labels()[0]:  # an area survey may have nothing labelled (no centreline, no gauges)
        ax.legend(loc="upper center", fontsize=8, framealpha=0.9, ncol=3)
    ax.set_title(title or "Track chart", fontsize=11)
    _fit_map(fig, ax, ref_x, ref_y)
    _scale_bar(ax)
    _save(fig, path)


def velocity_vectors(time, x, y, *, window_s: float = 4.0, accel_window_s: float = 20.0):
    """Velocity (m/s) and acceleration (m/s²) east/north components from positions at ``time``.

    Centred differences over about ``window_s`` (like :func:`riverdepth.position.motion.speed_over_ground`, whose
    magnitude the velocity reproduces); acceleration is the centred difference of the velocity over
    ``accel_window_s`` (longer: differentiating twice amplifies the position noise).
    """
    t = _utc(time)
    t = seconds_since(t, t[0])
    x, y = np.asarray(x, float), np.asarray(y, float)
    n = t.size
    if n < 3:
        z = np.full(n, np.nan)
        return z, z, z, z
    dt = np.median(np.diff(t))

    def diff(a, b, window):
        k = max(1, int(round(window / dt / 2)))
        i0, i1 = np.clip(np.arange(n) - k, 0, n - 1), np.clip(np.arange(n) + k, 0, n - 1)
        span = t[i1] - t[i0]
        with np.errstate(invalid="ignore", divide="ignore"):
            span = np.where((span > 0) & (span <= 2.5 * k * dt), span, np.nan)  # not across GNSS gaps
            return (a[i1] - a[i0]) / span, (b[i1] - b[i0]) / span

    ve, vn = diff(x, y, window_s)
    ae, an = diff(ve, vn, accel_window_s)
    return ve, vn, ae, an


def plot_velocity_vectors(epochs, path, *, centreline=None, gauges=None, stop_speed: float = 0.5,
                          convergence_deg=None, crs_name: str = "", title: str = "") -> None:
    """Velocity vectors along the track (every 2 min, true-scale map), and zooms on the turn(s) and on the
    longest stop with velocity (blue) and acceleration (red) vectors every 10 s."""
    plt = _pyplot()
    e = epochs[np.isfinite(epochs.x) & np.isfinite(epochs.y)].reset_index(drop=True)
    t = _utc(e.time)
    ve, vn, ae, an = velocity_vectors(t, e.x, e.y)
    x, y = e.x.to_numpy(), e.y.to_numpy()
    sec = seconds_since(t, t[0])
    # zoom windows: pass changes and the longest stop
    zooms = []
    passes = e["pass"].to_numpy()
    for i in np.flatnonzero(np.diff(passes) != 0)[:2]:
        if passes[i] > 0 and passes[i + 1] > 0:
            zooms.append(("turn between pass %d and %d" % (passes[i], passes[i + 1]), sec[i] - 240, sec[i] + 240))
    spd = np.hypot(ve, vn)
    stopped = spd < stop_speed
    if stopped.any():
        edges = np.flatnonzero(np.diff(np.r_[0, stopped.astype(int), 0]))
        runs = edges.reshape(-1, 2)
        a, b = runs[np.argmax(runs[:, 1] - runs[:, 0])]
        if b - a > 60 and a > 0 and b < len(sec):
            zooms.append((f"stop of {(sec[b - 1] - sec[a]) / 60:.0f} min", sec[a] - 180, sec[a] + 120))
    zooms = zooms[:2]
    fig = plt.figure(figsize=(14, 9.5))
    gs = fig.add_gridspec(2, max(len(zooms), 1), height_ratios=[1.25, 1])
    ax = fig.add_subplot(gs[0, :])
    _draw_reference(ax, centreline, None, gauges, None)
    ax.plot(x, y, color="0.6", lw=0.6, zorder=3)
    every = np.arange(0, len(x), 120)
    metres_per_ms = 0.8 * 120.0  # an arrow is 0.8 of the distance run between arrows
    q = ax.quiver(x[every], y[every], ve[every], vn[every], angles="xy", scale_units="xy", scale=1.0 / metres_per_ms,
                  width=0.0016, headwidth=4, color="#08519c", zorder=5)
    ax.quiverkey(q, 0.80, 0.06, 2.0, "2 m/s (velocity over ground, every 2 min)", labelpos="E", coordinates="axes",
                 fontproperties={"size": 8})
    _km_axes(ax, crs_name)
    _pad_limits(ax, x, y)
    _scale_bar(ax)
    _north_arrow(ax, convergence_deg)
    ax.set_title(title or "Velocity over ground along the track", fontsize=11)
    for j, (label, t0, t1) in enumerate(zooms):
        az = fig.add_subplot(gs[1, j])
        sel = (sec >= t0) & (sec <= t1)
        az.plot(x[sel], y[sel], color="0.5", lw=0.8)
        k = np.flatnonzero(sel)[::10]
        zspan = max(np.ptp(x[sel]), np.ptp(y[sel]), 50.0)
        vs = zspan / 25.0      # metres on the map per m/s
        asc = zspan / 0.5      # metres on the map per m/s²
        qv = az.quiver(x[k], y[k], ve[k], vn[k], angles="xy", scale_units="xy", scale=1.0 / vs, width=0.004,
                       color="#08519c", label="velocity")
        qa = az.quiver(x[k], y[k], ae[k], an[k], angles="xy", scale_units="xy", scale=1.0 / asc, width=0.004,
                       color="#cb181d", label="acceleration")
        az.quiverkey(qv, 0.1, 1.04, 1.0, "1 m/s", labelpos="E", coordinates="axes", fontproperties={"size": 7})
        az.quiverkey(qa, 0.55, 1.04, 0.05, "0.05 m/s²", labelpos="E", coordinates="axes", fontproperties={"size": 7})
        _km_axes(az, "")
        az.xaxis.set_major_locator(plt.MaxNLocator(4))
        az.yaxis.set_major_locator(plt.MaxNLocator(5))
        az.xaxis.set_major_formatter(plt.FuncFormatter(lambda v, _: f"{v:,.0f}"))
        az.yaxis.set_major_formatter(plt.FuncFormatter(lambda v, _: f"{v:,.0f}"))
        az.set_xlabel("easting (m)")
        az.set_ylabel("northing (m)")
        _pad_limits(az, x[sel], y[sel], 0.12)
        _scale_bar(az)
        _north_arrow(az, None, loc=(0.93, 0.78))
        tt = t[sel]
        az.set_title(f"{label}: {str(tt[0])[11:16]}–{str(tt[-1])[11:16]} UTC, vectors every 10 s", fontsize=9,
                     pad=18)
    fig.tight_layout()
    _save(fig, path)


def _relief_reach(grid, length_m: float = 4000.0) -> tuple[float, float]:
    """The ``length_m`` reach of chainage where the gridded depth varies most (max − min)."""
    on = np.isfinite(grid.bands["depth_cd_m"]) & np.isfinite(grid.chainage_m)
    s, z = grid.chainage_m[on], grid.bands["depth_cd_m"][on]
    if s.size == 0:
        return 0.0, length_m
    b = 250.0
    k = np.floor((s - s.min()) / b).astype(int)
    nb = k.max() + 1
    hi = np.full(nb, -np.inf)
    lo = np.full(nb, np.inf)
    np.maximum.at(hi, k, z)
    np.minimum.at(lo, k, z)
    w = max(1, int(length_m / b))

    relief = maximum_filter1d(hi, w, origin=-(w // 2)) - minimum_filter1d(lo, w, origin=-(w // 2))
    relief[~np.isfinite(relief)] = -1
    start = s.min() + b * int(np.argmax(relief[: max(1, nb - w + 1)]))
    return float(start), float(start + length_m)


def plot_bed_map(grid, path, *, soundings=None, contours=None, sections=None, chainage_range=None, centreline=None,
                 convergence_deg=None, crs_name: str = "", title: str = "") -> None:
    """True-scale map of the gridded depth below CD over a reach (``chainage_range`` m; default the 4 km
    where the bed varies most), with contours, soundings, cross-section lines; cells interpolated between
    passes are faded."""
    plt = _pyplot()
    cmap, norm = _depth_cmap()
    z = grid.bands["depth_cd_m"]
    s = grid.chainage_m
    area = not np.isfinite(s).any()  # an area survey: no chainage, the whole grid
    lo, hi = (0.0, 0.0) if area else chainage_range if chainage_range is not None else _relief_reach(grid)
    inreach = np.isfinite(z) & np.isfinite(s) & (s >= lo) & (s <= hi)
    if not inreach.any():
        inreach = np.isfinite(z)
    rows, cols = np.nonzero(inreach)
    r0, r1, c0, c1 = rows.min(), rows.max() + 1, cols.min(), cols.max() + 1
    t = grid.transform
    extent = (t.c + c0 * t.a, t.c + c1 * t.a, t.f + r1 * t.e, t.f + r0 * t.e)
    cov = grid.bands["coverage"]
    sub = np.where(inreach, z, np.nan)[r0:r1, c0:c1]
    interp = (cov == 2)[r0:r1, c0:c1]
    fig, ax = plt.subplots(figsize=_map_figsize([extent[0], extent[1]], [extent[2], extent[3]], width=13.0,
                                                frac=0.02))
    im = ax.imshow(np.ma.masked_invalid(np.where(interp, np.nan, sub)), extent=extent, cmap=cmap, norm=norm,
                   interpolation="nearest", zorder=2)
    ax.imshow(np.ma.masked_invalid(np.where(interp, sub, np.nan)), extent=extent, cmap=cmap, norm=norm,
              interpolation="nearest", alpha=0.6, zorder=2)
    if contours is not None and len(contours):
        for r in contours.itertuples():
            xy = np.asarray(r.geometry.coords)
            keep = (xy[:, 0] >= extent[0]) & (xy[:, 0] <= extent[1]) & (xy[:, 1] >= extent[2]) & (xy[:, 1] <= extent[3])
            if keep.sum() >= 2:
                major = abs(r.depth_m % 5) < 1e-9
                ax.plot(np.where(keep, xy[:, 0], np.nan), np.where(keep, xy[:, 1], np.nan), color="#1d2733",
                        lw=1.0 if major else 0.45, alpha=0.8, zorder=4)
    if soundings is not None and len(soundings):
        sx, sy = soundings.x.to_numpy(), soundings.y.to_numpy()
        ok = (sx >= extent[0]) & (sx <= extent[1]) & (sy >= extent[2]) & (sy <= extent[3])
        ax.plot(sx[ok][::5], sy[ok][::5], ".", ms=0.8, color="k", alpha=0.5, zorder=5,
                label="soundings (every 5th)")
    if sections is not None and len(sections):
        for r in sections.itertuples():
            xy = np.asarray(r.geometry.coords)
            if lo - 10 <= r.chainage_m <= hi + 10:
                ax.plot(xy[:, 0], xy[:, 1], "k-.", lw=1.0, zorder=6)
                ax.annotate(r.label, xy[0], xytext=(4, 4), textcoords="offset points", fontsize=8, zorder=7,
                            bbox={"facecolor": "white", "alpha": 0.8, "lw": 0, "pad": 0.8})
    if centreline is not None:
        ax.plot(centreline.x, centreline.y, ls="--", lw=0.7, color="#1b4f8a", zorder=4, label="centreline")
    _km_axes(ax, crs_name)
    _pad_limits(ax, [extent[0], extent[1]], [extent[2], extent[3]], 0.02)
    _north_arrow(ax, convergence_deg)
    _depth_colorbar(fig, im, ax, fraction=0.03, pad=0.01)
    from matplotlib.patches import Patch  # matplotlib on first drawing (module docstring)

    handles, labels = ax.get_legend_handles_labels()
    handles.append(Patch(facecolor=DEPTH_COLOURS[6], alpha=0.6, edgecolor="none"))
    labels.append("faded: interpolated between " + ("lines" if area else "passes"))
    ax.legend(handles, labels, loc="lower right", fontsize=8, framealpha=0.9, markerscale=8)
    if area:
        where = ""
    else:
        drawn = s[inreach & np.isfinite(s)]  # the chainage actually on the map (the reach may be longer than the data)
        lo, hi = (max(lo, float(drawn.min())), min(hi, float(drawn.max()))) if drawn.size else (lo, hi)
        where = f", chainage km {max(lo, 0) / 1000:.1f}–{hi / 1000:.1f}"
    ax.set_title(title or f"Bed surface{where} (contours every "
                 f"{grid.params.contour_interval_m:g} m, thick every 5 m)", fontsize=11)
    _fit_map(fig, ax, [extent[0], extent[1]], [extent[2], extent[3]], 0.02)
    _scale_bar(ax)
    _save(fig, path)


def _sn_image(grid, ds: float, dn: float):
    """The gridded depth and coverage resampled onto a regular (chainage, offset) lattice."""
    on = np.isfinite(grid.bands["depth_cd_m"]) & np.isfinite(grid.chainage_m)
    s, n = grid.chainage_m[on], grid.offset_m[on]
    z, cov = grid.bands["depth_cd_m"][on].astype(float), grid.bands["coverage"][on].astype(float)
    s0, n0 = np.floor(s.min() / ds) * ds, np.floor(n.min() / dn) * dn
    i, j = ((n - n0) / dn).astype(int), ((s - s0) / ds).astype(int)
    shape = (i.max() + 1, j.max() + 1)
    flat = i * shape[1] + j
    cnt = np.bincount(flat, minlength=shape[0] * shape[1]).reshape(shape)
    zs = np.bincount(flat, weights=z, minlength=cnt.size).reshape(shape)
    cs = np.bincount(flat, weights=cov, minlength=cnt.size).reshape(shape)
    # fill the holes the resampling leaves (a lattice bin between two grid cells) from the 3 × 3 neighbours
    valid = (cnt > 0).astype(float)
    with np.errstate(invalid="ignore", divide="ignore"):
        zm, cm = zs / cnt, cs / cnt
        nb = uniform_filter(valid, 3, mode="constant")
        fz = uniform_filter(np.where(cnt > 0, zm, 0.0), 3, mode="constant") / nb
        fc = uniform_filter(np.where(cnt > 0, cm, 0.0), 3, mode="constant") / nb
    hole = (cnt == 0) & (nb >= 4 / 9)
    zm = np.where(cnt > 0, zm, np.where(hole, fz, np.nan))
    cm = np.where(cnt > 0, cm, np.where(hole, fc, np.nan))
    return zm, cm, (s0, s0 + shape[1] * ds, n0, n0 + shape[0] * dn)


def plot_bed_strip(grid, path, *, rows: int | None = None, title: str = "") -> None:
    """The gridded depth in channel coordinates: chainage along, offset across (a straightened river, not a
    map: the offset axis is exaggerated), in rows of equal chainage; interpolated cells faded."""
    plt = _pyplot()
    cmap, norm = _depth_cmap()
    cell = grid.params.cell_m
    if not np.isfinite(grid.bands["depth_cd_m"]).any():
        return
    zm, cm, (s0, s1, n0, n1) = _sn_image(grid, cell, cell)
    rgba = cmap(norm(np.ma.masked_invalid(zm)))
    rgba[..., 3] = np.where(np.isfinite(zm), np.where(cm > 1.5, 0.6, 1.0), 0.0)
    km0, km1 = np.floor(s0 / 1000.0), np.ceil(s1 / 1000.0)
    rows = rows or int(min(6, max(1, np.ceil((km1 - km0) / 10.0))))
    step = (km1 - km0) / rows
    fig, axes = plt.subplots(rows, 1, figsize=(14, 1.75 * rows + 1.2), squeeze=False)
    for k, ax in enumerate(axes[:, 0]):
        a, b = km0 + k * step, km0 + (k + 1) * step
        ax.imshow(rgba, extent=(s0 / 1000, s1 / 1000, n0, n1), origin="lower", aspect="auto",
                  interpolation="nearest")
        ax.set_xlim(a, b)
        ax.set_ylim(n0 - 10, n1 + 10)
        ax.axhline(0, color="#1b4f8a", ls="--", lw=0.6)
        ax.set_ylabel("offset (m)", fontsize=8)
        ax.tick_params(labelsize=8)
        ax.grid(alpha=0.25, lw=0.5)
    bbox = axes[0, 0].get_window_extent()
    ex = (step * 1000 / bbox.width) / ((n1 - n0 + 20) / bbox.height)
    axes[0, 0].text(0.995, 1.02, f"offset exaggerated ×{ex:.0f}", transform=axes[0, 0].transAxes, ha="right",
                    fontsize=7.5, color="0.3")
    axes[-1, 0].set_xlabel("chainage from the mouth (km); offset + = left of the centreline facing upstream")
    import matplotlib.cm as mcm  # matplotlib on first drawing (module docstring)

    sm = mcm.ScalarMappable(norm=norm, cmap=cmap)
    fig.suptitle(title or f"Bed surface in channel coordinates ({cell:g} m cells; faded: interpolated between "
                 "passes)", fontsize=11)
    fig.tight_layout(rect=(0, 0, 0.92, 1))
    cax = fig.add_axes((0.93, 0.12, 0.012, 0.76))
    cb = fig.colorbar(sm, cax=cax, extend="both", ticks=DEPTH_BOUNDS[1:-1])
    cb.set_label("depth below chart datum (m); below 0: dries", fontsize=8)
    cb.ax.invert_yaxis()
    cb.ax.tick_params(labelsize=8)
    _save(fig, path)


# ------------------------------------------------------------------------------------------- time series


def _shade_runs(ax, t, mask, **kw) -> None:
    mask = np.asarray(mask, bool)
    if not mask.any():
        return
    edges = np.flatnonzero(np.diff(np.r_[0, mask.astype(int), 0])).reshape(-1, 2)
    for k, (a, b) in enumerate(edges):
        ax.axvspan(t[a], t[min(b, len(t) - 1)], **({**kw, "label": kw.get("label") if k == 0 else None}))


def _gnss_gaps(ax, t, max_gap_s: float, label: bool = True) -> None:
    sec = seconds_since(t, t[0])
    for k, i in enumerate(np.flatnonzero(np.diff(sec) > max_gap_s)):
        ax.axvspan(t[i], t[i + 1], color="#fcbba1", alpha=0.8, lw=0,
                   label=f"no GNSS (> {max_gap_s:g} s gap)" if (k == 0 and label) else None)


def plot_speed_heading(epochs, path, *, stop_speed: float = 0.5, max_gap_s: float = 3.0, title: str = "") -> None:
    """Speed over ground (m/s and knots) and heading against time, passes coloured, stops and GNSS gaps shaded."""
    plt = _pyplot()
    e = epochs.sort_values("time")
    t = _utc(e.time)
    spd, hdg, passes = e.speed_ms.to_numpy(float), e.heading_deg.to_numpy(float), e["pass"].to_numpy()
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(13, 6.8), sharex=True)
    stopped = np.nan_to_num(spd, nan=np.inf) < stop_speed
    for ax in (a1, a2):
        _shade_runs(ax, t, stopped, color="0.85", lw=0, label=f"stopped (< {stop_speed:g} m/s)")
        _gnss_gaps(ax, t, max_gap_s, label=ax is a1)
    for p in np.unique(passes):
        sel = passes == p
        c = _pass_colour(p)
        name = f"pass {p}" if p > 0 else "not on a pass"
        a1.plot(t[sel], np.where(sel, spd, np.nan)[sel], ".", ms=1.2, color=c, label=name)
        a2.plot(t[sel], hdg[sel], ".", ms=1.2, color=c)
    a1.set_ylabel("speed over ground (m/s)")
    a1.set_ylim(bottom=0)
    kn = a1.secondary_yaxis("right", functions=(lambda v: v * 3600 / 1852, lambda v: v * 1852 / 3600))
    kn.set_ylabel("knots")
    a1.grid(alpha=0.3)
    a1.legend(fontsize=8, loc="lower left", bbox_to_anchor=(0.0, 1.01), ncol=6, markerscale=6, frameon=False)
    sec = seconds_since(t, t[0])
    for a, b in _runs(stopped):
        if sec[b - 1] - sec[a] >= 120:
            a1.annotate(f"stop {(sec[b - 1] - sec[a]) / 60:.0f} min", (t[a], 0.3), xytext=(2, 0),
                        textcoords="offset points", fontsize=7, color="0.25")
    a2.set_ylabel("heading (° grid)")
    a2.set_ylim(0, 360)
    a2.set_yticks(range(0, 361, 45))
    a2.grid(alpha=0.3)
    _time_axis(a2, _day_label(e.time))
    fig.suptitle(title or "Speed over ground and heading", fontsize=11)
    fig.tight_layout()
    _save(fig, path)


def plot_water_level(soundings, path, *, cd_profile=None, max_gap_s: float = 3.0, title: str = "") -> None:
    """GNSS water surface against the modelled tide at the boat, both as ellipsoidal heights: the tide is
    lifted by the chart-datum height at the boat's chainage (the passes' mean CD-height profile, or the
    day's median without one). Below: the residual GNSS − (tide + CD height) per pass."""
    plt = _pyplot()
    s = soundings[[c for c in ("time", "water_surface_m", "tide_m", "tide_uncertainty_m", "chainage_m", "pass")
                   if c in soundings]]  # only the columns drawn: a row selection of all of them costs more
    s = s[np.isfinite(s.water_surface_m) & np.isfinite(s.tide_m)].sort_values("time")
    s = s.iloc[::5]  # 1 Hz is plenty
    if not len(s):
        _plot_tide_only(soundings, path, title=title)
        return
    t = _utc(s.time)
    surface, tide = s.water_surface_m.to_numpy(float), s.tide_m.to_numpy(float)
    if cd_profile is not None and len(cd_profile):
        prof = cd_profile.groupby("chainage_m").cd_height_m_median.mean()
        cd = np.interp(s.chainage_m.to_numpy(float), prof.index.to_numpy(), prof.to_numpy())
        how = "CD height at the boat's chainage (mean of the passes' profiles)"
    else:
        cd = np.full(len(s), float(np.nanmedian(surface - tide)) if len(s) else 0.0)
        how = f"the day's median CD height ({cd[0]:.2f} m)" if len(s) else "0"
    model = tide + cd
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(13, 7), sharex=True, gridspec_kw={"height_ratios": [1.7, 1]})
    passes = s["pass"].to_numpy()
    sec = seconds_since(t, t[0])
    u = s.tide_uncertainty_m.to_numpy(float) if "tide_uncertainty_m" in s else np.full(len(s), np.nan)
    k = _m4(sec, (model, model - u, model + u), _lattice(fig)[0])  # the pixels' worth of the curve and band
    a1.plot(t[k], model[k], color="k", lw=1.0, label=f"modelled tide at the boat + {how}")
    if np.isfinite(u).any():
        a1.fill_between(t[k], (model - u)[k], (model + u)[k], color="k", alpha=0.12, lw=0, label="tide ±1σ")
    a2.axhspan(-0.05, 0.05, color="0.88", lw=0, label="±0.05 m")
    resid = surface - model
    on1 = _thin(sec, surface, passes, cells=_lattice(fig))  # the dots the pixels can show (a million pings)
    on2 = _thin(sec, resid, passes, cells=_lattice(fig))
    for p in np.unique(passes):
        name = f"pass {p}" if p > 0 else "not on a pass"
        k1, k2 = on1[passes[on1] == p], on2[passes[on2] == p]
        a1.plot(t[k1], surface[k1], ".", ms=1.2, color=_pass_colour(p), label=f"GNSS water surface, {name}")
        a2.plot(t[k2], resid[k2], ".", ms=1.2, color=_pass_colour(p), label=name)
    for ax in (a1, a2):
        _gnss_gaps(ax, t, max(max_gap_s, 5.0), label=ax is a1)
        ax.grid(alpha=0.3)
    a2.axhline(0, color="0.3", lw=0.8)
    a1.set_ylabel("height (m, ellipsoidal)")
    a1.legend(fontsize=8, loc="best", markerscale=6, framealpha=0.9)
    a2.set_ylabel("GNSS − model (m)")
    a2.legend(fontsize=7, loc="upper left", markerscale=6, ncol=4, framealpha=0.9)
    a2.text(0.99, 0.04, "where the passes disagree the tide model is off in time or height", ha="right",
            transform=a2.transAxes, fontsize=7.5, color="0.3")
    _time_axis(a2, _day_label(s.time))
    a1.set_title(title or "Water surface from GNSS against the modelled tide at the boat", fontsize=11)
    fig.tight_layout()
    _save(fig, path)


def _plot_tide_only(soundings, path, *, title: str = "") -> None:
    """The water-level figure of a day without GNSS heights (NMEA positions only): the tide applied at the
    boat (±1σ) and a note that the water surface was not measured. Raises when there is no tide either."""
    s = soundings[np.isfinite(soundings.tide_m)].sort_values("time").iloc[::5]
    if not len(s):
        raise ValueError("no GNSS water surface and no tide at any sounding: nothing to draw")
    plt = _pyplot()
    t = _utc(s.time)
    tide = s.tide_m.to_numpy(float)
    fig, ax = plt.subplots(figsize=(13, 5))
    ax.plot(t, tide, color="k", lw=1.2, label="tide applied at the boat (m above CD)")
    u = s.tide_uncertainty_m.to_numpy(float) if "tide_uncertainty_m" in s else np.full(len(s), np.nan)
    if np.isfinite(u).any():
        ax.fill_between(t, tide - u, tide + u, color="k", alpha=0.12, lw=0, label="±1σ")
    lo, hi = np.nanmin(tide - np.nan_to_num(u)), np.nanmax(tide + np.nan_to_num(u))
    ax.set_ylim(lo - 0.2 - 0.1 * (hi - lo), hi + 0.2 + 0.1 * (hi - lo))
    ax.text(0.5, 0.06, "no GNSS heights in this survey: the water surface is not measured, so it cannot be "
            "checked against the tide", transform=ax.transAxes, ha="center", fontsize=9, color="0.25",
            bbox={"facecolor": "#fff7e6", "edgecolor": "0.7", "pad": 4})
    ax.set_ylabel("level (m above chart datum)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="upper left", framealpha=0.9)
    _time_axis(ax, _day_label(s.time))
    ax.set_title(title or "Tide at the boat", fontsize=11)
    fig.tight_layout()
    _save(fig, path)


def plot_gauge_tides(tide, gauges, path, *, start, end, approach=None, title: str = "") -> None:
    """Tide curve (sine half-waves between the tabulated extremes) at each gauge over the survey day, the
    extremes marked, and the time each pass came closest to the gauge (with the distance)."""
    plt = _pyplot()
    start, end = _utc([start, end])
    pad = np.timedelta64(90, "m")
    t = np.arange(start - pad, end + pad, np.timedelta64(2, "m")).astype("datetime64[ns]")
    n = max(len(gauges), 1)
    fig, axes = plt.subplots(n, 1, figsize=(13, 1.9 * n + 1.3), sharex=True, squeeze=False)
    for ax, g in zip(axes[:, 0], gauges):
        h = tide.at_gauge(g.name, t) if tide is not None else np.full(t.size, np.nan)
        ax.axvspan(start, end, color="#deebf7", lw=0, label="survey")
        ax.plot(t, h, color="k", lw=1.2, label="tide (half-waves)")
        gt = np.asarray(g.times, "datetime64[ns]")
        sel = (gt >= t[0]) & (gt <= t[-1])
        for tt, hh, kk in zip(gt[sel], np.asarray(g.heights)[sel], np.asarray(g.kinds)[sel]):
            ax.plot(tt, hh, "o", ms=4, color="#08519c" if kk == "HW" else "#a50f15")
            ax.annotate(f"{kk} {hh:.2f} m {str(tt)[11:16]}", (tt, hh), xytext=(0, 5 if kk == "HW" else -11),
                        textcoords="offset points", ha="center", fontsize=6.5)
        lo, hi = np.nanmin(h), np.nanmax(h)
        ax.set_ylim(lo - 0.45 * (hi - lo) - 0.1, hi + 0.55 * (hi - lo) + 0.1)
        if approach is not None and len(approach):
            rows = approach[approach["target"] == g.name]
            times = _utc(rows["time_utc"])
            for j, (tt, r) in enumerate(zip(times, rows.to_dict("records"))):
                c = _pass_colour(r["pass"])
                ax.axvline(tt, color=c, lw=1.4, ls=":" if r["at_pass_end"] else "-")
                lvl = tide.at_gauge(g.name, np.array([tt]))[0] if tide is not None else np.nan
                ax.plot(tt, lvl, "D", ms=5, color=c, zorder=5)
                note = " (pass end)" if r["at_pass_end"] else ""
                ax.annotate(f"pass {r['pass']}: {str(tt)[11:16]} UTC, {r['distance_m']:.0f} m off, tide {lvl:.2f} m{note}",
                            (tt, 1.0),
                            xycoords=("data", "axes fraction"), xytext=(3, -3 - 10 * j), textcoords="offset points",
                            fontsize=7, va="top", color=c,
                            bbox={"facecolor": "white", "alpha": 0.75, "lw": 0, "pad": 0.5})
        ax.set_ylabel(f"{g.name}\n(m above {g.datum})", fontsize=9)
        ax.grid(alpha=0.3)
    axes[0, 0].legend(fontsize=7, loc="lower right", framealpha=0.9)
    _time_axis(axes[-1, 0], _day_label([start, end]))
    fig.suptitle((title or "Tide at the gauges and the boat's closest approach per pass")
                 + "\n◆ and vertical lines: closest approach of each pass (dotted: only at the end of the pass)",
                 fontsize=10)
    fig.tight_layout()
    _save(fig, path)


# ------------------------------------------------------------------------------------------- cross-sections


def plot_cross_sections(profiles, path, *, soundings=None, title: str = "") -> None:
    """Depth below CD across the river at each cross-section: the gridded surface with its 95 %
    uncertainty band (dashed where interpolated between passes) and the soundings within a few metres
    of chainage, per pass. Drawn looking downstream (true left bank on the left)."""
    plt = _pyplot()
    chains = sorted(profiles["chainage_m"].unique()) if len(profiles) else []
    if not chains:
        fig, ax = plt.subplots(figsize=(8, 3))
        ax.text(0.5, 0.5, "no cross-section crosses the gridded surface", ha="center", transform=ax.transAxes)
        ax.set_axis_off()
        _save(fig, path)
        return
    ncol = 2 if len(chains) > 1 else 1
    nrow = int(np.ceil(len(chains) / ncol))
    fig, axes = plt.subplots(nrow, ncol, figsize=(13, 3.0 * nrow + 0.8), squeeze=False)
    for ax, ch in zip(axes.ravel(), chains):
        pr = profiles[profiles["chainage_m"] == ch].sort_values("offset_m")
        n, d, u = pr.offset_m.to_numpy(), pr.depth_cd_m.to_numpy(float), pr.uncertainty_m.to_numpy(float)
        interp = pr.coverage.to_numpy() == 2
        ax.fill_between(n, d - u, d + u, color="#9ecae1", alpha=0.5, lw=0, label="gridded ± 95 % uncertainty")
        ax.plot(n, d, color="#08306b", lw=1.1, ls="--", label="gridded, interpolated between passes")
        ax.plot(n, np.where(~interp, d, np.nan), color="#08306b", lw=1.8, label="gridded, surveyed corridor")
        if soundings is not None and len(soundings):
            near = soundings[soundings["section_m"] == ch]
            for p, grp in near.groupby("pass"):
                ax.plot(grp.offset_m, grp.depth_cd_m, ".", ms=3, color=_pass_colour(p), label=f"soundings, pass {p}")
        ax.invert_yaxis()
        ax.axhline(0, color="0.4", lw=0.7)
        ax.grid(alpha=0.3)
        ax.set_title(f"chainage {ch / 1000:.2f} km", fontsize=9)
        ax.set_ylabel("depth below CD (m)", fontsize=8)
        ax.tick_params(labelsize=8)
        ax.text(0.01, 0.02, "◄ true left bank", transform=ax.transAxes, fontsize=7, color="0.3")
        ax.text(0.99, 0.02, "true right bank ►", transform=ax.transAxes, fontsize=7, color="0.3", ha="right")
    for ax in axes.ravel()[len(chains):]:
        ax.set_axis_off()
    for ax in axes[-1, :]:
        ax.set_xlabel("offset from the centreline (m; + = left facing upstream)", fontsize=8)
    handles = {}
    for ax in axes.ravel():
        for h, lab in zip(*ax.get_legend_handles_labels()):
            handles.setdefault(lab, h)
    fig.suptitle(title or "Cross-sections, looking downstream", fontsize=11)
    fig.tight_layout(rect=(0, 0.05, 1, 1))
    fig.legend(list(handles.values()), list(handles), loc="lower center", ncol=5, fontsize=8, markerscale=2,
               frameon=False)
    _save(fig, path)


def plot_tide_day(source, path, *, date=None, places=None, step_min: float = 5.0) -> Path:
    """Draw the level at each gauge of a tide source (and at each :class:`riverdepth.tide.query.Place`) over one
    UTC day; write ``path`` (PNG/PDF/SVG). For ``riverdepth tide plot``."""
    plt = _pyplot()
    day = day_of(source, date)
    t = day.astype("datetime64[ns]") + np.arange(0, 24 * 60 + 1, step_min).astype("timedelta64[m]")
    gauges = [source] if isinstance(source, GaugeSource) else list(source.sources)
    chain = [math.nan] if isinstance(source, GaugeSource) else list(source.chainages_m)
    fig, ax = plt.subplots(figsize=(11, 5.5), constrained_layout=True)
    x = t.astype("datetime64[m]").astype(object)
    for g, c in zip(gauges, chain):
        lev = g.level(t)
        label = f"{g.name} ({g.method}" + (f", {c / 1000:.1f} km" if math.isfinite(c) else "") + ")"
        line, = ax.plot(x, lev, lw=1.4, label=label)
        if g.method != "constant":
            try:
                te, he, ke = g.extremes(t[0], t[-1])
            except TideError:
                te = np.zeros(0, "datetime64[ns]")
            if te.size:
                ax.plot(te.astype("datetime64[m]").astype(object), he, "o", ms=4, color=line.get_color())
    for p in places or []:
        if isinstance(source, RiverTide):
            r = source.level(p.chainage_m, t)
            line, = ax.plot(x, r.level_m, "k--", lw=1.6, label=f"at {p.text}")
            ax.fill_between(x, r.level_m - r.uncertainty_m, r.level_m + r.uncertainty_m, color="k", alpha=0.12,
                            lw=0, label="±1 σ")
    datum = gauges[0].datum or "datum"
    ax.set_xlabel(f"{np.datetime_as_string(day)} (UTC)")
    ax.set_ylabel(f"level (m above {datum})")
    title = getattr(source, "origin", "") or getattr(source, "source", "")
    ax.set_title(f"Tide {Path(title).name if title else ''}: curves at the gauges (dots: high/low waters)", fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="best")
    import matplotlib.dates as mdates  # matplotlib on first drawing (module docstring)

    ax.xaxis.set_major_formatter(mdates.DateFormatter("%H:%M"))
    path = Path(path)
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=120, format=path.suffix.lstrip(".").lower() or "png")
    plt.close(fig)
    return path
