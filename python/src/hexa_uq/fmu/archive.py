"""An FMU archive read and extracted once (`FmuArchive`): its model
description, its variables by name, its fingerprint; the airship models'
identifiers and where `make fmus` writes them."""

from __future__ import annotations

import hashlib
import shutil
import tempfile
import weakref
import zipfile
from functools import cache
from pathlib import Path
from typing import Any

from fmpy import extract, read_model_description

from .variables import declared_range, value_reference_map, variables_by_name

PLANT, CONTROLLER, CLOSED_LOOP = "HexaAirshipPlant", "HexaAirshipController", "HexaAirship"
MODELS = (PLANT, CONTROLLER, CLOSED_LOOP)
# N vehicles in one instance; FMI 3.0 only, so it lives in target/fmu/fmi3/.
ENSEMBLE = "HexaAirshipEnsemble"
FMI3_ONLY = {ENSEMBLE: "fmi3"}


def repository_root() -> Path | None:
    """The hexa-airship checkout this package is installed from, if any."""
    root = Path(__file__).resolve().parents[4]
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
        self.value_references: dict[str, int] = value_reference_map(self.description)
        self._variables = variables_by_name(self.description)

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

    def declared_range(self, name: str) -> tuple[float, float]:
        """The variable's declared [min, max] (unbounded where it declares none)."""
        return declared_range(self._variables[name])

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
