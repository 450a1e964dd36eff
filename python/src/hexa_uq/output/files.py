"""A finished study's output files, from its results:

samples.csv      one row per sample: ambient, uncertain parameters, status, message, metrics
histories.zarr   the successful samples' time histories (xarray, Zarr), if asked for
statistics.csv   mean and 95 % band of each signal at every output instant
convergence.csv  delta_p (61) and delta_a (62) against n_s
summary.json     counts, excluded samples, spreads, hold offsets
"""

from __future__ import annotations

import csv
import json
import shutil
from collections.abc import Mapping
from pathlib import Path

import numpy as np

from ..analysis.metrics import METRIC_NAMES
from ..analysis.results import StudyResults
from ..analysis.statistics import PERCENTILES
from ..flight import RunSettings
from ..signals import STATISTICS
from .atomic import atomic_write

SAMPLES_CSV, STATISTICS_CSV, CONVERGENCE_CSV = "samples.csv", "statistics.csv", "convergence.csv"
HISTORIES, SUMMARY = "histories.zarr", "summary.json"


def write(
    directory: Path, settings: RunSettings, results: StudyResults, units: Mapping[str, str], *, ensemble: bool = True
) -> None:
    write_samples_csv(directory / SAMPLES_CSV, results)
    if ensemble:
        write_histories(directory / HISTORIES, settings, results, units)
    write_statistics_csv(directory / STATISTICS_CSV, results)
    with atomic_write(directory / CONVERGENCE_CSV) as f:
        out = csv.writer(f)
        out.writerow(["n_s", "delta_p_m", "delta_a_rad"])
        for n, (p, a) in enumerate(zip(results.delta_p_m, results.delta_a_rad, strict=True), start=1):
            out.writerow([n, repr(float(p)), repr(float(a))])
    with atomic_write(directory / SUMMARY) as f:
        json.dump(results.summary, f, indent=2)


def write_samples_csv(path: Path, results: StudyResults) -> None:
    # One column per uncertain parameter beyond the ambient (its FMU variable name; units in study.json).
    parameters = list(dict.fromkeys(name for f in results.flights for name, _ in f.sample.parameters))
    with atomic_write(path) as f:
        out = csv.writer(f)
        out.writerow(["index", "T_amb", "p_amb", *parameters, "status", "message", *METRIC_NAMES])
        for flight, metric in zip(results.flights, results.metrics, strict=True):
            values = [repr(v) for v in metric.as_row().values()] if metric else [""] * len(METRIC_NAMES)
            ambient = flight.sample.ambient
            drawn = dict(flight.sample.parameters)
            identity = [flight.sample.index, repr(ambient.temperature_k), repr(ambient.pressure_pa)]
            identity += [repr(drawn[name]) if name in drawn else "" for name in parameters]
            out.writerow([*identity, flight.status, flight.message, *values])


def write_statistics_csv(path: Path, results: StudyResults) -> None:
    low, high = (f"p{p:g}" for p in PERCENTILES)
    header = ["time"] + [f"{s}_{kind}" for s in STATISTICS for kind in ("mean", low, high)]
    table = np.empty((len(results.time), len(header)))
    table[:, 0] = results.time
    table[:, 1::3], table[:, 2::3], table[:, 3::3] = results.bands.mean, results.bands.low, results.bands.high
    with atomic_write(path) as f:
        f.write(",".join(header) + "\n")
        np.savetxt(f, table, delimiter=",", fmt="%.17g")


def write_histories(path: Path, settings: RunSettings, results: StudyResults, units: Mapping[str, str]) -> None:
    """The ensemble as an xarray Dataset in Zarr: one variable per signal (the
    FMU's name and unit), dims (sample, time); written beside, then moved in.
    xarray and Zarr are imported here alone: a study without it never loads them."""
    import xarray as xr
    from zarr.codecs import BloscCodec

    ok = [f for f in results.flights if f.ok and f.history is not None]
    # `assemble` stacked them already (the same flights, in the same order).
    stacked = (
        results.histories
        if results.histories is not None
        else np.stack([f.history for f in ok if f.history is not None])
    )
    data = {
        name: (("sample", "time"), stacked[:, :, j], {"units": units[name]}) for j, name in enumerate(settings.signals)
    }
    dataset = xr.Dataset(
        data,
        coords={
            "sample": [f.sample.index for f in ok],
            "time": ("time", results.time, {"units": "s"}),
            "T_amb": ("sample", [f.sample.ambient.temperature_k for f in ok], {"units": "K"}),
            "p_amb": ("sample", [f.sample.ambient.pressure_pa for f in ok], {"units": "Pa"}),
        },
        attrs={"mode": settings.mode, "controller_ambient": settings.controller_ambient},
    )
    temporary = path.with_name(f".{path.name}.tmp")
    shutil.rmtree(temporary, ignore_errors=True)
    chunks = (min(len(ok), 32), len(results.time))
    codec = BloscCodec(cname="zstd", clevel=3, shuffle="shuffle")
    encoding = {name: {"compressors": [codec], "chunks": chunks} for name in settings.signals}
    dataset.to_zarr(temporary, mode="w", consolidated=False, zarr_format=3, encoding=encoding)
    shutil.rmtree(path, ignore_errors=True)
    temporary.rename(path)
