"""The dredging template: the design channel as rows of a trapezoidal prism per chainage range.

A row holds, for ``from_chainage_m ≤ s < to_chainage_m``:

- ``axis_offset_m`` a — the channel axis as an offset from the centreline (metres, **+ left** facing upstream);
- ``bottom_width_m`` w — half width b = w/2 either side of the axis;
- ``required_depth_m`` D — below chart datum (CD), positive down;
- ``side_slope`` m — horizontal per 1 vertical (3 = 1 in 3);
- ``advance_maintenance_m`` AM and ``allowable_overdepth_m`` AO — bands below D (≥ 0), after USACE
  EM 1110-2-1003 ch. 15 (dredge measurement and payment).

Band depths: D_required = D, D_advance_maintenance = D + AM, D_allowable_overdepth = D + AM + AO. The
template depth of band k at (s, n) in row r is::

    d_k(s, n) = D_k − max(0, |n − a| − b) / m

a flat bottom of width w at D_k and side slopes rising 1 vertical per m horizontal from the toes at
n = a ± b (the same bottom width for every band: the slopes are parallel). The **footprint** of a row is
``|n − a| ≤ b + D_max·m`` with D_max = D + AM + AO: the widest prism reaching CD (depth 0). Inside the
footprint d_k may be negative (a narrower band's slope continued above CD); material there still counts if
the bed is shallower. Outside the footprint, or in a gap between rows, :meth:`Template.depths` gives NaN.

Rows are sorted by chainage and must not overlap; gaps between rows are allowed and reported by
:meth:`Template.gaps` (not in the template: no volume, no condition). A template is read from a CSV of
these rows (:func:`read_template_csv`) or from toe polygons (:mod:`riverdepth.dredge.toe_polygons`); see
:func:`riverdepth.dredge.read_template`.
"""

from __future__ import annotations

import csv
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from ..errors import InputFileError, InputFormatError

__all__ = ["TEMPLATE_COLUMNS", "BAND_NAMES", "Template", "read_template_csv"]

#: the template CSV's columns, exactly these, in any order
TEMPLATE_COLUMNS = ("from_chainage_m", "to_chainage_m", "axis_offset_m", "bottom_width_m", "required_depth_m",
                    "side_slope", "advance_maintenance_m", "allowable_overdepth_m")
#: the template surfaces, shallowest first (the volume categories between them are named after them)
BAND_NAMES = ("required", "advance_maintenance", "allowable_overdepth")


@dataclass(frozen=True)
class Template:
    """A validated dredging template: one row per chainage range (see the module docstring).

    Build it with :meth:`from_rows` (validates) or :func:`read_template`. ``rows`` is a DataFrame with
    :data:`TEMPLATE_COLUMNS`, sorted by chainage, index 0..k-1 (the row numbers used everywhere).
    """

    rows: pd.DataFrame
    source: str = "template"

    @classmethod
    def from_rows(cls, rows, source: str = "template", *, lines=None, names=None) -> Template:
        """A template from a DataFrame or a list of dicts with :data:`TEMPLATE_COLUMNS`.

        ``lines``: the file line of each row, for messages (default: row numbers 1…); ``names``: instead, how
        messages name each row (e.g. ``"template.gpkg: feature 3"``). Raises
        :class:`~riverdepth.errors.InputFormatError` with one line naming ``source``, the row, the column,
        the bad value and what is accepted.
        """
        df = pd.DataFrame(rows)
        missing = [c for c in TEMPLATE_COLUMNS if c not in df.columns]
        extra = [c for c in df.columns if c not in TEMPLATE_COLUMNS]
        if missing or extra:
            raise InputFormatError(f"{source}: columns {_names(missing, 'missing')}{'; ' if missing and extra else ''}"
                                   f"{_names(extra, 'unknown')}; expected exactly {', '.join(TEMPLATE_COLUMNS)}")
        if len(df) == 0:
            raise InputFormatError(f"{source}: no template rows; expected at least one row of "
                                   f"{', '.join(TEMPLATE_COLUMNS)}")
        lines = list(range(1, len(df) + 1)) if lines is None else list(lines)
        where = list(names) if names is not None else [f"{source}: row {i + 1} (line {ln})"
                                                         for i, ln in enumerate(lines)]
        values = {}
        for c in TEMPLATE_COLUMNS:
            col = np.empty(len(df))
            for i, v in enumerate(df[c].tolist()):
                try:
                    col[i] = float(v)
                except (TypeError, ValueError):
                    raise InputFormatError(f"{where[i]}: {c} = {v!r}; expected a number") from None
                if not math.isfinite(col[i]):
                    raise InputFormatError(f"{where[i]}: {c} = {v!r}; expected a finite number")
            values[c] = col
        for i in range(len(df)):
            f, t = values["from_chainage_m"][i], values["to_chainage_m"][i]
            if not t > f:
                raise InputFormatError(f"{where[i]}: to_chainage_m = {t:g} ≤ from_chainage_m = {f:g}; expected "
                                       "to_chainage_m > from_chainage_m")
            if i and f < values["from_chainage_m"][i - 1]:
                raise InputFormatError(f"{where[i]}: from_chainage_m = {f:g} < {values['from_chainage_m'][i - 1]:g} "
                                       "of the row before; expected rows sorted by chainage")
            if i and f < values["to_chainage_m"][i - 1]:
                raise InputFormatError(f"{where[i]}: from_chainage_m = {f:g} overlaps the row before (to "
                                       f"{values['to_chainage_m'][i - 1]:g}); expected from_chainage_m ≥ the "
                                       "previous to_chainage_m (gaps are allowed)")
            for c, what in (("bottom_width_m", "a width > 0 m"), ("required_depth_m", "a depth > 0 m below CD"),
                            ("side_slope", "a slope > 0 (horizontal per 1 vertical)")):
                if not values[c][i] > 0:
                    raise InputFormatError(f"{where[i]}: {c} = {values[c][i]:g}; expected {what}")
            for c in ("advance_maintenance_m", "allowable_overdepth_m"):
                if values[c][i] < 0:
                    raise InputFormatError(f"{where[i]}: {c} = {values[c][i]:g}; expected a band ≥ 0 m")
        out = pd.DataFrame(values)[list(TEMPLATE_COLUMNS)].reset_index(drop=True)
        return cls(out, source)

    # --- attributes --------------------------------------------------------------------------------

    def __len__(self) -> int:
        return len(self.rows)

    def col(self, name: str) -> np.ndarray:
        """One column as a float array (per row; read-only, cached: the methods read columns per batch of
        points, and a pandas column read costs more than the arithmetic)."""
        cache = vars(self).setdefault("_cols", {})  # frozen: the cache lives beside the fields
        v = cache.get(name)
        if v is None:
            v = np.array(self.rows[name].to_numpy(float), dtype=float)
            v.setflags(write=False)
            cache[name] = v
        return v

    def band_depths(self) -> dict[str, np.ndarray]:
        """Per row, the depth below CD of each band's bottom: D, D + AM, D + AM + AO (m)."""
        d = self.col("required_depth_m")
        am = d + self.col("advance_maintenance_m")
        return {"required": d, "advance_maintenance": am, "allowable_overdepth": am + self.col("allowable_overdepth_m")}

    def footprint_half_m(self) -> np.ndarray:
        """Per row, the footprint's half width about the axis: b + D_max·m (m), D_max = D + AM + AO."""
        return self.col("bottom_width_m") / 2 + self.band_depths()["allowable_overdepth"] * self.col("side_slope")

    def top_half_m(self) -> np.ndarray:
        """Per row, the half width about the axis where the required prism's slope meets CD: b + D·m (m)."""
        return self.col("bottom_width_m") / 2 + self.col("required_depth_m") * self.col("side_slope")

    def gaps(self) -> list[tuple[float, float]]:
        """Chainage ranges between rows (not in the template), as (from, to) pairs."""
        f, t = self.col("from_chainage_m"), self.col("to_chainage_m")
        return [(float(t[i]), float(f[i + 1])) for i in range(len(f) - 1) if f[i + 1] > t[i]]

    def check_on(self, centreline) -> Template:
        """Refuse rows outside [0, centreline.length]; returns the template itself.

        Raises :class:`~riverdepth.errors.InputFormatError` naming the row and the line's length.
        """
        f, t = self.col("from_chainage_m"), self.col("to_chainage_m")
        tol = 1e-9 * max(centreline.length, 1.0)
        for i in range(len(f)):
            if f[i] < -tol or t[i] > centreline.length + tol:
                raise InputFormatError(f"{self.source}: row {i + 1}: chainage {f[i]:g}–{t[i]:g} m is outside the "
                                       f"centreline {centreline.name!r} (0–{centreline.length:.1f} m); expected "
                                       "rows within the line")
        return self

    # --- the surface -------------------------------------------------------------------------------

    def row_at(self, s) -> np.ndarray:
        """Row index of each chainage ``s`` (``from ≤ s < to``; the last row includes its ``to``), −1 outside."""
        s = np.asarray(s, float)
        f, t = self.col("from_chainage_m"), self.col("to_chainage_m")
        i = np.searchsorted(f, s, side="right") - 1
        ic = np.clip(i, 0, len(f) - 1)
        with np.errstate(invalid="ignore"):
            inside = (i >= 0) & ((s < t[ic]) | ((ic == len(f) - 1) & (s == t[ic])))
        return np.where(inside, ic, -1)

    def depths(self, s, n, *, row=None, bands=BAND_NAMES) -> dict[str, np.ndarray]:
        """Template depth below CD of each band at channel coordinates (s, n): ``d_k = D_k − max(0, |n−a|−b)/m``.

        Returns a dict band → array shaped like ``s``/``n``, NaN outside the footprint ``|n − a| ≤ b + D_max·m``
        and outside every row. ``row``: evaluate every point with that row's parameters (its chainage range
        is then not checked — for end areas of sections just outside the row). ``bands``: only these.
        """
        s, n = np.broadcast_arrays(np.asarray(s, float), np.asarray(n, float))
        shape = s.shape
        s, n = s.ravel(), n.ravel()
        # evaluated only at the points in a row's footprint (a grid's cells are mostly outside)
        idx = np.flatnonzero(np.isfinite(s) & np.isfinite(n)) if row is None else np.arange(s.size)
        rc = self.row_at(s[idx]) if row is None else np.full(idx.size, int(row))
        idx, rc = idx[rc >= 0], rc[rc >= 0]
        u = np.abs(n[idx] - self.col("axis_offset_m")[rc])
        inside = u <= self.footprint_half_m()[rc]
        idx, rc, u = idx[inside], rc[inside], u[inside]
        drop = np.maximum(0.0, u - self.col("bottom_width_m")[rc] / 2) / self.col("side_slope")[rc]
        out = {}
        all_bands = self.band_depths()
        for k in bands:
            d = all_bands[k]
            v = np.full(s.size, np.nan)
            v[idx] = d[rc] - drop
            out[k] = v.reshape(shape)
        return out


def _names(cols, what):
    return f"{what} {', '.join(cols)}" if cols else ""


def read_template_csv(path) -> Template:
    """Read a template CSV: a header with exactly :data:`TEMPLATE_COLUMNS` (any order), one row per chainage
    range; lines starting with ``#`` and blank lines are skipped. Validated as :meth:`Template.from_rows`
    (messages name the file, the row and its line)."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8-sig")
    except OSError as exc:
        raise InputFileError(f"{path}: cannot read the template ({exc.strerror or exc})") from None
    except UnicodeDecodeError:
        raise InputFormatError(f"{path}: not UTF-8 text; expected a CSV with columns "
                               f"{', '.join(TEMPLATE_COLUMNS)}") from None
    numbered = [(i + 1, ln) for i, ln in enumerate(text.splitlines()) if ln.strip() and not ln.lstrip().startswith("#")]
    if not numbered:
        raise InputFormatError(f"{path}: empty; expected a header {','.join(TEMPLATE_COLUMNS)} and rows")
    table = list(csv.reader(ln for _, ln in numbered))
    header = [h.strip() for h in table[0]]
    rows, lines = [], []
    for (ln, _), cells in zip(numbered[1:], table[1:]):
        if len(cells) != len(header):
            raise InputFormatError(f"{path}: line {ln}: {len(cells)} fields; expected {len(header)} as in the header")
        rows.append({h: c.strip() for h, c in zip(header, cells)})
        lines.append(ln)
    if not rows:
        return Template.from_rows(pd.DataFrame(columns=header), str(path))
    return Template.from_rows(pd.DataFrame(rows, columns=header), str(path), lines=lines)
