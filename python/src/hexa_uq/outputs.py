"""A finished study's output files, from its flights:

samples.csv      one row per sample: ambient, status, message, metrics
histories.zarr   the successful samples' time histories (xarray, Zarr)
statistics.csv   mean and 95 % band of each signal at every output instant
convergence.csv  delta_p (61) and delta_a (62) against n_s
summary.json     counts, excluded samples, spreads, hold offsets
"""

from __future__ import annotations

import csv
import json
import shutil
from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np
import xarray as xr
from numpy.typing import NDArray
from zarr.codecs import BloscCodec

from .buoyancy import HoldOffsetModel
from .flight import ALTITUDE_LOST, CONTROLLER_MEASURED, Flight, RunSettings
from .metrics import METRIC_NAMES, SampleMetrics, columns, sample_metrics
from .signals import ATTITUDE, FORCE_COMMAND, LIFT, POSITION, STATISTICS, TORQUE_COMMAND
from .statistics import PERCENTILES, Bands, bands, convergence_metric
from .store import atomic_write

SAMPLES_CSV, STATISTICS_CSV, CONVERGENCE_CSV = "samples.csv", "statistics.csv", "convergence.csv"
HISTORIES, SUMMARY = "histories.zarr", "summary.json"


@dataclass
class StudyResults:
    """What the report reads back (see `load_results`)."""

    time: NDArray[np.float64]
    flights: list[Flight]
    metrics: list[SampleMetrics | None]
    bands: Bands  # of STATISTICS, in that order
    delta_p_m: NDArray[np.float64]
    delta_a_rad: NDArray[np.float64]
    summary: dict[str, Any]
    histories: NDArray[np.float64] | None = None  # [ok sample, instant, signal], the ensemble written out


def predicted_offset(model: HoldOffsetModel, settings: RunSettings, flight: Flight) -> float:
    assumed = flight.sample.ambient if settings.controller_ambient == CONTROLLER_MEASURED else None
    return model.offset_m(flight.sample.ambient, assumed)


def assemble(
    settings: RunSettings, flights: Sequence[Flight], offsets: HoldOffsetModel, extra: dict[str, Any]
) -> StudyResults:
    ok = [f for f in flights if f.ok and f.history is not None]
    if not ok:
        raise ValueError("no sample of the study succeeded: nothing to compute statistics from")
    time = settings.timing.times()
    histories = np.stack([f.history for f in ok if f.history is not None])
    metrics = [
        sample_metrics(f.history, settings.signals, predicted_offset(offsets, settings, f))
        if f.ok and f.history is not None
        else None
        for f in flights
    ]
    stats = bands(columns(histories, settings.signals, STATISTICS))
    delta_p = convergence_metric(time, columns(histories, settings.signals, POSITION))
    delta_a = convergence_metric(time, columns(histories, settings.signals, ATTITUDE))
    summary = summarize(settings, flights, metrics, stats, offsets) | {
        "convergence": {"delta_p_m_sqrt_s": float(delta_p[-1]), "delta_a_rad_sqrt_s": float(delta_a[-1])},
        "command_extremes": command_extremes(columns(histories, settings.signals, STATISTICS)),
        "hold_offset_model": asdict(offsets),
        **extra,
    }
    return StudyResults(time, list(flights), metrics, stats, delta_p, delta_a, summary, histories)


def command_extremes(histories: NDArray[np.float64]) -> dict[str, Any]:
    """The largest commands over every sample and instant (to compare with Table 2)."""
    torque = histories[:, :, [STATISTICS.index(t) for t in TORQUE_COMMAND]]
    force = histories[:, :, STATISTICS.index(FORCE_COMMAND)]
    return {
        "max_abs_torque_command_n_m": [float(x) for x in np.max(np.abs(torque), axis=(0, 1))],
        "force_command_range_n": [float(force.min()), float(force.max())],
    }


def spread(stats: Bands, names: Sequence[str]) -> float:
    """The widest 95 % band over time among the signals `names`."""
    width = stats.width()[:, [STATISTICS.index(n) for n in names]]
    return float(np.max(width))


def summarize(
    settings: RunSettings,
    flights: Sequence[Flight],
    metrics: Sequence[SampleMetrics | None],
    stats: Bands,
    offsets: HoldOffsetModel,
) -> dict[str, Any]:
    good = [m for m in metrics if m is not None]
    excluded = [f for f in flights if not f.ok]
    return {
        "mode": settings.mode,
        "communication_step_s": settings.step_s,
        "controller_ambient": settings.controller_ambient,
        "samples": len(flights),
        "succeeded": len(good),
        "excluded": len(excluded),
        "excluded_samples": [{"index": f.sample.index, "status": f.status, "message": f.message} for f in excluded],
        # Missions that flew but could not hold their altitude (the FMU's thrust_saturated): failed, not noise.
        "failed_missions": sum(f.status == ALTITUDE_LOST for f in flights),
        "percentiles": list(PERCENTILES),
        "percentile_method": "numpy.percentile, method='linear' (the default)",
        "spread_95": {
            "horizontal_m": spread(stats, POSITION[:2]),
            "altitude_m": spread(stats, POSITION[2:]),
            "attitude_deg": float(np.degrees(spread(stats, ATTITUDE))),
            "force_command_n": spread(stats, (FORCE_COMMAND,)),
            "torque_command_n_m": [spread(stats, (t,)) for t in TORQUE_COMMAND],
            "lift_n": spread(stats, (LIFT,)),
        },
        "hold_offset_m": {
            "min": min(m.hold_offset_m for m in good),
            "max": max(m.hold_offset_m for m in good),
            "largest_difference_from_formula": max(abs(m.hold_offset_difference_m) for m in good),
        },
        "static_offset_over_box_corners_m": corner_offsets(offsets, settings),
    }


def corner_offsets(offsets: HoldOffsetModel, settings: RunSettings) -> dict[str, float]:
    """The formula's offsets at the corners of the paper's T-p box (for the report)."""
    from .flight import Ambient
    from .sampling import P_RANGE_PA, T_RANGE_K

    corners = [Ambient(t, p) for t in T_RANGE_K for p in P_RANGE_PA]
    measured = settings.controller_ambient == CONTROLLER_MEASURED
    values = [offsets.offset_m(a, a if measured else None) for a in corners]
    return {"min": min(values), "max": max(values)}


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
    with atomic_write(path) as f:
        out = csv.writer(f)
        out.writerow(["index", "T_amb", "p_amb", "status", "message", *METRIC_NAMES])
        for flight, metric in zip(results.flights, results.metrics, strict=True):
            values = [repr(v) for v in metric.as_row().values()] if metric else [""] * len(METRIC_NAMES)
            ambient = flight.sample.ambient
            identity = [flight.sample.index, repr(ambient.temperature_k), repr(ambient.pressure_pa)]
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
    FMU's name and unit), dims (sample, time); written beside, then moved in."""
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
