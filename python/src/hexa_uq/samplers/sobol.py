"""Scrambled Sobol' points: a low-discrepancy sequence, randomised by the seed."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray


def unit_points(n: int, rng: np.random.Generator, dimensions: int = 2) -> NDArray[np.float64]:
    """The first `n` points in [0, 1)^dimensions of a scrambled Sobol' sequence."""
    # Imported here: scipy.stats is slow to import, and every
    # Dask worker process imports the samplers' importers.
    from scipy.stats import qmc

    # Balance properties hold for powers of 2; scipy warns otherwise.
    points: NDArray[np.float64] = qmc.Sobol(d=dimensions, scramble=True, rng=rng).random(n)
    return points
