"""Plain Monte Carlo: independent uniform points of the unit square."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray


def unit_points(n: int, rng: np.random.Generator) -> NDArray[np.float64]:
    """`n` independent uniform points in [0, 1)^2."""
    return rng.random((n, 2))
