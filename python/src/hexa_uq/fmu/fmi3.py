"""One instance of an FMI 3.0 co-simulation FMU (FMPy's `FMU3Slave`) that
keeps the FMU's log messages, and the hot-loop calls bound raw.

FMPy's `FMU3Slave.getFloat64(vrs, nValues=...)` reads array variables (the
values of every listed variable, row-major, back to back) but builds a list
on every call; `simulate_fmu` has no way to set a structural parameter in
Configuration Mode. So the ensemble mode drives FMU3Slave itself: the
life-cycle calls through FMPy (which raises on Error), fmi3GetFloat64,
fmi3GetBoolean and fmi3DoStep through ctypes with raw buffer addresses."""

from __future__ import annotations

import ctypes
from ctypes import c_bool, c_double, c_int, c_size_t, c_void_p
from typing import Any

from fmpy.fmi1 import FMICallException
from fmpy.fmi3 import FMU3Slave

from .archive import FmuArchive
from .library_lock import load_serialised
from .status import FMI_DISCARD, LogEntry
from .variables import references

# The C signatures of FMI 3.0 (fmi3FunctionTypes.h), with pointers as c_void_p.
_SIGNATURES: dict[str, list[Any]] = {
    "fmi3GetFloat64": [c_void_p, c_void_p, c_size_t, c_void_p, c_size_t],
    "fmi3GetBoolean": [c_void_p, c_void_p, c_size_t, c_void_p, c_size_t],
    "fmi3DoStep": [c_void_p, c_double, c_double, c_bool, c_void_p, c_void_p, c_void_p, c_void_p],
}


class Fmu3:
    """An instantiated FMI 3.0 co-simulation instance of `archive`."""

    def __init__(self, archive: FmuArchive, name: str) -> None:
        self.archive = archive
        self.vr = archive.value_references
        self.messages: list[LogEntry] = []
        self.slave: Any = load_serialised(
            lambda: FMU3Slave(
                guid=archive.description.guid,
                unzipDirectory=archive.directory,
                modelIdentifier=archive.model,
                instanceName=name,
            )
        )
        # FMI 3.0: with loggingOn false the FMU calls logMessage not even for errors.
        self.slave.instantiate(loggingOn=True, logMessage=self._log)
        functions = {}
        for function_name, argtypes in _SIGNATURES.items():
            # `dll[name]` makes a new function object: FMPy's own stays untouched.
            function = self.slave.dll[function_name]
            function.argtypes = argtypes
            function.restype = c_int
            functions[function_name] = function
        self.get_float64 = functions["fmi3GetFloat64"]
        self.get_boolean = functions["fmi3GetBoolean"]
        self.do_step = functions["fmi3DoStep"]
        # fmi3DoStep's four out-arguments, allocated once.
        self._flags = (c_bool * 3)()
        self._last_time = c_double()

    @property
    def instance(self) -> int:
        return int(self.slave.component)

    def _log(self, env: object, status: int, category: bytes, message: bytes) -> None:
        self.messages.append((status, category.decode(), message.decode()))

    def problems(self, since: int = 0) -> list[str]:
        """Messages logged at Discard or worse, from entry `since` on."""
        return [m for s, _, m in self.messages[since:] if s >= FMI_DISCARD]

    def warnings(self, since: int = 0) -> list[str]:
        """Messages logged at Warning or worse, from entry `since` on."""
        return [m for s, _, m in self.messages[since:] if s > 0]

    def configure_uint64(self, name: str, value: int) -> None:
        """Set a structural parameter in Configuration Mode (from Instantiated)."""
        self.slave.enterConfigurationMode()
        self.slave.setUInt64(references(self.vr, [name]), [value])
        self.slave.exitConfigurationMode()

    def step(self, time_s: float, step_s: float) -> int:
        """fmi3DoStep; returns the fmi3Status."""
        flags, last = self._flags, self._last_time
        return int(
            self.do_step(
                self.instance,
                time_s,
                step_s,
                True,
                ctypes.addressof(flags),
                ctypes.addressof(flags) + 1,
                ctypes.addressof(flags) + 2,
                ctypes.addressof(last),
            )
        )

    def reset(self) -> bool:
        """fmi3Reset; False if the FMU refused it."""
        try:
            self.slave.reset()
        except FMICallException:
            return False
        return True

    def free(self) -> None:
        """FMPy's `freeInstance`: fmi3FreeInstance, then the library unloaded."""
        self.slave.freeInstance()
