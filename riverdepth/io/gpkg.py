"""GeoPackage output: several layers into one file, written atomically (temp file + rename), with QGIS
default styles in the ``layer_styles`` table, layer descriptions and provenance metadata.

- Layers are written with pyogrio (GDAL) through Arrow (pyarrow: a million soundings in a third of the time a
  feature-by-feature write takes, the same tables, rows and R-trees): a GeoDataFrame becomes a feature table with
  an R-tree spatial index (GDAL's default for GPKG), a plain DataFrame an attribute table. Times are stored to the
  millisecond, cut (not rounded) as GDAL does without Arrow: :func:`as_stored`.
- ``styles``: ``{layer: QML text}`` goes into ``layer_styles`` — the table, columns and conventions QGIS
  itself uses (empty catalog and schema, the geometry column name, ``useAsDefault`` = 1), so QGIS applies the
  style when the layer is added. The table is registered in ``gpkg_contents`` as an attribute table.
- ``metadata``: a JSON-able dict stored as one dataset-scope document (``application/json``) of the
  GeoPackage metadata extension (``gpkg_metadata`` + ``gpkg_metadata_reference``); GDAL shows it as
  ``GPKG_METADATA_ITEM_1`` (``ogrinfo``, QGIS layer properties), :func:`read_metadata` returns it. (GDAL's
  own XML dataset metadata is avoided: reading it makes GDAL ≥ 3.10 leave a ``.aux.xml`` beside the file.)
- ``descriptions``: ``{layer: text}`` → ``gpkg_contents.description``; ``layer_metadata``: ``{layer: {key: text}}``.
"""

from __future__ import annotations

import datetime as _dt
import json
import shutil
import sqlite3
from pathlib import Path

import geopandas as gpd
import pandas as pd
import pyogrio

from .atomic import atomic_path

__all__ = ["write_gpkg", "replace_layers", "read_layer", "as_stored", "read_styles", "read_metadata", "GEOMETRY_COLUMN",
           "METADATA_URI"]

#: md_standard_uri of riverdepth's provenance document in gpkg_metadata
METADATA_URI = "https://github.com/riverdepth/riverdepth#provenance"

#: geometry column name GDAL gives GPKG feature tables
GEOMETRY_COLUMN = "geom"

_LAYER_STYLES_DDL = """
CREATE TABLE IF NOT EXISTS layer_styles (
    id INTEGER PRIMARY KEY AUTOINCREMENT,
    f_table_catalog TEXT(256),
    f_table_schema TEXT(256),
    f_table_name TEXT(256),
    f_geometry_column TEXT(256),
    styleName TEXT(30),
    styleQML TEXT,
    styleSLD TEXT,
    useAsDefault BOOLEAN,
    description TEXT,
    owner TEXT(30),
    ui TEXT(30),
    update_time DATETIME DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ','now'))
)"""


_METADATA_DDL = (
    """CREATE TABLE IF NOT EXISTS gpkg_metadata (
        id INTEGER CONSTRAINT m_pk PRIMARY KEY ASC NOT NULL, md_scope TEXT NOT NULL DEFAULT 'dataset',
        md_standard_uri TEXT NOT NULL, mime_type TEXT NOT NULL DEFAULT 'text/xml', metadata TEXT NOT NULL DEFAULT '')""",
    """CREATE TABLE IF NOT EXISTS gpkg_metadata_reference (
        reference_scope TEXT NOT NULL, table_name TEXT, column_name TEXT, row_id_value INTEGER,
        timestamp DATETIME NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ','now')), md_file_id INTEGER NOT NULL,
        md_parent_id INTEGER, CONSTRAINT crmr_mfi_fk FOREIGN KEY (md_file_id) REFERENCES gpkg_metadata(id),
        CONSTRAINT crmr_mpi_fk FOREIGN KEY (md_parent_id) REFERENCES gpkg_metadata(id))""",
)


def _put_metadata(path: Path, doc: dict) -> None:
    """(Re)place riverdepth's dataset-level JSON document in the GeoPackage metadata extension."""
    con = sqlite3.connect(path)
    try:
        for ddl in _METADATA_DDL:
            con.execute(ddl)
        con.execute("CREATE TABLE IF NOT EXISTS gpkg_extensions (table_name TEXT, column_name TEXT, "
                    "extension_name TEXT NOT NULL, definition TEXT NOT NULL, scope TEXT NOT NULL, "
                    "CONSTRAINT ge_tce UNIQUE (table_name, column_name, extension_name))")
        for table in ("gpkg_metadata", "gpkg_metadata_reference"):
            con.execute("INSERT OR IGNORE INTO gpkg_extensions (table_name, column_name, extension_name, definition, "
                        "scope) VALUES (?, NULL, 'gpkg_metadata', 'http://www.geopackage.org/spec120/#extension_metadata',"
                        " 'read-write')", (table,))
        old = [r[0] for r in con.execute("SELECT id FROM gpkg_metadata WHERE md_standard_uri = ?", (METADATA_URI,))]
        for i in old:
            con.execute("DELETE FROM gpkg_metadata_reference WHERE md_file_id = ?", (i,))
            con.execute("DELETE FROM gpkg_metadata WHERE id = ?", (i,))
        cur = con.execute("INSERT INTO gpkg_metadata (md_scope, md_standard_uri, mime_type, metadata) "
                          "VALUES ('dataset', ?, 'application/json', ?)", (METADATA_URI, json.dumps(doc, default=str)))
        con.execute("INSERT INTO gpkg_metadata_reference (reference_scope, md_file_id) VALUES ('geopackage', ?)",
                    (cur.lastrowid,))
        con.commit()
    finally:
        con.close()


def read_metadata(path) -> dict:
    """riverdepth's provenance document of a GeoPackage ({} when it has none)."""
    con = sqlite3.connect(f"file:{Path(path)}?mode=ro", uri=True)
    try:
        if not con.execute("SELECT 1 FROM sqlite_master WHERE name = 'gpkg_metadata'").fetchone():
            return {}
        row = con.execute("SELECT metadata FROM gpkg_metadata WHERE md_standard_uri = ? ORDER BY id DESC LIMIT 1",
                          (METADATA_URI,)).fetchone()
        return json.loads(row[0]) if row else {}
    finally:
        con.close()


def as_stored(frame: pd.DataFrame) -> pd.DataFrame:
    """``frame`` with its times cut to the millisecond (``datetime64[ms]``), what a GeoPackage field holds and
    reads back as (GDAL without Arrow cuts, with Arrow it rounds: cutting first makes both write the same file).
    A frame without times is returned as is."""
    times = [c for c in frame.columns if frame[c].dtype.kind == "M" and frame[c].dt.unit != "ms"]
    if not times:
        return frame  # also a frame already stored: its times are in ms
    out = frame.copy(deep=False)  # the other columns are not copied
    for c in times:
        out[c] = out[c].dt.floor("ms").dt.as_unit("ms")
    return out


def read_layer(path, layer: str, columns=None) -> pd.DataFrame:
    """One layer of a GeoPackage (a GeoDataFrame for a feature table), read through Arrow; ``columns``: only these
    fields (and the geometry)."""
    return pyogrio.read_dataframe(path, layer=layer, columns=columns, use_arrow=True)


def _write_layers(tmp: Path, layers: dict, *, descriptions=None, layer_metadata=None,
                  first_creates: bool = True) -> None:
    for i, (name, frame) in enumerate(layers.items()):
        opts = {"OVERWRITE": "YES"}
        if descriptions and name in descriptions:
            opts["DESCRIPTION"] = descriptions[name]
        kwargs = {}
        if i == 0 and first_creates:
            # GeoPackage 1.2: what GDAL ≥ 2.2 and QGIS 3 read without a version warning
            kwargs["dataset_options"] = {"VERSION": "1.2"}
        if layer_metadata and name in layer_metadata:
            kwargs["layer_metadata"] = {str(k): str(v) for k, v in layer_metadata[name].items()}
        pyogrio.write_dataframe(as_stored(frame), tmp, layer=name, driver="GPKG", layer_options=opts, use_arrow=True,
                                **kwargs)


def _put_styles(path: Path, styles: dict[str, str], geometry_layers: set[str], when: str | None = None) -> None:
    """(Re)place the default QGIS style of each layer in ``layer_styles`` (``update_time`` = ``when``, ISO 8601
    UTC; default now)."""
    now = when or _dt.datetime.now(_dt.timezone.utc).strftime("%Y-%m-%dT%H:%M:%S.%fZ")[:-4] + "Z"
    con = sqlite3.connect(path)
    try:
        con.execute(_LAYER_STYLES_DDL)
        registered = con.execute("SELECT 1 FROM gpkg_contents WHERE table_name = 'layer_styles'").fetchone()
        if not registered:
            con.execute("INSERT INTO gpkg_contents (table_name, data_type, identifier, description, last_change) "
                        "VALUES ('layer_styles', 'attributes', 'layer_styles', 'QGIS default styles of the layers', ?)",
                        (now,))
        for layer, qml in styles.items():
            geom = GEOMETRY_COLUMN if layer in geometry_layers else ""
            con.execute("DELETE FROM layer_styles WHERE f_table_name = ?", (layer,))
            con.execute("INSERT INTO layer_styles (f_table_catalog, f_table_schema, f_table_name, f_geometry_column, "
                        "styleName, styleQML, styleSLD, useAsDefault, description, owner, ui, update_time) "
                        "VALUES ('', '', ?, ?, ?, ?, '', 1, ?, 'riverdepth', '', ?)",
                        (layer, geom, f"{layer} (riverdepth)", qml, f"riverdepth default style of {layer}", now))
        # keep GDAL's cached feature count right if it tracks the table
        has_ogr = con.execute("SELECT 1 FROM sqlite_master WHERE name = 'gpkg_ogr_contents'").fetchone()
        if has_ogr:
            n = con.execute("SELECT COUNT(*) FROM layer_styles").fetchone()[0]
            con.execute("DELETE FROM gpkg_ogr_contents WHERE table_name = 'layer_styles'")
            con.execute("INSERT INTO gpkg_ogr_contents (table_name, feature_count) VALUES ('layer_styles', ?)", (n,))
        con.commit()
    finally:
        con.close()


def _geometry_layers(layers: dict) -> set[str]:
    return {name for name, f in layers.items() if isinstance(f, gpd.GeoDataFrame)}


def write_gpkg(path, layers: dict[str, pd.DataFrame], *, styles: dict[str, str] | None = None,
               metadata: dict | None = None, descriptions: dict[str, str] | None = None,
               layer_metadata: dict[str, dict[str, str]] | None = None, style_time: str | None = None) -> None:
    """Write ``{layer name: GeoDataFrame or DataFrame}`` to ``path`` (replacing it atomically).

    See the module docstring for ``styles``, ``metadata``, ``descriptions`` and ``layer_metadata``;
    ``style_time`` is the styles' ``update_time`` (pass a fixed one for reproducible files).
    """
    with atomic_path(path, suffix=".gpkg") as tmp:
        _write_layers(tmp, layers, descriptions=descriptions, layer_metadata=layer_metadata)
        if metadata:
            _put_metadata(tmp, metadata)
        if styles:
            _put_styles(tmp, {k: v for k, v in styles.items() if k in layers}, _geometry_layers(layers), style_time)


def replace_layers(path, layers: dict[str, pd.DataFrame], *, styles: dict[str, str] | None = None,
                   descriptions: dict[str, str] | None = None, style_time: str | None = None) -> None:
    """Replace (or add) some layers of an existing GeoPackage, atomically: the file is copied, the layers
    rewritten in the copy and the copy renamed over the original."""
    path = Path(path)
    with atomic_path(path, suffix=".gpkg") as tmp:
        shutil.copy2(path, tmp)
        _write_layers(tmp, layers, descriptions=descriptions, first_creates=False)
        if styles:
            _put_styles(tmp, {k: v for k, v in styles.items() if k in layers}, _geometry_layers(layers), style_time)


def read_styles(path) -> pd.DataFrame:
    """The ``layer_styles`` rows of a GeoPackage (empty frame when it has none)."""
    con = sqlite3.connect(f"file:{Path(path)}?mode=ro", uri=True)
    try:
        if not con.execute("SELECT 1 FROM sqlite_master WHERE name = 'layer_styles'").fetchone():
            return pd.DataFrame(columns=["f_table_name", "f_geometry_column", "styleName", "useAsDefault"])
        return pd.read_sql_query("SELECT * FROM layer_styles", con)
    finally:
        con.close()
