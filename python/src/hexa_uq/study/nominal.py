"""`hexa-uq nominal`: the paper's mission at the controller's own ambient
(20 degC, 1 atm), its time histories, the docs/model.md section 9 metrics,
and the equivalents of the paper's Figs. 6-9."""

from __future__ import annotations

import csv
import json
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from .. import signals
from ..analysis.metrics import columns
from ..analysis.mission import section9_metrics
from ..flight import Ambient, RunSettings, Sample
from ..fmu.archive import CLOSED_LOOP, CONTROLLER, FmuArchive, fmu_path
from ..modes.registry import MODES
from ..output import figures
from ..output.atomic import atomic_write
from .pipeline import check_settings


def fly_once(settings: RunSettings, fmu_dir: Path, ambient: Ambient) -> NDArray[np.float64]:
    mode = MODES[settings.mode]
    fmus = {m: FmuArchive(fmu_path(m, fmu_dir)) for m in mode.models}
    runner = mode.runner(fmus, settings)
    try:
        flight = runner.fly(Sample(0, ambient))
    finally:
        runner.close()
    if not flight.ok or flight.history is None:
        raise ValueError(f"the nominal mission failed ({flight.status}): {flight.message}")
    return flight.history


def run_nominal(out: Path, settings: RunSettings, fmu_dir: Path) -> dict[str, Any]:
    check_settings(settings)
    description_model = CLOSED_LOOP if settings.mode == "closed-loop" else CONTROLLER
    constants = FmuArchive(fmu_path(description_model, fmu_dir))
    nominal = Ambient(constants.start_real("T_nom"), constants.start_real("p_nom"))
    time = settings.timing.times()
    names = list(settings.signals)
    # The attitude command is an output of the controller FMU only: in the
    # closed-loop mode, fly the coupled pair at 1 ms (the same trajectory) for it.
    if settings.mode == "cosim":
        both = fly_once(replace(settings, signals=(*settings.signals, *signals.ATTITUDE_COMMAND)), fmu_dir, nominal)
        history, command = both[:, : len(names)], both[:, len(names) :]
        agreement = None
    else:
        history = fly_once(settings, fmu_dir, nominal)
        wanted = (*signals.ATTITUDE_COMMAND, *signals.POSITION)
        coupled = fly_once(RunSettings("cosim", wanted, step_s=0.001), fmu_dir, nominal)
        command = coupled[:, :3]
        agreement = float(np.max(np.abs(coupled[:, 3:] - columns(history, names, signals.POSITION))))
    metrics = section9_metrics(time, history, names, constants, nominal)
    metrics |= {"ambient": {"T_amb_K": nominal.temperature_k, "p_amb_Pa": nominal.pressure_pa}}
    metrics |= {"mode": settings.mode, "attitude_command_source": "HexaAirshipController.fmu"}
    if agreement is not None:
        metrics["cosim_1ms_vs_closed_loop_max_position_difference_m"] = agreement
    out.mkdir(parents=True, exist_ok=True)
    table = np.column_stack([time, history, command])
    with atomic_write(out / "nominal.csv") as f:
        csv.writer(f).writerow(["time", *names, *signals.ATTITUDE_COMMAND])
        np.savetxt(f, table, delimiter=",", fmt="%.17g")
    with atomic_write(out / "metrics.json") as f:
        json.dump(metrics, f, indent=2)
    figures.nominal_figures(
        out / "figures", time=time, history=history, names=names, attitude_command=command, fmu=constants
    )
    print_metrics(metrics, out)
    return metrics


def print_metrics(metrics: dict[str, Any], out: Path) -> None:
    print(f"nominal mission ({metrics['mode']}), written to {out}:")
    for leg in metrics["legs"]:
        print(
            f"  {leg['axis']} ramp {leg['ramp_s'][0]:.0f}-{leg['ramp_s'][1]:.0f} s: lag at its end "
            f"{leg['lag_at_ramp_end_m']:.3f} m (steady {leg['steady_ramp_lag_K2_over_K1_times_speed_m']:.3f} m), "
            f"overshoot {leg['overshoot_m'] * 100:.2f} cm, settled within 5 cm after {leg['settling_time_5cm_s']:.1f} s"
        )
    print(
        f"  hover thrust {metrics['hover_thrust_at_hold_ends_n'][-1]:.3f} N "
        f"(m g - F_b = {metrics['hover_thrust_m_g_minus_lift_n']:.3f} N), rotor speed "
        f"{metrics['hover_rotor_speed_at_hold_ends_rad_s'][-1]:.2f} rad/s"
    )
    if "cosim_1ms_vs_closed_loop_max_position_difference_m" in metrics:
        print(
            "  co-simulation at 1 ms vs closed-loop FMU: largest position difference "
            f"{metrics['cosim_1ms_vs_closed_loop_max_position_difference_m']:.1e} m"
        )
