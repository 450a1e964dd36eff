"""The ensemble FMU (FMI 3.0) through FMPy's `FMU3Slave`: N vehicles in one
instance, N set in Configuration Mode, each vehicle's ambient an element of
the arrays T_amb[N] (K) and p_amb[N] (Pa); one fmi3DoStep advances them all.

Prints each vehicle's T, p and final position r[N, 3] (m) after the 150 s
mission, in shortest round-trip form: the bits HexaAirship.fmu gives alone.

    python examples/ensemble_fmu3slave.py [N]   # N vehicles over the paper's T-p box (default 4)
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi3 import FMU3Slave

FMU = Path(__file__).resolve().parents[1] / "target" / "fmu" / "fmi3" / "HexaAirshipEnsemble.fmu"
STEP_S, STOP_S = 0.01, 150.0


def main(n: int) -> None:
    description = read_model_description(str(FMU))
    vr = {v.name: v.valueReference for v in description.modelVariables}
    temperatures = np.linspace(273.15, 313.15, n).tolist()
    pressures = np.linspace(101325.0, 78417.0, n).tolist()
    slave = FMU3Slave(
        guid=description.guid,
        unzipDirectory=extract(str(FMU)),
        modelIdentifier=description.coSimulation.modelIdentifier,
        instanceName="ensemble",
    )
    slave.instantiate()
    try:
        slave.enterConfigurationMode()
        slave.setUInt64([vr["N"]], [n])  # the structural parameter: the arrays' first dimension
        slave.exitConfigurationMode()
        slave.setFloat64([vr["T_amb"], vr["p_amb"]], temperatures + pressures)  # both arrays, back to back
        slave.enterInitializationMode(startTime=0.0)
        slave.exitInitializationMode()
        for k in range(round(STOP_S / STEP_S)):
            slave.doStep(currentCommunicationPoint=k * STEP_S, communicationStepSize=STEP_S)
        position = np.array(slave.getFloat64([vr["r"]], nValues=3 * n)).reshape(n, 3)  # row-major [N, 3]
        slave.terminate()
    finally:
        slave.freeInstance()
    print("T_amb_K p_amb_Pa r1_m r2_m r3_m")
    for temperature, pressure, r in zip(temperatures, pressures, position, strict=True):
        print(repr(temperature), repr(pressure), *(repr(float(x)) for x in r))


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 4)
