"""A typed wrapper over FMPy's FMU2Slave: one co-simulation instance of an
FMU archive, addressed by variable name, that keeps the FMU's own log
messages (`Fmu`)."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

from fmpy import calloc, free
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)

from .archive import FmuArchive, archive, fmu_path
from .library_lock import load_serialised
from .status import FMI_DISCARD, FMI_ERROR, FMI_WARNING, LogEntry
from .variables import references


class Fmu:
    """One co-simulation instance of a model, addressed by variable names; the
    FMU's log messages are kept in `messages`."""

    def __init__(
        self, model: str, name: str = "instance", *, fmu: FmuArchive | None = None, fmu_dir: Path | None = None
    ) -> None:
        self.model = model
        self.name = name
        self.archive = fmu if fmu is not None else archive(fmu_path(model, fmu_dir).resolve())
        self.description: Any = self.archive.description
        self.vr = self.archive.value_references
        self.messages: list[LogEntry] = []
        self.slave: Any = load_serialised(
            lambda: FMU2Slave(
                guid=self.description.guid,
                unzipDirectory=self.archive.directory,
                modelIdentifier=model,
                instanceName=name,
            )
        )
        self.callbacks: Any = fmi2CallbackFunctions()
        self.callbacks.logger = fmi2CallbackLoggerTYPE(self._log)
        self.callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        self.callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        self.time = 0.0

    def _log(self, env: object, instance: bytes, status: int, category: bytes, message: bytes) -> None:
        # The FMU passes its text as a printf format with '%' escaped and no
        # arguments, so no varargs proxy is needed (FMPy's is process-wide).
        self.messages.append((status, category.decode(), message.decode().replace("%%", "%")))

    def instantiate(self, logging_on: bool = False) -> Fmu:
        self.slave.instantiate(callbacks=self.callbacks, loggingOn=logging_on)
        return self

    def start(self, start_values: dict[str, float] | None = None, start_time: float = 0.0) -> Fmu:
        """Instantiate, set start values, and initialize."""
        self.instantiate()
        self.slave.setupExperiment(startTime=start_time)
        if start_values:
            self.set(start_values)
        self.slave.enterInitializationMode()
        self.slave.exitInitializationMode()
        self.time = start_time
        return self

    def set(self, values: dict[str, float]) -> None:
        self.slave.setReal(references(self.vr, values), list(values.values()))

    def get(self, names: Sequence[str]) -> list[float]:
        return [float(x) for x in self.slave.getReal(references(self.vr, names))]

    def vector(self, name: str, n: int) -> list[str]:
        return [f"{name}[{i + 1}]" for i in range(n)]

    def step(self, dt: float) -> None:
        self.slave.doStep(currentCommunicationPoint=self.time, communicationStepSize=dt)
        self.time += dt

    def free(self) -> None:
        self.slave.terminate()
        self.slave.freeInstance()

    def errors(self) -> list[str]:
        return [m for s, _, m in self.messages if s >= FMI_ERROR]

    def problems(self, since: int = 0) -> list[str]:
        """Messages logged at fmi2Discard or worse, from entry `since` on."""
        return [m for s, _, m in self.messages[since:] if s >= FMI_DISCARD]

    def warnings(self, since: int = 0) -> list[str]:
        """Messages logged at fmi2Warning, from entry `since` on."""
        return [m for s, _, m in self.messages[since:] if s == FMI_WARNING]
