"""A typed wrapper over FMPy's FMU2Slave: an FMU archive read and extracted
once (`FmuArchive`), and instances of it addressed by variable name that keep
the FMU's own log messages (`Fmu`)."""

from __future__ import annotations

import hashlib
import shutil
import tempfile
import weakref
import zipfile
from collections.abc import Callable, Sequence
from functools import cache
from pathlib import Path
from typing import Any

from fmpy import calloc, extract, free, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)

PLANT, CONTROLLER, CLOSED_LOOP = "HexaAirshipPlant", "HexaAirshipController", "HexaAirship"
MODELS = (PLANT, CONTROLLER, CLOSED_LOOP)
# N vehicles in one instance; FMI 3.0 only, so it lives in target/fmu/fmi3/.
ENSEMBLE = "HexaAirshipEnsemble"
FMI3_ONLY = {ENSEMBLE: "fmi3"}
# fmi2Status values.
FMI_OK, FMI_WARNING, FMI_DISCARD, FMI_ERROR, FMI_FATAL = 0, 1, 2, 3, 4

LogEntry = tuple[int, str, str]  # (fmi2Status, category, message)


def repository_root() -> Path | None:
    """The hexa-airship checkout this package is installed from, if any."""
    root = Path(__file__).resolve().parents[3]
    return root if (root / "Cargo.toml").is_file() else None


def default_fmu_dir() -> Path:
    """`target/fmu/` of the repository (where `make fmus` writes), else of the current directory."""
    root = repository_root()
    return (root if root is not None else Path.cwd()) / "target" / "fmu"


def fmu_path(model: str, fmu_dir: Path | None = None) -> Path:
    """Where `make fmus` writes `model` under `fmu_dir` (FMI 3.0-only models in its fmi3/)."""
    directory = fmu_dir if fmu_dir is not None else default_fmu_dir()
    return directory / FMI3_ONLY.get(model, "") / f"{model}.fmu"


class FmuArchive:
    """One `.fmu` file: its model description, read once, and its contents
    extracted once into a temporary directory that is removed with this object
    (or at interpreter exit)."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self.description: Any = read_model_description(str(path))
        self.model: str = self.description.coSimulation.modelIdentifier
        self.directory = tempfile.mkdtemp(prefix=f"hexa-uq-{self.model}-")
        self._cleanup = weakref.finalize(self, shutil.rmtree, self.directory, True)
        extract(str(path), self.directory)
        self.value_references: dict[str, int] = {v.name: v.valueReference for v in self.description.modelVariables}
        self._variables = {v.name: v for v in self.description.modelVariables}

    def start_real(self, name: str) -> float:
        """The declared start value of a Real variable (a parameter's default)."""
        start = self._variables[name].start
        if start is None:
            raise KeyError(f"{self.model}: {name} declares no start value")
        return float(start)

    def unit(self, name: str) -> str:
        unit = self._variables[name].unit
        return str(unit) if unit else "1"

    def causality(self, name: str) -> str:
        return str(self._variables[name].causality)

    def has(self, name: str) -> bool:
        return name in self._variables

    def fingerprint(self) -> str:
        """sha256 over the model description and the binaries (not the zip
        metadata, which changes with every packaging run)."""
        digest = hashlib.sha256()
        with zipfile.ZipFile(self.path) as archive:
            for name in sorted(archive.namelist()):
                if name == "modelDescription.xml" or name.startswith("binaries/"):
                    digest.update(name.encode())
                    digest.update(archive.read(name))
        return digest.hexdigest()

    def close(self) -> None:
        self._cleanup()


@cache
def archive(path: Path) -> FmuArchive:
    """The archive at `path`, extracted once per process (for scripts and tests)."""
    return FmuArchive(path)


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
        self.slave: Any = FMU2Slave(
            guid=self.description.guid,
            unzipDirectory=self.archive.directory,
            modelIdentifier=model,
            instanceName=name,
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
        self.slave.setReal([self.vr[k] for k in values], list(values.values()))

    def get(self, names: Sequence[str]) -> list[float]:
        return [float(x) for x in self.slave.getReal([self.vr[n] for n in names])]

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


def status_of(call: Callable[..., object], *args: object) -> int:
    """The FMI status of a call that FMPy would raise on."""
    try:
        call(*args)
    except FMICallException as e:
        return int(e.status)
    return FMI_OK
