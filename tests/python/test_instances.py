"""Several instances in one process, also stepped concurrently from threads,
give the same results as one alone; thousands of instantiate/simulate/free
cycles keep memory flat; fmi2Reset gives exactly a fresh instance's results."""

from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from hexa_uq.fmu.archive import CLOSED_LOOP, PLANT
from hexa_uq.fmu.fmi2 import Fmu

PAGE = 4096
OUT = ["r[1]", "r[2]", "r[3]", "psi", "omega[4]", "F_cmd"]
AMBIENTS = [(273.15, 101325.0), (293.15, 101325.0), (313.15, 78417.0), (283.15, 90000.0)]


def fly(ambient: tuple[float, float], name: str, until: float = 45.0, step: float = 0.05) -> list[list[float]]:
    fmu = Fmu(CLOSED_LOOP, name).start({"T_amb": ambient[0], "p_amb": ambient[1]})
    rows = []
    while fmu.time < until - 1e-9:
        fmu.step(step)
        rows.append(fmu.get(OUT))
    fmu.free()
    return rows


def test_parallel_instances_equal_serial_runs() -> None:
    serial = [fly(a, f"serial{i}") for i, a in enumerate(AMBIENTS)]
    with ThreadPoolExecutor(max_workers=len(AMBIENTS)) as pool:
        parallel = list(pool.map(lambda ia: fly(ia[1], f"thread{ia[0]}"), enumerate(AMBIENTS)))
    assert parallel == serial  # bit for bit
    # And the runs differ from each other: the instances really are independent.
    assert serial[0][-1][2] != serial[2][-1][2]


def test_interleaved_instances_do_not_share_state() -> None:
    a = Fmu(CLOSED_LOOP, "a").start({"T_amb": 313.15})
    b = Fmu(CLOSED_LOOP, "b").start()
    for _ in range(400):
        a.step(0.05)
        b.step(0.05)
    za, zb = a.get(["r[3]"])[0], b.get(["r[3]"])[0]
    a.free()
    b.free()
    alone = fly((293.15, 101325.0), "alone", until=20.0)
    assert zb == alone[-1][2]
    assert za != zb


def resident_bytes() -> int:
    return int(Path("/proc/self/statm").read_text().split()[1]) * PAGE


def cycle() -> float:
    fmu = Fmu(PLANT, "soak").start()
    for _ in range(5):
        fmu.step(0.01)
    z = fmu.get(["r[3]"])[0]
    fmu.free()  # FMPy unloads the shared library here
    return z


def test_thousands_of_cycles_keep_memory_flat() -> None:
    for _ in range(200):
        cycle()
    warm = resident_bytes()
    for _ in range(2000):
        assert abs(cycle()) < 1e-9
    growth = resident_bytes() - warm
    print(f"resident memory growth over 2000 instantiate/simulate/free cycles: {growth / 1e6:.2f} MB")
    # A leak of one instance (~3 kB) or one library mapping (~1 MB) per cycle would show as >= 6 MB.
    assert growth < 4e6


def test_reset_gives_exactly_a_fresh_instance() -> None:
    fmu = Fmu(CLOSED_LOOP, "reset").start({"T_amb": 303.15})
    for _ in range(300):
        fmu.step(0.05)
    fmu.slave.reset()
    fmu.slave.setupExperiment(startTime=0.0)
    fmu.slave.enterInitializationMode()
    fmu.slave.exitInitializationMode()
    fmu.time = 0.0
    rows = []
    while fmu.time < 45.0 - 1e-9:
        fmu.step(0.05)
        rows.append(fmu.get(OUT))
    fmu.free()
    # After reset every parameter is back at its start value (T_amb = 20 degC).
    assert rows == fly((293.15, 101325.0), "fresh")
