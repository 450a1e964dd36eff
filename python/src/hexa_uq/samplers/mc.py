"""Plain Monte Carlo: independent uniform points of the unit cube."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray


def unit_points(n: int, rng: np.random.Generator, dimensions: int = 2) -> NDArray[np.float64]:
    """`n` independent uniform points in [0, 1)^dimensions."""
    return rng.random((n, dimensions))
