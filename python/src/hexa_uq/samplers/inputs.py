"""A study's uncertain inputs: the ambient model (the paper's independent
T-p box, the site-altitude model, or the nominal ambient) and any
`--uncertain` parameters, as the dimensions of the samplers' unit cube. Each
coordinate of a unit point is mapped through its distribution's inverse CDF
(`ppf`); the site-altitude model then derives p from the drawn altitude and
temperature (`barometric`)."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..flight import Ambient, Sample
from . import barometric
from .box import Box
from .uncertain import UncertainInput

BOX = "box"  # T, p independent uniform on the box (the paper, (57)-(60))
SITE_ALTITUDE = "site-altitude"  # h, T drawn; p from the barometric formula
NOMINAL = "nominal"  # T, p at the FMU's nominal ambient unless named by --uncertain
AMBIENT_MODELS = (BOX, SITE_ALTITUDE, NOMINAL)
TEMPERATURE, PRESSURE = "T_amb", "p_amb"  # the FMU's ambient variables, K and Pa
ALTITUDE = "h_site"  # the drawn site altitude, m (a dimension, not an FMU variable)
ALTITUDE_RANGE_M = (0.0, 2000.0)
NOMINAL_AMBIENT = Ambient(293.15, 101325.0)  # the FMUs' start values of T_amb, p_amb (docs/model.md Table 1)


def uniform(name: str, bounds: Sequence[float]) -> UncertainInput:
    return UncertainInput(name, "uniform", (float(bounds[0]), float(bounds[1])))


@dataclass(frozen=True)
class InputSpace:
    ambient: str = BOX
    box: Box = field(default_factory=Box)
    altitude_m: tuple[float, float] = ALTITUDE_RANGE_M  # site-altitude model only
    uncertain: tuple[UncertainInput, ...] = ()  # --uncertain, in the order given

    def __post_init__(self) -> None:
        if self.ambient not in AMBIENT_MODELS:
            raise ValueError(f"unknown ambient model {self.ambient!r}; choose one of {', '.join(AMBIENT_MODELS)}")
        names = [u.name for u in self.uncertain]
        repeated = sorted({n for n in names if names.count(n) > 1})
        if repeated:
            raise ValueError(f"--uncertain names {', '.join(repeated)} more than once")
        if self.ambient == NOMINAL and not names:
            raise ValueError(f"--ambient {NOMINAL} draws nothing by itself: name what is uncertain with --uncertain")
        if ALTITUDE in names:
            raise ValueError(f"{ALTITUDE} is the site-altitude model's own input: set it with --altitude-range")
        if self.ambient == SITE_ALTITUDE:
            if PRESSURE in names:
                raise ValueError(
                    f"--ambient {SITE_ALTITUDE} derives {PRESSURE} from the site altitude and the temperature: "
                    f"it cannot also be drawn by --uncertain (use --ambient {BOX} or {NOMINAL} for that)"
                )
            low, high = self.altitude_m
            if not 0.0 <= low <= high <= barometric.TROPOPAUSE_M:
                raise ValueError(
                    f"--altitude-range {low:g} {high:g}: the barometric formula holds in the troposphere, "
                    f"0 <= low <= high <= {barometric.TROPOPAUSE_M:g} m"
                )

    def dimensions(self) -> tuple[UncertainInput, ...]:
        """What each coordinate of a unit point becomes, in order: the ambient
        model's inputs first (an --uncertain T_amb or p_amb takes the place of
        the model's own), then the other --uncertain inputs."""
        named = {u.name: u for u in self.uncertain}
        first: list[UncertainInput] = []
        if self.ambient == BOX:
            first = [
                named.get(TEMPERATURE, uniform(TEMPERATURE, self.box.temperature_k)),
                named.get(PRESSURE, uniform(PRESSURE, self.box.pressure_pa)),
            ]
        elif self.ambient == SITE_ALTITUDE:
            first = [
                named.get(TEMPERATURE, uniform(TEMPERATURE, self.box.temperature_k)),
                uniform(ALTITUDE, self.altitude_m),
            ]
        taken = {u.name for u in first}
        return (*first, *(u for u in self.uncertain if u.name not in taken))

    def names(self) -> list[str]:
        return [u.name for u in self.dimensions()]

    def varied(self) -> list[str]:
        """The FMU variables this space sets per sample (the site altitude is not one; p derived from it is)."""
        names = [n for n in self.names() if n != ALTITUDE]
        return [*names, PRESSURE] if self.ambient == SITE_ALTITUDE else names

    def values(self, unit: NDArray[np.float64]) -> dict[str, NDArray[np.float64]]:
        """Unit points (n, d) to the values of every varied variable (and the site altitude), by name."""
        dimensions = self.dimensions()
        if unit.ndim != 2 or unit.shape[1] != len(dimensions):
            raise ValueError(f"need points with {len(dimensions)} coordinates ({', '.join(self.names())})")
        values = {u.name: u.ppf(unit[:, j]) for j, u in enumerate(dimensions)}
        if self.ambient == SITE_ALTITUDE:
            values[PRESSURE] = barometric.pressure_pa(values[ALTITUDE], values[TEMPERATURE])
        return values

    def samples(self, unit: NDArray[np.float64], first_index: int = 0) -> list[Sample]:
        values = self.values(unit)
        n = unit.shape[0]
        temperature = values.get(TEMPERATURE, np.full(n, NOMINAL_AMBIENT.temperature_k))
        pressure = values.get(PRESSURE, np.full(n, NOMINAL_AMBIENT.pressure_pa))
        others = [name for name in values if name not in (TEMPERATURE, PRESSURE, ALTITUDE)]
        return [
            Sample(
                first_index + i,
                Ambient(float(temperature[i]), float(pressure[i])),
                tuple((name, float(values[name][i])) for name in others),
            )
            for i in range(n)
        ]

    def supports(self) -> dict[str, tuple[float, float]]:
        """The interval each varied FMU variable's values lie in (infinite ends where unbounded)."""
        found = {u.name: u.support() for u in self.dimensions() if u.name != ALTITUDE}
        if self.ambient == SITE_ALTITUDE:
            (t_low, t_high), (h_low, h_high) = found[TEMPERATURE], self.altitude_m
            # p falls with h and rises with T (module barometric).
            low = float(barometric.pressure_pa(h_high, t_low)) if t_low > 0.0 else -np.inf
            high = float(barometric.pressure_pa(h_low, t_high)) if np.isfinite(t_high) else np.inf
            found[PRESSURE] = (low, high)
        return found

    def as_json(self, units: Mapping[str, str] | None = None) -> dict[str, Any]:
        """How the samples are drawn, for study.json: enough to draw them again."""
        units = units or {}
        inputs = [
            u.as_json() | {"unit": units.get(u.name, "m" if u.name == ALTITUDE else "")} for u in self.dimensions()
        ]
        record: dict[str, Any] = {"ambient": self.ambient, "inputs": inputs}
        if self.ambient == SITE_ALTITUDE:
            record["derived"] = {
                PRESSURE: f"p0 (1 - L {ALTITUDE} / {TEMPERATURE})^(g0 M / (R L)), p0 = {barometric.SEA_LEVEL_PA} Pa, "
                f"L = {barometric.LAPSE_K_PER_M} K/m, g0 M / (R L) = {barometric.EXPONENT!r}"
            }
        fixed = [n for n in (TEMPERATURE, PRESSURE) if n not in self.varied()]
        if fixed:
            nominal = {TEMPERATURE: NOMINAL_AMBIENT.temperature_k, PRESSURE: NOMINAL_AMBIENT.pressure_pa}
            record["fixed"] = {n: nominal[n] for n in fixed}
        return record


def as_space(design: Box | InputSpace) -> InputSpace:
    """A box is the paper's space on it."""
    return design if isinstance(design, InputSpace) else InputSpace(box=design)
