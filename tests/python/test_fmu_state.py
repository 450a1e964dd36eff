"""FMU state: get/set and serialize/deserialize round trips are exact."""

from __future__ import annotations

import pytest

from hexa_uq.fmu.archive import CLOSED_LOOP, CONTROLLER, PLANT
from hexa_uq.fmu.fmi2 import Fmu
from hexa_uq.fmu.status import FMI_ERROR, status_of

OUT = ["r[1]", "r[2]", "r[3]", "v[1]", "psi", "omega[1]", "omega_cmd[3]", "F_cmd", "T_cmd[2]"]


def run(fmu: Fmu, until: float, step: float = 0.01) -> list[float]:
    while fmu.time < until - 1e-9:
        fmu.step(step)
    return fmu.get(OUT)


def test_get_set_state_round_trip_is_bit_exact() -> None:
    fmu = Fmu(CLOSED_LOOP).start()
    run(fmu, 35.0)
    state = fmu.slave.getFMUstate()
    t1 = fmu.time
    first = run(fmu, 45.0)
    fmu.slave.setFMUstate(state)
    fmu.time = t1
    second = run(fmu, 45.0)
    assert first == second  # bit for bit
    fmu.slave.freeFMUstate(state)
    fmu.free()


def test_serialized_state_restores_in_a_fresh_instance() -> None:
    a = Fmu(CLOSED_LOOP, "a").start()
    run(a, 32.5)
    blob = a.slave.serializeFMUstate(a.slave.getFMUstate())
    saved_time = a.time
    expected = run(a, 40.0)
    b = Fmu(CLOSED_LOOP, "b").start()
    b.slave.setFMUstate(b.slave.deSerializeFMUstate(blob))
    b.time = saved_time
    assert run(b, 40.0) == expected
    a.free()
    b.free()


@pytest.mark.parametrize("model", [PLANT, CONTROLLER])
def test_state_round_trip_of_the_other_models(model: str) -> None:
    fmu = Fmu(model).start()
    names = ["r[3]", "omega[2]"] if model == PLANT else ["omega_cmd[1]", "F_cmd", "r_ref[3]"]
    for _ in range(50):
        fmu.step(0.01)
    blob = fmu.slave.serializeFMUstate(fmu.slave.getFMUstate())
    saved_time = fmu.time
    for _ in range(50):
        fmu.step(0.01)
    later = fmu.get(names)
    fmu.slave.setFMUstate(fmu.slave.deSerializeFMUstate(blob))
    fmu.time = saved_time
    for _ in range(50):
        fmu.step(0.01)
    assert fmu.get(names) == later
    fmu.free()


def test_state_from_another_model_or_corrupted_is_rejected() -> None:
    plant = Fmu(PLANT).start()
    closed = Fmu(CLOSED_LOOP).start()
    blob = plant.slave.serializeFMUstate(plant.slave.getFMUstate())
    assert status_of(closed.slave.deSerializeFMUstate, blob) == FMI_ERROR
    assert any("another model" in m for m in closed.errors())
    corrupted = bytearray(plant.slave.serializeFMUstate(plant.slave.getFMUstate()))
    corrupted[40] ^= 0x55
    assert status_of(plant.slave.deSerializeFMUstate, bytes(corrupted)) == FMI_ERROR
    assert any("corrupted" in m for m in plant.errors())
    assert status_of(plant.slave.deSerializeFMUstate, b"\x00" * 3) == FMI_ERROR
    plant.slave.freeInstance()
    closed.slave.freeInstance()
