"""Text columns of many rows and few distinct values (pass names, flag names, IHO orders), built by Arrow.

A Python string per row costs ~0.3 µs to turn into pandas' ``str`` column; Arrow's take of a few names by
their codes ~30 ns: a million-ping day's five text columns in 0.15 s instead of 1.5 s.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
import pyarrow as pa

__all__ = ["labels"]


def labels(codes, names) -> pd.api.extensions.ExtensionArray:
    """``names[codes]`` as a pandas ``str`` array (the dtype pandas gives a column of Python strings)."""
    taken = pa.array(list(names), pa.large_string()).take(pa.array(np.asarray(codes, np.int64).ravel()))
    return pd.array(taken, dtype="str")
