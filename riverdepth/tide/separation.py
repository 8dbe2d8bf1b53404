"""Chart-datum separation model: the ellipsoidal height of chart datum along the river.

A survey day with PPK heights measures the water surface; minus the modelled tide it gives the height of
chart datum, ``CD height(s) = z_surface − tide(s, t)``. Averaged per chainage bin over passes made at
different states of the tide, it becomes a reusable model: a later survey reduces its soundings from GNSS
heights alone, ``depth below CD = CD height(s) − bed elevation``, with no tide tables.

File format (CSV, ``#`` header lines hold ``key: value`` metadata)::

    # riverdepth CD separation model
    # crs: EPSG:32750
    # centreline: /path/centreline.csv
    chainage_m,cd_height_m,uncertainty_m,passes,soundings
    250.0,48.0912,0.031,2,1880
"""

from __future__ import annotations

import io
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from ..errors import InputFileError, InputFormatError
from ..interrupts import sigint_held
from ..io.atomic import atomic_write_text
from ..soundings.profile import bin_by_chainage

__all__ = ["SeparationModel", "build_separation", "read_separation"]

_COLUMNS = ("chainage_m", "cd_height_m", "uncertainty_m", "passes", "soundings")


@dataclass
class SeparationModel:
    """CD ellipsoidal height (m) at bin-centre chainages (m), with a 1-σ uncertainty per bin."""

    chainage_m: np.ndarray
    cd_height_m: np.ndarray
    uncertainty_m: np.ndarray
    passes: np.ndarray
    soundings: np.ndarray
    meta: dict = field(default_factory=dict)

    def at(self, chainage):
        """``(cd_height_m, uncertainty_m, inside)`` at chainages: linear between bin centres, NaN outside."""
        s = np.asarray(chainage, float)
        inside = np.isfinite(s) & (s >= self.chainage_m[0]) & (s <= self.chainage_m[-1])
        h = np.where(inside, np.interp(s, self.chainage_m, self.cd_height_m), np.nan)
        u = np.where(inside, np.interp(s, self.chainage_m, self.uncertainty_m), np.nan)
        return h, u, inside

    def write(self, path) -> None:
        """Write the model as CSV with a metadata header (atomically)."""
        head = ["# riverdepth CD separation model: ellipsoidal height of chart datum along the centreline",
                *(f"# {k}: {v}" for k, v in self.meta.items())]
        frame = pd.DataFrame({c: getattr(self, c) for c in _COLUMNS})
        body = frame.to_csv(index=False, float_format="%.4f", lineterminator="\n")
        atomic_write_text(path, "\n".join(head) + "\n" + body)


def build_separation(chainage, cd_height, passes, *, bin_m: float = 500.0, tide_uncertainty=None,
                     min_soundings: int = 20, meta: dict | None = None) -> SeparationModel:
    """Build a model from per-sounding CD heights (only usable soundings should be passed).

    Per pass and bin the median CD height; per bin the mean over passes. The bin's uncertainty combines
    the spread between passes (their standard error; with one pass, the spread of its soundings) and the
    tide model's own uncertainty (its mean in the bin), which averaging over passes does not remove
    entirely. Bins with fewer than ``min_soundings`` in a pass are left out for that pass.
    """
    binned = bin_by_chainage(chainage, cd_height, passes, bin_m, name="cd")
    binned = binned[binned.n >= min_soundings]
    if binned.empty:
        raise InputFormatError("no chainage bin has enough soundings to build a CD separation model")
    g = binned.groupby("chainage_m")
    mean = g.cd_median.mean()
    npass = g.cd_median.size()
    spread = g.cd_median.std(ddof=1) / np.sqrt(npass)
    within = ((g.cd_max.max() - g.cd_min.min()) / 4.0)  # ~1σ of one pass's soundings (range ≈ 4σ)
    sigma = spread.where(npass > 1, within).fillna(within)
    if tide_uncertainty is not None:
        tu = bin_by_chainage(chainage, tide_uncertainty, np.zeros(len(np.asarray(chainage))), bin_m, name="u")
        tu = tu.set_index("chainage_m").u_median.reindex(mean.index)
        sigma = np.sqrt(sigma ** 2 + (tu.fillna(0) / np.sqrt(npass)) ** 2)
    meta = {"bin_m": bin_m, **(meta or {})}  # no wall-clock stamp: the same inputs give the same file
    return SeparationModel(mean.index.to_numpy(float), mean.to_numpy(float), sigma.to_numpy(float),
                           npass.to_numpy(), g.n.sum().to_numpy(), meta)


def read_separation(path) -> SeparationModel:
    """Read a model written by :meth:`SeparationModel.write`."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise InputFileError(f"{path}: no such separation model (riverdepth process writes cd_separation.csv)") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise InputFileError(f"{path}: cannot read separation model ({exc})") from None
    meta = {}
    for line in text.splitlines():
        if line.startswith("#") and ": " in line:
            key, value = line[1:].strip().split(": ", 1)
            meta[key] = value
    try:
        with sigint_held():  # pandas' C parser turns a Ctrl-C inside its reads into a ParserError
            frame = pd.read_csv(io.StringIO(text), comment="#")
    except (pd.errors.ParserError, pd.errors.EmptyDataError) as exc:
        raise InputFormatError(f"{path}: not a separation model CSV ({exc})") from None
    missing = [c for c in _COLUMNS[:3] if c not in frame.columns]
    if missing:
        raise InputFormatError(f"{path}: missing column(s) {', '.join(missing)} (expected {','.join(_COLUMNS)})")
    frame = frame.sort_values("chainage_m")
    if len(frame) < 2 or not np.isfinite(frame[list(_COLUMNS[:3])].to_numpy()).all():
        raise InputFormatError(f"{path}: needs at least 2 rows of finite chainage_m,cd_height_m,uncertainty_m")
    n = len(frame)
    return SeparationModel(frame.chainage_m.to_numpy(float), frame.cd_height_m.to_numpy(float),
                           frame.uncertainty_m.to_numpy(float),
                           frame.get("passes", pd.Series(np.ones(n))).to_numpy(),
                           frame.get("soundings", pd.Series(np.zeros(n))).to_numpy(), meta)
