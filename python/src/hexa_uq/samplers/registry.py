"""Every sampler by the name `--sampler` accepts, and the design it draws:
`n` samples of the study's inputs, reproducible from the seed."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from numpy.typing import NDArray

from ..flight import Sample
from . import lhs, mc, sobol
from .box import Box
from .inputs import InputSpace, as_space

Sampler = Callable[[int, np.random.Generator, int], NDArray[np.float64]]  # (n, rng, d) -> n points in [0, 1)^d

SAMPLERS: dict[str, Sampler] = {
    "mc": mc.unit_points,
    "lhs": lhs.unit_points,
    "sobol": sobol.unit_points,
}


def unit_points(sampler: str, n: int, seed: int, dimensions: int = 2) -> NDArray[np.float64]:
    """`n` points in [0, 1)^dimensions from the sampler named `sampler`, its generator seeded with `seed`."""
    if n < 1:
        raise ValueError(f"the number of samples must be at least 1, not {n}")
    rng = np.random.default_rng(seed)
    if sampler not in SAMPLERS:
        raise ValueError(f"unknown sampler {sampler!r}; choose one of {', '.join(SAMPLERS)}")
    return SAMPLERS[sampler](n, rng, dimensions)


def draw(sampler: str, n: int, seed: int, space: Box | InputSpace) -> list[Sample]:
    """`n` samples of `space` (a box: the paper's T-p box), each unit point mapped through the inverse CDFs."""
    inputs = as_space(space)
    return inputs.samples(unit_points(sampler, n, seed, len(inputs.dimensions())))
