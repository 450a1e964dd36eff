"""What one sample flight takes and gives: the ambient it flies in, the
settings of the run, and the recorded time history or the reason it failed."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

# Statuses of a flight.
OK = "ok"
REJECTED = "rejected"  # the FMU refused the start values (fmi2Error before the first step)
DIVERGED = "diverged"  # a step returned fmi2Discard: the state stopped being finite
FAILED = "failed"  # any other error status during the run
# The mission could not be flown: the FMU's `thrust_saturated` turned true (the
# vertical force command stayed at its bound F_max[3]; the altitude cannot be held).
ALTITUDE_LOST = "altitude_lost"
THRUST_SATURATED = "thrust_saturated"  # the FMUs' Boolean output of that verdict

CONTROLLER_NOMINAL = "nominal"  # the controller keeps T_nom, p_nom (the paper)
CONTROLLER_MEASURED = "measured"  # the controller is told the true T, p


@dataclass(frozen=True)
class Ambient:
    temperature_k: float
    pressure_pa: float


@dataclass(frozen=True)
class Sample:
    """One realisation of the ambient, with its position in the study."""

    index: int
    ambient: Ambient
    # Uncertain FMU parameters other than the ambient (name, value in the FMU's unit), set as start values.
    parameters: tuple[tuple[str, float], ...] = ()


# The finest output grid, the FMUs' default interval (s): a study's interval is
# a whole multiple of it, so its instants are instants of the dense record.
DENSE_OUTPUT_INTERVAL_S = 0.01
# A study's default output interval (s): the instants its statistics, bands,
# figures and stored histories are at. Every 10th instant of the dense record:
# the FMUs fly the same bits whatever the communication step, so the bands and
# hold offsets equal the dense ones at these instants; the peak horizontal
# error and the integrals (61)-(62) are taken over these instants.
STUDY_OUTPUT_INTERVAL_S = 0.1


@dataclass(frozen=True)
class Timing:
    """The output grid: every `output_interval_s` from 0 to `stop_s`."""

    stop_s: float = 150.0
    output_interval_s: float = 0.01

    @property
    def outputs(self) -> int:
        return round(self.stop_s / self.output_interval_s) + 1

    def times(self) -> NDArray[np.float64]:
        return np.arange(self.outputs, dtype=np.float64) * self.output_interval_s

    def check(self) -> None:
        """Refuse (ValueError) an interval that is not a whole multiple of the
        dense 0.01 s or does not divide the mission's duration: the record
        would miss its end (the hold offset at t_f) or the dense instants."""
        interval = self.output_interval_s
        per_dense = round(interval / DENSE_OUTPUT_INTERVAL_S) if math.isfinite(interval) else 0
        steps = round(self.stop_s / interval) if per_dense >= 1 else 0
        if (
            per_dense < 1
            or abs(per_dense * DENSE_OUTPUT_INTERVAL_S - interval) > 1e-12
            or abs(steps * interval - self.stop_s) > 1e-9
        ):
            raise ValueError(
                f"--output-interval must be a whole multiple of {DENSE_OUTPUT_INTERVAL_S} s that divides the "
                f"{self.stop_s:g} s mission, not {interval!r}"
            )


@dataclass(frozen=True)
class RunSettings:
    """How to fly a sample. Hashable: workers keep one runner per settings."""

    mode: str
    signals: tuple[str, ...]
    timing: Timing = field(default_factory=Timing)
    step_s: float = 0.01  # communication step (closed loop: the output interval)
    controller_ambient: str = CONTROLLER_NOMINAL


@dataclass
class Flight:
    """A flown sample: `history[k, j]` is signal j at output instant k (None unless ok)."""

    sample: Sample
    status: str
    message: str = ""
    history: NDArray[np.float64] | None = None
    elapsed_s: float = 0.0  # wall time of the flight on its worker
    flown_at_s: float = 0.0  # when it landed (Unix time, s): tells which run flew it

    @property
    def ok(self) -> bool:
        return self.status == OK


class FmuFailure(Exception):
    """An FMI call returned fmi2Discard or worse."""

    def __init__(self, status: str, call: str, fmi_status: int) -> None:
        super().__init__(f"{call} returned fmi2Status {fmi_status}")
        self.status = status
        self.call = call
        self.fmi_status = fmi_status
