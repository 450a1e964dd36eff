"""Closed-loop mode: `HexaAirship.fmu` (plant + controller at its own 1 ms
period + mission in one FMU), one reused instance, stepped at the output
interval and read after every step."""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
from numpy.typing import NDArray

from ..flight import ALTITUDE_LOST, CONTROLLER_MEASURED, FAILED, OK, Flight, FmuFailure, RunSettings, Sample
from ..fmu.archive import CLOSED_LOOP, FmuArchive
from ..fmu.instance import ReusableInstance
from ..fmu.status import FMI_WARNING
from ..fmu.variables import value_references
from .ambient import ambient_values, assumed_values
from .verdicts import altitude_lost, altitude_lost_message, step_failure


class ClosedLoopRunner:
    def __init__(self, fmus: Mapping[str, FmuArchive], settings: RunSettings) -> None:
        self.settings = settings
        self._instance = ReusableInstance(fmus[CLOSED_LOOP], "hexa-uq")
        self._signals = value_references(self._instance.fmu.vr, settings.signals)

    def fly(self, sample: Sample) -> Flight:
        try:
            values = ambient_values(sample.ambient)
            if self.settings.controller_ambient == CONTROLLER_MEASURED:
                values |= assumed_values(sample.ambient)
            values |= dict(sample.parameters)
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
