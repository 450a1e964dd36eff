"""`HexaAirship.ssp` (the plant + controller pair, its connections and the
ambient parameter set) flown by the three SSP importers: FMPy's SSP runner,
libcosim and ecos. All three step every FMU before passing values on (the
one-step command delay of `fmpy_masters`); FMPy's runner also starts every
connector at 0 and keeps its clock by adding the step.

- FMPy: `simulate_ssp` takes the parameter set as an argument, with names
  prefixed by the component (`plant.T_amb`); `fmpy_parameter_set` builds it
  from the SSD's own binding. Its result rows are labelled with the time at
  the start of each step but hold the outputs after it.
- libcosim applies a component's first parameter set by default.
- ecos applies the set `init(parameter_set=...)` names."""

from __future__ import annotations

import zipfile
from pathlib import Path

import numpy as np
from ecospy import EcosSimulation
from fmpy.ssp.simulation import simulate_ssp
from fmpy.ssp.ssd import Parameter, ParameterSet, read_ssd
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimObserver import CosimObserver

from nominal import POSITION, STEP_S, STOP_TIME_S, Ambient, Trajectory, record_steps

PLANT_INSTANCE = "plant"
PARAMETER_SET = "ambient"
PARAMETER_FILE = "resources/ambient.ssv"


def with_ambient(ssp: Path, ambient: Ambient, directory: Path) -> Path:
    """A copy of `ssp` in `directory` whose parameter set holds `ambient`."""
    copy = directory / ssp.name
    with zipfile.ZipFile(ssp) as source, zipfile.ZipFile(copy, "w", zipfile.ZIP_DEFLATED) as target:
        for item in source.infolist():
            data = source.read(item.filename)
            if item.filename == PARAMETER_FILE:
                text = data.decode()
                for name, value in ambient.start_values().items():
                    start = text.index(f'name="{name}"')
                    value_at = text.index('value="', start) + len('value="')
                    end = text.index('"', value_at)
                    text = text[:value_at] + repr(value) + text[end:]
                data = text.encode()
            target.writestr(item, data)
    return copy


def fmpy_parameter_set(ssp: Path) -> ParameterSet:
    """The SSD's parameter set of the plant, with the component-prefixed names FMPy's runner expects."""
    system = read_ssd(str(ssp)).system
    plant = next(e for e in system.elements if e.name == PLANT_INSTANCE)
    bound = plant.parameterBindings[0].parameterValues[0]
    prefixed = [
        Parameter(name=f"{PLANT_INSTANCE}.{p.name}", type=p.type, value=p.value, unit=p.unit) for p in bound.parameters
    ]
    return ParameterSet(name=bound.name, parameters=prefixed)


def fmpy(ssp: Path) -> Trajectory:
    """FMPy's SSP runner over the mission, with the SSD's parameter set."""
    result = simulate_ssp(str(ssp), stop_time=STOP_TIME_S, step_size=STEP_S, parameter_set=fmpy_parameter_set(ssp))
    steps, every = record_steps()
    # Row i holds the outputs after step i + 1; the runner's accumulated clock
    # ends a rounding short of 150 s and takes one step more, which is dropped.
    after = np.arange(every, steps + 1, every)
    rows = [[k * STEP_S, *(float(result[f"{PLANT_INSTANCE}.{n}"][k - 1]) for n in POSITION)] for k in after]
    assert abs(float(result["time"][steps - 1]) + STEP_S - STOP_TIME_S) < 1e-9
    return Trajectory.from_rows(rows)


def libcosim(ssp: Path) -> Trajectory:
    """libcosim's SSP loader (its OSP fixed-step algorithm, 1 ms) over the mission."""
    log_output_level(CosimLogLevel.WARNING)
    execution = CosimExecution.from_ssp_file(str(ssp))
    plant = execution.slave_index_from_instance_name(PLANT_INSTANCE)
    assert plant is not None
    refs = {v.name.decode(): v.reference for v in execution.slave_variables(plant)}
    observer = CosimObserver.create_last_value()
    assert execution.add_observer(observer)
    steps, every = record_steps()
    rows: list[list[float]] = []
    for k in range(every, steps + 1, every):
        assert execution.step(every), f"libcosim step failed before t = {k * STEP_S} s"
        rows.append([k * STEP_S, *observer.last_real_values(plant, [refs[n] for n in POSITION])])
    assert execution.status().current_time == round(STOP_TIME_S * 1e9)
    return Trajectory.from_rows(rows)


def ecos(ssp: Path, parameter_set: str | None = PARAMETER_SET) -> tuple[Trajectory, dict[str, float]]:
    """ecos's SSP loader over the mission with `parameter_set`; also the plant's ambient it flew."""
    simulation = EcosSimulation(ssp_path=str(ssp), step_size=STEP_S)
    try:
        assert simulation.init(parameter_set=parameter_set), "ecos failed to initialize the SSP"
        ambient = {n: simulation.get_real(f"{PLANT_INSTANCE}::{n}") for n in ("T_amb", "p_amb")}
        steps, every = record_steps()
        rows = [[0.0, *(simulation.get_real(f"{PLANT_INSTANCE}::{n}") for n in POSITION)]]
        for k in range(every, steps + 1, every):
            simulation.step(every)
            rows.append([k * STEP_S, *(simulation.get_real(f"{PLANT_INSTANCE}::{n}") for n in POSITION)])
        assert abs(simulation.get_time() - STOP_TIME_S) < 1e-9
        simulation.terminate()
    finally:
        simulation.free()
    return Trajectory.from_rows(rows), ambient
