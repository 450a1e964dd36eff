"""The ensemble FMU as OpenTURNS functions, so that every OpenTURNS algorithm
(polynomial chaos, kriging, reliability, its Sobol' estimators) runs on the
study's fast path:

* `ensemble_function`: an `ot.Function` from (T_amb in K, p_amb in Pa) to
  the final altitude error and the peak horizontal error (m), the metrics
  `hold_offset_m` and `peak_horizontal_error_m` of `hexa-uq mc`;
* `ensemble_field_function`: an `ot.PointToFieldFunction` from the same
  point to the altitude error z - zbar and the horizontal error
  |(r - rbar)_xy| (m) on an `ot.RegularGrid` of the output instants;
* `input_distribution`: the inputs as an `ot.JointDistribution`, from
  (name, scipy.stats frozen distribution) pairs, the paper's uniform T-p box
  by default.

A sample evaluation flies the whole sample through one ensemble instance
(N = the sample size, or chunks of `chunk` vehicles), never point by point.
OpenTURNS is imported here only, when a function is made."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from .modes.ensemble_points import FIELDS, INPUTS, METRICS, EnsemblePoints
from .samplers.box import Box

UncertainInput = tuple[str, Any]  # (FMU variable name, scipy.stats frozen distribution)


def paper_inputs(box: Box | None = None) -> list[UncertainInput]:
    """T_amb and p_amb independent and uniform on the box (the paper's by default), as scipy.stats."""
    from scipy import stats

    box = box or Box()
    (t_low, t_high), (p_low, p_high) = box.temperature_k, box.pressure_pa
    return [("T_amb", stats.uniform(t_low, t_high - t_low)), ("p_amb", stats.uniform(p_low, p_high - p_low))]


def ot_marginal(frozen: Any) -> Any:
    """An OpenTURNS distribution equal to a scipy.stats frozen one: uniform and
    normal as OpenTURNS' own (their polynomial families, Legendre and Hermite,
    are then exact), any other through `ot.SciPyDistribution`."""
    import openturns as ot

    name = frozen.dist.name
    if name == "uniform":
        low, high = frozen.support()
        return ot.Uniform(float(low), float(high))
    if name == "norm":
        return ot.Normal(float(frozen.mean()), float(frozen.std()))
    return ot.Distribution(ot.SciPyDistribution(frozen))


def input_distribution(inputs: Sequence[UncertainInput] | None = None) -> Any:
    """The independent joint distribution of `inputs` (default `paper_inputs()`),
    described by their names. The ensemble varies T_amb and p_amb per vehicle:
    `inputs` names both, once each, in any order (the functions' input order)."""
    import openturns as ot

    inputs = list(inputs) if inputs is not None else paper_inputs()
    names = [name for name, _ in inputs]
    if sorted(names) != sorted(INPUTS):
        raise ValueError(
            f"the ensemble function's inputs are {' and '.join(INPUTS)}, once each, not {', '.join(names)}: "
            "the ensemble FMU varies only these per vehicle"
        )
    joint = ot.JointDistribution([ot_marginal(frozen) for _, frozen in inputs])
    joint.setDescription(names)
    return joint


def _order(names: Sequence[str]) -> list[int]:
    """Columns of a point in `names` order that give it in `INPUTS` order."""
    if sorted(names) != sorted(INPUTS):
        raise ValueError(f"the inputs must be {' and '.join(INPUTS)}, once each, not {', '.join(names)}")
    return [list(names).index(name) for name in INPUTS]


def ensemble_function(
    points: EnsemblePoints | None = None,
    *,
    fmu_dir: Path | None = None,
    chunk: int | None = None,
    input_names: Sequence[str] = INPUTS,
) -> Any:
    """An `ot.Function` R^2 -> R^2: (inputs in `input_names` order) -> (`METRICS`).
    Flies on `points` (or a new `EnsemblePoints(fmu_dir, chunk)`, whose FMU
    instance then lives as long as the function: pass your own in a `with`
    block to free it when done); a point the FMU refuses or whose mission
    fails raises, naming it."""
    import openturns as ot

    flyer = points if points is not None else EnsemblePoints(fmu_dir, chunk)
    order = _order(input_names)

    def evaluate_sample(sample: Any) -> Any:
        values = flyer.metrics(np.asarray(sample, dtype=np.float64)[:, order])
        return ot.Sample(values)

    function = ot.PythonFunction(len(INPUTS), len(METRICS), func_sample=evaluate_sample)
    function.setInputDescription(list(input_names))
    function.setOutputDescription(list(METRICS))
    return function


def output_grid(points: EnsemblePoints) -> Any:
    """The output instants (0 to 150 s every 0.01 s) as an `ot.RegularGrid`."""
    import openturns as ot

    timing = points.settings.timing
    return ot.RegularGrid(0.0, timing.output_interval_s, timing.outputs)


def ensemble_field_function(
    points: EnsemblePoints | None = None,
    *,
    fmu_dir: Path | None = None,
    chunk: int | None = None,
    input_names: Sequence[str] = INPUTS,
) -> Any:
    """An `ot.PointToFieldFunction`: (inputs in `input_names` order) -> the
    `FIELDS` (m) on `output_grid`. A sample of points given to it from Python
    flies as one ensemble; an OpenTURNS algorithm that evaluates it from C++
    does so point by point (one vehicle each), OpenTURNS' own limitation:
    pass such an algorithm the `ot.ProcessSample` of one sample evaluation
    (e.g. `ot.PointToFieldFunctionalChaosAlgorithm`) instead."""
    import openturns as ot

    flyer = points if points is not None else EnsemblePoints(fmu_dir, chunk)
    order = _order(input_names)
    grid = output_grid(flyer)

    class Fields(ot.OpenTURNSPythonPointToFieldFunction):  # type: ignore[misc]
        def __init__(self) -> None:
            super().__init__(len(INPUTS), grid, len(FIELDS))
            self.setInputDescription(list(input_names))
            self.setOutputDescription(list(FIELDS))

        def _exec(self, point: Any) -> Any:
            return self._exec_sample([point])[0]

        def _exec_sample(self, sample: Any) -> Any:
            errors = flyer.errors(np.asarray(sample, dtype=np.float64).reshape(-1, len(INPUTS))[:, order])
            fields = ot.ProcessSample(grid, 0, len(FIELDS))
            for history in errors:
                fields.add(ot.Sample(history))
            return fields

    class EnsembleFieldFunction(ot.PointToFieldFunction):  # type: ignore[misc]
        """OpenTURNS' C++ wrapper evaluates a Python field function point by
        point; a sample passed from Python goes to the ensemble at once."""

        def __init__(self, fields: Fields) -> None:
            super().__init__(fields)
            self._fields = fields

        def __call__(self, argument: Any) -> Any:
            if np.asarray(argument).ndim == 2:
                return self._fields._exec_sample(argument)
            return super().__call__(argument)

    return EnsembleFieldFunction(Fields())
