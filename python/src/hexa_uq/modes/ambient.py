"""A sample's ambient as the start values of the FMUs: the plant's true
ambient and, with `--controller-ambient measured`, the controller's."""

from __future__ import annotations

from ..flight import Ambient


def ambient_values(ambient: Ambient) -> dict[str, float]:
    """The plant's true ambient (tunable parameters T_amb in K, p_amb in Pa)."""
    return {"T_amb": ambient.temperature_k, "p_amb": ambient.pressure_pa}


def assumed_values(ambient: Ambient) -> dict[str, float]:
    """The ambient the controller assumes (fixed parameters T_nom in K, p_nom in Pa)."""
    return {"T_nom": ambient.temperature_k, "p_nom": ambient.pressure_pa}
