"""An FMU instance that flies one sample after another: fmi2Reset and new
start values between samples, re-instantiated only if a reset fails. Every
failing call is turned into an `FmuFailure` that names the call."""

from __future__ import annotations

from collections.abc import Callable, Mapping

from fmpy.fmi1 import FMICallException

from ..flight import FAILED, REJECTED, FmuFailure
from .archive import FmuArchive
from .fmi2 import Fmu
from .fmi2_raw import RawFmi2, reals
from .status import FMI_WARNING
from .variables import value_references


class ReusableInstance:
    def __init__(self, fmu: FmuArchive, name: str) -> None:
        self._archive = fmu
        self._name = name
        self._used = False
        self.fmu, self.raw = self._instantiate()

    def _instantiate(self) -> tuple[Fmu, RawFmi2]:
        fmu = Fmu(self._archive.model, self._name, fmu=self._archive).instantiate()
        return fmu, RawFmi2(fmu)

    def begin(self, start_values: Mapping[str, float], start_time_s: float = 0.0) -> None:
        """Reset if used, then set up, set the start values and initialize.
        A refusal raises `FmuFailure` with status `rejected`."""
        if self._used:
            self._reset()
        self._used = True
        self.fmu.messages.clear()
        self._call(REJECTED, "fmi2SetupExperiment", self.fmu.slave.setupExperiment, None, start_time_s)
        if start_values:
            vrs = value_references(self.fmu.vr, start_values)
            values = reals(len(start_values))
            values[:] = list(start_values.values())
            status = self.raw.set_real(self.raw.component, vrs, len(start_values), values)
            if status > FMI_WARNING:
                raise FmuFailure(REJECTED, f"fmi2SetReal({', '.join(start_values)})", status)
        self._call(REJECTED, "fmi2EnterInitializationMode", self.fmu.slave.enterInitializationMode)
        self._call(REJECTED, "fmi2ExitInitializationMode", self.fmu.slave.exitInitializationMode)
        self.fmu.time = start_time_s

    def end(self) -> None:
        self._call(FAILED, "fmi2Terminate", self.fmu.slave.terminate)

    def warnings(self) -> list[str]:
        """What the FMU logged at fmi2Warning since `begin`."""
        return self.fmu.warnings()

    def problems(self) -> list[str]:
        """What the FMU logged at fmi2Discard or worse since `begin`."""
        return self.fmu.problems()

    def _reset(self) -> None:
        try:
            self.fmu.slave.reset()
        except FMICallException:
            self.fmu.slave.freeInstance()
            self.fmu, self.raw = self._instantiate()

    def close(self) -> None:
        self.fmu.slave.freeInstance()

    @staticmethod
    def _call(status: str, name: str, call: Callable[..., object], *args: object) -> None:
        try:
            call(*args)
        except FMICallException as e:
            raise FmuFailure(status, name, int(e.status)) from e
