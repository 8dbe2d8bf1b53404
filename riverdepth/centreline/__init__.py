"""Centreline: the river's line from the mouth upstream, chainage and offset of points on it, and lines
fitted to survey tracks, to a river polygon or between two banks."""

from .fit import fit_tracks, longest_path, reverse_report, smooth_resample, split_passes
from .index import SegmentIndex, segment_dist2
from .line import DISTANCES, Centreline
from .orient import orient_by_tide
from .points import locate_points
from .skeleton import banks_centreline, polygon_centreline
from .track import continuous_segments, track_budget

__all__ = ["Centreline", "DISTANCES", "locate_points", "orient_by_tide", "fit_tracks", "split_passes",
           "smooth_resample", "longest_path", "reverse_report", "polygon_centreline", "banks_centreline",
           "SegmentIndex", "segment_dist2", "continuous_segments", "track_budget"]
