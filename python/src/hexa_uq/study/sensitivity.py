"""`hexa-uq sensitivity`: first-order and total Sobol' indices of the final
altitude error and of the peak horizontal error with respect to the
study's uncertain inputs, T and p by default (SALib: Saltelli's design,
Jansen/Saltelli estimators, bootstrap intervals)."""

from __future__ import annotations

import csv
import json
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from ..analysis.sobol_indices import CONFIDENCE, indices, saltelli_samples
from ..flight import RunSettings
from ..output import figures
from ..output.atomic import atomic_write
from ..samplers.box import Box
from ..samplers.inputs import InputSpace, as_space
from .design import Design
from .pipeline import StudyPlan, run_study

# Output name -> the samples.csv metric it is.
OUTPUTS = {
    "final altitude error (m)": "hold_offset_m",
    "peak horizontal error (m)": "peak_horizontal_error_m",
}


def run_sensitivity(
    out: Path,
    settings: RunSettings,
    client_factory: Callable[[], Any],
    *,
    box: Box | InputSpace,
    base: int,
    seed: int,
    fmu_dir: Path,
    restart: bool = False,
    chunk: int | None = None,
    units: dict[str, str] | None = None,
    histories: bool = True,
) -> list[dict[str, Any]]:
    """Fly the Saltelli design in `out` (a resumable study) and write
    sensitivity.csv, sensitivity.json and figures/sobol_indices.png."""
    space = as_space(box)
    samples = saltelli_samples(space, base, seed)
    source = {"saltelli_base": base, "seed": seed, "T_range_K": space.box.temperature_k}
    source |= {"p_range_Pa": space.box.pressure_pa, "inputs": space.as_json(units)}
    plan = StudyPlan(settings, Design(tuple(samples), source), fmu_dir, chunk)
    run = run_study(plan, out, client_factory, restart=restart, histories=histories)
    failed = [f.sample.index for f in run.results.flights if not f.ok]
    if failed:
        raise ValueError(f"Sobol' indices need every sample of the design; samples {failed} failed")
    table = []
    for output, metric in OUTPUTS.items():
        values = np.array([getattr(m, metric) for m in run.results.metrics if m is not None])
        found = indices(space, values, seed)
        for j, parameter in enumerate(space.names()):
            table.append({"output": output, "parameter": parameter} | {k: v[j] for k, v in found.items()})
    with atomic_write(out / "sensitivity.csv") as f:
        writer = csv.DictWriter(f, fieldnames=list(table[0]))
        writer.writeheader()
        writer.writerows(table)
    with atomic_write(out / "sensitivity.json") as f:
        json.dump(
            {"confidence_level": CONFIDENCE, "design": source, "runs": len(samples), "indices": table}, f, indent=2
        )
    figures.sensitivity_bars(out / "figures" / "sobol_indices.png", table)
    for row in table:
        print(
            f"{row['output']:>28} / {row['parameter']}: S1 {row['S1']:.3f} ± {row['S1_conf']:.3f}, "
            f"ST {row['ST']:.3f} ± {row['ST_conf']:.3f}"
        )
    return table
