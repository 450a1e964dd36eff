"""Sobol' indices (first order and total) of a study output with respect to
its uncertain inputs (by default T and p), with SALib: Saltelli's design and
the Jansen/Saltelli estimators with bootstrap intervals. The design is drawn
in the unit cube and mapped through each input's inverse CDF, so any
distribution is sampled the same way. The design and the estimators belong
together (the estimators read the design's rows in its order), so both live
here."""

from __future__ import annotations

from typing import Any

import numpy as np
from SALib.analyze import sobol as sobol_analysis
from SALib.sample import sobol as sobol_design

from ..flight import Sample
from ..samplers.box import Box
from ..samplers.inputs import InputSpace, as_space

PARAMETERS = ("T_amb", "p_amb")  # the paper's inputs
CONFIDENCE = 0.95


def problem(space: Box | InputSpace) -> dict[str, Any]:
    """SALib's problem in the unit cube, one dimension per input of `space`."""
    names = as_space(space).names()
    return {"num_vars": len(names), "names": names, "bounds": [[0.0, 1.0]] * len(names)}


def saltelli_samples(space: Box | InputSpace, base: int, seed: int) -> list[Sample]:
    """N (d + 2) points (first-order and total indices, no second order): 4 N for T and p."""
    if base < 2 or base & (base - 1):
        raise ValueError(f"--base must be a power of 2 (Sobol' sequence balance), not {base}")
    inputs = as_space(space)
    unit = sobol_design.sample(problem(inputs), base, calc_second_order=False, scramble=True, seed=seed)
    return inputs.samples(np.asarray(unit, dtype=np.float64))


def indices(
    space: Box | InputSpace, values: np.ndarray[Any, np.dtype[np.float64]], seed: int
) -> dict[str, list[float]]:
    result = sobol_analysis.analyze(
        problem(space), values, calc_second_order=False, conf_level=CONFIDENCE, seed=seed, print_to_console=False
    )
    return {k: [float(x) for x in result[k]] for k in ("S1", "S1_conf", "ST", "ST_conf")}
