"""Per-sample metrics of a flown mission (docs/model.md sections 8-9)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import asdict, dataclass

import numpy as np
from numpy.typing import NDArray

from ..signals import POSITION, REFERENCE


def columns(history: NDArray[np.float64], signals: Sequence[str], names: Sequence[str]) -> NDArray[np.float64]:
    """The columns `names` of a history recorded with `signals` (last axis):
    a view when they are adjacent and in order (no copy of a whole ensemble)."""
    index = [list(signals).index(n) for n in names]
    if index == list(range(index[0], index[0] + len(index))):
        return history[..., index[0] : index[0] + len(index)]
    return history[..., index]


@dataclass(frozen=True)
class SampleMetrics:
    final_position_error_m: float  # |r(t_f) - rbar(t_f)|
    peak_horizontal_error_m: float  # max over t of |(r - rbar)_xy|, the ramp lag included
    hold_offset_m: float  # z - zbar at the end of the final hold (t_f = 150 s)
    predicted_hold_offset_m: float  # dF / (m K1_33), section 9
    hold_offset_difference_m: float  # measured - predicted

    def as_row(self) -> dict[str, float]:
        return asdict(self)


METRIC_NAMES = tuple(SampleMetrics.__dataclass_fields__)


def sample_metrics(history: NDArray[np.float64], signals: Sequence[str], predicted_offset_m: float) -> SampleMetrics:
    error = columns(history, signals, POSITION) - columns(history, signals, REFERENCE)
    hold = float(error[-1, 2])
    return SampleMetrics(
        final_position_error_m=float(np.linalg.norm(error[-1])),
        peak_horizontal_error_m=float(np.max(np.hypot(error[:, 0], error[:, 1]))),
        hold_offset_m=hold,
        predicted_hold_offset_m=predicted_offset_m,
        hold_offset_difference_m=hold - predicted_offset_m,
    )
