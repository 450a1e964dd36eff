"""Latin hypercube: one point in each of `n` strata of each dimension."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray


def unit_points(n: int, rng: np.random.Generator, dimensions: int = 2) -> NDArray[np.float64]:
    """`n` points in [0, 1)^dimensions, one per stratum [k/n, (k+1)/n) of each coordinate."""
    # Imported here: scipy.stats is slow to import, and every
    # Dask worker process imports the samplers' importers.
    from scipy.stats import qmc

    points: NDArray[np.float64] = qmc.LatinHypercube(d=dimensions, rng=rng).random(n)
    return points
