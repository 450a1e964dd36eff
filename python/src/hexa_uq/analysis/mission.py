"""The nominal mission's metrics (docs/model.md section 9): from where the
reference rbar(t) ramps, the lag at the end of each ramp against the steady
lag K2/K1 times the speed, the overshoot and settling time of each hold, the
hover thrust and rotor speed against m g - F_b, and the commands against
their bounds (Table 2), with the constants read from the FMU."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from .. import signals
from ..flight import Ambient
from ..fmu.archive import FmuArchive
from .buoyancy import Buoyancy
from .metrics import columns

SETTLING_BAND_M = 0.05  # "accommodation within 5 cm" (Section 4)


@dataclass(frozen=True)
class Ramp:
    """A leg of the reference: axis (0 = x, 1 = y, 2 = z) moving from start_s to end_s."""

    axis: int
    start_s: float
    end_s: float
    target_m: float
    hold_end_s: float  # when the next ramp (or the mission) starts


def ramps(time: NDArray[np.float64], reference: NDArray[np.float64]) -> list[Ramp]:
    """The ramps of the reference rbar(t) (columns x, y, z), from where it moves."""
    moving = np.any(np.abs(np.diff(reference, axis=0)) > 1e-12, axis=1)
    edges = np.flatnonzero(np.diff(np.concatenate([[False], moving, [False]]).astype(int)))
    found: list[tuple[int, float, float, float]] = []
    for start, end in zip(edges[::2], edges[1::2], strict=True):
        axis = int(np.argmax(np.abs(reference[end] - reference[start])))
        found.append((axis, float(time[start]), float(time[end]), float(reference[end, axis])))
    return [
        Ramp(axis, start, end, target, found[i + 1][1] if i + 1 < len(found) else float(time[-1]))
        for i, (axis, start, end, target) in enumerate(found)
    ]


def settling_time_s(time: NDArray[np.float64], error: NDArray[np.float64], band: float) -> float:
    """Time from the first sample of `error` until it stays within +-band."""
    outside = np.flatnonzero(np.abs(error) > band)
    return float(time[outside[-1] + 1] - time[0]) if outside.size else 0.0


def section9_metrics(
    time: NDArray[np.float64], history: NDArray[np.float64], names: Sequence[str], fmu: FmuArchive, ambient: Ambient
) -> dict[str, Any]:
    """Ramp lags, overshoot, settling, hover thrust and rotor speed, command bounds."""
    r, ref = columns(history, names, signals.POSITION), columns(history, names, signals.REFERENCE)
    axis_names = "xyz"
    legs = []
    for ramp in ramps(time, ref):
        at_end = int(np.searchsorted(time, ramp.end_s))
        hold = slice(at_end, int(np.searchsorted(time, ramp.hold_end_s)) + 1)
        direction = np.sign(ref[at_end, ramp.axis] - ref[int(np.searchsorted(time, ramp.start_s)), ramp.axis])
        error = r[hold, ramp.axis] - ramp.target_m
        k1, k2 = (fmu.start_real(f"{g}[{ramp.axis + 1}]") for g in ("K1", "K2"))
        speed = abs(ramp.target_m - ref[int(np.searchsorted(time, ramp.start_s)), ramp.axis]) / (
            ramp.end_s - ramp.start_s
        )
        legs.append(
            {
                "axis": axis_names[ramp.axis],
                "ramp_s": [ramp.start_s, ramp.end_s],
                "lag_at_ramp_end_m": float(abs(error[0])),
                "steady_ramp_lag_K2_over_K1_times_speed_m": k2 / k1 * speed,
                "overshoot_m": float(max(0.0, np.max(direction * error))),
                "settling_time_5cm_s": settling_time_s(time[hold], error, SETTLING_BAND_M),
                "error_at_hold_end_m": float(error[-1]),
            }
        )
    force, speed1 = columns(history, names, ("F_cmd", "omega[1]")).T
    hold_ends = [leg["ramp_s"][0] - 0.1 for leg in legs[1:]] + [float(time[-1])]
    buoyancy = Buoyancy.of(fmu)
    hover = -buoyancy.net_lift_n(ambient)
    k_f = fmu.start_real("k_f")
    torque = columns(history, names, signals.TORQUE_COMMAND)
    commands = columns(history, names, signals.ROTOR_COMMAND)
    at = [int(np.argmin(np.abs(time - t))) for t in hold_ends]
    return {
        "legs": legs,
        "hover_thrust_at_hold_ends_n": [float(force[i]) for i in at],
        "hover_thrust_m_g_minus_lift_n": hover,
        "hover_rotor_speed_at_hold_ends_rad_s": [float(speed1[i]) for i in at],
        "hover_rotor_speed_sqrt_thrust_over_6_kf_rad_s": float(np.sqrt(hover / (6 * k_f))),
        "max_abs_torque_command_n_m": [float(x) for x in np.max(np.abs(torque), axis=0)],
        "torque_bound_T_max_n_m": [fmu.start_real(f"T_max[{i}]") for i in (1, 2, 3)],
        "force_command_range_n": [float(force.min()), float(force.max())],
        "rotor_command_range_rad_s": [float(commands.min()), float(commands.max())],
        "rotor_speed_bound_omega_max_rad_s": fmu.start_real("omega_max"),
        "final_position_m": [float(x) for x in r[-1]],
    }
