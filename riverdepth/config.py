"""survey.toml: schema, loading and validation (every message names the file and key)."""

from __future__ import annotations

import datetime as dt
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from .errors import ConfigError, InputFileError

__all__ = ["SurveyConfig", "load_config", "SCHEMA"]

# section -> key -> (type, default). A default of REQUIRED means the key must be given; None = optional.
REQUIRED = object()
_PATH, _FLOAT, _STR, _VEC3, _INT = "path", "number", "string", "[x, y, z] in metres", "integer"

SCHEMA: dict[str, dict[str, tuple[str, Any]]] = {
    "survey": {"name": (_STR, "survey"), "crs": (_STR, "auto"), "date": (_STR, None)},
    "gnss": {
        "port_pos": (_PATH, None), "starboard_pos": (_PATH, None), "nmea": (_PATH, None),
        "latency_s": (_FLOAT, 0.0), "max_gap_s": (_FLOAT, 3.0), "dead_reckoning_s": (_FLOAT, 10.0),
        "min_satellites": (_INT, 5), "max_sdu_m": (_FLOAT, 0.10), "max_sdh_m": (_FLOAT, 0.10), "max_hdop": (_FLOAT, 4.0),
    },
    "sounder": {"log": (_PATH, REQUIRED), "latency_s": (_FLOAT, 0.0), "sentence": (_STR, "auto"),
                "beam_half_angle_deg": (_FLOAT, 4.0), "nominal_sound_speed_ms": (_FLOAT, None),
                "sound_speed_ms": (_FLOAT, None), "water_temperature_c": (_FLOAT, None), "salinity_psu": (_FLOAT, None)},
    "vessel": {
        "port_antenna": (_VEC3, (0.0, 0.0, 0.0)), "starboard_antenna": (_VEC3, None),
        "transducer": (_VEC3, REQUIRED), "waterline_z": (_FLOAT, 0.0),
        "squat_coefficient": (_FLOAT, 0.0), "pitch_deg": (_FLOAT, 0.0), "heave_sigma_m": (_FLOAT, 0.02),
    },
    "centreline": {"file": (_PATH, None), "layer": (_STR, None), "reverse": ("boolean", False),
                   "fit_spacing_m": (_FLOAT, 50.0), "fit_smooth_m": (_FLOAT, 1000.0), "mouth": (_STR, None),
                   "distance": (_STR, "grid"), "height_m": (_FLOAT, None)},
    "tide": {"tables": (_PATH, None), "beyond_gauges": (_STR, "hold"), "constant_level_m": (_FLOAT, None),
             "mode": (_STR, "tables"), "separation_model": (_PATH, None)},
    "qc": {
        "min_depth_m": (_FLOAT, 0.3), "max_depth_m": (_FLOAT, 100.0), "stop_speed_ms": (_FLOAT, 0.5),
        "multiple_echo_window_s": (_FLOAT, 20.0), "multiple_echo_tolerance": (_FLOAT, 0.15),
        "max_offset_m": (_FLOAT, 2000.0), "profile_bin_m": (_FLOAT, 100.0), "cd_bin_m": (_FLOAT, 500.0),
        "max_speed_ms": (_FLOAT, 6.0), "max_tilt_deg": (_FLOAT, 10.0),
        "spike_window_s": (_FLOAT, 10.0), "spike_n_mad": (_FLOAT, 5.0), "spike_min_m": (_FLOAT, 0.3),
        "latency_uncertainty_s": (_FLOAT, 0.05), "steep_slope_limit_m": (_FLOAT, 0.10),
        "estimate_latency": ("boolean", True),
    },
    "truth": {"dir": (_PATH, None)},
    "products": {"cell_m": (_FLOAT, 10.0), "anisotropy": (_FLOAT, 3.0), "corridor_across_m": (_FLOAT, 20.0),
                 "corridor_along_m": (_FLOAT, 200.0), "grid_extent": (_STR, "band"),
                 "contour_interval_m": (_FLOAT, 1.0), "cross_sections_m": ("list of numbers", None),
                 "landmarks": (_PATH, None), "river_polygon": (_PATH, None), "station_interval_m": (_FLOAT, 1000.0)},
}
_REQUIRED_SECTIONS = ("sounder", "vessel")
_CHOICES = {("products", "grid_extent"): ("band", "corridor"), ("centreline", "distance"): ("grid", "ground"), ("tide", "beyond_gauges"): ("hold", "refuse"), ("tide", "mode"): ("tables", "gnss"), ("sounder", "sentence"): ("auto", "DPT", "DBT", "DBS")}


@dataclass
class SurveyConfig:
    """Validated survey configuration; paths are absolute (resolved against the toml's folder)."""

    path: Path
    sections: dict[str, dict[str, Any]] = field(default_factory=dict)

    def __getitem__(self, section: str) -> dict[str, Any]:
        return self.sections[section]

    def as_dict(self) -> dict[str, dict[str, Any]]:
        """Plain JSON-friendly copy (paths as strings), for provenance."""
        return {s: {k: (str(v) if isinstance(v, Path) else v) for k, v in kv.items()} for s, kv in self.sections.items()}


def _coerce(kind: str, value: Any, where: str, base: Path):
    if kind == _PATH:
        if not isinstance(value, str) or not value:
            raise ConfigError(f"{where} = {value!r}: expected a file path (string, relative to the survey.toml)")
        return (base / value).resolve()
    if kind == _FLOAT:
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise ConfigError(f"{where} = {value!r}: expected a number")
        return float(value)
    if kind == _STR:
        if isinstance(value, dt.date):
            return value.isoformat()
        if not isinstance(value, str):
            raise ConfigError(f"{where} = {value!r}: expected a string")
        return value
    if kind == _INT:
        if isinstance(value, bool) or not isinstance(value, int):
            raise ConfigError(f"{where} = {value!r}: expected a whole number")
        return value
    if kind == "list of numbers":
        if not isinstance(value, list) or any(isinstance(v, bool) or not isinstance(v, int | float) for v in value):
            raise ConfigError(f"{where} = {value!r}: expected a list of numbers, e.g. [5000, 12500]")
        return [float(v) for v in value]
    if kind == "boolean":
        if not isinstance(value, bool):
            raise ConfigError(f"{where} = {value!r}: expected true or false")
        return value
    if kind == _VEC3:
        if (not isinstance(value, list) or len(value) != 3
                or any(isinstance(v, bool) or not isinstance(v, int | float) for v in value)):
            raise ConfigError(f"{where} = {value!r}: expected {kind} (x forward, y starboard, z down)")
        vec = tuple(float(v) for v in value)
        if max(abs(v) for v in vec) > 100:
            raise ConfigError(f"{where} = {value!r}: offsets over 100 m — are they in centimetres or mm? "
                              "riverdepth expects metres")
        return vec
    raise AssertionError(kind)  # pragma: no cover - schema typo


def load_config(path) -> SurveyConfig:
    """Read and validate ``survey.toml``; unknown sections/keys and wrong types are errors."""
    path = Path(path)
    try:
        raw = tomllib.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise InputFileError(f"{path}: no such survey file (create one like demo-survey/survey.toml "
                             "written by `riverdepth demo`)") from None
    except OSError as exc:
        raise InputFileError(f"{path}: cannot read ({exc.strerror})") from None
    except UnicodeDecodeError:
        raise ConfigError(f"{path}: not a text file (expected TOML)") from None
    except tomllib.TOMLDecodeError as exc:
        raise ConfigError(f"{path}: not valid TOML ({exc})") from None
    base = path.resolve().parent
    sections: dict[str, dict[str, Any]] = {}
    for name in raw:
        if name not in SCHEMA:
            raise ConfigError(f"{path}: unknown section [{name}] (known: {', '.join(SCHEMA)})")
        if not isinstance(raw[name], dict):
            raise ConfigError(f"{path}: {name} must be a [section], not a value")
    for section, keys in SCHEMA.items():
        given = raw.get(section, {})
        if section in _REQUIRED_SECTIONS and section not in raw:
            raise ConfigError(f"{path}: missing section [{section}] (needs {', '.join(k for k, (_, d) in keys.items() if d is REQUIRED)})")
        for key in given:
            if key not in keys:
                raise ConfigError(f"{path}: unknown key {section}.{key} (known in [{section}]: {', '.join(keys)})")
        values = {}
        for key, (kind, default) in keys.items():
            where = f"{path}: {section}.{key}"
            if key in given:
                values[key] = _coerce(kind, given[key], where, base)
            elif default is REQUIRED:
                raise ConfigError(f"{path}: missing key {section}.{key} ({kind})")
            else:
                values[key] = default
            choices = _CHOICES.get((section, key))
            if choices and values[key] not in choices:
                raise ConfigError(f"{where} = {values[key]!r}: expected one of {', '.join(choices)}")
        sections[section] = values
    if sections["survey"]["date"] is not None:
        try:
            dt.date.fromisoformat(sections["survey"]["date"])
        except ValueError:
            raise ConfigError(f"{path}: survey.date = {sections['survey']['date']!r}: expected YYYY-MM-DD") from None
    g = sections["gnss"]
    if g["port_pos"] is None and g["nmea"] is None:
        raise ConfigError(f"{path}: [gnss] needs port_pos (RTKLIB .pos) and/or nmea (a GGA log) for positions")
    if g["starboard_pos"] is not None and sections["vessel"]["starboard_antenna"] is None:
        raise ConfigError(f"{path}: gnss.starboard_pos is given but vessel.starboard_antenna is not")
    for key in ("max_gap_s",):
        if g[key] <= 0:
            raise ConfigError(f"{path}: gnss.{key} = {g[key]}: must be > 0 seconds")
    if abs(sections["sounder"]["latency_s"]) > 10:
        raise ConfigError(f"{path}: sounder.latency_s = {sections['sounder']['latency_s']}: over 10 s — is it in ms? expected seconds")
    for section, keys in sections.items():
        for key, value in keys.items():
            if SCHEMA[section][key][0] == _PATH and value is not None and not value.exists():
                raise InputFileError(f"{path}: {section}.{key}: {value} does not exist")
    snd = sections["sounder"]
    if snd["water_temperature_c"] is not None and snd["sound_speed_ms"] is not None:
        raise ConfigError(f"{path}: give sounder.sound_speed_ms or sounder.water_temperature_c (+ salinity_psu), not both")
    if (snd["sound_speed_ms"] is not None or snd["water_temperature_c"] is not None) and snd["nominal_sound_speed_ms"] is None:
        raise ConfigError(f"{path}: a sound-speed correction needs sounder.nominal_sound_speed_ms (the speed set in "
                          "the echo sounder, often 1500 m/s)")
    t = sections["tide"]
    if t["mode"] == "gnss" and t["separation_model"] is None:
        raise ConfigError(f"{path}: tide.mode = 'gnss' needs tide.separation_model (a cd_separation.csv written by "
                          "`riverdepth process` on an earlier day with tide tables)")
    q = sections["qc"]
    if not 0 <= q["min_depth_m"] < q["max_depth_m"]:
        raise ConfigError(f"{path}: qc.min_depth_m/max_depth_m = {q['min_depth_m']}/{q['max_depth_m']}: need 0 ≤ min < max")
    return SurveyConfig(path=path.resolve(), sections=sections)
