"""Direct calls of an instance's fmi2GetReal, fmi2SetReal and fmi2DoStep for
hot loops.

FMPy's `getReal`/`setReal` build ctypes arrays from Python lists and convert
the result back on every call, and every call goes through its logging and
status wrapper. Here the function pointers are bound once with `c_void_p`
arguments, so a loop passes pre-built value-reference arrays and raw buffer
addresses (a ctypes array, or a row of a numpy array) and gets the fmi2Status
back as an int. Their value-reference arguments come from
`variables.value_references`."""

from __future__ import annotations

import ctypes
from ctypes import c_double, c_int, c_size_t, c_void_p
from typing import Any

from .fmi2 import Fmu

# The C signatures of FMI 2.0 (fmi2FunctionTypes.h), with pointers as c_void_p.
_SIGNATURES: dict[str, list[Any]] = {
    "fmi2GetReal": [c_void_p, c_void_p, c_size_t, c_void_p],
    "fmi2SetReal": [c_void_p, c_void_p, c_size_t, c_void_p],
    "fmi2DoStep": [c_void_p, c_double, c_double, c_int],
}


def reals(n: int) -> ctypes.Array[c_double]:
    return (c_double * n)()


class RawFmi2:
    """fmi2GetReal/fmi2SetReal/fmi2DoStep of one instantiated `Fmu`."""

    def __init__(self, fmu: Fmu) -> None:
        if fmu.slave.component is None:
            raise ValueError(f"{fmu.model}: instantiate before binding the raw calls")
        self.component: int = fmu.slave.component
        functions = {}
        for name, argtypes in _SIGNATURES.items():
            # `dll[name]` makes a new function object: FMPy's own stays untouched.
            function = fmu.slave.dll[name]
            function.argtypes = argtypes
            function.restype = c_int
            functions[name] = function
        self.get_real = functions["fmi2GetReal"]
        self.set_real = functions["fmi2SetReal"]
        self.do_step = functions["fmi2DoStep"]
