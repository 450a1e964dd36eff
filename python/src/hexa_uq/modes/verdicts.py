"""How a flight ended, as the modes report it: a failed step, and a mission
that could not hold its altitude (the FMU's latched `thrust_saturated`)."""

from __future__ import annotations

from fmpy.fmi1 import FMICallException

from ..flight import DIVERGED, FAILED, THRUST_SATURATED, FmuFailure
from ..fmu.instance import ReusableInstance
from ..fmu.status import FMI_DISCARD
from ..fmu.variables import references


def step_failure(call: str, status: int) -> FmuFailure:
    return FmuFailure(DIVERGED if status == FMI_DISCARD else FAILED, call, status)


def altitude_lost_message(warnings: list[str], where: str = "") -> str:
    """The reason of an `altitude_lost` flight: the FMU's own warnings (the
    static hover check at initialization, the step that set the flag)."""
    said = [w for w in warnings if "F_max[3]" in w]
    reason = "; ".join(said) if said else "the vertical force command stayed at its bound F_max[3]"
    return f"mission failed{where}: {THRUST_SATURATED} became true, the altitude could not be held: {reason}"


def altitude_lost(instance: ReusableInstance) -> bool:
    """The FMU's `thrust_saturated` at the end of the mission (it latches)."""
    fmu = instance.fmu
    if THRUST_SATURATED not in fmu.vr:
        return False
    try:
        return bool(fmu.slave.getBoolean(references(fmu.vr, [THRUST_SATURATED]))[0])
    except FMICallException as e:
        raise FmuFailure(FAILED, f"fmi2GetBoolean({THRUST_SATURATED})", int(e.status)) from e
