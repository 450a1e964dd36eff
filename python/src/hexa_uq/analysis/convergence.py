"""How a study's answers settle as samples are added: the 95 % band width
(97.5th minus 2.5th percentile, `numpy.percentile`) of an output over the
first n_s samples, with a bootstrap interval, and Sobol' indices from the
prefixes of one Saltelli design (its first 4 N' rows are the design of base
N', its rows coming in groups of d + 2 per base point)."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..samplers.box import Box
from ..samplers.inputs import InputSpace, as_space
from .sobol_indices import indices
from .statistics import PERCENTILES

# The two outputs: (column name, label with unit).
OUTPUTS = {
    "hold_offset_m": "final altitude error (m)",
    "peak_horizontal_error_m": "peak horizontal error (m)",
}
CONFIDENCE = 0.95
BOOTSTRAP_RESAMPLES = 400
SMALLEST_BASE = 16  # the shortest prefix of the Saltelli design whose indices are reported


def sample_counts(n: int) -> list[int]:
    """10, 30, 100, 300, ... below n, then n itself."""
    counts = [c for k in range(1, 12) for c in (10**k, 3 * 10**k) if c < n]
    return [*counts, n]


def band_width(values: NDArray[np.float64]) -> float:
    low, high = np.percentile(values, PERCENTILES)
    return float(high - low)


def band_widths(values: NDArray[np.float64], counts: Sequence[int], seed: int) -> list[dict[str, float]]:
    """The band width of the first n_s values, for each n_s in `counts`, with
    a percentile-bootstrap interval at `CONFIDENCE` (resampling those n_s)."""
    rng = np.random.default_rng(seed)
    rows = []
    for n_s in counts:
        head = values[:n_s]
        resampled = head[rng.integers(0, n_s, size=(BOOTSTRAP_RESAMPLES, n_s))]
        low, high = np.percentile(resampled, PERCENTILES, axis=1)
        interval = np.percentile(high - low, [50 * (1 - CONFIDENCE), 50 * (1 + CONFIDENCE)])
        rows.append({"n_s": n_s, "width": band_width(head), "low": float(interval[0]), "high": float(interval[1])})
    return rows


def prefix_bases(base: int) -> list[int]:
    """SMALLEST_BASE, 2 SMALLEST_BASE, ... base (powers of 2)."""
    bases = [base]
    while bases[-1] // 2 >= SMALLEST_BASE:
        bases.append(bases[-1] // 2)
    return bases[::-1]


def sobol_convergence(
    space: Box | InputSpace, values: NDArray[np.float64], base: int, seed: int
) -> list[dict[str, Any]]:
    """Indices of each output from the design's prefixes of N' (d + 2) runs (4 N' for T and p)."""
    names = as_space(space).names()
    rows = []
    for prefix in prefix_bases(base):
        runs = (len(names) + 2) * prefix
        for j, output in enumerate(OUTPUTS):
            found = indices(space, values[:runs, j], seed)
            for k, parameter in enumerate(names):
                entry = {"runs": runs, "base": prefix, "output": output, "parameter": parameter}
                rows.append(entry | {name: v[k] for name, v in found.items()})
    return rows
