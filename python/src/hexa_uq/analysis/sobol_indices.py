"""Sobol' indices (first order and total) of a study output with respect to
T and p, with SALib: Saltelli's design and the Jansen/Saltelli estimators
with bootstrap intervals. The design and the estimators belong together (the
estimators read the design's rows in its order), so both live here."""

from __future__ import annotations

from typing import Any

import numpy as np
from SALib.analyze import sobol as sobol_analysis
from SALib.sample import sobol as sobol_design

from ..flight import Ambient, Sample
from ..samplers.box import Box

PARAMETERS = ("T_amb", "p_amb")
CONFIDENCE = 0.95


def problem(box: Box) -> dict[str, Any]:
    return {"num_vars": 2, "names": list(PARAMETERS), "bounds": [list(box.temperature_k), list(box.pressure_pa)]}


def saltelli_samples(box: Box, base: int, seed: int) -> list[Sample]:
    """N (d + 2) = 4 N points (first-order and total indices, no second order)."""
    if base < 2 or base & (base - 1):
        raise ValueError(f"--base must be a power of 2 (Sobol' sequence balance), not {base}")
    points = sobol_design.sample(problem(box), base, calc_second_order=False, scramble=True, seed=seed)
    return [Sample(i, Ambient(float(t), float(p))) for i, (t, p) in enumerate(points)]


def indices(box: Box, values: np.ndarray[Any, np.dtype[np.float64]], seed: int) -> dict[str, list[float]]:
    result = sobol_analysis.analyze(
        problem(box), values, calc_second_order=False, conf_level=CONFIDENCE, seed=seed, print_to_console=False
    )
    return {k: [float(x) for x in result[k]] for k in ("S1", "S1_conf", "ST", "ST_conf")}
