"""`hexa-uq convergence`: how the study's answers settle as samples are
added, affordable because the ensemble FMU flies a chunk of missions in one
instance.

* The 95 % band width (97.5th minus 2.5th percentile, `numpy.percentile`) of
  the final altitude error and of the peak horizontal error over the first
  n_s samples of one Monte Carlo design, for n_s = 10, 30, 100, ... up to n,
  each with a bootstrap 95 % interval (the band width's own uncertainty).
* Sobol' indices (first order and total, SALib) of the same two outputs from
  one Saltelli design of 4 N runs, and from its prefixes: the first 4 N' rows
  of SALib's design are the design of base N' (its rows come in groups of
  d + 2 per base point), so the indices against the number of runs cost no
  extra flight.

Only two numbers per mission are kept (reduced on the workers), so 10^4
missions need no more memory than one chunk of histories. Not resumable: a
killed run starts again."""

from __future__ import annotations

import csv
import json
import math
import time
from collections.abc import Callable, Sequence
from contextlib import AbstractContextManager
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from ..analysis.convergence import (
    BOOTSTRAP_RESAMPLES,
    CONFIDENCE,
    OUTPUTS,
    band_widths,
    sample_counts,
    sobol_convergence,
)
from ..analysis.metrics import sample_metrics
from ..analysis.sobol_indices import saltelli_samples
from ..analysis.statistics import PERCENTILES
from ..flight import OK, Flight, RunSettings, Sample
from ..fmu.archive import fmu_path
from ..modes.registry import MODES
from ..output.atomic import atomic_write
from ..samplers.box import Box
from ..samplers.inputs import InputSpace, as_space
from ..samplers.registry import draw
from ..signals import POSITION, REFERENCE
from .cluster import fly, workers_of
from .parameters import check_parameters_for_mode
from .pipeline import check_settings, chunk_size

SIGNALS = (*POSITION, *REFERENCE)  # all a mission's two numbers need


@dataclass(frozen=True)
class Outcome:
    """A mission reduced to what the convergence study keeps."""

    sample: Sample
    status: str
    message: str
    values: tuple[float, float]  # OUTPUTS, in order (NaN unless ok)


def outcome_of(flight: Flight) -> Outcome:
    """Run on the worker: the two outputs of a flight (docs/model.md section 9)."""
    if not flight.ok or flight.history is None:
        return Outcome(flight.sample, flight.status, flight.message, (math.nan, math.nan))
    metrics = sample_metrics(flight.history, SIGNALS, 0.0)
    return Outcome(flight.sample, flight.status, "", (metrics.hold_offset_m, metrics.peak_horizontal_error_m))


def fly_outcomes(
    client: Any, fmus: dict[str, Path], settings: RunSettings, samples: Sequence[Sample], chunk: int | None
) -> list[Outcome]:
    size = chunk_size(settings, len(samples), workers_of(client), chunk)
    landed = {o.sample.index: o for o in fly(client, fmus, settings, samples, outcome_of, chunk=size)}
    return [landed[s.index] for s in samples]


def write_csv(path: Path, rows: Sequence[dict[str, Any]]) -> None:
    with atomic_write(path) as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows({k: repr(v) if isinstance(v, float) else v for k, v in r.items()} for r in rows)


def run_convergence(
    out: Path,
    settings: RunSettings,
    client_factory: Callable[[], AbstractContextManager[Any]],
    *,
    fmu_dir: Path,
    box: Box | InputSpace,
    n: int,
    base: int,
    seed: int,
    chunk: int | None = None,
    say: Callable[[str], None] = print,
    units: dict[str, str] | None = None,
) -> dict[str, Any]:
    """Fly both designs and write, in `out`: convergence_samples.csv,
    band_convergence.csv, sobol_convergence.csv, convergence.json and
    figures/convergence.png. Returns the summary."""
    from ..output import figures

    settings = RunSettings(settings.mode, SIGNALS, settings.timing, settings.step_s, settings.controller_ambient)
    check_settings(settings)
    files = {model: fmu_path(model, fmu_dir) for model in MODES[settings.mode].models}
    for path in files.values():
        if not path.is_file():
            raise FileNotFoundError(f"{path} not found: build the FMUs with `make fmus` or pass --fmu-dir")
    space = as_space(box)
    check_parameters_for_mode(settings.mode, space.varied())
    monte_carlo, saltelli = draw("mc", n, seed, space), saltelli_samples(space, base, seed)
    with client_factory() as client:
        started = time.perf_counter()
        mc = fly_outcomes(client, files, settings, monte_carlo, chunk)
        mc_s = time.perf_counter() - started
        say(f"{n} Monte Carlo missions ({settings.mode}) in {mc_s:.1f} s")
        design = fly_outcomes(client, files, settings, saltelli, chunk)
        saltelli_s = time.perf_counter() - started - mc_s
        say(f"{len(saltelli)} Saltelli missions in {saltelli_s:.1f} s")

    out.mkdir(parents=True, exist_ok=True)
    write_csv(
        out / "convergence_samples.csv",
        [
            {"index": o.sample.index, "T_amb": o.sample.ambient.temperature_k, "p_amb": o.sample.ambient.pressure_pa}
            | dict(o.sample.parameters)
            | {"status": o.status, "message": o.message}
            | dict(zip(OUTPUTS, o.values, strict=True))
            for o in mc
        ],
    )
    good = np.array([o.values for o in mc if o.status == OK], dtype=np.float64).reshape(-1, len(OUTPUTS))
    if len(good) < 2:
        raise ValueError(f"only {len(good)} of {n} Monte Carlo missions succeeded: no band to converge")
    bands = [
        {"output": output} | row
        for j, output in enumerate(OUTPUTS)
        for row in band_widths(good[:, j], sample_counts(len(good)), seed)
    ]
    write_csv(out / "band_convergence.csv", bands)
    failed = [o.sample.index for o in design if o.status != OK]
    if failed:
        raise ValueError(f"Sobol' indices need every run of the Saltelli design; runs {failed[:10]} failed")
    sobol = sobol_convergence(space, np.array([o.values for o in design]), base, seed)
    write_csv(out / "sobol_convergence.csv", sobol)
    summary = {
        "mode": settings.mode,
        "monte_carlo": {"n": n, "seed": seed, "succeeded": len(good), "wall_time_s": mc_s},
        "saltelli": {"base": base, "runs": len(saltelli), "seed": seed, "wall_time_s": saltelli_s},
        "box": {"T_range_K": space.box.temperature_k, "p_range_Pa": space.box.pressure_pa},
        "inputs": space.as_json(units),
        "percentiles": list(PERCENTILES),
        "bootstrap": {"resamples": BOOTSTRAP_RESAMPLES, "confidence_level": CONFIDENCE},
        "final": {
            "band_width": {b["output"]: b["width"] for b in bands if b["n_s"] == len(good)},
            "sobol": [r for r in sobol if r["base"] == base],
        },
        "chunked": MODES[settings.mode].chunked,
    }
    with atomic_write(out / "convergence.json") as f:
        json.dump(summary, f, indent=2)
    figures.convergence_figure(out / "figures" / "convergence.png", bands, sobol, OUTPUTS)
    return summary
