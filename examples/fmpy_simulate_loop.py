"""FMPy's `simulate_fmu` over ambient (T, p) points with one HexaAirship.fmu
(FMI 2.0) instance reused from run to run, outputs read by name.

Each run sets the start values T_amb (K) and p_amb (Pa), flies the paper's
150 s mission, and prints T, p, the final altitude r[3] and the final
altitude error r[3] - r_ref[3] (m), each in its shortest round-trip form.
The first run is the nominal ambient, 20 degC and 1 atm.

    python examples/fmpy_simulate_loop.py [N]   # N temperatures x 2 pressures after it (default 2)
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
from fmpy import extract, instantiate_fmu, read_model_description, simulate_fmu

FMU = Path(__file__).resolve().parents[1] / "target" / "fmu" / "HexaAirship.fmu"


def main(n: int) -> None:
    description = read_model_description(str(FMU))
    directory = extract(str(FMU))
    instance = instantiate_fmu(directory, description, "CoSimulation")  # once, not per run
    points = [(293.15, 101325.0)] + [(t, p) for t in np.linspace(273.15, 313.15, n) for p in (78417.0, 101325.0)]
    print("T_amb_K p_amb_Pa final_altitude_m final_altitude_error_m")
    try:
        for temperature, pressure in points:
            result = simulate_fmu(
                directory,
                model_description=description,
                fmu_instance=instance,
                start_values={"T_amb": float(temperature), "p_amb": float(pressure)},
                output=["r[3]", "r_ref[3]"],
                stop_time=150.0,
                output_interval=0.01,
            )
            altitude, error = float(result["r[3]"][-1]), float(result["r[3]"][-1] - result["r_ref[3]"][-1])
            print(repr(float(temperature)), repr(float(pressure)), repr(altitude), repr(error))
            instance.reset()  # simulate_fmu terminated the instance: back to Instantiated for the next run
    finally:
        instance.freeInstance()


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 2)
