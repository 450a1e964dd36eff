"""The interface every way of flying a sample implements. A mode names the
FMUs it needs, builds a runner that flies one sample after another on them,
and tells which FMUs hold the constants of the static hold-offset formula. A
mode whose runner flies many samples at once (the ensemble) is `chunked`: a
Dask task then carries a chunk of samples instead of one."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Protocol

from ..analysis.buoyancy import HoldOffsetModel
from ..flight import Flight, RunSettings, Sample
from ..fmu.archive import FmuArchive


class SampleRunner(Protocol):
    """Flies samples one after another, reusing its FMU instances."""

    settings: RunSettings

    def fly(self, sample: Sample) -> Flight: ...

    def close(self) -> None: ...


@dataclass(frozen=True)
class Mode:
    name: str
    models: tuple[str, ...]  # the FMUs (model identifiers) it loads
    runner: Callable[[Mapping[str, FmuArchive], RunSettings], SampleRunner]
    offsets: Callable[[Mapping[str, FmuArchive]], HoldOffsetModel]
    summary: str
    chunked: bool = False  # its runner flies a chunk of samples together
