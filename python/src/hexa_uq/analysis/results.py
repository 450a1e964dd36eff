"""A finished study's results, from its flights: the per-sample metrics,
the bands and convergence metrics over the successful samples, and the
summary (counts, excluded samples, spreads, hold offsets) that
`output.files` writes."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..flight import ALTITUDE_LOST, CONTROLLER_MEASURED, Ambient, Flight, RunSettings
from ..samplers.box import P_RANGE_PA, T_RANGE_K
from ..signals import ATTITUDE, FORCE_COMMAND, LIFT, POSITION, STATISTICS, TORQUE_COMMAND
from .buoyancy import HoldOffsetModel
from .metrics import SampleMetrics, columns, sample_metrics
from .statistics import PERCENTILES, Bands, bands, convergence_metric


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
    corners = [Ambient(t, p) for t in T_RANGE_K for p in P_RANGE_PA]
    measured = settings.controller_ambient == CONTROLLER_MEASURED
    values = [offsets.offset_m(a, a if measured else None) for a in corners]
    return {"min": min(values), "max": max(values)}
