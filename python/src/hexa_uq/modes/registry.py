"""Every mode by the name `--mode` accepts, and the flight of a chunk of
samples on a mode's runner."""

from __future__ import annotations

from collections.abc import Sequence

from ..analysis.buoyancy import HoldOffsetModel
from ..flight import Flight, Sample
from ..fmu.archive import CLOSED_LOOP, CONTROLLER, ENSEMBLE, PLANT
from .closed_loop import ClosedLoopRunner
from .cosim import CoSimRunner
from .ensemble import EnsembleRunner
from .mode import Mode, SampleRunner


def fly_chunk(runner: SampleRunner, samples: Sequence[Sample]) -> list[Flight]:
    """The runner's flights of `samples`, in order: at once if it can, else one by one."""
    if isinstance(runner, EnsembleRunner):
        return runner.fly_chunk(samples)
    return [runner.fly(sample) for sample in samples]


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
