//! Saturated position law (32)-(35).

use super::saturation::saturate_box;
use crate::frames::e3;
use nalgebra::{Matrix3, Vector3};

/// The position controller's data: design mass and lift, gains and force box.
#[derive(Debug, Clone, Copy, serde::Serialize, serde::Deserialize)]
pub struct PositionLaw {
    /// Design translating mass `m = m_t + m_h` (nominal helium), kg.
    pub mass_kg: f64,
    /// Design lift `V g rho_air` (nominal air), N.
    pub lift_n: f64,
    /// Gravitational acceleration `g`, m/s^2.
    pub gravity_m_s2: f64,
    /// `K1` (diagonal), 1/s^2.
    pub k1: Matrix3<f64>,
    /// `K2` (diagonal), 1/s.
    pub k2: Matrix3<f64>,
    /// `F_min` in `S_G`, N.
    pub force_min_n: Vector3<f64>,
    /// `F_max` in `S_G`, N.
    pub force_max_n: Vector3<f64>,
}

impl PositionLaw {
    /// `gamma_p` of (33): `(m g - V g rho_air) e3 + m K1 (rbar - r) - m K2 v`, N.
    pub fn unsaturated_force_n(
        &self,
        reference_m: &Vector3<f64>,
        position_m: &Vector3<f64>,
        velocity_m_s: &Vector3<f64>,
    ) -> Vector3<f64> {
        e3() * (self.mass_kg * self.gravity_m_s2 - self.lift_n) + self.k1 * (reference_m - position_m) * self.mass_kg
            - self.k2 * velocity_m_s * self.mass_kg
    }

    /// Force command `Fbar_G = sigma_[F_min, F_max](gamma_p)` (32), N in `S_G`.
    pub fn force_command_n(
        &self,
        reference_m: &Vector3<f64>,
        position_m: &Vector3<f64>,
        velocity_m_s: &Vector3<f64>,
    ) -> Vector3<f64> {
        saturate_box(
            &self.unsaturated_force_n(reference_m, position_m, velocity_m_s),
            &self.force_min_n,
            &self.force_max_n,
        )
    }
}
