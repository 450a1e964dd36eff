"""ecos (through `ecospy`) flying the mission: the closed-loop FMU alone, and the
plant + controller pair with the connections of `modelDescription/connections.json`.
Variables are named `instance::variable`; the FMUs are FMI 2.0 or 3.0.

ecos steps every FMU, then passes outputs on (Jacobi): the pair flies with a
one-step command delay (see `fmpy_masters`). `libecosc.so` needs `libtbb.so.12`
from the `tbb` wheel on `LD_LIBRARY_PATH` (the Makefile sets it)."""

from __future__ import annotations

from ecospy import EcosSimulation, EcosSimulationStructure

from coupling import Coupling
from nominal import CLOSED_LOOP, PLANT, POSITION, STEP_S, STOP_TIME_S, Trajectory, Version, fmu_path, record_steps


def _fly(structure: EcosSimulationStructure, recorded: str) -> Trajectory:
    """Step the simulation over the mission, recording the position of instance `recorded`."""
    simulation = EcosSimulation(structure=structure, step_size=STEP_S)
    try:
        assert simulation.init(), "ecos failed to initialize the simulation"
        steps, every = record_steps()
        rows = [[0.0, *(simulation.get_real(f"{recorded}::{n}") for n in POSITION)]]
        for k in range(every, steps + 1, every):
            simulation.step(every)
            rows.append([k * STEP_S, *(simulation.get_real(f"{recorded}::{n}") for n in POSITION)])
        # ecos accumulates its time by adding the step: 150 s is reached to rounding.
        assert abs(simulation.get_time() - STOP_TIME_S) < 1e-9, simulation.get_time()
        simulation.terminate()
    finally:
        simulation.free()
    return Trajectory.from_rows(rows)


def closed_loop() -> Trajectory:
    structure = EcosSimulationStructure()
    structure.add_model("airship", str(fmu_path(CLOSED_LOOP)))
    return _fly(structure, "airship")


def pair(coupling: Coupling, version: Version = Version.FMI2) -> Trajectory:
    structure = EcosSimulationStructure()
    for name, model in coupling.models.items():
        structure.add_model(name, str(fmu_path(model, version)))
    for c in coupling.connections:
        structure.make_real_connection(f"{c.from_instance}::{c.from_variable}", f"{c.to_instance}::{c.to_variable}")
    plant = next(name for name, model in coupling.models.items() if model == PLANT)
    return _fly(structure, plant)
