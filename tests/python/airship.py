"""Helpers for the FMU tests: paths, a thin typed wrapper over FMPy's FMU2Slave
that looks variables up by name and captures the FMU's log messages."""

from __future__ import annotations

import csv
import subprocess
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterable, Sequence

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)
from fmpy import calloc, free

ROOT = Path(__file__).resolve().parents[2]
FMU_DIR = ROOT / "target" / "fmu"
MISSION_BIN = ROOT / "target" / "release" / "airship_mission"
PLANT, CONTROLLER, CLOSED_LOOP = "HexaAirshipPlant", "HexaAirshipController", "HexaAirship"
FMI_OK, FMI_WARNING, FMI_DISCARD, FMI_ERROR = 0, 1, 2, 3

_unzipped: dict[str, str] = {}


def fmu_path(model: str) -> Path:
    return FMU_DIR / f"{model}.fmu"


def unzipped(model: str) -> str:
    """Extract each FMU once per test session."""
    if model not in _unzipped:
        _unzipped[model] = extract(str(fmu_path(model)))
    return _unzipped[model]


@dataclass
class Fmu:
    """One instance of a model, addressed by variable names."""

    model: str
    name: str = "instance"
    messages: list[tuple[int, str, str]] = field(default_factory=list)

    def __post_init__(self) -> None:
        self.description = read_model_description(str(fmu_path(self.model)))
        self.vr = {v.name: v.valueReference for v in self.description.modelVariables}
        self.slave = FMU2Slave(
            guid=self.description.guid,
            unzipDirectory=unzipped(self.model),
            modelIdentifier=self.model,
            instanceName=self.name,
        )
        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = fmi2CallbackLoggerTYPE(self._log)
        self.callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        self.callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        self.time = 0.0

    def _log(self, env: object, instance: bytes, status: int, category: bytes, message: bytes) -> None:
        # The FMU passes its text as a printf format with '%' escaped and no
        # arguments, so no varargs proxy is needed (FMPy's is process-wide).
        self.messages.append((status, category.decode(), message.decode().replace("%%", "%")))

    def instantiate(self, logging_on: bool = False) -> "Fmu":
        self.slave.instantiate(callbacks=self.callbacks, loggingOn=logging_on)
        return self

    def start(self, start_values: dict[str, float] | None = None, start_time: float = 0.0) -> "Fmu":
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
        self.slave.setReal([self.vr[k] for k in values], list(values.values()))

    def get(self, names: Sequence[str]) -> list[float]:
        return list(self.slave.getReal([self.vr[n] for n in names]))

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


def status_of(call: object, *args: object) -> int:
    """The FMI status of a call that FMPy would raise on."""
    try:
        call(*args)  # type: ignore[operator]
    except FMICallException as e:
        return int(e.status)
    return FMI_OK


def core_nominal_run(output_interval: float, extra: Iterable[str] = ()) -> dict[str, np.ndarray]:
    """The core library's closed-loop run, through its command-line program."""
    out = subprocess.run(
        [str(MISSION_BIN), "--output-interval-s", str(output_interval), *extra],
        check=True,
        capture_output=True,
        text=True,
    ).stdout
    rows = list(csv.reader(out.splitlines()))
    header, data = rows[0], np.array(rows[1:], dtype=float)
    return {name: data[:, i] for i, name in enumerate(header)}
