"""`hexa-uq surrogate`: polynomial-chaos expansions of the final altitude
error and of the peak horizontal error, fitted on a Latin-hypercube design
flown through the ensemble FMU (through `hexa_uq.openturns.ensemble_function`),
checked by their leave-one-out error and on a fresh Monte Carlo sample of
held-out runs; their Sobol' indices beside a `hexa-uq sensitivity` study's
Saltelli ones, and the runs each method needs for the same interval width.

The 95 % band of the time histories is not fitted: a field expansion (a
Karhunen-Loeve basis over 15 001 instants, one chaos per mode) would cost
more than the ensemble's own Monte Carlo of the bands (10^4 missions in
minutes), so the bands stay the study's direct estimate."""

from __future__ import annotations

import csv
import json
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..analysis import chaos
from ..modes.ensemble_points import METRICS, EnsemblePoints
from ..output.atomic import atomic_write
from ..samplers.registry import unit_points

# The metrics by the labels `hexa-uq sensitivity` writes in sensitivity.json.
SALTELLI_LABELS = {"hold_offset_m": "final altitude error (m)", "peak_horizontal_error_m": "peak horizontal error (m)"}
LABELS = {"hold_offset_m": "final altitude error", "peak_horizontal_error_m": "peak horizontal error"}
TARGET_WIDTH = 0.02  # the 95 % interval width (index units, +-0.01) both methods are scaled to
HELD_OUT_SEED_OFFSET = 10_007  # the held-out sample's seed: --seed plus this, so it is never the design


def design_points(inputs: Sequence[tuple[str, Any]], sampler: str, n: int, seed: int) -> NDArray[np.float64]:
    """`n` points of the sampler in [0, 1)^d, through each input's inverse CDF (columns in `inputs` order)."""
    unit = unit_points(sampler, n, seed)
    return np.column_stack([frozen.ppf(unit[:, j]) for j, (_, frozen) in enumerate(inputs)])


def read_saltelli(directory: Path) -> dict[str, Any]:
    """The Sobol' indices of a `hexa-uq sensitivity` directory, by metric and parameter, with its runs."""
    path = directory / "sensitivity.json"
    if not path.is_file():
        raise FileNotFoundError(f"{path} not found: --sensitivity takes a `hexa-uq sensitivity` directory")
    found = json.loads(path.read_text())
    by_label = {label: metric for metric, label in SALTELLI_LABELS.items()}
    indices: dict[str, dict[str, dict[str, float]]] = {}
    for row in found["indices"]:
        if row["output"] in by_label:
            indices.setdefault(by_label[row["output"]], {})[row["parameter"]] = {
                k: float(row[k]) for k in ("S1", "S1_conf", "ST", "ST_conf")
            }
    timings = directory / "timings.json"
    flying = json.loads(timings.read_text()).get("flying_s") if timings.is_file() else None
    return {
        "directory": str(directory),
        "runs": int(found["runs"]),
        "flying_s": flying,
        "confidence_level": found["confidence_level"],
        "indices": indices,
    }


def output_summary(
    metric: str,
    *,
    names: Sequence[str],
    distribution: Any,
    design: tuple[NDArray[np.float64], NDArray[np.float64]],
    held: tuple[NDArray[np.float64], NDArray[np.float64]],
    degree: int,
    seed: int,
    resamples: int,
    saltelli: dict[str, Any] | None,
) -> tuple[dict[str, Any], NDArray[np.float64]]:
    """One metric's fit, errors and indices, and its predictions at the held-out points."""
    inputs, output = design
    result = chaos.fit(inputs, output, distribution, degree)
    loo = chaos.leave_one_out_mse(result)
    predicted = chaos.predict(result, held[0])
    errors = chaos.held_out_errors(predicted, held[1])
    mean, variance = chaos.mean_and_variance(result)
    indices = chaos.sobol_indices(result)
    intervals = chaos.bootstrap_indices(inputs, output, distribution, degree, seed=seed, resamples=resamples)
    rows = []
    for j, name in enumerate(names):
        for kind in ("S1", "ST"):
            interval = intervals[kind][j]
            row: dict[str, Any] = {
                "parameter": name,
                "index": kind,
                "pce": indices[kind][j],
                "pce_interval": [interval.low, interval.high],
                "pce_runs_for_target_width": max(
                    chaos.basis_size(len(names), degree),
                    chaos.runs_for_width(len(inputs), interval.width, TARGET_WIDTH),
                ),
            }
            if saltelli is not None and name in saltelli["indices"].get(metric, {}):
                found = saltelli["indices"][metric][name]
                width = 2 * found[f"{kind}_conf"]  # SALib's *_conf is the half-width
                row |= {
                    "saltelli": found[kind],
                    "saltelli_half_width": found[f"{kind}_conf"],
                    "saltelli_runs_for_target_width": chaos.runs_for_width(saltelli["runs"], width, TARGET_WIDTH),
                }
            rows.append(row)
    summary = {
        "output": metric,
        "label": LABELS[metric],
        "design_mean": float(np.mean(output)),
        "design_std": float(np.std(output, ddof=1)),
        "pce_mean": mean,
        "pce_std": float(np.sqrt(variance)),
        "leave_one_out": {"mse": loo, "q2": 1.0 - loo / float(np.var(output))},
        "held_out": errors.as_json(),
        "indices": rows,
    }
    return summary, predicted


def write_samples(
    path: Path, names: Sequence[str], parts: dict[str, tuple[NDArray[np.float64], NDArray[np.float64]]]
) -> None:
    """Every flown run (design and held-out), its inputs and metrics in their shortest round-trip form."""
    with atomic_write(path) as f:
        writer = csv.writer(f)
        writer.writerow(["set", "index", *names, *METRICS])
        for part, (inputs, outputs) in parts.items():
            for i, (x, y) in enumerate(zip(inputs, outputs, strict=True)):
                writer.writerow([part, i, *map(repr, map(float, x)), *map(repr, map(float, y))])


def run_surrogate(
    out: Path,
    *,
    fmu_dir: Path | None,
    n: int,
    degree: int,
    seed: int,
    held_out: int,
    sensitivity: Path | None = None,
    inputs: Sequence[tuple[str, Any]] | None = None,
    chunk: int | None = None,
    resamples: int = chaos.BOOTSTRAP_RESAMPLES,
    say: Callable[[str], None] = print,
) -> dict[str, Any]:
    """Fly the design and the held-out sample, fit, and write in `out`:
    surrogate.json, surrogate.md, surrogate_samples.csv and figures/surrogate.png."""
    import openturns as ot

    from ..openturns import ensemble_function, input_distribution, paper_inputs
    from ..output import surrogate_figures
    from ..output.surrogate_text import markdown

    inputs = list(inputs) if inputs is not None else paper_inputs()
    names = [name for name, _ in inputs]
    if degree < 1:
        raise ValueError(f"--degree must be at least 1, not {degree}")
    if n < chaos.basis_size(len(names), degree):
        raise ValueError(
            f"--n {n} is too few for --degree {degree}: the expansion has {chaos.basis_size(len(names), degree)} terms"
        )
    if held_out < 2:
        raise ValueError(f"--held-out must be at least 2 runs, not {held_out}")
    saltelli = read_saltelli(sensitivity) if sensitivity is not None else None
    distribution = input_distribution(inputs)
    design_x = design_points(inputs, "lhs", n, seed)
    held_x = design_points(inputs, "mc", held_out, seed + HELD_OUT_SEED_OFFSET)
    with EnsemblePoints(fmu_dir, chunk) as points:
        function = ensemble_function(points, input_names=names)
        started = time.perf_counter()
        design_y = np.asarray(function(ot.Sample(design_x)), dtype=np.float64)
        design_s = time.perf_counter() - started
        held_y = np.asarray(function(ot.Sample(held_x)), dtype=np.float64)
        held_s = time.perf_counter() - started - design_s
    say(f"{n} design runs in {design_s:.1f} s, {held_out} held-out runs in {held_s:.1f} s (ensemble FMU)")
    started = time.perf_counter()
    outputs, predictions = [], []
    for j, metric in enumerate(METRICS):
        summary, predicted = output_summary(
            metric,
            names=names,
            distribution=distribution,
            design=(design_x, design_y[:, j]),
            held=(held_x, held_y[:, j]),
            degree=degree,
            seed=seed,
            resamples=resamples,
            saltelli=saltelli,
        )
        outputs.append(summary)
        predictions.append(predicted)
    fit_s = time.perf_counter() - started
    result = {
        "inputs": [{"name": name, "distribution": str(distribution.getMarginal(j))} for j, name in enumerate(names)],
        "degree": degree,
        "basis_size": chaos.basis_size(len(names), degree),
        "design": {"sampler": "lhs", "runs": n, "seed": seed, "flying_s": design_s},
        "held_out": {"sampler": "mc", "runs": held_out, "seed": seed + HELD_OUT_SEED_OFFSET, "flying_s": held_s},
        "fitting_s": fit_s,
        "bootstrap": {"resamples": resamples, "confidence_level": chaos.CONFIDENCE},
        "target_width": TARGET_WIDTH,
        "saltelli": None if saltelli is None else {k: v for k, v in saltelli.items() if k != "indices"},
        "outputs": outputs,
    }
    out.mkdir(parents=True, exist_ok=True)
    write_samples(out / "surrogate_samples.csv", names, {"design": (design_x, design_y), "held_out": (held_x, held_y)})
    with atomic_write(out / "surrogate.json") as f:
        json.dump(result, f, indent=2)
    surrogate_figures.surrogate_figure(out / "figures" / "surrogate.png", result, held_y, np.column_stack(predictions))
    with atomic_write(out / "surrogate.md") as f:
        f.write(markdown(result, "figures/surrogate.png"))
    for summary in outputs:
        held = summary["held_out"]
        say(
            f"{summary['label']:>22}: 1 - Q2 (leave-one-out) {1 - summary['leave_one_out']['q2']:.2e}, held-out RMSE "
            f"{held['relative_rmse']:.2e} std, max {held['relative_max_abs']:.2e} std"
        )
    return result
