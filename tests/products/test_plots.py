"""Tests of riverdepth.products.plots: every figure is drawn from small synthetic inputs; map helpers and the
velocity/acceleration vectors are checked against analytic answers."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pandas as pd
import pytest

from riverdepth.products import plots
from riverdepth.products.styles import DEPTH_BOUNDS, DEPTH_COLOURS
from riverdepth.centreline.line import Centreline
from tests.images import ink, saved_from

T0 = np.datetime64("2026-03-14T00:00:00", "ns")


def written(path, fig, min_ink=0.02):
    """``path`` is the PNG of ``fig``: its pixel size is the figure's at the plots' dpi, and it is drawn on."""
    assert saved_from(path, fig, plots._DPI), path
    assert ink(path) > min_ink, path


def lines(ax, **match):
    """The axis's Line2D artists whose properties match, e.g. marker=".", linestyle="--"."""
    return [ln for ln in ax.lines if all(getattr(ln, f"get_{k}")() == v for k, v in match.items())]


def texts(ax):
    return [tx.get_text() for tx in ax.texts]


def as_ns(values):
    """Line x data (datetime64 or matplotlib date numbers) as datetime64[ns]."""
    import matplotlib.dates as mdates

    v = np.asarray(values)
    if np.issubdtype(v.dtype, np.datetime64):
        return v.astype("datetime64[ns]")
    return np.array([np.datetime64(d.replace(tzinfo=None), "ns") for d in mdates.num2date(v.astype(float))])


@pytest.fixture(scope="module")
def day():
    """A boat going east 2 km, stopping 5 min, coming back 60 m further north; a straight centreline."""
    x = np.r_[np.arange(0, 2000, 2.0), np.full(300, 2000.0), np.arange(2000, 0, -2.0)]
    y = np.r_[np.zeros(1000), np.zeros(300), np.full(1000, 60.0)]
    n = x.size
    t = T0 + (np.arange(n) * 1e9).astype("timedelta64[ns]")
    speed = np.r_[np.full(1000, 2.0), np.zeros(300), np.full(1000, 2.0)]
    heading = np.r_[np.full(1000, 90.0), np.full(300, 90.0), np.full(1000, 270.0)]
    passes = np.r_[np.ones(1300, int), np.full(1000, 2)]
    epochs = pd.DataFrame({"time": t, "x": x + 500000, "y": y + 9900000, "speed_ms": speed, "heading_deg": heading,
                           "pass": passes, "chainage_m": x})
    cl = Centreline([499900, 502100], [9900030, 9900030], "EPSG:32750")
    return epochs, cl


def test_velocity_vectors_straight_and_circle():
    """Constant velocity (2, −1) m/s → exactly that, acceleration 0; a 100 m circle at 2 m/s → centripetal
    acceleration v²/r = 0.04 m/s² pointing at the centre (within 2 %)."""
    t = T0 + (np.arange(200) * 1e9).astype("timedelta64[ns]")
    ve, vn, ae, an = plots.velocity_vectors(t, 2.0 * np.arange(200), -1.0 * np.arange(200))
    assert np.allclose(ve[20:-20], 2.0) and np.allclose(vn[20:-20], -1.0)
    assert np.allclose(ae[20:-20], 0.0, atol=1e-12)
    w = 2.0 / 100.0
    ang = w * np.arange(600)
    x, y = 100 * np.cos(ang), 100 * np.sin(ang)
    t = T0 + (np.arange(600) * 1e9).astype("timedelta64[ns]")
    ve, vn, ae, an = plots.velocity_vectors(t, x, y, window_s=2.0, accel_window_s=2.0)
    k = slice(50, -50)
    assert np.hypot(ve, vn)[k] == pytest.approx(2.0, rel=0.01)
    assert np.hypot(ae, an)[k] == pytest.approx(0.04, rel=0.02)
    assert np.allclose((ae * x + an * y)[k] / (np.hypot(ae, an) * 100)[k], -1.0, atol=1e-3)  # towards the centre


def test_map_helpers():
    """Round scale-bar lengths; limits widened to the axes' shape so that the map is at true scale;
    lines broken at gaps."""
    assert plots._nice_length(5234.0) == 1000.0 and plots._nice_length(47000.0) == 10000.0
    assert plots._nice_length(900.0) == 200.0
    plt = plots._pyplot()
    fig, ax = plt.subplots(figsize=(10, 4))
    plots._pad_limits(ax, [0, 1000], [0, 100])
    (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
    w, h = fig.get_size_inches() * np.array(ax.get_position().size)
    assert (y1 - y0) / (x1 - x0) == pytest.approx(h / w)
    plt.close(fig)
    x, y = plots._break_gaps([0, 1, 2, 5, 6], [1, 1, 1, 1, 1], step=1.0)
    assert np.isnan(x[3]) and x.size == 6 and np.isnan(y[3])


def test_track_chart_draws_the_track_and_references(day, tmp_path, drawn_figures):
    """Track chart: the track coloured by time, each epoch step in the colour of its time (drawn as one polyline
    per run of steps on one colour of the map), over the centreline, the 5-km posts and the gauge; each pass is
    labelled and the 5-min stop is marked at its mean position."""
    import matplotlib.dates as mdates

    epochs, cl = day
    gauges = pd.DataFrame({"name": ["G1"], "x": [501000.0], "y": [9900100.0]})
    st = pd.DataFrame({"x": [500000.0, 501000.0, 500500.0], "y": [9900030.0] * 3, "chainage_m": [0.0, 5000.0, 2500.0]})
    plots.plot_track_chart(epochs, tmp_path / "t.png", centreline=cl, stations=st, gauges=gauges,
                           convergence_deg=0.01, crs_name="UTM zone 50S")
    (fig,) = drawn_figures
    written(tmp_path / "t.png", fig)
    ax = fig.axes[0]
    xy = epochs[["x", "y"]].to_numpy()
    (lc,) = [c for c in ax.collections if type(c).__name__ == "LineCollection"]
    runs = lc.get_segments()
    assert 1 < len(runs) <= lc.cmap.N
    # the runs go through every epoch in order, one after the other (no gap > 10 s in this day)
    np.testing.assert_allclose(np.concatenate([runs[0]] + [r[1:] for r in runs[1:]]), xy)
    # each step in the colour of its time, on the colour bar's range of the steps' times
    t_step = mdates.date2num(epochs.time.to_numpy()[:-1])
    assert (lc.norm.vmin, lc.norm.vmax) == (t_step.min(), t_step.max())
    run_of_step = np.repeat(np.arange(len(runs)), [len(r) - 1 for r in runs])
    np.testing.assert_array_equal(lc.cmap(lc.norm(lc.get_array()))[run_of_step], lc.cmap(lc.norm(t_step)))
    (centre,) = lines(ax, linestyle="--")
    np.testing.assert_allclose(centre.get_xydata(), np.column_stack([cl.x, cl.y]))
    (posts,) = lines(ax, marker="s")
    np.testing.assert_allclose(posts.get_xydata(), [[500000.0, 9900030.0], [501000.0, 9900030.0]])  # not km 2.5
    (gauge,) = lines(ax, marker="^")
    np.testing.assert_allclose(gauge.get_xydata(), [[501000.0, 9900100.0]])
    (stop,) = lines(ax, marker="o")
    np.testing.assert_allclose(stop.get_xydata(), [[502000.0, 9900000.0]])
    labels = texts(ax)
    assert {"km 0", "km 5", "G1", "pass 1", "pass 2", "stop 5 min\n00:16 UTC"} <= set(labels), labels
    assert ax.get_title() == "Track chart"


def test_speed_heading_figure_plots_each_pass(day, tmp_path, drawn_figures):
    """Speed and heading against time, one series per pass holding exactly that pass's epochs; the stop is
    shaded and labelled."""
    import matplotlib.dates as mdates

    epochs, _ = day
    plots.plot_speed_heading(epochs, tmp_path / "s.png")
    (fig,) = drawn_figures
    written(tmp_path / "s.png", fig)
    a1, a2 = fig.axes[:2]
    for ax, column in ((a1, "speed_ms"), (a2, "heading_deg")):
        series = lines(ax, marker=".")
        assert len(series) == 2
        for p, ln in zip((1, 2), series):
            sel = epochs[epochs["pass"] == p]
            assert np.array_equal(as_ns(ln.get_xdata()), sel.time.to_numpy("datetime64[ns]"))
            np.testing.assert_allclose(ln.get_ydata(), sel[column].to_numpy())
    assert "stop 5 min" in texts(a1)
    (shade,) = [p for p in a1.patches if p.get_label().startswith("stopped")]
    x0, x1 = shade.get_x(), shade.get_x() + shade.get_width()
    np.testing.assert_allclose([x0, x1], mdates.date2num(epochs.time.to_numpy()[[1000, 1300]]), atol=1e-9)


def test_velocity_vectors_figure(day, tmp_path, drawn_figures):
    """Velocity arrows every 2 min along the track show the known velocity (2 m/s east, 0 at the stop, 2 m/s west
    on the way back); zooms on the turn and on the stop carry velocity and acceleration arrows."""
    epochs, cl = day
    gauges = pd.DataFrame({"name": ["G1"], "x": [501000.0], "y": [9900100.0]})
    plots.plot_velocity_vectors(epochs, tmp_path / "v.png", centreline=cl, gauges=gauges)
    (fig,) = drawn_figures
    written(tmp_path / "v.png", fig)
    main, *zooms = fig.axes
    (q,) = [c for c in main.collections if type(c).__name__ == "Quiver"]
    every = np.arange(0, len(epochs), 120)
    np.testing.assert_allclose(q.get_offsets(), epochs[["x", "y"]].to_numpy()[every])
    expected_u = np.select([every < 1000, every < 1300], [2.0, 0.0], -2.0)
    np.testing.assert_allclose(q.U, expected_u, atol=1e-9)
    np.testing.assert_allclose(q.V, 0.0, atol=1e-9)
    assert [z.get_title().split(":")[0] for z in zooms] == ["turn between pass 1 and 2", "stop of 5 min"]
    for z in zooms:
        assert [c.get_label() for c in z.collections if type(c).__name__ == "Quiver"] == ["velocity", "acceleration"]


def test_along_river_and_tide_figures(day, tmp_path, drawn_figures):
    """Profile, CD height, water level and gauge tide figures plot the data they were given: per-pass medians
    against km, the pass difference (−0.03 m) with its statistics, the GNSS surface against tide + CD height,
    and the tide curve, its extreme and the passes' closest approaches at the gauge."""
    epochs, _ = day
    km = np.arange(50.0, 2000.0, 100.0)
    prof = pd.concat([pd.DataFrame({"group": g, "chainage_m": km, "depth_cd_m_median": 5 + km / 1000,
                                    "depth_cd_m_min": 4.8 + km / 1000, "depth_cd_m_max": 5.2 + km / 1000, "n": 10})
                      for g in ("1 downstream", "2 upstream")])
    cdp = pd.concat([pd.DataFrame({"group": g, "chainage_m": km, "cd_height_m_median": 48 + d + km / 1e4,
                                   "cd_height_m_min": 47.9 + km / 1e4, "cd_height_m_max": 48.1 + km / 1e4, "n": 10})
                     for g, d in (("1 downstream", 0.0), ("2 upstream", 0.03))])
    gauge = SimpleNamespace(name="G1", chainage_m=1000.0, datum="CD",
                            times=np.array(["2026-03-13T22:00", "2026-03-14T04:10", "2026-03-14T10:20"], "datetime64[ns]"),
                            heights=np.array([2.8, 1.2, 2.9]), kinds=np.array(["HW", "LW", "HW"]))

    def level(t):
        return 2.0 + 0.8 * np.cos(2 * np.pi * ((np.asarray(t, "datetime64[ns]") - gauge.times[0])
                                                / np.timedelta64(1, "h")) / 12.4)

    tide = SimpleNamespace(at_gauge=lambda name, t: level(t))
    snd = epochs.assign(water_surface_m=50.0 + 0.01 * np.arange(len(epochs)) / 100, tide_m=2.0,
                        tide_uncertainty_m=0.05)
    approach = pd.DataFrame({"target": ["G1", "G1"], "pass": [1, 2], "time_utc": [T0 + np.timedelta64(500, "s"),
                             T0 + np.timedelta64(1800, "s")], "distance_m": [70.0, 30.0], "at_pass_end": [False, False]})

    plots.plot_profile(prof, [gauge], tmp_path / "p.png", cd_profile=cdp)
    fig = drawn_figures[-1]
    written(tmp_path / "p.png", fig)
    top, bottom = fig.axes
    assert top.yaxis_inverted()
    medians = [ln for ln in top.lines if ln.get_label().startswith("pass ")]
    assert [ln.get_label().split(" (")[0] for ln in medians] == ["pass 1 downstream", "pass 2 upstream"]
    for ln in medians:
        np.testing.assert_allclose(ln.get_xydata(), np.column_stack([km / 1000, 5 + km / 1000]))
    cd_lines = lines(bottom, marker=".")
    assert len(cd_lines) == 2
    for ln, d in zip(cd_lines, (0.0, 0.03)):
        np.testing.assert_allclose(ln.get_xydata(), np.column_stack([km / 1000, 48 + d + km / 1e4]))
    for ax in (top, bottom):  # the gauge's chainage
        assert [ln.get_xdata()[0] for ln in lines(ax, linestyle=":")] == [1.0]
    assert "G1" in texts(top)

    plots.plot_cd_height(cdp, tmp_path / "c.png", gauges=[gauge])
    fig = drawn_figures[-1]
    written(tmp_path / "c.png", fig)
    ax, ax2 = fig.axes
    cd_lines = lines(ax, marker=".")
    assert len(cd_lines) == 2
    for ln, d in zip(cd_lines, (0.0, 0.03)):
        np.testing.assert_allclose(ln.get_ydata(), 48 + d + km / 1e4)
    (diff,) = [ln for ln in ax2.lines if ln.get_label().startswith("pass 1 downstream − pass 2 upstream")]
    np.testing.assert_allclose(diff.get_xydata(), np.column_stack([km / 1000, np.full(km.size, -0.03)]), atol=1e-9)
    assert "mean -0.030 m, RMS 0.030 m, max |d| 0.030 m (20 bins)" in texts(ax2)

    plots.plot_water_level(snd, tmp_path / "w.png", cd_profile=cdp)
    fig = drawn_figures[-1]
    written(tmp_path / "w.png", fig)
    a1, a2 = fig.axes
    every5 = snd.iloc[::5]
    cd = np.interp(every5.chainage_m, km, 48.015 + km / 1e4)  # the passes' mean CD height at the boat
    (model,) = [ln for ln in a1.lines if ln.get_label().startswith("modelled tide")]
    assert np.array_equal(as_ns(model.get_xdata()), every5.time.to_numpy("datetime64[ns]"))
    np.testing.assert_allclose(model.get_ydata(), 2.0 + cd, atol=1e-9)
    surfaces, residuals = lines(a1, marker="."), lines(a2, marker=".")
    assert len(surfaces) == len(residuals) == 2
    for p, surface, resid in zip((1, 2), surfaces, residuals):
        sel = every5["pass"].to_numpy() == p
        np.testing.assert_allclose(surface.get_ydata(), every5.water_surface_m[sel])
        np.testing.assert_allclose(resid.get_ydata(), every5.water_surface_m[sel] - 2.0 - cd[sel], atol=1e-9)

    plots.plot_gauge_tides(tide, [gauge], tmp_path / "g.png", start=T0, end=T0 + np.timedelta64(3, "h"),
                           approach=approach)
    fig = drawn_figures[-1]
    written(tmp_path / "g.png", fig)
    ax = fig.axes[0]
    (curve,) = [ln for ln in ax.lines if ln.get_label() == "tide (half-waves)"]
    t = as_ns(curve.get_xdata())
    assert t[0] == T0 - np.timedelta64(90, "m") and np.all(np.diff(t) == np.timedelta64(2, "m"))
    assert t[-1] == T0 + np.timedelta64(268, "m")
    np.testing.assert_allclose(curve.get_ydata(), level(t))
    (extreme,) = lines(ax, marker="o")  # only the 04:10 low water is inside the plotted hours
    assert as_ns(extreme.get_xdata())[0] == gauge.times[1] and extreme.get_ydata()[0] == 1.2
    closest = lines(ax, marker="D")
    assert [as_ns(ln.get_xdata())[0] for ln in closest] == list(approach.time_utc.to_numpy("datetime64[ns]"))
    np.testing.assert_allclose([ln.get_ydata()[0] for ln in closest],
                               level(approach.time_utc.to_numpy("datetime64[ns]")))
    notes = [s for s in texts(ax) if s.startswith("pass ")]
    assert [s.split(", tide")[0] for s in notes] == ["pass 1: 00:08 UTC, 70 m off", "pass 2: 00:30 UTC, 30 m off"]
    assert ax.get_ylabel() == "G1\n(m above CD)"


def test_bed_figures(tmp_path, drawn_figures):
    """Bed map, bed strip and cross-section figures from a gridded synthetic two-line survey show the grid's
    depths, the sections and the soundings they were given."""
    from matplotlib.colors import to_rgb

    from riverdepth.surface.grid import cross_section_lines, grid_soundings

    theta = np.linspace(0.0, 1.0, 200)
    cl = Centreline(500000 + 3000 * np.sin(theta), 9900000 + 3000 * (1 - np.cos(theta)), "EPSG:32750")
    frames = []
    for p, n0 in ((1, -50.0), (2, 50.0)):
        s = np.arange(50.0, cl.length - 50, 2.0)
        x, y = cl.point_at(s, np.full(s.size, n0))
        frames.append(pd.DataFrame({"x": x, "y": y, "depth_cd_m": 6 + 0.01 * n0 + s / 2000, "bed_elevation_m": 40.0,
                                    "pass": p, "qc_flags": 0, "accepted": True, "chainage_m": s, "offset_m": n0}))
    snd = pd.concat(frames, ignore_index=True)
    g = grid_soundings(snd, cl, "EPSG:32750")
    depth = g.bands["depth_cd_m"]
    sec, prof = cross_section_lines(g, cl, [1000.0, 2000.0])

    plots.plot_bed_map(g, tmp_path / "m.png", soundings=snd, sections=sec, centreline=cl)
    fig = drawn_figures[-1]
    written(tmp_path / "m.png", fig)
    ax = fig.axes[0]
    surveyed, interpolated = (np.ma.filled(im.get_array().astype(float), np.nan) for im in ax.images)
    shown = np.where(np.isfinite(surveyed), surveyed, interpolated)
    assert not (np.isfinite(surveyed) & np.isfinite(interpolated)).any()
    # the 3-km line is shorter than the 4-km reach: the map shows every gridded cell, at its place
    assert np.isfinite(shown).sum() == np.isfinite(depth).sum() > 1000
    t = g.transform
    x0, x1, y0, y1 = ax.images[0].get_extent()
    c0, r0 = int(round((x0 - t.c) / t.a)), int(round((y1 - t.f) / t.e))
    np.testing.assert_array_equal(shown, depth[r0:r0 + shown.shape[0], c0:c0 + shown.shape[1]])
    (pts,) = lines(ax, marker=".")
    inside = snd[snd.x.between(x0, x1) & snd.y.between(y0, y1)].iloc[::5]
    np.testing.assert_allclose(pts.get_xydata(), inside[["x", "y"]].to_numpy())
    drawn = lines(ax, linestyle="-.")
    assert len(drawn) == 2
    for ln, geom in zip(drawn, sec.geometry):
        np.testing.assert_allclose(ln.get_xydata(), np.asarray(geom.coords))
    assert {"XS 1.0 km", "XS 2.0 km"} <= set(texts(ax)) and set(sec.label) == {"XS 1.0 km", "XS 2.0 km"}

    plots.plot_bed_strip(g, tmp_path / "b.png")
    fig = drawn_figures[-1]
    written(tmp_path / "b.png", fig)
    (im,) = fig.axes[0].images
    s0, s1, n0, n1 = im.get_extent()
    on = np.isfinite(depth)
    assert s0 * 1000 <= np.nanmin(g.chainage_m[on]) and np.nanmax(g.chainage_m[on]) <= s1 * 1000
    assert n0 <= np.nanmin(g.offset_m[on]) and np.nanmax(g.offset_m[on]) <= n1
    rgba = im.get_array()
    opaque = rgba[..., 3] > 0
    assert opaque.mean() > 0.5
    # every opaque pixel is the colour of a depth class the gridded depths fall in
    lo, hi = np.searchsorted(DEPTH_BOUNDS, [np.nanmin(depth), np.nanmax(depth)])
    allowed = np.array([to_rgb(c) for c in DEPTH_COLOURS[lo - 1:hi]])
    colours = np.unique(np.round(rgba[opaque][:, :3], 4), axis=0)
    assert all(np.abs(allowed - c).max(axis=1).min() < 1e-3 for c in colours), colours

    near = snd[np.abs(snd.chainage_m - 1000) < 5].assign(section_m=1000.0)
    plots.plot_cross_sections(prof, tmp_path / "x.png", soundings=near)
    fig = drawn_figures[-1]
    written(tmp_path / "x.png", fig)
    for ax, ch in zip(fig.axes, (1000.0, 2000.0)):
        assert ax.get_title() == f"chainage {ch / 1000:.2f} km" and ax.yaxis_inverted()
        pr = prof[prof.chainage_m == ch].sort_values("offset_m")
        (gridded,) = [ln for ln in ax.lines if ln.get_label() == "gridded, interpolated between passes"]
        np.testing.assert_allclose(gridded.get_xydata(), pr[["offset_m", "depth_cd_m"]].to_numpy())
        passes = lines(ax, marker=".")
        assert len(passes) == (2 if ch == 1000.0 else 0)
        for p, ln in zip((1, 2), passes):
            sel = near[near["pass"] == p]
            np.testing.assert_allclose(ln.get_xydata(), sel[["offset_m", "depth_cd_m"]].to_numpy())
