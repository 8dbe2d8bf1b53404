"""Random processes of the simulator: correlated (AR(1)) noise and bursts of consecutive samples."""

from __future__ import annotations

import numpy as np

__all__ = ["ar1", "bursts"]


def ar1(rng, n: int, tau_s: float, sigma: float, dt: float = 1.0):
    """Stationary AR(1) (first-order Gauss-Markov) series, correlation time ``tau_s``, std ``sigma``."""
    if n == 0:
        return np.zeros(0)
    rho = np.exp(-dt / tau_s)
    e = rng.standard_normal(n) * sigma * np.sqrt(1.0 - rho * rho)
    e[0] = rng.standard_normal() * sigma
    from scipy.signal import lfilter  # here: scipy.signal takes ~1.5 s to import, `process` never needs it

    return lfilter([1.0], [1.0, -rho], e)


def bursts(rng, eligible: np.ndarray, fraction: float, lengths: tuple[int, int]):
    """Mark bursts of consecutive eligible samples covering about ``fraction`` of them.

    Returns (mask over all samples, burst id per sample or −1).
    """
    idx = np.flatnonzero(eligible)
    mask, ids = np.zeros(eligible.size, bool), np.full(eligible.size, -1)
    lo, hi = lengths
    nb = min(rng.poisson(fraction * idx.size / (0.5 * (lo + hi)) if idx.size else 0), idx.size)
    if nb == 0:
        return mask, ids
    starts = np.sort(rng.choice(idx.size, nb, replace=False))
    ends = np.minimum(starts + rng.integers(lo, hi + 1, nb), idx.size)
    mark = np.zeros(idx.size + 1, int)
    np.add.at(mark, starts, 1)
    np.add.at(mark, ends, -1)
    inside = np.cumsum(mark)[:-1] > 0
    first = np.zeros(idx.size, int)
    first[starts] = 1
    mask[idx[inside]] = True
    ids[idx[inside]] = (np.cumsum(first) - 1)[inside]
    return mask, ids
