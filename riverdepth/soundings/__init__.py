"""Soundings: pings from the echo sounder, their QC filters, calibration (sound speed, tilt, latency), passes,
the reduction to chart datum, TVU and IHO order, and along-river profiles."""

from .calibrate import (BarCheck, LatencyEstimate, bar_check, correct_sound_speed, corrected_depth, estimate_latency,
                        latency_check, sound_speed)
from .passes import assign_passes, split_passes
from .pings import read_pings
from .profile import bin_by_chainage, compare_reductions, pass_agreement
from .qc import (beam_tilt_deg, depth_gate, depth_rate, flag_soundings, multiple_echoes, speed_limits, spikes,
                 steep_slope, stops, tilt)
from .reduce import reduce_soundings
from .tvu import (IHO_ORDERS, K95, allowed_tvu, best_order, estimate_tvu, order_shares, sounder_sigma, sounding_tvu,
                  tvu_components)

__all__ = ["BarCheck", "LatencyEstimate", "bar_check", "correct_sound_speed", "corrected_depth", "estimate_latency",
           "latency_check", "sound_speed", "assign_passes", "split_passes", "read_pings", "bin_by_chainage",
           "compare_reductions", "pass_agreement", "beam_tilt_deg", "depth_gate", "depth_rate", "flag_soundings",
           "multiple_echoes", "speed_limits", "spikes", "steep_slope", "stops", "tilt", "reduce_soundings",
           "IHO_ORDERS", "K95", "allowed_tvu", "best_order", "estimate_tvu", "order_shares", "sounder_sigma",
           "sounding_tvu", "tvu_components"]
