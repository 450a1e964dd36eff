"""The ways of flying a sample. A mode names the FMUs it needs, builds a
runner that flies one sample after another on them, and tells which FMUs
hold the constants of the static hold-offset formula. A mode whose runner
flies many samples at once (the ensemble) is `chunked`: a Dask task then
carries a chunk of samples instead of one."""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Protocol

from .buoyancy import HoldOffsetModel
from .closed_loop import ClosedLoopRunner
from .cosim import CoSimRunner
from .ensemble import EnsembleRunner
from .flight import Flight, RunSettings, Sample
from .fmu import CLOSED_LOOP, CONTROLLER, ENSEMBLE, PLANT, FmuArchive


class SampleRunner(Protocol):
    """Flies samples one after another, reusing its FMU instances."""

    settings: RunSettings

    def fly(self, sample: Sample) -> Flight: ...

    def close(self) -> None: ...


def fly_chunk(runner: SampleRunner, samples: Sequence[Sample]) -> list[Flight]:
    """The runner's flights of `samples`, in order: at once if it can, else one by one."""
    if isinstance(runner, EnsembleRunner):
        return runner.fly_chunk(samples)
    return [runner.fly(sample) for sample in samples]


@dataclass(frozen=True)
class Mode:
    name: str
    models: tuple[str, ...]  # the FMUs (model identifiers) it loads
    runner: Callable[[Mapping[str, FmuArchive], RunSettings], SampleRunner]
    offsets: Callable[[Mapping[str, FmuArchive]], HoldOffsetModel]
    summary: str
    chunked: bool = False  # its runner flies a chunk of samples together


MODES: dict[str, Mode] = {
    mode.name: mode
    for mode in (
        Mode(
            "closed-loop",
            (CLOSED_LOOP,),
            ClosedLoopRunner,
            lambda fmus: HoldOffsetModel.of(fmus[CLOSED_LOOP], fmus[CLOSED_LOOP]),
            "HexaAirship.fmu: plant, controller (1 ms) and mission in one FMU",
        ),
        Mode(
            "cosim",
            (PLANT, CONTROLLER),
            CoSimRunner,
            lambda fmus: HoldOffsetModel.of(fmus[PLANT], fmus[CONTROLLER]),
            "an FMPy master loop over HexaAirshipPlant.fmu + HexaAirshipController.fmu",
        ),
        Mode(
            "ensemble",
            (ENSEMBLE, CLOSED_LOOP),
            EnsembleRunner,
            lambda fmus: HoldOffsetModel.of(fmus[CLOSED_LOOP], fmus[CLOSED_LOOP]),
            "HexaAirshipEnsemble.fmu (FMI 3.0): a chunk of samples as the N vehicles of one instance "
            "(HexaAirship.fmu flies the shared reference once)",
            chunked=True,
        ),
    )
}
