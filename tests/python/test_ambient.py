"""T_amb and p_amb: before initialization and, tunable, in mid-simulation,
they change the densities, the lift and the hold altitude as the physics says."""

from __future__ import annotations

from hexa_uq.fmu.archive import CLOSED_LOOP, PLANT
from hexa_uq.fmu.fmi2 import Fmu

R_AIR, R_HE, V, G, M_T, K1_Z = 286.9, 2077.0, 5.3, 9.81, 9.392, 0.7
NOMINAL = (293.15, 101325.0)


def net_lift(t: float, p: float) -> float:
    """Lift minus weight (7), (56), N."""
    return V * G * p / (R_AIR * t) - (M_T + V * p / (R_HE * t)) * G


def predicted_offset(t: float, p: float) -> float:
    """docs/model.md section 9: dF / (m_nominal K1_33), m."""
    m0 = M_T + V * NOMINAL[1] / (R_HE * NOMINAL[0])
    return (net_lift(t, p) - net_lift(*NOMINAL)) / (m0 * K1_Z)


def hold_altitude(fmu: Fmu, until: float, step: float = 0.05) -> float:
    while fmu.time < until - 1e-9:
        fmu.step(step)
    return fmu.get(["r[3]"])[0]


def test_start_values_set_densities_and_lift() -> None:
    t, p = 273.15, 0.85 * 101325.0
    fmu = Fmu(PLANT).start({"T_amb": t, "p_amb": p})
    rho_air, rho_he, lift = fmu.get(["rho_air", "rho_helium", "F_b"])
    assert abs(rho_air - p / (R_AIR * t)) < 1e-12 and abs(rho_he - p / (R_HE * t)) < 1e-13
    assert abs(lift - V * G * p / (R_AIR * t)) < 1e-10
    fmu.free()


def test_tunable_change_mid_flight_moves_the_hold_altitude_as_predicted() -> None:
    # Hold at P1 of a mission that ends there; change T, p at t = 40 s.
    fmu = Fmu(CLOSED_LOOP).instantiate()
    fmu.slave.setupExperiment(startTime=0.0)
    fmu.slave.setString([fmu.vr["mission"]], ['[{"target_m":[0,0,5],"speed_m_s":0.5,"hold_s":200,"heading_rad":0}]'])
    fmu.slave.enterInitializationMode()
    fmu.slave.exitInitializationMode()
    z_nominal = hold_altitude(fmu, 40.0)
    assert abs(z_nominal - 5.0) < 1e-3
    hot, thin = 313.15, 0.7739 * 101325.0
    z_before = fmu.get(["r[3]"])[0]
    fmu.set({"T_amb": hot, "p_amb": thin})
    # The densities and the lift follow at once; the motion from the next step.
    assert abs(fmu.get(["F_b"])[0] - V * G * thin / (R_AIR * hot)) < 1e-9
    assert fmu.get(["r[3]"])[0] == z_before
    z_hot = hold_altitude(fmu, 140.0)
    assert abs(fmu.get(["F_b"])[0] - V * G * thin / (R_AIR * hot)) < 1e-9
    expected = 5.0 + predicted_offset(hot, thin)
    print(f"mid-flight change to 40 degC, 0.7739 atm: hold z {z_hot:.4f} m, predicted {expected:.4f} m")
    assert abs(z_hot - expected) < 1e-3
    fmu.free()


def test_cold_dense_air_lifts_the_hold() -> None:
    fmu = Fmu(CLOSED_LOOP).instantiate()
    fmu.slave.setupExperiment(startTime=0.0)
    fmu.slave.setString([fmu.vr["mission"]], ['[{"target_m":[0,0,2],"speed_m_s":0.5,"hold_s":100,"heading_rad":0}]'])
    fmu.set({"T_amb": 273.15, "p_amb": 101325.0})
    fmu.slave.enterInitializationMode()
    fmu.slave.exitInitializationMode()
    z = hold_altitude(fmu, 100.0)
    assert abs(z - (2.0 + predicted_offset(273.15, 101325.0))) < 1e-3
    assert predicted_offset(273.15, 101325.0) > 0.5
    fmu.free()
