"""The uncertain inputs of a study against the FMUs it flies, before anything
flies: each must be a real-valued parameter (causality parameter,
variability fixed or tunable) that one of the mode's FMUs declares, a
bounded distribution's support must lie within the declared [min, max]
(an unbounded one, normal or lognormal, is checked by its drawn values in
`ranges.check_samples`), and the ensemble mode, whose FMU varies only the
ambient per vehicle, flies no other."""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Any

from ..fmu.variables import declared_range, variables_by_name
from ..modes.ensemble import AMBIENT as PER_VEHICLE
from ..modes.registry import MODES
from ..samplers.inputs import InputSpace
from .ranges import DeclaredRange, descriptions_of_mode

REAL_TYPES = ("Real", "Float64", "Float32")  # FMI 2.0 and 3.0 spellings
SETTABLE = ("fixed", "tunable")  # variabilities of a parameter that start values set


def check_parameters_for_mode(mode: str, names: Iterable[str]) -> None:
    """Refuse (ValueError) in ensemble mode any varied variable other than the per-vehicle ambient."""
    shared = [n for n in names if n not in PER_VEHICLE]
    if mode == "ensemble" and shared:
        others = ", ".join(m for m in MODES if m != "ensemble")
        raise ValueError(
            f"--mode ensemble cannot vary {', '.join(shared)}: HexaAirshipEnsemble.fmu sets only "
            f"{' and '.join(PER_VEHICLE)} per vehicle; every other parameter is shared by all vehicles of an "
            f"instance, and the samples of a chunk do not share their values. Fly this study with --mode {others}"
        )


def declared_parameters(names: Sequence[str], descriptions: Sequence[Any]) -> dict[str, DeclaredRange]:
    """The declared range (and unit) of each name, the intersection over the
    FMUs that declare it; refused (ValueError) unless some FMU declares it and
    every one that does declares a settable real parameter."""
    found: dict[str, DeclaredRange] = {}
    for name in names:
        for description in descriptions:
            model = description.coSimulation.modelIdentifier
            variable = variables_by_name(description).get(name)
            if variable is None:
                continue
            if variable.causality != "parameter" or variable.variability not in SETTABLE:
                raise ValueError(
                    f"--uncertain {name}: {model}.fmu declares it with causality {variable.causality} and "
                    f"variability {variable.variability}; only a parameter (fixed or tunable) can be drawn"
                )
            if variable.type not in REAL_TYPES:
                raise ValueError(f"--uncertain {name}: {model}.fmu declares it a {variable.type}, not a real number")
            low, high = declared_range(variable)
            known = found.get(name)
            if known is not None:
                low, high = max(low, known.low), min(high, known.high)
            found[name] = DeclaredRange(name, variable.unit or "1", low, high, model)
        if name not in found:
            models = ", ".join(f"{d.coSimulation.modelIdentifier}.fmu" for d in descriptions)
            raise ValueError(
                f"--uncertain {name}: no parameter of that name in {models}; the names are those of "
                "modelDescription.xml (e.g. m_t, V, J[3], T_amb)"
            )
    return found


def check_space(space: InputSpace, mode: str, fmu_dir: Path) -> dict[str, str]:
    """Refuse (ValueError) a space the mode's FMUs cannot fly; the unit of each varied variable."""
    check_parameters_for_mode(mode, space.varied())
    declared = declared_parameters(space.varied(), descriptions_of_mode(mode, fmu_dir))
    for name, (low, high) in space.supports().items():
        limits = declared[name]
        bounded = low > -float("inf") and high < float("inf")
        if bounded and not (limits.contains(low) and limits.contains(high)):
            drawn = next((u.text() for u in space.dimensions() if u.name == name), f"{name} (derived)")
            raise ValueError(
                f"{drawn} has values in [{low:g}, {high:g}], not inside the declared range {limits.text()}: "
                "samples outside it would be refused by the FMU. Choose a distribution within it."
            )
    return {name: r.unit for name, r in declared.items()}
