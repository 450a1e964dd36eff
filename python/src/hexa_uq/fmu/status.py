"""FMI status values (fmi2Status and fmi3Status share them), the log entries
the instances keep, and the status of a call that FMPy raises on."""

from __future__ import annotations

from collections.abc import Callable

from fmpy.fmi1 import FMICallException

FMI_OK, FMI_WARNING, FMI_DISCARD, FMI_ERROR, FMI_FATAL = 0, 1, 2, 3, 4

LogEntry = tuple[int, str, str]  # (status, category, message)


def status_of(call: Callable[..., object], *args: object) -> int:
    """The FMI status of a call that FMPy would raise on."""
    try:
        call(*args)
    except FMICallException as e:
        return int(e.status)
    return FMI_OK
