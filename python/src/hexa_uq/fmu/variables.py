"""The one place that resolves an FMU's variables: each variable of a model
description (FMPy's) by name, the value reference of each name, a variable's
declared range, the row width of an array variable, and the value-reference
arguments of the FMI calls. The rest of the package addresses variables by
name and gets their value references from here, never from the description
itself or from numbers of its own."""

from __future__ import annotations

import ctypes
import math
from collections.abc import Iterable, Mapping
from ctypes import c_uint
from typing import Any

ValueReferences = Mapping[str, int]  # variable name -> value reference


def variables_by_name(description: Any) -> dict[str, Any]:
    """The model variables of a description, by name."""
    return {v.name: v for v in description.modelVariables}


def value_reference_map(description: Any) -> dict[str, int]:
    """The value reference of every variable of a description, by name."""
    return {v.name: v.valueReference for v in description.modelVariables}


def references(vr: ValueReferences, names: Iterable[str]) -> list[int]:
    """The value references of `names`, in order, for FMPy's calls (which take lists)."""
    return [vr[name] for name in names]


def value_references(vr: ValueReferences, names: Iterable[str]) -> ctypes.Array[c_uint]:
    """The value references of `names`, in order, as the `const fmi2ValueReference*`
    / `const fmi3ValueReference*` argument of a raw FMI call (both are unsigned int)."""
    found = references(vr, names)
    return (c_uint * len(found))(*found)


def declared_range(variable: Any) -> tuple[float, float]:
    """The variable's declared [min, max], unbounded where it declares none."""
    low = float(variable.min) if variable.min is not None else -math.inf
    high = float(variable.max) if variable.max is not None else math.inf
    return low, high


def row_width(variable: Any, leading_vr: int) -> int | None:
    """Elements per index of the first dimension of an array variable whose
    first dimension is the (structural) variable `leading_vr`; None if it is
    not such an array."""
    dimensions = variable.dimensions
    if not dimensions or dimensions[0].valueReference != leading_vr:
        return None
    return math.prod(int(d.start) for d in dimensions[1:]) if len(dimensions) > 1 else 1
