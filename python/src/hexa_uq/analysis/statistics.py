"""Ensemble statistics over samples: the mean and 95 % band at each instant
(`numpy.percentile`, default linear interpolation) and the convergence
metrics (61)-(62) against the number of samples."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

PERCENTILES = (2.5, 97.5)


@dataclass(frozen=True)
class Bands:
    """Per instant and signal (arrays of shape (time, signal))."""

    mean: NDArray[np.float64]
    low: NDArray[np.float64]  # 2.5th percentile
    high: NDArray[np.float64]  # 97.5th percentile

    def width(self) -> NDArray[np.float64]:
        return self.high - self.low


def bands(histories: NDArray[np.float64]) -> Bands:
    """`histories[n, k, j]`: sample n, instant k, signal j."""
    if histories.shape[0] == 0:
        raise ValueError("no successful sample to compute statistics from")
    low, high = np.percentile(histories, PERCENTILES, axis=0)
    return Bands(histories.mean(axis=0), low, high)


def convergence_metric(time: NDArray[np.float64], vectors: NDArray[np.float64]) -> NDArray[np.float64]:
    """delta(n_s) = ((1/n_s) sum_{n<=n_s} integral_0^tf |x(t, n)|^2 dt)^(1/2), for
    n_s = 1..N, from `vectors[n, k, :]` (sample n at time[k]); (61) with x = r,
    (62) with x = the Euler angles. The integral is the trapezoidal rule."""
    integrals = np.trapezoid(np.sum(vectors**2, axis=2), time, axis=1)
    counts = np.arange(1, vectors.shape[0] + 1)
    result: NDArray[np.float64] = np.sqrt(np.cumsum(integrals) / counts)
    return result
