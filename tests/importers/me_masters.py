"""The plant's model exchange in FMPy: open loop through `simulate_fmu`
(CVode or FMPy's fixed-step forward Euler) driven by a rotor-command
schedule with steps, beside the co-simulation plant driven by the same
schedule; and closed loop, the model-exchange plant integrated by FMPy's
CVode between the 1 ms samples of the co-simulation controller FMU.

The schedule holds the hover command for 1 s, then spins rotors 1, 3, 5 up
and 2, 4, 6 down by 3 % (a yaw torque), then from 3 s a tilting pattern, so
that the plant turns, tilts and drifts (0.7 m and 33 degrees in 10 s)."""

from __future__ import annotations

import numpy as np
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Model, FMU2Slave
from fmpy.fmi3 import FMU3Model, FMU3Slave
from fmpy.simulation import Input
from fmpy.sundials import CVodeSolver

from coupling import Coupling
from nominal import CONTROLLER, PLANT, POSITION, STEP_S, Trajectory, Version, fmu_path, grid_time_s, record_steps

OPEN_LOOP_S = 10.0
COMMANDS = [f"omega_cmd[{i}]" for i in range(1, 7)]
DISTURBANCES = [f"F_dist[{i}]" for i in (1, 2, 3)] + [f"T_dist[{i}]" for i in (1, 2, 3)]
# (start time s, relative change of each rotor command from hover)
SCHEDULE = [
    (0.0, [0.0] * 6),
    (1.0, [0.03, -0.03, 0.03, -0.03, 0.03, -0.03]),
    (3.0, [0.02, 0.01, -0.01, -0.02, -0.01, 0.01]),
]
QUATERNION_STATE = [f"q_state[{i}]" for i in (1, 2, 3, 4)]
RECORDED = [*POSITION, "psi", *QUATERNION_STATE]


def hover_rad_s() -> float:
    """The plant's hover rotor speed: the start value of its rotor commands."""
    description = read_model_description(str(fmu_path(PLANT)))
    return float(next(v for v in description.modelVariables if v.name == "omega_cmd[1]").start)


def rotor_steps() -> np.ndarray:
    """The schedule as FMPy input signals: a repeated time is a step (an input event)."""
    hover = hover_rad_s()
    rows: list[tuple[float, ...]] = []
    for k, (start, pattern) in enumerate(SCHEDULE):
        end = SCHEDULE[k + 1][0] if k + 1 < len(SCHEDULE) else OPEN_LOOP_S
        commands = [hover * (1.0 + p) for p in pattern]
        rows += [(start, *commands, *[0.0] * 6), (end, *commands, *[0.0] * 6)]
    dtype = [("time", np.float64)] + [(n, np.float64) for n in COMMANDS + DISTURBANCES]
    return np.array(rows, dtype=dtype)


def on_the_grid(result: np.ndarray, interval_s: float = STEP_S) -> np.ndarray:
    """The rows at the multiples of `interval_s` (after an event, the later row)."""
    k = np.round(result["time"] / interval_s).astype(np.int64)
    on = np.abs(result["time"] / interval_s - k) < 1e-6
    last: dict[int, int] = {}
    for i in np.flatnonzero(on):
        last[int(k[i])] = int(i)
    return result[[last[j] for j in sorted(last)]]


def open_loop_co_simulation(version: Version) -> np.ndarray:
    """The co-simulation plant (RK4 at 1 ms) under the schedule, every 1 ms."""
    result: np.ndarray = simulate_fmu(
        str(fmu_path(PLANT, version)),
        fmi_type="CoSimulation",
        stop_time=OPEN_LOOP_S,
        output_interval=STEP_S,
        input=rotor_steps(),
        output=RECORDED,
    )
    return result


def open_loop_cvode(version: Version, relative_tolerance: float) -> np.ndarray:
    """The model-exchange plant integrated by CVode under the schedule, every 1 ms."""
    result = simulate_fmu(
        str(fmu_path(PLANT, version)),
        fmi_type="ModelExchange",
        solver="CVode",
        relative_tolerance=relative_tolerance,
        stop_time=OPEN_LOOP_S,
        output_interval=STEP_S,
        input=rotor_steps(),
        output=RECORDED,
    )
    return on_the_grid(result)


def open_loop_euler(version: Version, step_s: float) -> np.ndarray:
    """The model-exchange plant under FMPy's forward Euler (one step per output point), every 1 ms."""
    result = simulate_fmu(
        str(fmu_path(PLANT, version)),
        fmi_type="ModelExchange",
        solver="Euler",
        step_size=step_s,
        output_interval=step_s,
        stop_time=OPEN_LOOP_S,
        input=rotor_steps(),
        output=RECORDED,
    )
    return on_the_grid(result)


def largest_position_difference_m(a: np.ndarray, b: np.ndarray) -> float:
    """The largest position difference at the 1 ms instants both results have (at least every 2 ms)."""
    ka, kb = (np.round(r["time"] / STEP_S).astype(np.int64) for r in (a, b))
    common, i, j = np.intersect1d(ka, kb, return_indices=True)
    assert len(common) >= len(kb) // 2 and common[-1] == round(OPEN_LOOP_S / STEP_S)
    return max(float(np.max(np.abs(a[n][i] - b[n][j]))) for n in POSITION)


def largest_norm_drift(result: np.ndarray) -> float:
    """The largest | |q_state| - 1 | of a model-exchange run."""
    norm = np.sqrt(sum(result[n] ** 2 for n in QUATERNION_STATE))
    return float(np.max(np.abs(norm - 1.0)))


def closed_loop_cvode(coupling: Coupling, version: Version, relative_tolerance: float) -> Trajectory:
    """The nominal mission: the model-exchange plant under FMPy's CVode, reset at every 1 ms sample of
    the co-simulation controller (read the plant, set the controller, read its commands, set the plant,
    step the controller, integrate the plant to the next sample)."""
    plant_path, controller_path = str(fmu_path(PLANT, version)), str(fmu_path(CONTROLLER, version))
    plant_md, controller_md = read_model_description(plant_path), read_model_description(controller_path)
    p = {v.name: v.valueReference for v in plant_md.modelVariables}
    c = {v.name: v.valueReference for v in controller_md.modelVariables}
    to_controller = [x for x in coupling.connections if x.to_instance == "controller"]
    to_plant = [x for x in coupling.connections if x.to_instance == "plant"]
    measured_out, measured_in = [p[x.from_variable] for x in to_controller], [c[x.to_variable] for x in to_controller]
    command_out, command_in = [c[x.from_variable] for x in to_plant], [p[x.to_variable] for x in to_plant]
    position = [p[n] for n in POSITION]
    plant_args = {"unzipDirectory": extract(plant_path), "modelIdentifier": PLANT, "instanceName": "plant"}
    controller_args = {"unzipDirectory": extract(controller_path), "modelIdentifier": CONTROLLER}
    controller_args["instanceName"] = "controller"
    if version is Version.FMI2:
        plant2 = FMU2Model(guid=plant_md.guid, **plant_args)
        controller2 = FMU2Slave(guid=controller_md.guid, **controller_args)
        plant2.instantiate()
        plant2.setupExperiment(startTime=0.0)
        plant2.enterInitializationMode()
        plant2.exitInitializationMode()
        plant2.newDiscreteStates()
        plant2.enterContinuousTimeMode()
        controller2.instantiate()
        controller2.setupExperiment(startTime=0.0)
        controller2.enterInitializationMode()
        controller2.exitInitializationMode()
        get_plant, set_plant, get_dx = plant2.getReal, plant2.setReal, plant2.getDerivatives
        get_controller, set_controller = controller2.getReal, controller2.setReal
        plant_fmu: FMU2Model | FMU3Model = plant2
        controller_fmu: FMU2Slave | FMU3Slave = controller2
    else:
        plant3 = FMU3Model(guid=plant_md.guid, **plant_args)
        controller3 = FMU3Slave(guid=controller_md.guid, **controller_args)
        plant3.instantiate()
        plant3.enterInitializationMode(startTime=0.0)
        plant3.exitInitializationMode()
        plant3.updateDiscreteStates()
        plant3.enterContinuousTimeMode()
        controller3.instantiate()
        controller3.enterInitializationMode(startTime=0.0)
        controller3.exitInitializationMode()
        get_plant, set_plant, get_dx = plant3.getFloat64, plant3.setFloat64, plant3.getContinuousStateDerivatives
        get_controller, set_controller = controller3.getFloat64, controller3.setFloat64
        plant_fmu, controller_fmu = plant3, controller3
    solver = CVodeSolver(
        nx=plant_md.numberOfContinuousStates,
        nz=0,
        get_x=plant_fmu.getContinuousStates,
        set_x=plant_fmu.setContinuousStates,
        get_dx=get_dx,
        get_z=plant_fmu.getEventIndicators,
        get_nominals=plant_fmu.getNominalsOfContinuousStates,
        set_time=plant_fmu.setTime,
        input=Input(plant_fmu, plant_md, None),
        startTime=0.0,
        maxStep=STEP_S,
        relativeTolerance=relative_tolerance,
    )
    steps, every = record_steps()
    rows: list[list[float]] = []
    t = 0.0
    for k in range(steps + 1):
        set_controller(measured_in, get_plant(measured_out))
        set_plant(command_in, get_controller(command_out))
        if k % every == 0:
            rows.append([k * STEP_S, *get_plant(position)])
        if k == steps:
            break
        t_next = grid_time_s(k + 1)
        solver.reset(t)  # the commands just stepped: restart the integrator
        _, _, t = solver.step(t, t_next)
        plant_fmu.setTime(t)
        controller_fmu.doStep(currentCommunicationPoint=grid_time_s(k), communicationStepSize=t_next - grid_time_s(k))
    plant_fmu.terminate()
    plant_fmu.freeInstance()
    controller_fmu.terminate()
    controller_fmu.freeInstance()
    return Trajectory.from_rows(rows)
