"""Along-river summaries by chainage bin and reach: depth profiles, CD height profiles, pass-to-pass agreement,
the agreement of two reductions; and the rounding of the figures summary.json reports."""

from __future__ import annotations

import numpy as np
import pandas as pd

__all__ = ["bin_by_chainage", "pass_agreement", "compare_reductions", "finite_stat", "rounded"]


def bin_by_chainage(chainage, value, group, bin_m: float, *, name: str = "value") -> pd.DataFrame:
    """Median, min, max and count of ``value`` per (group, chainage bin); NaN values are left out.

    Returns columns ``group, chainage_m`` (bin centre), ``<name>_median``, ``<name>_min``, ``<name>_max``, ``n``.
    """
    df = pd.DataFrame({"group": np.asarray(group), "s": np.asarray(chainage, float), "v": np.asarray(value, float)})
    df = df[np.isfinite(df.s) & np.isfinite(df.v)]
    df["bin"] = np.floor(df.s / bin_m).astype(np.int64)
    g = df.groupby(["group", "bin"], sort=True).v
    out = g.agg(["median", "min", "max", "size"]).reset_index()
    out["chainage_m"] = (out.pop("bin") + 0.5) * bin_m
    out = out.rename(columns={"median": f"{name}_median", "min": f"{name}_min", "max": f"{name}_max", "size": "n"})
    return out[["group", "chainage_m", f"{name}_median", f"{name}_min", f"{name}_max", "n"]]


def pass_agreement(binned: pd.DataFrame, value: str, group_a, group_b, report_m: float = 5000.0) -> pd.DataFrame:
    """Difference a − b of a binned median between two groups, summarised per ``report_m`` of chainage.

    Returns one row per reach: ``from_km, to_km, mean_m, std_m, max_abs_m, bins``.
    """
    col = f"{value}_median"
    a = binned[binned.group == group_a].set_index("chainage_m")[col]
    b = binned[binned.group == group_b].set_index("chainage_m")[col]
    diff = (a - b).dropna()
    if diff.empty:
        return pd.DataFrame(columns=["from_km", "to_km", "mean_m", "std_m", "max_abs_m", "bins"])
    reach = np.floor(diff.index.to_numpy() / report_m).astype(int)
    rows = []
    for r in np.unique(reach):
        d = diff.to_numpy()[reach == r]
        rows.append({"from_km": r * report_m / 1000, "to_km": (r + 1) * report_m / 1000, "mean_m": float(d.mean()),
                     "std_m": float(d.std(ddof=1)) if d.size > 1 else 0.0, "max_abs_m": float(np.abs(d).max()),
                     "bins": int(d.size)})
    return pd.DataFrame(rows)


def compare_reductions(tables, gnss, chainage, usable, reach_m: float = 5000.0) -> dict:
    """Depth below CD by GNSS + separation model minus by tide tables (= tide_tables − tide_gnss).

    ``tables`` and ``gnss`` are ``(level, uncertainty, flags)`` of the two tide sources. Reported overall and
    per reach, with the share of soundings where the difference lies within the two methods' combined 1σ
    and 2σ.
    """
    diff = tables[0] - gnss[0]
    sigma = np.hypot(tables[1], gnss[1])
    ok = usable & np.isfinite(diff)
    if not ok.any():
        return {}
    d, sg, sc = diff[ok], sigma[ok], np.asarray(chainage)[ok]
    reach = np.floor(sc / reach_m).astype(int)
    per_reach = [{"from_km": r * reach_m / 1000, "to_km": (r + 1) * reach_m / 1000, "mean_m": rounded(d[reach == r].mean()),
                  "std_m": rounded(d[reach == r].std()), "combined_sigma_m": rounded(np.nanmean(sg[reach == r]))}
                 for r in np.unique(reach)]
    return {"what": "depth_cd(gnss + separation model) − depth_cd(tide tables), m", "n": int(ok.sum()),
            "mean_m": rounded(d.mean()), "std_m": rounded(d.std()), "rms_m": rounded(np.sqrt(np.mean(d ** 2))),
            "combined_sigma_mean_m": rounded(np.nanmean(sg)),
            "within_1_sigma": rounded(np.mean(np.abs(d) <= sg)), "within_2_sigma": rounded(np.mean(np.abs(d) <= 2 * sg)),
            "per_reach": per_reach}


def finite_stat(fn, values):
    """``fn`` over the finite values, rounded; None when there are none."""
    values = np.asarray(values, float)
    values = values[np.isfinite(values)]
    return rounded(fn(values)) if values.size else None


def rounded(x, nd: int = 4):
    """``x`` rounded to ``nd`` decimals as a float; None for None, NaN or inf."""
    return None if x is None or not np.isfinite(x) else round(float(x), nd)
