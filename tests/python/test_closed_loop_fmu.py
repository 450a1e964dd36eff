"""`HexaAirship.fmu` through fmpy.simulate_fmu: it reproduces the core library,
shows the docs/model.md section 9 facts, and does not depend on the output interval."""

from __future__ import annotations

from collections.abc import Callable
from functools import lru_cache

import numpy as np
from fmpy import simulate_fmu

from hexa_uq.fmu.archive import CLOSED_LOOP, fmu_path

# Core CSV column -> FMU variable.
COLUMNS = {f"r{i}_m": f"r[{i}]" for i in (1, 2, 3)} | {f"v{i}_m_s": f"v[{i}]" for i in (1, 2, 3)}
COLUMNS |= {"phi_rad": "phi", "theta_rad": "theta", "psi_rad": "psi", "F_cmd_N": "F_cmd", "F_b_N": "F_b"}
COLUMNS |= {f"Omega{i}_rad_s": f"Omega[{i}]" for i in (1, 2, 3)} | {f"T_cmd{i}_N_m": f"T_cmd[{i}]" for i in (1, 2, 3)}
COLUMNS |= {f"omega{i}_rad_s": f"omega[{i}]" for i in range(1, 7)} | {
    f"omega_cmd{i}_rad_s": f"omega_cmd[{i}]" for i in range(1, 7)
}
COLUMNS |= {f"r_ref{i}_m": f"r_ref[{i}]" for i in (1, 2, 3)}


@lru_cache(maxsize=None)
def fmu_run(output_interval: float = 0.01, **start: float) -> np.ndarray:
    return simulate_fmu(str(fmu_path(CLOSED_LOOP)), output_interval=output_interval, start_values=dict(start))


def test_simulate_fmu_reproduces_the_core_library(core_nominal_run: Callable[[float], dict[str, np.ndarray]]) -> None:
    fmu = fmu_run()
    core = core_nominal_run(0.01)
    assert np.allclose(fmu["time"], core["time_s"], atol=1e-12, rtol=0)
    worst = 0.0
    for column, name in COLUMNS.items():
        scale = max(1.0, float(np.max(np.abs(core[column]))))
        diff = float(np.max(np.abs(fmu[name] - core[column]))) / scale
        worst = max(worst, diff)
        assert diff < 1e-9, f"{name}: relative difference {diff:e}"
    print(f"largest relative difference FMU vs core over {len(COLUMNS)} signals: {worst:.2e}")


def test_section9_facts_on_the_fmu_output() -> None:
    r = fmu_run()
    t = r["time"]

    def at(name: str, time: float) -> float:
        return float(r[name][np.argmin(np.abs(t - time))])

    # Hover thrust 38.15 N and rotor speed ~704 rad/s at the holds.
    for time in (29.9, 89.9, 149.9):
        assert abs(at("F_cmd", time) - 38.15) < 0.02
        assert abs(at("omega[1]", time) - 704.0) < 1.0
    # Ramp-end lags: below K2/K1 x 0.5 m/s (2.14 m in z, 2.0 m in x, 2.5 m in y), near 2 m.
    for time, name, target, steady in ((10.0, "r[3]", 5.0, 2.143), (40.0, "r[1]", 5.0, 2.0), (70.0, "r[2]", 5.0, 2.5)):
        lag = target - at(name, time)
        assert 0.9 * steady < lag < steady, (name, lag)
    # Commands inside their bounds throughout.
    assert np.all(np.abs(r["T_cmd[3]"]) <= 0.58) and np.all(np.abs(r["T_cmd[1]"]) <= 16.3)
    assert np.all((r["F_cmd"] > 2.7) & (r["F_cmd"] < np.linalg.norm([5.8, 5.8, 54.6])))
    for i in range(1, 7):
        assert np.all((r[f"omega_cmd[{i}]"] >= 0) & (r[f"omega_cmd[{i}]"] <= 906.66))
    # Mission complete: at P5 = (0, 0, 5) within 5 cm.
    assert np.hypot(r["r[1]"][-1], r["r[2]"][-1]) < 0.05 and abs(r["r[3]"][-1] - 5.0) < 0.05


def test_results_do_not_depend_on_the_output_interval() -> None:
    fine, coarse = fmu_run(0.01), fmu_run(0.05)
    common = np.isin(np.round(fine["time"], 9), np.round(coarse["time"], 9))
    assert common.sum() == len(coarse)
    for name in ("r[1]", "r[2]", "r[3]", "psi", "omega[1]", "F_cmd"):
        diff = float(np.max(np.abs(fine[name][common] - coarse[name])))
        assert diff < 1e-9 * max(1.0, float(np.max(np.abs(coarse[name])))), (name, diff)


def test_ambient_start_values_move_the_hold_altitude_as_predicted() -> None:
    # 40 degC, 0.7739 atm: offset = dF / (m_nom K1_33) = -2.068 m (docs/model.md section 9,
    # the same formula the core's steady-state test checks); the hold at P1 is
    # 20 s, so compare with the first-order-settled value at the end of the
    # mission's last hold instead: a 20 s hold leaves < 1.5 cm of transient.
    r = fmu_run(0.01, T_amb=313.15, p_amb=0.7739 * 101325.0)
    rho_air = 0.7739 * 101325.0 / (286.9 * 313.15)
    rho_he = 0.7739 * 101325.0 / (2077.0 * 313.15)
    rho_air0, rho_he0 = 101325.0 / (286.9 * 293.15), 101325.0 / (2077.0 * 293.15)
    m0 = 9.392 + 5.3 * rho_he0
    d_f = (5.3 * 9.81 * rho_air - (9.392 + 5.3 * rho_he) * 9.81) - (5.3 * 9.81 * rho_air0 - m0 * 9.81)
    expected = d_f / (m0 * 0.7)
    assert abs(float(r["F_b"][-1]) - 5.3 * 9.81 * rho_air) < 1e-9
    offset = float(r["r[3]"][-1]) - 5.0
    print(f"hold offset at 40 degC, 0.7739 atm: {offset:+.4f} m, predicted {expected:+.4f} m")
    assert abs(offset - expected) < 0.02


def test_disturbance_inputs_shift_the_hold_by_f_over_m_k1() -> None:
    # A constant force F_dist in S_G balances the position law at an offset
    # F / (m K1) (m = m_t + rho_helium V, K1 = diag(0.5, 0.2, 0.7)).
    from hexa_uq.fmu.fmi2 import Fmu

    fmu = Fmu(CLOSED_LOOP).instantiate()
    fmu.slave.setupExperiment(startTime=0.0)
    fmu.slave.setString([fmu.vr["mission"]], ['[{"target_m":[0,0,0],"speed_m_s":1,"hold_s":100,"heading_rad":0}]'])
    fmu.slave.enterInitializationMode()
    fmu.slave.exitInitializationMode()
    fmu.set({"F_dist[1]": 0.5, "F_dist[2]": -0.3})
    while fmu.time < 80.0 - 1e-9:
        fmu.step(0.1)
    m = 9.392 + 5.3 * 101325.0 / (2077.0 * 293.15)
    x, y = fmu.get(["r[1]", "r[2]"])
    assert abs(x - 0.5 / (m * 0.5)) < 1e-3 and abs(y + 0.3 / (m * 0.2)) < 1e-3, (x, y)
    fmu.free()


def test_variable_communication_steps_give_the_same_trajectory() -> None:
    # canHandleVariableCommunicationStepSize: alternating 3 ms and 17 ms steps
    # land on the same controller grid as 10 ms steps.
    from hexa_uq.fmu.fmi2 import Fmu

    regular, irregular = Fmu(CLOSED_LOOP, "regular").start(), Fmu(CLOSED_LOOP, "irregular").start()
    for _ in range(1000):  # 20 s
        regular.step(0.01)
        regular.step(0.01)
        irregular.step(0.003)
        irregular.step(0.017)
    a, b = regular.get(["r[1]", "r[3]", "omega[2]"]), irregular.get(["r[1]", "r[3]", "omega[2]"])
    assert max(abs(x - y) for x, y in zip(a, b)) < 1e-9, (a, b)
    regular.free()
    irregular.free()


def test_a_later_start_time_shifts_the_mission() -> None:
    shifted = simulate_fmu(str(fmu_path(CLOSED_LOOP)), start_time=10.0, stop_time=60.0, output_interval=0.01)
    nominal = fmu_run()
    for name in ("r[1]", "r[3]", "F_cmd"):
        diff = float(np.max(np.abs(shifted[name] - nominal[name][: len(shifted)])))
        assert diff < 1e-9, (name, diff)
    assert abs(shifted["time"][0] - 10.0) < 1e-12


def test_controller_follows_an_external_reference() -> None:
    from hexa_uq.fmu.archive import CONTROLLER
    from hexa_uq.fmu.fmi2 import Fmu

    fmu = Fmu(CONTROLLER).instantiate()
    fmu.slave.setupExperiment(startTime=0.0)
    fmu.slave.setBoolean([fmu.vr["use_external_reference"]], [True])
    fmu.set({"r_ext[1]": 1.0, "r_ext[2]": -2.0, "r_ext[3]": 1.0, "psi_ext": 0.1})
    fmu.slave.enterInitializationMode()
    fmu.slave.exitInitializationMode()
    assert fmu.get(["r_ref[1]", "r_ref[2]", "r_ref[3]", "psi_ref"]) == [1.0, -2.0, 1.0, 0.1]
    # At rest at the origin: (33) pulls towards the reference, +x and -y, more lift.
    fx, fy, fz = fmu.get(["F_cmd_G[1]", "F_cmd_G[2]", "F_cmd_G[3]"])
    m = 9.392 + 5.3 * 101325.0 / (2077.0 * 293.15)
    assert abs(fx - m * 0.5 * 1.0) < 1e-9 and abs(fy - m * 0.2 * -2.0) < 1e-9
    assert abs(fz - (38.15 + m * 0.7 * 1.0)) < 0.01
    # 3 m below the reference, (33) asks 59.7 N: saturated at F_max_3 = 54.6 N (32).
    fmu.set({"r_ext[3]": 3.0})
    assert fmu.get(["F_cmd_G[3]"]) == [54.6]
    fmu.free()
