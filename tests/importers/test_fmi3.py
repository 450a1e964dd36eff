"""The FMI 3.0 co-simulation FMUs in FMPy: `simulate_fmu` of the closed loop
equals the core run bit for bit, the pair stepped by `FMU3Slave` in
feedthrough order equals it to rounding, and the FMI 3.0 calls follow the
same rules on bad input as FMI 2.0 (errors named in the log, error state,
reset), plus FMI 3.0's own: `time` is the independent variable, `nValues`
must match, logging off means no callback."""

from __future__ import annotations

import math
from collections.abc import Callable
from ctypes import POINTER, byref, c_bool, c_double, c_int, c_size_t, c_uint32, c_void_p

import pytest
from fmpy.fmi3 import FMU3Slave

import fmpy_masters
from agreement import TIGHT_M, assert_mission_flown
from coupling import Coupling
from fmi3_instance import DISCARD, ERROR, OK, Fmu3, status_of
from fmpy_masters import Clock, Order
from nominal import CLOSED_LOOP, CONTROLLER, PLANT, Trajectory, Version


def test_simulate_fmu_of_the_fmi3_closed_loop_equals_the_core_run_bit_for_bit(core: Trajectory) -> None:
    assert fmpy_masters.closed_loop(Version.FMI3).largest_difference_m(core) == 0.0


def test_fmi3_pair_in_feedthrough_order_equals_the_core_run(coupling: Coupling, core: Trajectory) -> None:
    pair = fmpy_masters.stepped(coupling, Order.FEEDTHROUGH, Clock.GRID, version=Version.FMI3)
    difference = pair.largest_difference_m(core)
    print(f"FMPy FMU3Slave pair, feedthrough order, vs core: {difference:.2e} m")
    assert difference <= TIGHT_M
    assert_mission_flown(pair)


def slave(fmu: Fmu3) -> FMU3Slave:
    assert isinstance(fmu.fmu, FMU3Slave)
    return fmu.fmu


def test_time_is_the_independent_variable_read_but_never_set() -> None:
    fmu = Fmu3(PLANT).start(start_time=2.0)
    time = fmu.vr["time"]
    assert next(v for v in fmu.description.modelVariables if v.name == "time").causality == "independent"
    assert fmu.get(["time"]) == [2.0]
    _, terminate, _, last = slave(fmu).doStep(2.0, 0.25)
    assert (terminate, last) == (False, 2.25)
    assert fmu.get(["time", "r[3]"])[0] == 2.25
    assert status_of(fmu.fmu.setFloat64, [time], [3.0]) == ERROR
    assert any("independent variable" in m for m in fmu.errors())
    fmu.free()


@pytest.mark.parametrize(
    ("name", "value", "words"),
    [
        ("omega_cmd[2]", math.nan, "must be finite"),
        ("T_dist[1]", math.inf, "must be finite"),
        ("T_amb", 400.0, "outside its declared range"),
        ("p_amb", 0.0, "outside its declared range"),
    ],
)
def test_bad_values_are_rejected_by_name_and_reset_recovers(name: str, value: float, words: str) -> None:
    fmu = Fmu3(PLANT).start()
    before = fmu.get(["r[3]"])
    assert status_of(fmu.fmu.setFloat64, [fmu.vr[name]], [value]) == ERROR
    assert any(name in m and words in m for m in fmu.errors()), fmu.errors()
    assert fmu.get(["r[3]"]) == before, "nothing was written"
    # FMI 3.0: an error ends in Terminated; stepping on is an illegal call.
    assert status_of(slave(fmu).doStep, 0.0, 0.01) == ERROR
    assert any("illegal call sequence" in m for m in fmu.errors())
    fmu.fmu.reset()
    fmu.fmu.enterInitializationMode(startTime=0.0)
    fmu.fmu.exitInitializationMode()
    slave(fmu).doStep(0.0, 0.01)
    fmu.free()


def test_unknown_references_wrong_types_counts_and_states_are_refused() -> None:
    fmu = Fmu3(CLOSED_LOOP).instantiate()
    assert status_of(fmu.fmu.getFloat64, [77_777]) == ERROR
    assert any("77777" in m for m in fmu.errors())
    fmu.fmu.reset()
    assert status_of(fmu.fmu.getInt32, [fmu.vr["r[1]"]]) == ERROR
    assert any("r[1]" in m and "Float64, not an Int32" in m for m in fmu.errors())
    fmu.fmu.reset()
    assert status_of(fmu.fmu.getFloat64, [fmu.vr["r[1]"]], 2) == ERROR
    assert any("nValues = 2" in m for m in fmu.errors())
    fmu.fmu.reset()
    assert status_of(slave(fmu).doStep, 0.0, 0.01) == ERROR
    assert any("fmi3DoStep: illegal call sequence" in m for m in fmu.errors())
    fmu.fmu.reset()
    # A fixed parameter cannot be set after initialization; a co-simulation instance has no event mode.
    fmu.fmu.enterInitializationMode(startTime=0.0)
    fmu.fmu.exitInitializationMode()
    assert status_of(fmu.fmu.setFloat64, [fmu.vr["m_t"]], [3.0]) == ERROR
    assert any("m_t" in m and "cannot be set" in m for m in fmu.errors())
    fmu.fmu.reset()
    fmu.fmu.enterInitializationMode(startTime=0.0)
    fmu.fmu.exitInitializationMode()
    assert status_of(fmu.fmu.enterEventMode) == ERROR
    fmu.free()


def test_null_pointers_are_refused_without_a_crash() -> None:
    fmu = Fmu3(PLANT).start()
    get = fmu.fmu.dll.fmi3GetFloat64
    get.argtypes = [c_void_p, POINTER(c_uint32), c_size_t, POINTER(c_double), c_size_t]
    get.restype = c_int
    assert get(fmu.fmu.component, (c_uint32 * 1)(0), 1, None, 1) == ERROR
    assert any("null pointer" in m for m in fmu.errors())
    fmu.fmu.reset()
    raw_do_step(fmu)  # sets the argument types
    fmu.fmu.enterInitializationMode(startTime=0.0)
    fmu.fmu.exitInitializationMode()
    assert fmu.fmu.dll.fmi3DoStep(fmu.fmu.component, 0.0, 0.01, True, None, None, None, None) == ERROR
    assert any("fmi3DoStep" in m and "null pointer" in m for m in fmu.errors())
    fmu.free()


def test_wrong_token_and_model_exchange_of_the_controller_are_refused() -> None:
    fmu = Fmu3(PLANT)
    fmu.fmu.guid = "{00000000-0000-0000-0000-000000000000}"
    with pytest.raises(Exception, match="Failed to instantiate"):
        fmu.instantiate()
    assert any("matches none" in m for m in fmu.errors())
    controller = Fmu3(CONTROLLER, model_exchange=True)
    with pytest.raises(Exception, match="Failed to instantiate"):
        controller.instantiate()
    assert any("co-simulation only" in m for m in controller.errors())


def test_logging_off_means_no_callback_until_switched_on() -> None:
    fmu = Fmu3(PLANT).instantiate(logging_on=False)
    assert status_of(fmu.fmu.getFloat64, [77_777]) == ERROR
    assert fmu.messages == [], "loggingOn = false: the callback is never called"
    fmu.fmu.reset()
    fmu.fmu.setDebugLogging(True, [])
    assert status_of(fmu.fmu.getFloat64, [88_888]) == ERROR
    assert any("88888" in m for m in fmu.errors())
    fmu.free()


def test_fmu_state_round_trips_bit_for_bit_and_serialized() -> None:
    names = ["r[1]", "r[2]", "r[3]", "v[1]", "omega[1]", "omega_cmd[3]", "F_cmd"]
    fmu = Fmu3(CLOSED_LOOP).start()
    t = 0.0
    for _ in range(300):
        slave(fmu).doStep(t, 0.1)
        t += 0.1
    state = fmu.fmu.getFMUState()
    blob = fmu.fmu.serializeFMUState(state)
    t_saved = t
    for _ in range(50):
        slave(fmu).doStep(t, 0.1)
        t += 0.1
    later = fmu.get(names)
    fmu.fmu.setFMUState(state)
    assert fmu.get(["time"]) == [t_saved]
    t = t_saved
    for _ in range(50):
        slave(fmu).doStep(t, 0.1)
        t += 0.1
    assert fmu.get(names) == later
    other = Fmu3(CLOSED_LOOP, name="other").start()
    other.fmu.setFMUState(other.fmu.deserializeFMUState(blob))
    t = t_saved
    for _ in range(50):
        slave(other).doStep(t, 0.1)
        t += 0.1
    assert other.get(names) == later
    fmu.fmu.freeFMUState(state)
    plant = Fmu3(PLANT, name="plant").start()
    plant_blob = plant.fmu.serializeFMUState(plant.fmu.getFMUState())
    assert status_of(other.fmu.deserializeFMUState, plant_blob) == ERROR
    assert any("another model" in m for m in other.errors())
    for f in (fmu, other, plant):
        f.free()


def raw_do_step(fmu: Fmu3) -> Callable[[float, float], tuple[int, bool, float]]:
    """fmi3DoStep with its status and outputs (FMPy's wrapper raises on a discard and loses them)."""
    step = fmu.fmu.dll.fmi3DoStep
    flag = POINTER(c_bool)
    step.argtypes = [c_void_p, c_double, c_double, c_bool, flag, flag, flag, POINTER(c_double)]
    step.restype = c_int

    def call(t: float, dt: float) -> tuple[int, bool, float]:
        event, terminate, early, last = c_bool(), c_bool(), c_bool(), c_double()
        status = step(fmu.fmu.component, t, dt, True, byref(event), byref(terminate), byref(early), byref(last))
        return status, terminate.value, last.value

    return call


def test_divergence_is_discarded_with_terminate_never_nan() -> None:
    fmu = Fmu3(PLANT).start()
    fmu.set({"T_dist[3]": 1e4})  # the largest yaw torque declared: the body rate runs away
    do_step = raw_do_step(fmu)
    t, status, terminate, last = 0.0, OK, False, 0.0
    for _ in range(1000):
        status, terminate, last = do_step(t, 0.01)
        if status != OK:
            break
        t = last
    assert status == DISCARD
    assert terminate, "a discarded step asks to terminate"
    assert last == t, "lastSuccessfulTime is the start of the discarded step"
    assert any(s == DISCARD and "discarded" in m for s, _, m in fmu.messages)
    assert all(math.isfinite(v) for v in fmu.get(["r[3]", "Omega[3]", "q[4]"]))
    assert fmu.get(["time"]) == [t]
    assert status_of(slave(fmu).doStep, t, 0.01) == ERROR, "no step after a discard"
    fmu.free()
