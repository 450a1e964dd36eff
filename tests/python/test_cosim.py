"""Co-simulation of HexaAirshipPlant + HexaAirshipController by a hand-written
FMPy master loop, against the closed-loop FMU; and the sample-period limit of
docs/model.md section 7 (stable below about 9 ms; a 10 ms exchange diverges in yaw)."""

from __future__ import annotations

from functools import lru_cache

import numpy as np
from fmpy import simulate_fmu

from hexa_uq.fmu.archive import CLOSED_LOOP, fmu_path
from hexa_uq.modes.cosim import RECORDED, co_simulate


@lru_cache(maxsize=None)
def coupled(step: float) -> dict[str, np.ndarray]:
    return co_simulate(step)


@lru_cache(maxsize=None)
def closed_loop(controller_period: float) -> np.ndarray:
    return simulate_fmu(str(fmu_path(CLOSED_LOOP)), output_interval=0.01, start_values={"Ts": controller_period})


def largest_difference(a: dict[str, np.ndarray], b: np.ndarray, name: str) -> float:
    assert np.allclose(a["time"], b["time"], atol=1e-9)
    return float(np.max(np.abs(a[name] - b[name])))


def test_coupled_fmus_at_1ms_match_the_closed_loop_fmu() -> None:
    # The same arithmetic in the same order: agreement to rounding. The bound
    # sits far below the effect of the controller forgetting to commit its
    # sample (the rotor-gyroscopic term of (38) then uses stale commands).
    cs, cl = coupled(0.001), closed_loop(0.001)
    for name in RECORDED:
        diff = largest_difference(cs, cl, name)
        print(f"1 ms coupling vs closed-loop FMU, {name}: {diff:.2e}")
        assert diff < 1e-12 * max(1.0, float(np.max(np.abs(cl[name])))), (name, diff)


def test_coupled_fmus_at_5ms_still_fly_the_mission() -> None:
    cs, reference = coupled(0.005), closed_loop(0.001)
    position = max(largest_difference(cs, reference, f"r[{i}]") for i in (1, 2, 3))
    heading = largest_difference(cs, reference, "psi")
    print(f"5 ms coupling vs 1 ms closed loop: position {position:.2e} m, heading {np.degrees(heading):.2e} deg")
    # Sampling at 5 ms instead of 1 ms changes the ramp responses by millimetres.
    assert position < 0.01 and heading < np.radians(0.01)
    # The same sampled system inside one FMU gives the same numbers.
    assert largest_difference(cs, closed_loop(0.005), "r[3]") < 1e-9
    assert np.hypot(cs["r[1]"][-1], cs["r[2]"][-1]) < 0.05 and abs(cs["r[3]"][-1] - 5.0) < 0.05


def test_10ms_exchange_diverges_in_yaw() -> None:
    # docs/model.md section 7: above ~9 ms the rotor-acceleration reaction torque,
    # acting through the hold, drives a growing yaw oscillation that saturates
    # the yaw torque command (0.58 N m). 9 ms is still stable.
    cs = coupled(0.010)
    saturated = cs["time"][np.abs(cs["T_cmd[3]"]) >= 0.58 - 1e-12]
    assert len(saturated) > 0, "the yaw torque never saturated at 10 ms"
    print(
        f"10 ms coupling: yaw torque saturated first at t = {saturated[0]:.2f} s, max |psi| = {np.degrees(np.max(np.abs(cs['psi']))):.3f} deg, final z = {cs['r[3]'][-1]:.3f} m"
    )
    assert 30.0 < saturated[0] < 90.0
    assert abs(cs["r[3]"][-1] - 5.0) > 0.3, "the mission was still flown"
    stable = closed_loop(0.009)
    assert np.max(np.abs(stable["T_cmd[3]"])) < 0.58 and abs(stable["r[3]"][-1] - 5.0) < 0.05
