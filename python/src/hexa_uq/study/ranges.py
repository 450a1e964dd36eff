"""The ranges the FMUs declare (the min and max of `T_amb`, `p_amb` and of
any uncertain parameter in their modelDescription.xml), checked before
anything is flown:
a study box or a design row outside them would only fly into the FMU's
refusal, sample after sample."""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from fmpy import read_model_description

from ..flight import Sample
from ..fmu.archive import fmu_path
from ..fmu.variables import declared_range, variables_by_name
from ..modes.registry import MODES
from ..samplers.box import Box

AMBIENT = (("T_amb", "K", "--T-range"), ("p_amb", "Pa", "--p-range"))
MAX_ROWS_NAMED = 5  # rows of a design named in a refusal; the rest are counted


@dataclass(frozen=True)
class DeclaredRange:
    name: str  # the variable, e.g. T_amb
    unit: str
    low: float
    high: float
    model: str  # the FMU that declares it

    def contains(self, value: float) -> bool:
        return self.low <= value <= self.high  # NaN fails too

    def text(self) -> str:
        return f"[{self.low:g}, {self.high:g}] {self.unit} of {self.name} declared by {self.model}.fmu"


def declared_ranges(descriptions: Iterable[Any], parameters: Iterable[str] = ()) -> dict[str, DeclaredRange]:
    """The declared range of each ambient variable (and of each of
    `parameters`) that every model description (FMPy's) having it accepts:
    the intersection of their ranges, named after the last FMU that narrowed it."""
    ranges: dict[str, DeclaredRange] = {}
    wanted = [(name, unit) for name, unit, _ in AMBIENT] + [(name, "") for name in parameters]
    for description in descriptions:
        model = description.coSimulation.modelIdentifier
        variables = variables_by_name(description)
        for name, wanted_unit in wanted:
            variable = variables.get(name)
            if variable is None:
                continue
            unit = wanted_unit or variable.unit or "1"
            low, high = declared_range(variable)
            known = ranges.get(name)
            if known is None:
                ranges[name] = DeclaredRange(name, unit, low, high, model)
            elif low > known.low or high < known.high:
                ranges[name] = DeclaredRange(name, unit, max(low, known.low), min(high, known.high), model)
    return ranges


def descriptions_of_mode(mode: str, fmu_dir: Path) -> list[Any]:
    """The model descriptions of the FMUs that `mode` flies (FMPy's objects)."""
    descriptions = []
    for model in MODES[mode].models:
        path = fmu_path(model, fmu_dir)
        if not path.is_file():
            raise FileNotFoundError(f"{path} not found: build the FMUs with `make fmus` or pass --fmu-dir")
        descriptions.append(read_model_description(str(path)))
    return descriptions


def mode_ranges(mode: str, fmu_dir: Path) -> dict[str, DeclaredRange]:
    """The declared ambient ranges of the FMUs that `mode` flies."""
    return declared_ranges(descriptions_of_mode(mode, fmu_dir))


def check_box(box: Box, mode: str, fmu_dir: Path) -> None:
    """Refuse (ValueError) a study box that is not inside the declared ranges."""
    ranges = mode_ranges(mode, fmu_dir)
    for (name, _, option), (low, high) in zip(AMBIENT, (box.temperature_k, box.pressure_pa), strict=True):
        declared = ranges.get(name)
        if declared is not None and not (declared.contains(low) and declared.contains(high)):
            raise ValueError(
                f"{option} {low:g} {high:g} is not inside the declared range {declared.text()}: "
                "every sample outside it would be refused by the FMU. Choose a range within it."
            )


def check_samples(samples: Sequence[Sample], descriptions: Iterable[Any]) -> None:
    """Refuse (ValueError) a design with a value outside the declared ranges
    (its ambient or an uncertain parameter's), naming the first
    `MAX_ROWS_NAMED` and the range, and counting them all."""
    parameters = dict.fromkeys(name for sample in samples for name, _ in sample.parameters)
    ranges = declared_ranges(descriptions, parameters)
    bad: list[str] = []
    for sample in samples:
        values = [("T_amb", sample.ambient.temperature_k), ("p_amb", sample.ambient.pressure_pa), *sample.parameters]
        for name, value in values:
            declared = ranges.get(name)
            if declared is not None and not declared.contains(value):
                bad.append(f"sample {sample.index}: {name} = {value!r} is outside {declared.text()}")
    if bad:
        more = f" (and {len(bad) - MAX_ROWS_NAMED} more)" if len(bad) > MAX_ROWS_NAMED else ""
        raise ValueError(
            f"{len(bad)} value(s) of the design lie outside the FMU's declared ranges, "
            f"so nothing was flown: {'; '.join(bad[:MAX_ROWS_NAMED])}{more}"
        )


def descriptions_of(archives: Mapping[str, Any]) -> list[Any]:
    """The FMPy model descriptions of opened `FmuArchive`s."""
    return [a.description for a in archives.values()]
