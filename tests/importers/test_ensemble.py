"""HexaAirshipEnsemble (FMI 3.0 arrays sized by the structural parameter N)
in FMPy's FMU3Slave: N set in Configuration Mode, T_amb[N] and p_amb[N] set
as arrays, every output array equal bit for bit to N HexaAirship FMUs flown
at those ambients on the same communication grid; nValues that do not match
the array sizes, and N outside Configuration Mode, are errors."""

from __future__ import annotations

import struct

import pytest
from fmpy import simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.fmi3 import FMU3Slave

from fmi3_instance import ERROR, OK, Fmu3, status_of
from nominal import CLOSED_LOOP, ENSEMBLE, Version, fmu_path

# Cold and dense, nominal, hot and thin: inside the declared ranges.
AMBIENTS = [(263.15, 105_000.0), (293.15, 101_325.0), (313.15, 78_418.0)]
STEP_S = 0.01
STEPS = 100  # 1 s: the vehicles take off differently
# The ensemble's outputs and HexaAirship's scalars of one vehicle, in row order.
ROWS = {
    "r": ["r[1]", "r[2]", "r[3]"],
    "v": ["v[1]", "v[2]", "v[3]"],
    "phi": ["phi"],
    "theta": ["theta"],
    "psi": ["psi"],
    "F_cmd": ["F_cmd"],
    "T_cmd": ["T_cmd[1]", "T_cmd[2]", "T_cmd[3]"],
    "F_b": ["F_b"],
}


def slave(fmu: Fmu3) -> FMU3Slave:
    assert isinstance(fmu.fmu, FMU3Slave)
    return fmu.fmu


def ensemble(n: int) -> Fmu3:
    """An instantiated ensemble with N = n (Configuration Mode entered and left)."""
    fmu = Fmu3(ENSEMBLE).instantiate()
    s = slave(fmu)
    s.enterConfigurationMode()
    s.setUInt64([fmu.vr["N"]], [n])
    s.exitConfigurationMode()
    return fmu


def bits(values: list[float]) -> list[bytes]:
    return [struct.pack("<d", x) for x in values]


def test_the_arrays_equal_three_hexa_airship_runs_bit_for_bit() -> None:
    fmu = ensemble(len(AMBIENTS))
    s = slave(fmu)
    s.setFloat64([fmu.vr["T_amb"]], [t for t, _ in AMBIENTS])
    s.setFloat64([fmu.vr["p_amb"]], [p for _, p in AMBIENTS])
    singles = [
        Fmu3(CLOSED_LOOP, name=f"vehicle{i}").start({"T_amb": t, "p_amb": p}) for i, (t, p) in enumerate(AMBIENTS)
    ]
    s.enterInitializationMode(startTime=0.0)
    s.exitInitializationMode()
    n = len(AMBIENTS)
    for k in range(STEPS + 1):
        if k > 0:
            t = (k - 1) * STEP_S
            s.doStep(t, STEP_S)
            for single in singles:
                slave(single).doStep(t, STEP_S)
        if k % 20 != 0:
            continue
        for array, names in ROWS.items():
            values = list(s.getFloat64([fmu.vr[array]], nValues=n * len(names)))
            for i, single in enumerate(singles):
                row = values[i * len(names) : (i + 1) * len(names)]
                assert bits(row) == bits(single.get(names)), f"{array}, vehicle {i}, step {k}"
    assert list(s.getBoolean([fmu.vr["diverged"]], nValues=n)) == [False] * n
    heights = list(s.getFloat64([fmu.vr["r"]], nValues=3 * n))[2::3]
    assert len(set(heights)) == n, f"the ambients change the climb: {heights}"
    for single in singles:
        single.free()
    fmu.free()


@pytest.mark.parametrize(("name", "n_values"), [("r", 8), ("r", 10), ("T_amb", 2), ("phi", 4)])
def test_n_values_that_do_not_match_the_array_sizes_are_errors(name: str, n_values: int) -> None:
    fmu = ensemble(3)
    s = slave(fmu)
    s.enterInitializationMode(startTime=0.0)
    s.exitInitializationMode()
    assert status_of(s.getFloat64, [fmu.vr[name]], n_values) == ERROR
    assert any("nValues" in m and "stand for" in m for m in fmu.errors()), fmu.errors()
    fmu.free()


def test_n_is_a_structural_parameter_set_in_configuration_mode_only() -> None:
    fmu = Fmu3(ENSEMBLE).instantiate()
    s = slave(fmu)
    assert list(s.getUInt64([fmu.vr["N"]])) == [8]
    assert status_of(s.setUInt64, [fmu.vr["N"]], [3]) == ERROR
    assert any("configuration mode" in m for m in fmu.errors())
    fmu.free()
    fmu = Fmu3(ENSEMBLE).instantiate()
    s = slave(fmu)
    s.enterConfigurationMode()
    assert status_of(s.setUInt64, [fmu.vr["N"]], [0]) == ERROR
    assert any("outside its declared range [1, 100000]" in m for m in fmu.errors())
    fmu.free()
    fmu = ensemble(2)
    assert status_of(slave(fmu).setFloat64, [fmu.vr["T_amb"]], [300.0, 400.0]) == ERROR
    assert any("T_amb[2] = 400 rejected" in m for m in fmu.errors())
    fmu.free()
    fmu = ensemble(2)
    assert status_of(slave(fmu).setFloat64, [fmu.vr["T_amb"]], [300.0, 301.0]) == OK
    assert list(slave(fmu).getFloat64([fmu.vr["T_amb"]], nValues=2)) == [300.0, 301.0]
    fmu.free()


def test_simulate_fmu_takes_an_array_start_value_but_cannot_change_n() -> None:
    """FMPy's `simulate_fmu` at the default N = 8: T_amb given as a list, each
    vehicle's lift is V g p / (R_air T) (7), (56) at its own temperature; N
    as a start value is set outside Configuration Mode and refused."""
    path = str(fmu_path(ENSEMBLE, Version.FMI3))
    temperatures = [263.15 + 10.0 * i for i in range(8)]
    result = simulate_fmu(path, stop_time=0.05, output_interval=0.01, start_values={"T_amb": temperatures})
    lift = list(result[-1]["F_b"])
    pressure = 101_325.0
    fmu = Fmu3(ENSEMBLE)
    starts = {v.name: v.start for v in fmu.description.modelVariables}
    volume, gravity, r_air = (float(starts[k]) for k in ("V", "g", "R_air"))
    expected = [volume * gravity * pressure / (r_air * t) for t in temperatures]
    assert lift == pytest.approx(expected, rel=1e-12)
    with pytest.raises(FMICallException):
        simulate_fmu(path, stop_time=0.05, start_values={"N": 3})
