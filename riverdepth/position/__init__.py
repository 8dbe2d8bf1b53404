"""Positioning: one UTC time base, the GNSS antennas and their quality, vessel motion and attitude, and the
epochs → pings step that puts every ping's transducer in the projected CRS."""

from .dead_reckoning import dead_reckon
from .epochs import position_epochs, position_pings
from .gnss import flags_at, gnss_quality, read_antennas
from .motion import (attitude_from_antennas, heading_from_track, heave_from_height, rotation_vessel_to_enu,
                     speed_over_ground, squat, transducer_draft, vessel_to_enu)
from .timebase import apply_latency, interp_angle_deg, interp_at, repair_clock, sort_unique

__all__ = ["dead_reckon", "position_epochs", "position_pings", "flags_at", "gnss_quality", "read_antennas",
           "attitude_from_antennas", "heading_from_track", "heave_from_height", "rotation_vessel_to_enu",
           "speed_over_ground", "squat", "transducer_draft", "vessel_to_enu", "apply_latency", "interp_angle_deg",
           "interp_at", "repair_clock", "sort_unique"]
