"""Every sampler by the name `--sampler` accepts, and the design it draws:
`n` samples in the box, reproducible from the seed."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from numpy.typing import NDArray

from ..flight import Ambient, Sample
from . import lhs, mc, sobol
from .box import Box

Sampler = Callable[[int, np.random.Generator], NDArray[np.float64]]  # (n, rng) -> n points in [0, 1)^2

SAMPLERS: dict[str, Sampler] = {
    "mc": mc.unit_points,
    "lhs": lhs.unit_points,
    "sobol": sobol.unit_points,
}


def unit_points(sampler: str, n: int, seed: int) -> NDArray[np.float64]:
    """`n` points in [0, 1)^2 from the sampler named `sampler`, its generator seeded with `seed`."""
    if n < 1:
        raise ValueError(f"the number of samples must be at least 1, not {n}")
    rng = np.random.default_rng(seed)
    if sampler not in SAMPLERS:
        raise ValueError(f"unknown sampler {sampler!r}; choose one of {', '.join(SAMPLERS)}")
    return SAMPLERS[sampler](n, rng)


def draw(sampler: str, n: int, seed: int, box: Box) -> list[Sample]:
    points = box.scale(unit_points(sampler, n, seed))
    return [Sample(i, Ambient(float(t), float(p))) for i, (t, p) in enumerate(points)]
