"""`hexa-uq nominal`: the section-9 facts of the paper's mission as the
command measures them (Section 4: lag of about 2 m, no overshoot, settling
within 5 cm in 10-14 s, hover thrust m g - V g rho_air = 38.15 N)."""

from __future__ import annotations

import csv
from pathlib import Path
from typing import Any

import pytest

from hexa_uq.flight import RunSettings
from hexa_uq.fmu.archive import default_fmu_dir
from hexa_uq.signals import NOMINAL
from hexa_uq.study.nominal import run_nominal


@pytest.fixture(scope="module")
def nominal(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, dict[str, Any]]:
    out = tmp_path_factory.mktemp("nominal")
    return out, run_nominal(out, RunSettings("closed-loop", NOMINAL), default_fmu_dir())


def test_the_five_legs_lag_settle_and_do_not_overshoot(nominal: tuple[Path, dict[str, Any]]) -> None:
    _, metrics = nominal
    legs = metrics["legs"]
    assert [leg["axis"] for leg in legs] == ["z", "x", "y", "x", "y"]
    assert [leg["ramp_s"] for leg in legs] == [[0.0, 10.0], [30.0, 40.0], [60.0, 70.0], [90.0, 100.0], [120.0, 130.0]]
    steady = {"x": 2.0 / 0.5 * 0.5, "y": 1.0 / 0.2 * 0.5, "z": 3.0 / 0.7 * 0.5}  # K2/K1 x 0.5 m/s (Table 2)
    for leg in legs:
        assert leg["steady_ramp_lag_K2_over_K1_times_speed_m"] == pytest.approx(steady[leg["axis"]], rel=1e-12)
        # A 10 s ramp ends a little before the steady lag is reached.
        assert 0.9 * steady[leg["axis"]] < leg["lag_at_ramp_end_m"] < steady[leg["axis"]]
        assert leg["overshoot_m"] < 1e-3
        assert 10.0 <= leg["settling_time_5cm_s"] <= 14.0
        assert abs(leg["error_at_hold_end_m"]) < 0.05


def test_hover_thrust_and_rotor_speed(nominal: tuple[Path, dict[str, Any]]) -> None:
    _, metrics = nominal
    rho_air, rho_he = 101325.0 / (286.9 * 293.15), 101325.0 / (2077.0 * 293.15)
    hover = (9.392 + 5.3 * rho_he) * 9.81 - 5.3 * 9.81 * rho_air
    assert abs(hover - 38.15) < 0.01
    assert metrics["hover_thrust_m_g_minus_lift_n"] == pytest.approx(hover, rel=1e-12)
    for thrust in metrics["hover_thrust_at_hold_ends_n"][1:]:
        assert abs(thrust - hover) < 0.02
    for speed in metrics["hover_rotor_speed_at_hold_ends_rad_s"]:
        assert abs(speed - (hover / (6 * 1.2838e-5)) ** 0.5) < 1.0
    assert all(
        t < b for t, b in zip(metrics["max_abs_torque_command_n_m"], metrics["torque_bound_T_max_n_m"], strict=True)
    )


def test_the_attitude_command_comes_from_the_same_trajectory(nominal: tuple[Path, dict[str, Any]]) -> None:
    out, metrics = nominal
    assert metrics["cosim_1ms_vs_closed_loop_max_position_difference_m"] < 1e-9
    with (out / "nominal.csv").open(newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        rows = list(reader)
    assert header[0] == "time" and {"phi_cmd", "theta_cmd", "r[3]", "omega_cmd[6]"} <= set(header)
    assert len(rows) == 15001 and float(rows[-1][0]) == pytest.approx(150.0)
    # At the start of the first x ramp the pitch command leads the pitch.
    at = next(i for i, r in enumerate(rows) if float(r[0]) >= 31.0)
    assert float(rows[at][header.index("theta_cmd")]) > float(rows[at][header.index("theta")]) > 0.0
    pngs = sorted(p.name for p in (out / "figures").glob("*.png"))
    assert pngs == [
        "fig06_nominal_position.png",
        "fig07_nominal_attitude.png",
        "fig08_nominal_force_command.png",
        "fig09_nominal_torque_command.png",
    ]
