"""Bad input gets an error status and a logged message naming the problem, and
the instance stays consistent: cleanly in error (values still readable, steps
refused) until fmi2Reset, after which it runs normally."""

from __future__ import annotations

import math
from ctypes import POINTER, byref, c_char_p, c_double, c_int, c_size_t, c_uint, c_void_p

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.fmi2 import fmi2CallbackFunctions

from hexa_uq.fmu.archive import CLOSED_LOOP, CONTROLLER, PLANT, fmu_path
from hexa_uq.fmu.fmi2 import Fmu
from hexa_uq.fmu.status import FMI_DISCARD, FMI_ERROR, FMI_OK, FMI_WARNING, status_of

STATE = ["r[1]", "r[2]", "r[3]", "omega[1]", "psi"]


def started(model: str = CLOSED_LOOP) -> Fmu:
    return Fmu(model).start()


def assert_cleanly_in_error_then_recovers(fmu: Fmu, model: str = CLOSED_LOOP) -> None:
    values = fmu.get(["r[3]"] if model != CONTROLLER else ["omega_cmd[1]"])
    assert all(math.isfinite(v) for v in values)
    assert status_of(fmu.slave.doStep, fmu.time, 0.01) == FMI_ERROR
    assert any("illegal call sequence" in m for m in fmu.errors())
    fmu.slave.reset()
    fmu.slave.setupExperiment(startTime=0.0)
    fmu.slave.enterInitializationMode()
    fmu.slave.exitInitializationMode()
    fmu.time = 0.0
    for _ in range(10):
        fmu.step(0.01)
    fmu.free()


@pytest.mark.parametrize("value", [math.nan, math.inf, -math.inf])
def test_non_finite_input_is_rejected(value: float) -> None:
    fmu = started(PLANT)
    before = fmu.get(["r[3]"])
    assert status_of(fmu.slave.setReal, [fmu.vr["omega_cmd[2]"]], [value]) == FMI_ERROR
    assert any("omega_cmd[2]" in m and "finite" in m for m in fmu.errors())
    assert fmu.get(["r[3]"]) == before
    assert_cleanly_in_error_then_recovers(fmu, PLANT)


@pytest.mark.parametrize(
    ("name", "value"), [("T_amb", 0.0), ("T_amb", -5.0), ("T_amb", 400.0), ("p_amb", 0.0), ("p_amb", 2e5)]
)
def test_ambient_outside_its_declared_range_is_rejected_when_set(name: str, value: float) -> None:
    # Before initialization and, tunable, during the run: the value alone is
    # checked against the declared min/max at the set call itself.
    fmu = Fmu(CLOSED_LOOP).instantiate()
    assert status_of(fmu.slave.setReal, [fmu.vr[name]], [value]) == FMI_ERROR
    assert any(f"{name} = {value:g}" in m and "outside its declared range" in m for m in fmu.errors()), fmu.errors()
    fmu.slave.freeInstance()
    fmu = started()
    fmu.step(0.01)
    assert status_of(fmu.slave.setReal, [fmu.vr[name]], [value]) == FMI_ERROR
    assert any("outside its declared range" in m for m in fmu.errors()), fmu.errors()
    # The rejected value did not reach the model.
    assert fmu.get([name])[0] == {"T_amb": 293.15, "p_amb": 101325.0}[name]
    assert_cleanly_in_error_then_recovers(fmu)


def test_non_finite_parameter_is_rejected_when_set() -> None:
    fmu = Fmu(CLOSED_LOOP).instantiate()
    assert status_of(fmu.slave.setReal, [fmu.vr["T_amb"]], [math.nan]) == FMI_ERROR
    assert any("T_amb = NaN rejected: must be finite" in m for m in fmu.errors()), fmu.errors()
    fmu.slave.freeInstance()


@pytest.mark.parametrize(
    ("name", "value"), [("m_t", -1.0), ("tau_omega", 0.0), ("J[2]", 0.0), ("h", 0.0), ("k_f", 1.0)]
)
def test_table_1_parameter_outside_its_declared_range_is_rejected_when_set(name: str, value: float) -> None:
    fmu = Fmu(PLANT).instantiate()
    assert status_of(fmu.slave.setReal, [fmu.vr[name]], [value]) == FMI_ERROR
    assert any(
        m.startswith(f"fmi2SetReal: {name} = {value:g} rejected: outside its declared range") for m in fmu.errors()
    ), fmu.errors()
    fmu.slave.freeInstance()


@pytest.mark.parametrize(
    ("model", "values", "words"),
    [
        (PLANT, {"b": 1.3}, "semi_axis_b_m"),
        (PLANT, {"h": 0.005, "tau_omega": 0.002}, "must not exceed the rotor time constant"),
        (CLOSED_LOOP, {"F_min[3]": 60.0, "F_max[3]": 50.0}, "force_min_n[3]"),
        (PLANT, {"V": 20.0}, "cannot hover"),
        (PLANT, {"omega_max": 650.0}, "must not exceed omega_max"),
        (CONTROLLER, {"V": 20.0}, "cannot hover"),
        (CONTROLLER, {"omega_max": 650.0}, "must not exceed omega_max"),
    ],
)
def test_rules_between_parameters_are_checked_at_initialization(
    model: str, values: dict[str, float], words: str
) -> None:
    # Each value alone is inside its declared range, so each set succeeds; the
    # rule between them fails when initialization mode is entered.
    fmu = Fmu(model).instantiate()
    fmu.slave.setupExperiment(startTime=0.0)
    for name, value in values.items():
        assert status_of(fmu.slave.setReal, [fmu.vr[name]], [value]) == FMI_OK, fmu.errors()
    assert status_of(fmu.slave.enterInitializationMode) == FMI_ERROR
    assert any("fmi2EnterInitializationMode" in m and words in m for m in fmu.errors()), fmu.errors()
    fmu.slave.freeInstance()


@pytest.mark.parametrize(
    ("model", "values"), [(PLANT, {"a": 0.7, "b": 0.5}), (CLOSED_LOOP, {"F_min[3]": 60.0, "F_max[3]": 70.0})]
)
def test_regression_parameter_validation_does_not_depend_on_set_order(model: str, values: dict[str, float]) -> None:
    # FMPy sets start values one at a time; a = 0.7 alone (with b = 0.8 still)
    # breaks b < a, and F_min[3] = 60 alone breaks F_min < F_max. Both orders work.
    for ordered in (values, dict(reversed(list(values.items())))):
        result = simulate_fmu(str(fmu_path(model)), stop_time=1.0, start_values=ordered)
        assert np.all(np.isfinite(result["r[3]"]))
    # And the values took effect: the plant's added mass follows the new
    # spheroid; the closed loop climbs with the larger minimum thrust.
    if model == CLOSED_LOOP:
        assert result["r[3]"][-1] > simulate_fmu(str(fmu_path(model)), stop_time=1.0)["r[3]"][-1] + 0.1


def test_fixed_parameter_and_output_cannot_be_set() -> None:
    fmu = started()
    assert status_of(fmu.slave.setReal, [fmu.vr["m_t"]], [9.0]) == FMI_ERROR
    assert any("m_t" in m and "fixed parameter" in m for m in fmu.errors())
    fmu.slave.freeInstance()
    fmu = Fmu(PLANT).instantiate()
    assert status_of(fmu.slave.setReal, [fmu.vr["r[1]"]], [1.0]) == FMI_ERROR
    assert any("r[1]" in m and "output" in m for m in fmu.errors())
    fmu.slave.freeInstance()


def test_unknown_value_references_are_rejected() -> None:
    fmu = started()
    assert status_of(fmu.slave.getReal, [99_999]) == FMI_ERROR
    assert any("unknown value reference 99999" in m for m in fmu.errors())
    assert_cleanly_in_error_then_recovers(fmu)
    fmu = started()
    assert status_of(fmu.slave.setReal, [fmu.vr["F_dist[1]"], 12_345], [0.0, 1.0]) == FMI_ERROR
    assert fmu.get(["F_dist[1]"]) == [0.0], "a rejected batch is not applied in part"
    fmu.slave.freeInstance()
    fmu = started()
    assert status_of(fmu.slave.getInteger, [0]) == FMI_ERROR
    assert any("not an Integer" in m for m in fmu.errors())
    fmu.slave.freeInstance()


def test_wrong_state_calls_are_rejected() -> None:
    fmu = Fmu(CLOSED_LOOP).instantiate()
    assert status_of(fmu.slave.doStep, 0.0, 0.01) == FMI_ERROR
    assert any("fmi2DoStep" in m and "illegal call sequence" in m for m in fmu.errors())
    fmu.slave.reset()
    assert status_of(fmu.slave.getReal, [fmu.vr["r[1]"]]) == FMI_ERROR
    fmu.slave.reset()
    assert status_of(fmu.slave.exitInitializationMode) == FMI_ERROR
    fmu.slave.reset()
    fmu.slave.setupExperiment(startTime=0.0)
    fmu.slave.enterInitializationMode()
    assert status_of(fmu.slave.setupExperiment, None, 0.0) == FMI_ERROR
    fmu.slave.reset()
    assert status_of(fmu.slave.terminate) == FMI_ERROR
    fmu.slave.freeInstance()


@pytest.mark.parametrize(
    ("current", "step", "words"),
    [(0.0, 0.0, "positive"), (0.0, -0.01, "positive"), (0.0, math.nan, "positive"), (0.5, 0.01, "does not match")],
)
def test_bad_do_step_arguments_are_rejected(current: float, step: float, words: str) -> None:
    fmu = started()
    assert status_of(fmu.slave.doStep, current, step) == FMI_ERROR
    assert any(words in m for m in fmu.errors()), fmu.errors()
    assert_cleanly_in_error_then_recovers(fmu)


def test_null_pointers_are_rejected_without_a_crash() -> None:
    fmu = started()
    dll = fmu.slave.dll
    get_real = dll.fmi2GetReal
    get_real.argtypes, get_real.restype = [c_void_p, POINTER(c_uint), c_int, POINTER(c_double)], c_int
    vr = (c_uint * 1)(fmu.vr["r[1]"])
    assert get_real(fmu.slave.component, vr, 1, None) == FMI_ERROR
    assert any("null pointer" in m for m in fmu.errors())
    assert get_real(None, vr, 1, (c_double * 1)()) == FMI_ERROR
    set_string = dll.fmi2SetString
    set_string.argtypes, set_string.restype = [c_void_p, POINTER(c_uint), c_int, POINTER(c_char_p)], c_int
    assert set_string(fmu.slave.component, vr, 1, None) == FMI_ERROR
    instantiate = dll.fmi2Instantiate
    instantiate.argtypes = [c_char_p, c_int, c_char_p, c_char_p, c_void_p, c_int, c_int]
    instantiate.restype = c_void_p
    assert instantiate(b"x", 1, fmu.description.guid.encode(), b"", None, 0, 0) is None
    assert instantiate(None, 1, fmu.description.guid.encode(), b"", byref(fmi2CallbackFunctions()), 0, 0) is None
    fmu.slave.freeInstance()


def test_wrong_guid_and_model_exchange_are_refused() -> None:
    fmu = Fmu(PLANT)
    fmu.slave.guid = "{00000000-0000-0000-0000-000000000000}"
    with pytest.raises(Exception, match="Failed to instantiate"):
        fmu.instantiate()
    assert any("matches none" in m for m in fmu.errors())
    other = Fmu(CONTROLLER)  # the plant offers model exchange too
    instantiate = other.slave.dll.fmi2Instantiate
    instantiate.argtypes = [c_char_p, c_int, c_char_p, c_char_p, c_void_p, c_int, c_int]
    instantiate.restype = c_void_p
    assert instantiate(b"me", 0, other.description.guid.encode(), b"", byref(other.callbacks), 0, 0) is None
    assert any("co-simulation only" in m for m in other.errors())


def test_bad_strings_and_log_categories_are_rejected() -> None:
    fmu = Fmu(CLOSED_LOOP).instantiate()
    assert status_of(fmu.slave.setString, [fmu.vr["mission"]], ["[{not json"]) == FMI_ERROR
    assert any("mission" in m and "JSON" in m for m in fmu.errors())
    fmu.slave.reset()
    assert (
        status_of(
            fmu.slave.setString,
            [fmu.vr["mission"]],
            ['[{"target_m":[0,0,5],"speed_m_s":0,"hold_s":1,"heading_rad":0}]'],
        )
        == FMI_ERROR
    )
    assert any("speed_m_s" in m for m in fmu.errors())
    fmu.slave.reset()
    assert status_of(fmu.slave.setDebugLogging, True, ["logNoSuchThing"]) == FMI_ERROR
    assert any("logNoSuchThing" in m for m in fmu.errors())
    fmu.slave.reset()
    assert status_of(fmu.slave.setDebugLogging, True, ["logCalls"]) == FMI_OK
    fmu.slave.setupExperiment(startTime=0.0)
    assert any(c == "logCalls" and "fmi2SetupExperiment" in m for _, c, m in fmu.messages)
    fmu.slave.setDebugLogging(False, ["logCalls"])
    calls_before = sum(c == "logCalls" for _, c, _ in fmu.messages)
    fmu.slave.enterInitializationMode()
    fmu.slave.exitInitializationMode()
    assert sum(c == "logCalls" for _, c, _ in fmu.messages) == calls_before, "logCalls was switched off"
    # Errors are reported whatever the debug logging says.
    fmu.slave.setDebugLogging(False, [])
    assert status_of(fmu.slave.getReal, [77_777]) == FMI_ERROR
    assert any("77777" in m for m in fmu.errors())
    fmu.slave.freeInstance()


def raw_get_real(fmu: Fmu, names: list[str]) -> tuple[int, list[float]]:
    """fmi2GetReal with its status (FMPy's wrapper does not report a warning)."""
    get_real = fmu.slave.dll.fmi2GetReal
    get_real.argtypes, get_real.restype = [c_void_p, POINTER(c_uint), c_size_t, POINTER(c_double)], c_int
    vrs = (c_uint * len(names))(*[fmu.vr[n] for n in names])
    values = (c_double * len(names))()
    status = get_real(fmu.slave.component, vrs, len(names), values)
    return status, list(values)


ZERO_MEASUREMENT = {
    name: 0.0
    for name in [
        "r[1]",
        "r[2]",
        "r[3]",
        "v[1]",
        "v[2]",
        "v[3]",
        "q[1]",
        "q[2]",
        "q[3]",
        "q[4]",
        "Omega[1]",
        "Omega[2]",
        "Omega[3]",
    ]
}


def test_regression_zero_connections_keep_the_last_good_command() -> None:
    # A master that starts every connection at 0 (FMPy's SSP runner, a
    # container reading outputs before it has set inputs) gives the controller
    # q = (0, 0, 0, 0), which is not a rotation. Before the first step that is
    # an input not yet connected: the controller holds its hover command, OK.
    fmu = Fmu(CONTROLLER).start()
    fmu.set(ZERO_MEASUREMENT)
    commands = fmu.vector("omega_cmd", 6)
    status, hover = raw_get_real(fmu, [*commands, "F_cmd"])
    assert status == FMI_OK
    assert len(set(hover[:6])) == 1 and abs(hover[0] - 703.75) < 0.01 and abs(hover[6] - 38.15) < 0.01
    fmu.step(0.001)
    # After a step it is a fault of the master's: the last good command is kept, with a warning.
    fmu.set({"q[4]": 1.0, "r[3]": -5.0})
    status, good = raw_get_real(fmu, commands)
    assert status == FMI_OK and good != hover[:6]
    fmu.step(0.001)
    fmu.set(ZERO_MEASUREMENT)
    status, kept = raw_get_real(fmu, commands)
    assert status == FMI_WARNING
    assert kept == good
    assert any(s == FMI_WARNING and c == "logStatusWarning" and "not a rotation" in m for s, c, m in fmu.messages), (
        fmu.messages
    )
    fmu.step(0.001)  # the run goes on
    fmu.set({"q[4]": 1.0})
    status, _ = raw_get_real(fmu, commands)
    assert status == FMI_OK
    assert not fmu.errors()
    fmu.free()


def test_divergence_is_discarded_never_nan() -> None:
    fmu = started(PLANT)
    fmu.set({"T_dist[3]": 1e4})  # the largest yaw torque declared: the body rate runs away
    status = FMI_OK
    steps = 0
    while status == FMI_OK and steps < 1000:
        status = status_of(fmu.slave.doStep, fmu.time, 0.01)
        if status == FMI_OK:
            fmu.time += 0.01
        steps += 1
    assert status == FMI_DISCARD
    assert any(s == FMI_DISCARD and "discarded" in m and ("diverged" in m or "finite" in m) for s, _, m in fmu.messages)
    values = fmu.get(STATE)
    assert all(math.isfinite(v) for v in values)
    assert abs(fmu.slave.getRealStatus(2) - fmu.time) < 1e-12
    assert fmu.slave.getBooleanStatus(3)
    fmu.slave.terminate()
    fmu.slave.freeInstance()


def test_regression_logging_on_does_not_trace_every_call() -> None:
    # libcosim instantiates with loggingOn = true: that must not cost a
    # formatted line per call. The trace comes only when asked for by name.
    fmu = Fmu(CLOSED_LOOP).instantiate(logging_on=True)
    fmu.slave.setupExperiment(startTime=0.0)
    fmu.slave.enterInitializationMode()
    fmu.slave.exitInitializationMode()
    for _ in range(10):
        fmu.step(0.01)
    assert not any(c == "logCalls" for _, c, _ in fmu.messages), fmu.messages
    fmu.slave.setDebugLogging(True, [])
    fmu.step(0.01)
    assert not any(c == "logCalls" for _, c, _ in fmu.messages), "an empty category list is not a request for the trace"
    fmu.slave.setDebugLogging(True, ["logCalls"])
    fmu.step(0.01)
    assert any(c == "logCalls" and "fmi2DoStep" in m for _, c, m in fmu.messages)
    fmu.free()


def test_regression_stepping_past_the_stop_time_is_an_error() -> None:
    fmu = Fmu(PLANT).instantiate()
    fmu.slave.setupExperiment(startTime=0.0, stopTime=0.05)
    fmu.slave.enterInitializationMode()
    fmu.slave.exitInitializationMode()
    for _ in range(5):
        fmu.step(0.01)  # the last one lands on 0.05 up to rounding: accepted
    assert status_of(fmu.slave.doStep, fmu.time, 0.01) == FMI_ERROR
    assert any("past the stop time" in m for m in fmu.errors()), fmu.errors()
    fmu.slave.freeInstance()


def test_regression_get_string_returns_the_mission_as_set() -> None:
    fmu = Fmu(CLOSED_LOOP).instantiate()
    mission = fmu.vr["mission"]
    text = '[{"target_m":[0,0,1e-3],"speed_m_s":0.5,"hold_s":10,"heading_rad":0}]'
    fmu.slave.setString([mission], [text])
    fmu.slave.setupExperiment(startTime=0.0)
    fmu.slave.enterInitializationMode()
    assert fmu.slave.getString([mission]) == [text.encode()]
    fmu.slave.freeInstance()
