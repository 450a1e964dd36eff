"""The T-p box a study samples: independent uniform ambient temperature and
pressure, the maximum-entropy result (57)-(60) of docs/model.md section 8."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

ATM_PA = 101325.0
# docs/model.md section 8: T in [0, 40] degC, p in [0.7739, 1] atm.
T_RANGE_K = (273.15, 313.15)
P_RANGE_PA = (78417.0, ATM_PA)


@dataclass(frozen=True)
class Box:
    temperature_k: tuple[float, float] = T_RANGE_K
    pressure_pa: tuple[float, float] = P_RANGE_PA

    def __post_init__(self) -> None:
        for name, (low, high) in (("temperature", self.temperature_k), ("pressure", self.pressure_pa)):
            if not 0.0 < low <= high < float("inf"):
                raise ValueError(f"the {name} range [{low}, {high}] must be positive, finite and ordered")

    def scale(self, unit: NDArray[np.float64]) -> NDArray[np.float64]:
        """Points of the unit square to (T in K, p in Pa)."""
        low = np.array([self.temperature_k[0], self.pressure_pa[0]])
        high = np.array([self.temperature_k[1], self.pressure_pa[1]])
        points: NDArray[np.float64] = low + unit * (high - low)
        return points
