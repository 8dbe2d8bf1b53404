"""Tests for riverdepth.tide.separation and the GNSS reduction mode: a CD model from one day reduces another."""

from __future__ import annotations

import numpy as np
import pytest

from riverdepth.errors import ConfigError, InputFormatError
from riverdepth.pipeline import process
from riverdepth.tide.separation import build_separation, read_separation
from tests.days import survey_toml_elsewhere


def test_model_averages_passes_and_round_trips(tmp_path):
    """Two passes with opposite ±5 cm tide errors average to the true CD height; the CSV round-trips."""
    s = np.tile(np.arange(0, 5000, 5.0), 2)
    true = 48.0 + 1e-5 * s
    passes = np.repeat(["1 downstream", "2 upstream"], s.size // 2)
    cd = true + np.where(passes == "1 downstream", 0.05, -0.05)
    model = build_separation(s, cd, passes, bin_m=500.0, tide_uncertainty=np.full(s.size, 0.1))
    h, u, inside = model.at([250.0, 2600.0, 6000.0])
    np.testing.assert_allclose(h[:2], 48.0 + 1e-5 * np.array([250.0, 2600.0]), atol=1e-3)
    assert inside.tolist() == [True, True, False] and np.isnan(h[2])
    assert np.all(u[:2] > 0.05)  # pass spread (0.05) ⊕ tide σ / √2
    model.write(tmp_path / "m.csv")
    back = read_separation(tmp_path / "m.csv")
    np.testing.assert_allclose(back.cd_height_m, model.cd_height_m, atol=1e-4)
    assert back.meta["bin_m"] == "500.0"


def test_bad_model_file(tmp_path):
    """A CSV without the model's columns is a clear error."""
    (tmp_path / "bad.csv").write_text("a,b\n1,2\n")
    with pytest.raises(InputFormatError, match="cd_height_m"):
        read_separation(tmp_path / "bad.csv")


def test_gnss_reduction_agrees_with_tables_within_uncertainty(earlier_cd_model, short_day, tmp_path):
    """Today (the short day) reduced by GNSS + the earlier day's CD model (other tide phase, other noise; conftest's
    earlier_cd_model): agrees with the tables within 2σ, and with truth."""
    model = read_separation(earlier_cd_model)
    # 500-m bins over the reach both days ran (km 1–8), every one with a CD height
    assert model.chainage_m[0] <= 1000.0 and model.chainage_m[-1] >= 7500.0 and np.isfinite(model.cd_height_m).all()
    gnss_mode = f'beyond_gauges = "hold"\nmode = "gnss"\nseparation_model = "{earlier_cd_model}"'
    toml = survey_toml_elsewhere(short_day, tmp_path, ('beyond_gauges = "hold"', gnss_mode))
    res = process(toml)
    comp = res.summary["reduction_comparison"]
    assert comp["n"] > 10000
    assert comp["within_2_sigma"] >= 0.95
    assert abs(comp["mean_m"]) <= 2 * comp["combined_sigma_mean_m"]
    truth = res.summary["truth"]
    assert truth["depth_cd"]["rms_m"] <= 0.15
    assert res.summary["tide"]["mode"] == "gnss" and res.summary["tide"]["source"] == str(earlier_cd_model)


def test_gnss_mode_needs_a_model(short_day, tmp_path):
    """mode = 'gnss' without separation_model is refused with what to do."""
    no_model = 'beyond_gauges = "hold"\nmode = "gnss"'
    bad = survey_toml_elsewhere(short_day, tmp_path, ('beyond_gauges = "hold"', no_model))
    with pytest.raises(ConfigError, match="separation_model.*cd_separation.csv written by `riverdepth process`"):
        process(bad)
