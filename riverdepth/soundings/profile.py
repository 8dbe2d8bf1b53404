"""Along-river summaries by chainage bin: depth profiles, CD height profiles, pass-to-pass agreement."""

from __future__ import annotations

import numpy as np
import pandas as pd

__all__ = ["bin_by_chainage", "pass_agreement"]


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
