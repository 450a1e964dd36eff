"""Polynomial-chaos expansions (OpenTURNS) of one study output over the
uncertain inputs: a full basis of total degree D of the inputs' orthonormal
polynomials (Legendre for uniform inputs), its coefficients by least
squares on a design, no model selection, so that the analytical
leave-one-out error is exact (OpenTURNS' `FunctionalChaosValidation`);
the Sobol' indices read off the coefficients; their bootstrap interval
over resampled designs; errors on held-out runs. OpenTURNS is imported in
the functions, when a fit is made."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

CONFIDENCE = 0.95  # of the bootstrap intervals of the indices
BOOTSTRAP_RESAMPLES = 200


def basis_size(dimension: int, degree: int) -> int:
    """Terms of a full basis of total degree `degree` in `dimension` inputs: C(d + D, D)."""
    from math import comb

    return comb(dimension + degree, degree)


def fit(inputs: NDArray[np.float64], output: NDArray[np.float64], distribution: Any, degree: int) -> Any:
    """The `ot.FunctionalChaosResult` of a least-squares fit of `output` (one
    value per row of `inputs`) on the full basis of total `degree`."""
    import openturns as ot

    dimension = distribution.getDimension()
    size = basis_size(dimension, degree)
    if len(inputs) < size:
        raise ValueError(
            f"a degree-{degree} expansion has {size} terms: it needs at least {size} runs, not {len(inputs)}"
        )
    enumerate_function = ot.LinearEnumerateFunction(dimension)
    families = [ot.UniVariateDistributionPolynomialFactory(distribution.getMarginal(i)) for i in range(dimension)]
    basis = ot.OrthogonalProductPolynomialFactory(families, enumerate_function)
    algorithm = ot.LeastSquaresExpansion(
        ot.Sample(np.asarray(inputs)), ot.Sample(np.asarray(output).reshape(-1, 1)), distribution, basis, size, "SVD"
    )
    algorithm.run()
    return algorithm.getResult()


def predict(result: Any, inputs: NDArray[np.float64]) -> NDArray[np.float64]:
    """The expansion at each row of `inputs`."""
    import openturns as ot

    values = np.asarray(result.getMetaModel()(ot.Sample(np.asarray(inputs))), dtype=np.float64)
    return values[:, 0]


def leave_one_out_mse(result: Any) -> float:
    """The mean squared leave-one-out error of the fit (the analytical formula
    for least squares on a fixed basis: residual_i / (1 - h_ii))."""
    import openturns as ot

    size = result.getInputSample().getSize()
    validation = ot.FunctionalChaosValidation(result, ot.LeaveOneOutSplitter(size))
    return float(validation.computeMeanSquaredError()[0])


def mean_and_variance(result: Any) -> tuple[float, float]:
    """The output's mean and variance under the input distribution, from the coefficients."""
    import openturns as ot

    moments = ot.FunctionalChaosRandomVector(result)
    return float(moments.getMean()[0]), float(moments.getCovariance()[0, 0])


def sobol_indices(result: Any) -> dict[str, list[float]]:
    """First-order (S1) and total (ST) Sobol' indices of each input, from the coefficients."""
    import openturns as ot

    sobol = ot.FunctionalChaosSobolIndices(result)
    dimension = result.getDistribution().getDimension()
    return {
        "S1": [float(sobol.getSobolIndex(i)) for i in range(dimension)],
        "ST": [float(sobol.getSobolTotalIndex(i)) for i in range(dimension)],
    }


@dataclass(frozen=True)
class Interval:
    low: float
    high: float

    @property
    def width(self) -> float:
        return self.high - self.low


def bootstrap_indices(
    inputs: NDArray[np.float64],
    output: NDArray[np.float64],
    distribution: Any,
    degree: int,
    *,
    seed: int,
    resamples: int = BOOTSTRAP_RESAMPLES,
) -> dict[str, list[Interval]]:
    """The `CONFIDENCE` percentile intervals of S1 and ST of each input over
    `resamples` fits on designs drawn from the design with replacement."""
    rng = np.random.default_rng(seed)
    draws: dict[str, list[list[float]]] = {"S1": [], "ST": []}
    for _ in range(resamples):
        rows = rng.integers(0, len(inputs), len(inputs))
        found = sobol_indices(fit(inputs[rows], output[rows], distribution, degree))
        for key, values in draws.items():
            values.append(found[key])
    tail = 100 * (1 - CONFIDENCE) / 2
    intervals: dict[str, list[Interval]] = {}
    for key, values in draws.items():
        low, high = np.percentile(np.array(values), [tail, 100 - tail], axis=0)
        intervals[key] = [Interval(float(a), float(b)) for a, b in zip(low, high, strict=True)]
    return intervals


@dataclass(frozen=True)
class HeldOutErrors:
    """Errors of the expansion on runs it was not fitted on, in m and relative to the runs' std."""

    rmse: float
    max_abs: float
    std: float  # of the held-out outputs (ddof 1)

    @property
    def relative_rmse(self) -> float:
        return self.rmse / self.std

    @property
    def relative_max_abs(self) -> float:
        return self.max_abs / self.std

    def as_json(self) -> dict[str, float]:
        return {
            "rmse": self.rmse,
            "max_abs": self.max_abs,
            "std": self.std,
            "relative_rmse": self.relative_rmse,
            "relative_max_abs": self.relative_max_abs,
        }


def held_out_errors(predicted: NDArray[np.float64], flown: NDArray[np.float64]) -> HeldOutErrors:
    error = predicted - flown
    return HeldOutErrors(float(np.sqrt(np.mean(error**2))), float(np.max(np.abs(error))), float(np.std(flown, ddof=1)))


def runs_for_width(runs: int, width: float, target: float) -> float:
    """Runs a method needs for an interval of width `target`, from `runs` that gave `width`
    (width ~ 1 / sqrt(runs), the central-limit rate of both estimators)."""
    return runs * (width / target) ** 2
