//! The static balance of the vehicle at given parameters and ambient: densities
//! (56), translating mass `m = m_t + rho_helium V`, lift (7), the thrust that
//! holds it (`m g - F_b`) and the rotor speed that gives that thrust.
//!
//! Computed here once, for the plant (at the true ambient) and for the
//! controller's design model (at its nominal ambient), so that the two cannot
//! drift apart.

use super::aerostatics::lift_n;
use super::atmosphere::Densities;
use super::rotors::ROTOR_COUNT;
use crate::params::{Ambient, ParamError, VehicleParams};

/// Masses and forces of the vehicle at rest in still air.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct StaticBalance {
    /// Air and helium densities (56), kg/m^3.
    pub densities: Densities,
    /// Translating mass `m = m_t + rho_helium V`, kg.
    pub mass_kg: f64,
    /// Aerostatic lift `F_b = V g rho_air` (7), N.
    pub lift_n: f64,
    /// Thrust that holds the vehicle, `m g - F_b`, N (<= 0 if it is lighter
    /// than air or weightless).
    pub hover_thrust_n: f64,
    /// Rotor speed at which six equal rotors give the hover thrust,
    /// `sqrt(max(m g - F_b, 0) / (6 k_f))`, rad/s: 0 for a vehicle that needs
    /// no thrust, and not clamped to `wbar_max` (see [`StaticBalance::require_hover`]).
    pub hover_rotor_speed_rad_s: f64,
}

impl StaticBalance {
    /// The balance of `vehicle` in `ambient` (both validated); an error if a
    /// derived quantity is not finite.
    pub fn of(vehicle: &VehicleParams, ambient: &Ambient) -> Result<Self, ParamError> {
        vehicle.validate()?;
        ambient.validate()?;
        let densities = Densities::of(ambient, vehicle);
        let mass_kg = vehicle.empty_mass_kg + densities.helium_kg_m3 * vehicle.volume_m3;
        let lift_n = lift_n(vehicle.volume_m3, vehicle.gravity_m_s2, densities.air_kg_m3);
        let hover_thrust_n = mass_kg * vehicle.gravity_m_s2 - lift_n;
        let hover_rotor_speed_rad_s = (hover_thrust_n.max(0.0) / (ROTOR_COUNT as f64 * vehicle.k_f)).sqrt();
        let derived = [
            ("air density (kg/m3)", densities.air_kg_m3),
            ("helium density (kg/m3)", densities.helium_kg_m3),
            ("translating mass (kg)", mass_kg),
            ("lift F_b (N)", lift_n),
            ("hover thrust m g - F_b (N)", hover_thrust_n),
            ("hover rotor speed (rad/s)", hover_rotor_speed_rad_s),
        ];
        for (name, value) in derived {
            if !value.is_finite() {
                return Err(ParamError::new(
                    name,
                    value,
                    format!(
                        "must be finite (derived from the vehicle parameters at T = {} K, p = {} Pa)",
                        ambient.temperature_k, ambient.pressure_pa
                    ),
                ));
            }
        }
        Ok(Self {
            densities,
            mass_kg,
            lift_n,
            hover_thrust_n,
            hover_rotor_speed_rad_s,
        })
    }

    /// Rejects a vehicle that cannot hover on its rotors: one that is lighter
    /// than air (the controller's positive thrust bound `F_min_3` would carry
    /// it away) or whose hover speed exceeds `omega_max_rad_s` (the rotors
    /// cannot hold it). The controller's design model and every FMU require it.
    pub fn require_hover(&self, omega_max_rad_s: f64) -> Result<(), ParamError> {
        if self.hover_thrust_n <= 0.0 {
            return Err(ParamError::new(
                "hover thrust m g - F_b (N)",
                self.hover_thrust_n,
                format!(
                    "must be > 0: the lift {} N is not below the weight {} N, so the vehicle cannot hover on its rotors",
                    self.lift_n,
                    self.lift_n + self.hover_thrust_n
                ),
            ));
        }
        if self.hover_rotor_speed_rad_s > omega_max_rad_s {
            return Err(ParamError::new(
                "hover rotor speed (rad/s)",
                self.hover_rotor_speed_rad_s,
                format!(
                    "must not exceed omega_max = {omega_max_rad_s} rad/s: the rotors cannot hold the hover thrust {} N",
                    self.hover_thrust_n
                ),
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nominal_balance_is_the_papers_hover() {
        let v = VehicleParams::default();
        let b = StaticBalance::of(&v, &Ambient::NOMINAL).unwrap();
        // docs/model.md section 9: m g - V g rho_air = 38.15 N, hover speed about 704 rad/s.
        let rho_air = 101_325.0 / (286.9 * 293.15);
        let rho_he = 101_325.0 / (2077.0 * 293.15);
        let thrust = (9.392 + rho_he * 5.3) * 9.81 - 5.3 * 9.81 * rho_air;
        assert!((b.hover_thrust_n - thrust).abs() < 1e-12 && (thrust - 38.15).abs() < 0.01);
        let w = (thrust / (6.0 * 1.2838e-5)).sqrt();
        assert!((b.hover_rotor_speed_rad_s - w).abs() < 1e-9 && (w - 704.0).abs() < 0.5);
        assert!((b.mass_kg * 9.81 - b.lift_n - b.hover_thrust_n).abs() < 1e-12);
    }

    #[test]
    fn a_vehicle_that_cannot_hover_is_rejected_with_the_reason() {
        let light = VehicleParams {
            volume_m3: 20.0,
            ..VehicleParams::default()
        };
        let balance = StaticBalance::of(&light, &Ambient::NOMINAL).unwrap();
        assert_eq!(balance.hover_rotor_speed_rad_s, 0.0);
        let err = balance.require_hover(light.omega_max_rad_s).unwrap_err();
        assert!(err.value < 0.0 && err.reason.contains("not below the weight"), "{err}");
        let v = VehicleParams::default();
        let nominal = StaticBalance::of(&v, &Ambient::NOMINAL).unwrap();
        nominal.require_hover(v.omega_max_rad_s).unwrap();
        let err = nominal.require_hover(700.0).unwrap_err();
        assert!(err.value > 700.0 && err.reason.contains("omega_max"), "{err}");
    }
}
