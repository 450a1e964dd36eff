"""Closed-loop mode: `HexaAirship.fmu` (plant + controller at its own 1 ms
period + mission in one FMU), one reused instance, stepped at the output
interval and read after every step."""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
from fmpy.fmi1 import FMICallException
from numpy.typing import NDArray

from .flight import (
    ALTITUDE_LOST,
    CONTROLLER_MEASURED,
    DIVERGED,
    FAILED,
    OK,
    THRUST_SATURATED,
    Ambient,
    Flight,
    FmuFailure,
    RunSettings,
    Sample,
)
from .fmu import CLOSED_LOOP, FMI_DISCARD, FMI_WARNING, FmuArchive
from .instance import ReusableInstance
from .raw import value_references


def ambient_values(ambient: Ambient) -> dict[str, float]:
    """The plant's true ambient (tunable parameters T_amb, p_amb)."""
    return {"T_amb": ambient.temperature_k, "p_amb": ambient.pressure_pa}


def assumed_values(ambient: Ambient) -> dict[str, float]:
    """The ambient the controller assumes (fixed parameters T_nom, p_nom)."""
    return {"T_nom": ambient.temperature_k, "p_nom": ambient.pressure_pa}


def step_failure(call: str, status: int) -> FmuFailure:
    return FmuFailure(DIVERGED if status == FMI_DISCARD else FAILED, call, status)


def altitude_lost_message(warnings: list[str], where: str = "") -> str:
    """The reason of an `altitude_lost` flight: the FMU's own warnings (the
    static hover check at initialization, the step that set the flag)."""
    said = [w for w in warnings if "F_max[3]" in w]
    reason = "; ".join(said) if said else "the vertical force command stayed at its bound F_max[3]"
    return f"mission failed{where}: {THRUST_SATURATED} became true, the altitude could not be held: {reason}"


def altitude_lost(instance: ReusableInstance) -> bool:
    """The FMU's `thrust_saturated` at the end of the mission (it latches)."""
    fmu = instance.fmu
    if THRUST_SATURATED not in fmu.vr:
        return False
    try:
        return bool(fmu.slave.getBoolean([fmu.vr[THRUST_SATURATED]])[0])
    except FMICallException as e:
        raise FmuFailure(FAILED, f"fmi2GetBoolean({THRUST_SATURATED})", int(e.status)) from e


class ClosedLoopRunner:
    def __init__(self, fmus: Mapping[str, FmuArchive], settings: RunSettings) -> None:
        self.settings = settings
        self._instance = ReusableInstance(fmus[CLOSED_LOOP], "hexa-uq")
        self._signals = value_references([self._instance.fmu.vr[s] for s in settings.signals])

    def fly(self, sample: Sample) -> Flight:
        try:
            values = ambient_values(sample.ambient)
            if self.settings.controller_ambient == CONTROLLER_MEASURED:
                values |= assumed_values(sample.ambient)
            self._instance.begin(values)
            history = self._record()
            lost = altitude_lost(self._instance)
            self._instance.end()
        except FmuFailure as failure:
            return Flight(sample, failure.status, "; ".join(self._instance.problems()) or str(failure))
        if lost:
            return Flight(sample, ALTITUDE_LOST, altitude_lost_message(self._instance.warnings()))
        return Flight(sample, OK, history=history)

    def _record(self) -> NDArray[np.float64]:
        timing = self.settings.timing
        history = np.empty((timing.outputs, len(self.settings.signals)), dtype=np.float64)
        base, row_bytes = history.ctypes.data, history.strides[0]
        raw = self._instance.raw
        get, step, component = raw.get_real, raw.do_step, raw.component
        vrs, count, dt = self._signals, len(self.settings.signals), timing.output_interval_s
        if (status := get(component, vrs, count, base)) > FMI_WARNING:
            raise FmuFailure(FAILED, "fmi2GetReal", status)
        for k in range(1, timing.outputs):
            if (status := step(component, (k - 1) * dt, dt, 1)) > FMI_WARNING:
                raise step_failure("fmi2DoStep", status)
            if (status := get(component, vrs, count, base + k * row_bytes)) > FMI_WARNING:
                raise FmuFailure(FAILED, "fmi2GetReal", status)
        return history

    def close(self) -> None:
        self._instance.close()
