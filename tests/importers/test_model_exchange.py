"""The plant's model exchange (FMI 2.0 and 3.0) integrated by FMPy: CVode
converges to the co-simulation plant driven by the same rotor commands (the
difference falls with the tolerance to the co-simulation's own RK4 error),
FMPy's fixed-step Euler converges at first order, and under CVode the plant
flies the nominal mission with the controller FMU as the core run does. A
quaternion state whose norm drifts is renormalised in the outputs and, past
its declared range, the evaluation is discarded."""

from __future__ import annotations

import math
from ctypes import c_double

import pytest

import me_masters
from agreement import assert_mission_flown
from coupling import Coupling
from fmi3_instance import DISCARD, Fmu3, status_of
from nominal import PLANT, Trajectory, Version

VERSIONS = [Version.FMI2, Version.FMI3]


@pytest.mark.parametrize("version", VERSIONS)
def test_cvode_converges_to_the_co_simulation_plant(version: Version) -> None:
    reference = me_masters.open_loop_co_simulation(version)
    loose = me_masters.largest_position_difference_m(me_masters.open_loop_cvode(version, 1e-6), reference)
    tight = me_masters.largest_position_difference_m(me_masters.open_loop_cvode(version, 1e-10), reference)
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
    fine = me_masters.largest_position_difference_m(me_masters.open_loop_euler(version, 2e-4), reference)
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


def test_a_drifted_quaternion_is_renormalised_and_discarded_past_its_range() -> None:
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
    fmu.fmu.setContinuousStates(x, n)
    assert status_of(fmu.fmu.getContinuousStateDerivatives, dx, n) == DISCARD
    assert any(s == DISCARD and "q_state" in m and "norm 1.2" in m for s, _, m in fmu.messages), fmu.messages
    fmu.fmu.terminate()
    fmu.free()
