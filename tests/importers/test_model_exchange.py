"""The plant's model exchange (FMI 2.0 and 3.0) integrated by FMPy: CVode
converges to the co-simulation plant driven by the same rotor commands (the
difference falls with the tolerance to the co-simulation's own RK4 error),
FMPy's fixed-step Euler converges at first order, and under CVode the plant
flies the nominal mission with the controller FMU as the core run does. A
quaternion state whose norm drifts is renormalised in the outputs and, past
its declared range, the evaluation is discarded."""

from __future__ import annotations

import math
from ctypes import c_double, c_int, c_size_t, c_void_p

import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Model, FMU2Slave

import me_masters
from agreement import assert_mission_flown
from coupling import Coupling
from fmi3_instance import DISCARD, Fmu3, status_of
from nominal import PLANT, Trajectory, Version, fmu_path

VERSIONS = [Version.FMI2, Version.FMI3]


@pytest.mark.parametrize("version", VERSIONS)
def test_cvode_converges_to_the_co_simulation_plant(version: Version) -> None:
    reference = me_masters.open_loop_co_simulation(version)
    loose_run = me_masters.open_loop_cvode(version, 1e-6)
    loose = me_masters.largest_position_difference_m(loose_run, reference)
    tight = me_masters.largest_position_difference_m(me_masters.open_loop_cvode(version, 1e-10), reference)
    # A correct integration keeps |q_state| far inside its declared 1 +- 0.1 (measured 8.8e-6 at rtol 1e-6).
    assert me_masters.largest_norm_drift(loose_run) < 1e-4
    print(f"{version.value} ME, CVode vs co-simulation (RK4 1 ms), 10 s: rtol 1e-6 {loose:.2e} m, 1e-10 {tight:.2e} m")
    # Measured: 3.0e-5 m and 9.7e-9 m; the plant moved 0.7 m and turned 33 degrees.
    assert tight < 5e-8
    assert loose > 100 * tight
    moved = math.hypot(float(reference["r[1]"][-1]), float(reference["r[2]"][-1]))
    assert moved > 0.5 and abs(float(reference["psi"][-1])) > 0.3


@pytest.mark.parametrize("version", VERSIONS)
def test_fmpy_euler_converges_at_first_order(version: Version) -> None:
    reference = me_masters.open_loop_co_simulation(version)
    coarse = me_masters.largest_position_difference_m(me_masters.open_loop_euler(version, 4e-4), reference)
    fine_run = me_masters.open_loop_euler(version, 2e-4)
    fine = me_masters.largest_position_difference_m(fine_run, reference)
    assert me_masters.largest_norm_drift(fine_run) < 1e-5  # measured 1.2e-6
    print(f"{version.value} ME, FMPy Euler vs co-simulation, 10 s: h 0.4 ms {coarse:.2e} m, 0.2 ms {fine:.2e} m")
    # Halving the step halves the error (measured 5.0e-5 m at 0.2 ms).
    assert 1.9 < coarse / fine < 2.1
    assert fine < 1e-4


def test_cvode_flies_the_mission_with_the_controller_as_the_core_run(coupling: Coupling, core: Trajectory) -> None:
    run = me_masters.closed_loop_cvode(coupling, Version.FMI3, 1e-8)
    difference = run.largest_difference_m(core)
    print(f"FMI 3.0 ME plant under CVode (rtol 1e-8) + controller, 1 ms samples, vs core: {difference:.2e} m")
    # The same sampled loop; only the plant's integrator differs (CVode against RK4 at 1 ms): measured 2.2e-5 m.
    assert difference < 5e-5
    assert_mission_flown(run)


def test_a_drifted_quaternion_is_renormalised_and_refused_past_its_range() -> None:
    fmu = Fmu3(PLANT, model_exchange=True).instantiate()
    fmu.fmu.enterInitializationMode(startTime=0.0)
    fmu.fmu.exitInitializationMode()
    fmu.fmu.updateDiscreteStates()
    fmu.fmu.enterContinuousTimeMode()
    n = fmu.fmu.getNumberOfContinuousStates()
    assert n == 19
    x = (c_double * n)()
    fmu.fmu.getContinuousStates(x, n)
    q_state = [fmu.vr[f"q_state[{i}]"] for i in (1, 2, 3, 4)]
    states = [d.variable.derivative.valueReference for d in fmu.description.derivatives]
    offset = states.index(q_state[0])
    for i in range(4):
        x[offset + i] *= 1.05
    fmu.fmu.setContinuousStates(x, n)
    q = fmu.get(["q[1]", "q[2]", "q[3]", "q[4]"])
    assert abs(math.sqrt(sum(c * c for c in q)) - 1.0) < 1e-15, q
    assert (
        abs(math.sqrt(sum(c * c for c in fmu.get(["q_state[1]", "q_state[2]", "q_state[3]", "q_state[4]"]))) - 1.05)
        < 1e-12
    )
    dx = (c_double * n)()
    fmu.fmu.getContinuousStateDerivatives(dx, n)
    assert all(math.isfinite(v) for v in dx)
    for i in range(4):
        x[offset + i] *= 1.2 / 1.05
    # Past 1 +- 0.1 the vector is refused at the set call, and the states stay as they were.
    assert status_of(fmu.fmu.setContinuousStates, x, n) == DISCARD
    assert any(s == DISCARD and "q_state" in m and "norm 1.2" in m for s, _, m in fmu.messages), fmu.messages
    assert status_of(fmu.fmu.getContinuousStateDerivatives, dx, n) == 0
    assert all(math.isfinite(v) for v in dx)
    fmu.fmu.terminate()
    fmu.free()


def test_functions_of_the_other_interface_are_refused() -> None:
    path = str(fmu_path(PLANT))
    description = read_model_description(path)
    arguments = {"guid": description.guid, "unzipDirectory": extract(path), "modelIdentifier": PLANT}
    slave = FMU2Slave(instanceName="cs", **arguments)
    slave.instantiate()
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    get_derivatives = slave.dll.fmi2GetDerivatives
    get_derivatives.argtypes, get_derivatives.restype = [c_void_p, c_void_p, c_size_t], c_int
    dx = (c_double * 19)()
    assert get_derivatives(slave.component, dx, 19) == 3, "a co-simulation instance has no derivatives"
    slave.freeInstance()
    model = FMU2Model(instanceName="me", **arguments)
    model.instantiate()
    model.setupExperiment(startTime=0.0)
    model.enterInitializationMode()
    model.exitInitializationMode()
    assert status_of(model.terminate) == 0
    model.reset()
    model.setupExperiment(startTime=0.0)
    model.enterInitializationMode()
    model.exitInitializationMode()
    do_step = model.dll.fmi2DoStep
    do_step.argtypes, do_step.restype = [c_void_p, c_double, c_double, c_int], c_int
    assert do_step(model.component, 0.0, 0.01, 1) == 3, "a model-exchange instance cannot step"
    model.freeInstance()
