"""An FMI 3.0 instance through FMPy (`FMU3Slave` or `FMU3Model`) addressed by
variable names, with the FMU's log messages captured, and the status of a
call that FMPy raises on."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi3 import FMU3Model, FMU3Slave
from fmpy.model_description import ModelDescription

from nominal import Version, fmu_path

OK, WARNING, DISCARD, ERROR = 0, 1, 2, 3

_unzipped: dict[tuple[str, bool], str] = {}


def status_of(call: Callable[..., object], *args: object) -> int:
    """The FMI status of a call (FMPy raises on anything worse than a warning)."""
    try:
        call(*args)
    except FMICallException as e:
        return int(e.status)
    return OK


@dataclass
class Fmu3:
    """One FMI 3.0 instance of `model`, co-simulation or (`model_exchange`) model exchange."""

    model: str
    model_exchange: bool = False
    name: str = "instance"
    messages: list[tuple[int, str, str]] = field(default_factory=list)

    def __post_init__(self) -> None:
        path = str(fmu_path(self.model, Version.FMI3))
        self.description: ModelDescription = read_model_description(path)
        self.vr = {v.name: v.valueReference for v in self.description.modelVariables}
        key = (self.model, self.model_exchange)
        if key not in _unzipped:
            _unzipped[key] = extract(path)
        arguments = {
            "guid": self.description.guid,
            "unzipDirectory": _unzipped[key],
            "modelIdentifier": self.model,
            "instanceName": self.name,
        }
        self.fmu: FMU3Slave | FMU3Model = FMU3Model(**arguments) if self.model_exchange else FMU3Slave(**arguments)

    def _log(self, _env: object, status: int, category: bytes, message: bytes) -> None:
        self.messages.append((status, category.decode(), message.decode()))

    def instantiate(self, logging_on: bool = True) -> Fmu3:
        self.fmu.instantiate(loggingOn=logging_on, logMessage=self._log)
        return self

    def start(self, start_values: dict[str, float] | None = None, start_time: float = 0.0) -> Fmu3:
        """Instantiate (logging on), set start values and initialize."""
        self.instantiate()
        if start_values:
            self.set(start_values)
        self.fmu.enterInitializationMode(startTime=start_time)
        self.fmu.exitInitializationMode()
        return self

    def set(self, values: dict[str, float]) -> None:
        self.fmu.setFloat64([self.vr[k] for k in values], list(values.values()))

    def get(self, names: list[str]) -> list[float]:
        return list(self.fmu.getFloat64([self.vr[n] for n in names]))

    def errors(self) -> list[str]:
        return [m for s, _, m in self.messages if s >= ERROR]

    def free(self) -> None:
        self.fmu.freeInstance()
