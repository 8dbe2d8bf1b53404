"""Tests for riverdepth.position.motion: rotation conventions, two-antenna attitude, lever arms, heave."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from riverdepth.position import motion


def test_forward_axis_points_along_heading():
    """Heading 90° (grid east): the vessel x axis maps to +E, y (starboard) to −N, z (down) to −U."""
    r = motion.rotation_vessel_to_enu([90.0], [0.0], [0.0])[0]
    np.testing.assert_allclose(r @ [1, 0, 0], [1, 0, 0], atol=1e-12)
    np.testing.assert_allclose(r @ [0, 1, 0], [0, -1, 0], atol=1e-12)
    np.testing.assert_allclose(r @ [0, 0, 1], [0, 0, -1], atol=1e-12)


def test_positive_roll_puts_starboard_down_and_pitch_bow_up():
    """Roll +10° lowers a starboard offset; pitch +5° raises a forward offset."""
    stbd = motion.vessel_to_enu([0, 1, 0], [0.0], [0.0], [10.0])[0]
    assert stbd[2] == pytest.approx(-np.sin(np.radians(10)))
    bow = motion.vessel_to_enu([1, 0, 0], [0.0], [5.0], [0.0])[0]
    assert bow[2] == pytest.approx(np.sin(np.radians(5)))


@settings(max_examples=60, deadline=None)
@given(st.floats(0, 360), st.floats(-5, 5), st.floats(-8, 8))
def test_rotation_is_orthonormal(h, p, r):
    """Every rotation matrix is orthonormal with determinant +1 (lengths preserved)."""
    m = motion.rotation_vessel_to_enu([h], [p], [r])[0]
    np.testing.assert_allclose(m @ m.T, np.eye(3), atol=1e-12)
    assert np.linalg.det(m) == pytest.approx(1.0)


@settings(max_examples=60, deadline=None)
@given(st.floats(0, 359.9), st.floats(-3, 3))
def test_attitude_from_antennas_inverts_the_rotation(h, r):
    """Antennas placed with a known heading and roll (no pitch) give that heading and roll back."""
    port, stbd = (0.0, -1.2, -2.8), (0.0, 1.2, -2.8)
    p = motion.vessel_to_enu(port, [h], [0.0], [r])
    s = motion.vessel_to_enu(stbd, [h], [0.0], [r])
    heading, roll = motion.attitude_from_antennas(p, s, port, stbd)
    assert (heading[0] - h + 180) % 360 - 180 == pytest.approx(0, abs=1e-9)
    assert roll[0] == pytest.approx(r, abs=1e-9)


def test_speed_and_squat():
    """A straight run at 3 m/s gives 3 m/s; squat = c·V²."""
    t = np.arange(100.0)
    v = motion.speed_over_ground(t, 3 * t, np.zeros_like(t))
    np.testing.assert_allclose(v, 3.0)
    assert motion.squat(3.0, 0.006) == pytest.approx(0.054)


def test_heave_recovers_waves_not_tide():
    """A 3.5-s wave on a slowly rising tide: heave ≈ the wave, the tide is removed."""
    t = np.arange(0, 600, 1.0)
    wave = 0.15 * np.sin(2 * np.pi * t / 3.5)
    tide = 0.001 * t
    heave = motion.heave_from_height(t, 48 + tide + wave, window_s=30)
    inner = slice(20, -20)
    assert np.sqrt(np.mean((heave[inner] - wave[inner]) ** 2)) < 0.02
